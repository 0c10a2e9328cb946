"""Layer 7, paper: Buffum's figures and claims, reproduced.

* :mod:`~rowcouple.paper.data`: the data of every figure and the figure registry;
* :mod:`~rowcouple.paper.verdicts`: the paper's claims (``paper_claims.csv``),
  measured on those data and judged;
* :mod:`~rowcouple.paper.reconstruction`: the labelled reconstruction of the
  program behind the published figures;
* :mod:`~rowcouple.paper.figures`: ``rowcouple figures``, which writes them all.

May import every layer below it, pictures included.

``rowcouple.paper`` was a module before 0.2: its names are still served here,
with a :class:`DeprecationWarning` naming :mod:`rowcouple.paper.data` and
:mod:`rowcouple.paper.verdicts`.
"""


def __getattr__(name):
    from .._moved import forward

    return forward("paper", name)
