r"""The values Buffum (1995) publishes in the Results section: one registry.

Every number the paper states about its Figs. 3-10 is here once, with the
paper's own words and its unit. The figures draw them
(:mod:`rowcouple.pictures.plotting`), the claims table judges against them
(``rowcouple/paper/paper_claims.csv`` names an entry instead of repeating its
number; :mod:`rowcouple.paper.verdicts`), the reconstruction's scan compares with
them (:mod:`rowcouple.paper.reconstruction`) and the tests read them from here.

The registry sits in the pictures layer, the lowest layer that draws a
published value, so that the figures and the paper layer above read the same
entries. The paper's *inputs* (Tables 1 and 2) are not here: they are the row
systems of :mod:`rowcouple.flow.configurations`.

Examples
--------
>>> values("fig3.ac_flutter_betas")
(75.0, 90.0, 105.0, 120.0)
>>> value("fig9.peak_ratio")
1.45
>>> PUBLISHED["fig9.peak_ratio"].wording
'nearly 45 % greater'
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Published", "PUBLISHED", "values", "value"]


@dataclass(frozen=True)
class Published:
    """One value the paper states.

    Attributes
    ----------
    figure : int
        The figure the statement is about (3..10).
    quantity : str
        What the number measures.
    values : tuple of float
        The number(s), as printed.
    unit : str
        Unit of :attr:`values` (``"-"`` for a ratio or a count).
    wording : str
        The paper's words.
    """

    figure: int
    quantity: str
    values: tuple
    unit: str
    wording: str


def _entry(figure, quantity, numbers, unit, wording):
    return Published(figure, quantity, tuple(float(v) for v in numbers), unit, wording)


#: Every published value, by name ``"figN.what"``.
PUBLISHED = {
    "fig3.rotor_window": _entry(3, "cut-on window of the configuration-I rotor at lambda = 1",
                                (-20.3, 146.4), "deg", "-20.3 < beta < 146.4 deg"),
    "fig3.ac_flutter_betas": _entry(3, "IBPAs (15 deg grid) at which the AC root of the rotor flutters",
                                    (75.0, 90.0, 105.0, 120.0), "deg", "75 <= beta <= 120 deg"),
    "fig4.roots_per_beta": _entry(4, "DC roots at each super-resonant IBPA", (3,), "-", "three solutions"),
    "fig4.computing_time": _entry(4, "computing time of the Fig. 4 DC solutions", (300.0,), "s",
                                  "about 5 min (80486 PC)"),
    "fig6.unstable_below": _entry(6, "gap delta/c below which the rotor flutters (AC)", (0.31,), "-",
                                  "unstable for delta/c < 0.31"),
    "fig6.stabilising_above": _entry(6, "gap delta/c above which the coupling is stabilising", (0.8,), "-",
                                     "stabilising for delta/c > 0.8"),
    "fig7.stator_window": _entry(7, "cut-on window of the configuration-II stator at lambda = 1",
                                 (-19.2, 19.2), "deg", "beta = +-19.2 deg"),
    "fig8.unstable_betas": _entry(8, "cut-on IBPAs at which a DC root of configuration II flutters",
                                  (10.0, 15.0), "deg", "10, 15 deg"),
    "fig9.peak_ratio": _entry(9, "AC stator response over the isolated response at resonance", (1.45,), "-",
                              "nearly 45 % greater"),
    "fig9.off_resonance_ratio": _entry(9, "AC stator response over the isolated response away from resonance",
                                       (1.2,), "-", "about 20 % greater"),
    "fig10.high_solidity": _entry(10, "rotor solidity c/s of the widely varying curve", (1.55,), "-",
                                  "(c/s) rotor = 1.55"),
    "fig10.high_max": _entry(10, "largest peak ratio over the gap at rotor solidity 1.55", (1.60,), "-",
                             "nearly 60 % above the isolated stator"),
    "fig10.high_min": _entry(10, "smallest peak ratio over the gap at rotor solidity 1.55", (0.85,), "-",
                             "15 % below the isolated stator"),
    "fig10.low_solidity": _entry(10, "rotor solidity c/s of the nearly flat curve", (1.45,), "-",
                                 "(c/s) rotor = 1.45"),
    "fig10.low_level": _entry(10, "peak ratio at rotor solidity 1.45, little varying with the gap", (1.13,), "-",
                              "about 13 % greater than the isolated stator"),
}


def values(name) -> tuple:
    """The number(s) of the published value ``name`` (a key of :data:`PUBLISHED`).

    Raises
    ------
    ValueError
        If ``name`` is not a key; the message lists the keys.
    """
    try:
        return PUBLISHED[name].values
    except (KeyError, TypeError):
        raise ValueError(f"name must be one of the published values {', '.join(PUBLISHED)}; got {name!r}") from None


def value(name) -> float:
    """The single number of the published value ``name``.

    Raises
    ------
    ValueError
        If ``name`` is not a key of :data:`PUBLISHED`, or names more than one number.
    """
    numbers = values(name)
    if len(numbers) != 1:
        raise ValueError(f"name must name a single published number; {name!r} holds {len(numbers)}: "
                         f"{numbers}; use values()")
    return numbers[0]
