"""Layer 5, response: structure plus aerodynamics.

* :mod:`~rowcouple.response.structure`: the torsional equations of motion of one
  and of several flexible rows (Eqs. (1)-(8), (10)-(13)) and their input checks;
* :mod:`~rowcouple.response.eigenproblem`: their roots, :math:`\\det A = 0`, for one
  row (NC, AC; Eqs. (23)-(24)) and for all rows (DC, Eq. (9));
* :mod:`~rowcouple.response.amplitudes`: the forced amplitudes, :math:`A x = B`;
* :mod:`~rowcouple.response.stability`: flutter over the IBPA, isolated (NC),
  aerodynamically coupled (AC) and dynamically coupled (DC), with its results in
  :mod:`~rowcouple.response.roots`;
* :mod:`~rowcouple.response.forced`: forced response to a wake;
* :mod:`~rowcouple.response.noise`: the Kaji-Okazaki rotor-stator noise case.

May import every layer below: base, flow, isolated, coupling.
"""
