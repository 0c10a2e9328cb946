"""Layer 4, coupling: rows together through the waves they reflect and transmit.

* :mod:`~rowcouple.coupling.system`: the paper's one-wave system of Eqs. (15)-(22)
  for one IBPA (and the coupled-mode model, ``modes=K``): influence coefficients;
* :mod:`~rowcouple.coupling.sweep`: the same system for many IBPAs and gaps in
  one batched solve;
* :mod:`~rowcouple.coupling.reference_points`: where each row's wave amplitudes
  are referred (the bookkeeping choices of the coupling);
* :mod:`~rowcouple.coupling.tandem`: the direct two-row solve, an independent check
  of the coupled-mode model.

May import: :mod:`rowcouple.base`, :mod:`rowcouple.flow`, :mod:`rowcouple.isolated`.

``rowcouple.coupling`` was a module before 0.2: its names are still served here,
with a :class:`DeprecationWarning` naming :mod:`rowcouple.coupling.system`.
"""


def __getattr__(name):
    from .._moved import forward

    return forward("coupling", name)
