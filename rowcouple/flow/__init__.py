"""Layer 2, flow: the stream, the rows in it and the waves it carries.

* :mod:`~rowcouple.flow.modes`: acoustic and vortical modes of a uniform stream
  (Eq. (14), cut-on);
* :mod:`~rowcouple.flow.rows`: a blade row and a system of rows (geometry, stream);
* :mod:`~rowcouple.flow.configurations`: the paper's configurations I and II and the
  Kaji-Okazaki pair, with their row indices;
* :mod:`~rowcouple.flow.kinematics`: one wave seen from every row's frame
  (Eqs. (10)-(12)), IBPA reduction and cut-on boundaries;
* :mod:`~rowcouple.flow.lattice`: which waves a system makes (the coupled-mode
  bookkeeping).

May import: :mod:`rowcouple.base`.
"""
