"""The paper's published values live in one registry (rowcouple.pictures.published).

The figures, the claims table, the reconstruction and these tests read them from
there; nothing else writes one of those numbers down.
"""

import csv
from importlib import resources

import pytest

from rowcouple.flow.configurations import configuration_I, configuration_II
from rowcouple.paper import reconstruction, verdicts
from rowcouple.pictures import explorer_data, plotting, published, widgets
from rowcouple.pictures.published import PUBLISHED


def _raw_claims():
    with resources.files("rowcouple.paper").joinpath("paper_claims.csv").open("r", newline="") as fh:
        return list(csv.DictReader(fh))


def test_every_entry_is_well_formed():
    for name, entry in PUBLISHED.items():
        figure, _, what = name.partition(".")
        assert figure == f"fig{entry.figure}" and what, name
        assert entry.values and all(isinstance(v, float) for v in entry.values), name
        assert entry.unit in ("deg", "s", "-") and entry.wording and entry.quantity, name


def test_the_claims_table_names_published_values_instead_of_repeating_them():
    numbers = {v for entry in PUBLISHED.values() for v in entry.values}
    used = set()
    for row in _raw_claims():
        for item in filter(None, (x.strip() for x in row["paper_value"].split(";"))):
            if item[:1].isalpha():
                assert item in PUBLISHED, (row["id"], item)
                used.add(item)
            else:   # a judgement's own threshold (0 for "stable", a share), never a published number
                assert float(item) not in numbers or float(item) == 0.0, (row["id"], item)
    # every published value is judged by some claim, except the solidities that only label Fig. 10's curves
    assert set(PUBLISHED) - used == {"fig10.high_solidity", "fig10.low_solidity"}


def test_claims_read_the_registry():
    table = verdicts.claim_table()
    assert table["fig9_resonance"].paper_value == (1.45,)
    assert table["fig10_solidity_155"].paper_value == (1.6, 0.85)
    assert table["fig6_unstable_below"].paper_value == (0.0, 0.31)
    assert table["fig3_ac_flutter"].paper_value == published.values("fig3.ac_flutter_betas")


def test_the_old_names_are_the_registry_values():
    assert plotting.PAPER_FIG3_FLUTTER_BETA_DEG == (75.0, 120.0)
    assert plotting.PAPER_FIG9_PEAK_RATIO == published.value("fig9.peak_ratio")
    assert plotting.PAPER_FIG9_OFF_RESONANCE_RATIO == published.value("fig9.off_resonance_ratio")
    assert plotting.PAPER_FIG10_HIGH_RANGE == (published.value("fig10.high_min"), published.value("fig10.high_max"))
    assert plotting.PAPER_FIG10_LOW_LEVEL == published.value("fig10.low_level")
    assert plotting.PAPER_FIG6_UNSTABLE_BELOW == published.value("fig6.unstable_below")
    assert reconstruction.PAPER_CLAIMS["fig3_unstable_15"] == published.values("fig3.ac_flutter_betas")
    assert reconstruction.PAPER_CLAIMS["fig8_unstable"] == published.values("fig8.unstable_betas")
    assert reconstruction.PAPER_CLAIMS["fig6_stabilising_above"] == published.value("fig6.stabilising_above")


def test_the_sliders_start_at_the_configurations_values():
    """The widgets' paper values are Tables 1 and 2 as the configurations hold them."""
    assert widgets.PAPER_VALUES is explorer_data.PAPER_VALUES
    assert widgets.PAPER_VALUES == {"I": {"gap": 0.1, "rotor_solidity": 1.4, "mach": 0.8},
                                    "II": {"gap": 0.5, "rotor_solidity": 1.5, "mach": 0.8}}
    assert widgets.explorer_system("I", **widgets.PAPER_VALUES["I"]) == configuration_I()
    assert widgets.explorer_system("II", **widgets.PAPER_VALUES["II"]) == configuration_II()


def test_a_bad_name_says_which_names_exist():
    with pytest.raises(ValueError, match="fig9.peak_ratio"):
        published.values("fig9.peak")
    with pytest.raises(ValueError, match="single published number"):
        published.value("fig3.rotor_window")


def test_the_claims_live_in_verdicts_only():
    from rowcouple.paper import data

    for name in ("claims", "claim_table", "judge", "CLAIM_COLUMNS"):
        assert hasattr(verdicts, name) and not hasattr(data, name)
