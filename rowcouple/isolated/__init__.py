"""Layer 3, isolated: one blade row alone.

* :mod:`~rowcouple.isolated.interface`: the contract an isolated-row model meets
  (:class:`~rowcouple.isolated.interface.IsolatedRowModel`), the normalisation of
  its answers, and the cache every coupled solve reads;
* :mod:`~rowcouple.isolated.cascade`: the flat-plate cascade (Whitehead's LINSUB
  method), the first such model: one cascade at one IBPA, its conventions and its
  response; built from
* :mod:`~rowcouple.isolated.kernel`: its integral equation's kernel and quadrature,
* :mod:`~rowcouple.isolated.batched`: the influence matrices of many IBPAs at once
  (the product rule), and
* :mod:`~rowcouple.isolated.reference`: the graded reference rule, its kernel sampled on
  the Chebyshev panels of :mod:`~rowcouple.isolated.panels`;
* :mod:`~rowcouple.isolated.linsub`: the LINSUB coefficient table of one row.

A second isolated-row model plugs in here by implementing the interface; nothing
above this layer changes. May import: :mod:`rowcouple.base`, :mod:`rowcouple.flow`.
Knows nothing of the coupling.

``rowcouple.isolated`` was a module before 0.2: its names are still served here,
with a :class:`DeprecationWarning` naming :mod:`rowcouple.isolated.interface`.
"""


def __getattr__(name):
    from .._moved import forward

    return forward("isolated", name)
