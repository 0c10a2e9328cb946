"""Layer 5, response: structure plus aerodynamics.

* :mod:`~rowcouple.response.structure`: the torsional equations of motion of one
  and of several flexible rows (Eqs. (1)-(9), (13), (23)-(24)) and their roots;
* :mod:`~rowcouple.response.stability`: flutter over the IBPA, isolated (NC),
  aerodynamically coupled (AC) and dynamically coupled (DC);
* :mod:`~rowcouple.response.forced`: forced response to a wake;
* :mod:`~rowcouple.response.noise`: the Kaji-Okazaki rotor-stator noise case.

May import every layer below: base, flow, isolated, coupling.
"""
