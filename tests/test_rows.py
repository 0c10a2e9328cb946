"""Blade rows, row systems and the paper's configurations (Tables 1-2)."""

import dataclasses
import math

import numpy as np
import pytest

from rowcouple.flow.configurations import configuration_I, configuration_II, kaji_okazaki_pair
from rowcouple.flow.rows import FLOW_TOLERANCE, BladeRow, RowSystem

SIN60 = math.sin(math.radians(60.0))


def stator(**changes):
    base = dict(chord=1.0, solidity=1.5, stagger_deg=0.0, mach=0.4, blade_mach=0.0, le_x=0.0,
                name="stator")
    base.update(changes)
    return BladeRow(**base)


def rotor(**changes):
    base = dict(chord=1.0, solidity=1.4, stagger_deg=60.0, mach=0.8, blade_mach=-0.8 * SIN60,
                le_x=1.0, name="rotor")
    base.update(changes)
    return BladeRow(**base)


# --- BladeRow validation ---------------------------------------------------------

@pytest.mark.parametrize(
    "field, value",
    [
        ("chord", -1.0),
        ("chord", 0.0),
        ("solidity", 0.0),
        ("stagger_deg", 90.0),
        ("stagger_deg", -90.0),
        ("mach", 1.0),
        ("mach", -0.1),
        ("radius_of_gyration", 0.0),
        ("mass_ratio", -200.0),
        ("natural_frequency_ratio", 0.0),
        ("damping", -0.001),
        ("chord", float("nan")),
        ("mach", float("nan")),
        ("blade_mach", float("inf")),
        ("le_x", float("nan")),
        ("elastic_axis", float("-inf")),
        ("solidity", "dense"),
    ],
)
def test_bad_parameter_is_named(field, value):
    with pytest.raises(ValueError, match=field):
        stator(**{field: value})


@pytest.mark.parametrize("field, valid", [("chord", "> 0"), ("stagger_deg", "90"), ("mach", "< 1")])
def test_nan_message_gives_valid_range(field, valid):
    with pytest.raises(ValueError, match=valid):
        stator(**{field: float("nan")})


def test_name_must_be_str():
    with pytest.raises(ValueError, match="name"):
        stator(name=3)


def test_defaults_and_frozen():
    row = stator()
    assert (row.elastic_axis, row.radius_of_gyration, row.mass_ratio) == (0.5, 0.4, 200.0)
    assert (row.natural_frequency_ratio, row.damping) == (1.0, 0.005)
    with pytest.raises(dataclasses.FrozenInstanceError):
        row.chord = 2.0


def test_row_properties():
    r = rotor(chord=2.0, solidity=1.6, le_x=0.25)
    assert r.spacing == pytest.approx(1.25)
    assert r.stagger == pytest.approx(math.pi / 3)
    assert r.axial_extent == pytest.approx(1.0)
    assert r.te_x == pytest.approx(1.25)
    assert r.mach_axial == pytest.approx(0.4)
    # documented convention: relative swirl along +y, frame speed along -y for the rotor
    assert r.mach_tangential_relative == pytest.approx(+0.6928, abs=1e-4)
    assert r.blade_mach == pytest.approx(-0.6928, abs=1e-4)
    assert r.mach_tangential_absolute == pytest.approx(0.0, abs=1e-15)


def test_zero_mach_row_allowed_alone_but_not_in_system():
    row = stator(mach=0.0)
    with pytest.raises(ValueError, match="mach must be > 0"):
        RowSystem.of(row)


# --- RowSystem validation --------------------------------------------------------

def test_system_needs_a_row():
    with pytest.raises(ValueError, match="at least one"):
        RowSystem(())


def test_overlapping_rows_named():
    with pytest.raises(ValueError, match=r"row 0 \('stator'\).*row 1 \('rotor'\)"):
        RowSystem.of(stator(le_x=0.0), rotor(le_x=0.9))


def test_rows_out_of_order_rejected():
    with pytest.raises(ValueError, match="upstream first"):
        RowSystem.of(stator(le_x=3.0), rotor(le_x=0.0))


def test_touching_rows_allowed():
    system = RowSystem.of(stator(le_x=-1.0), rotor(le_x=0.0), stator(le_x=0.5, name="s2"))
    np.testing.assert_allclose(system.gaps, [0.0, 0.0], atol=1e-12)


def test_inconsistent_axial_mach_named():
    with pytest.raises(ValueError, match="axial Mach number") as info:
        RowSystem.of(stator(), stator(le_x=2.0, mach=0.45, name="fast"))
    message = str(info.value)
    assert "'fast'" in message and "0.45" in message and "0.001" in message


def test_inconsistent_tangential_mach_named():
    with pytest.raises(ValueError, match="absolute tangential Mach") as info:
        RowSystem.of(stator(), rotor(blade_mach=-0.6))
    message = str(info.value)
    assert "'rotor'" in message and "'stator'" in message and "uniform" in message


def test_table_rounding_is_within_tolerance():
    # Table 1 prints U/a = -0.693; that passes the 1e-3 check (0.8 sin 60 = 0.69282).
    system = RowSystem.of(stator(le_x=-1.0), rotor(le_x=0.1, blade_mach=-0.693))
    assert 1e-4 < system.flow_nonuniformity < FLOW_TOLERANCE


def test_replace_row_revalidates():
    system = configuration_I()
    moved = system.replace_row(1, le_x=0.5)
    np.testing.assert_allclose(moved.gaps, [0.5, 0.5], atol=1e-12)
    assert system[1].le_x == pytest.approx(0.1)  # original untouched
    with pytest.raises(ValueError, match="overlap"):
        system.replace_row(1, le_x=1.2)


# --- configurations --------------------------------------------------------------

def test_configuration_I_geometry():
    system = configuration_I()
    assert [r.name for r in system] == ["stator 1", "rotor", "stator 2"]
    np.testing.assert_allclose([r.le_x for r in system], [-1.0, 0.1, 1.5])
    np.testing.assert_allclose(system.gaps, [0.1, 0.9], atol=1e-12)
    assert system[1].axial_extent == pytest.approx(0.5)
    np.testing.assert_allclose(configuration_I(delta=1.0).gaps, [1.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(configuration_I(delta=0.0).gaps, [0.0, 1.0], atol=1e-12)


def test_configuration_I_table_1():
    system = configuration_I()
    assert [r.solidity for r in system] == [1.5, 1.4, 1.5]
    assert [r.stagger_deg for r in system] == [0.0, 60.0, 0.0]
    assert [r.mach for r in system] == [0.4, 0.8, 0.4]
    np.testing.assert_allclose([r.blade_mach for r in system], [0.0, -0.693, 0.0], atol=5e-4)
    assert all(r.chord == 1.0 and r.elastic_axis == 0.4 and r.radius_of_gyration == 0.4 for r in system)
    assert all(r.mass_ratio == 200 and r.natural_frequency_ratio == 1 and r.damping == 0.005 for r in system)
    assert system.flow_nonuniformity < 1e-15  # exact U/a, not the rounded table value
    assert system.mach_axial == pytest.approx(0.4)
    assert system.mach_tangential_absolute == pytest.approx(0.0, abs=1e-15)


def test_configuration_II_geometry_and_table_2():
    system = configuration_II()
    assert [r.name for r in system] == ["rotor 1", "stator", "rotor 3"]
    np.testing.assert_allclose(system.gaps, [0.5, 0.5], atol=1e-12)
    assert system[2].le_x - system[0].te_x == pytest.approx(2.0)
    assert [r.solidity for r in system] == [1.5, 1.3, 1.5]
    assert [r.stagger_deg for r in system] == [60.0, 0.0, 60.0]
    assert all(r.elastic_axis == 0.5 for r in system)
    assert system.flow_nonuniformity < 1e-15
    np.testing.assert_allclose(configuration_II(upstream_gap=1.0).gaps, [1.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(configuration_II(upstream_gap=0.0).gaps, [0.0, 1.0], atol=1e-12)
    assert configuration_II(rotor_solidity=1.55)[2].solidity == 1.55


@pytest.mark.parametrize(
    "make, name",
    [
        (lambda: configuration_I(delta=1.01), "delta"),
        (lambda: configuration_I(delta=-0.1), "delta"),
        (lambda: configuration_I(delta=float("nan")), "delta"),
        (lambda: configuration_II(upstream_gap=1.5), "upstream_gap"),
        (lambda: configuration_II(rotor_solidity=0.0), "rotor_solidity"),
        (lambda: kaji_okazaki_pair(1.0, 0.5), "mach"),
        (lambda: kaji_okazaki_pair(0.0, 0.5), "mach"),
        (lambda: kaji_okazaki_pair(0.5, -0.1), "gap"),
    ],
)
def test_configuration_parameter_errors(make, name):
    with pytest.raises(ValueError, match=name):
        make()


def test_kaji_okazaki_pair():
    system = kaji_okazaki_pair(0.6, 0.3)
    up, down = system
    assert (up.stagger_deg, down.stagger_deg) == (30.0, -30.0)
    assert (up.solidity, down.solidity, up.chord, down.chord) == (1.0, 1.0, 1.0, 1.0)
    assert down.blade_mach == 0.0 and up.blade_mach == pytest.approx(-0.6)
    assert up.le_x == 0.0
    np.testing.assert_allclose(system.gaps, [0.3])
    # both rows see absolute swirl -M sin 30 and axial M cos 30
    assert up.mach_tangential_absolute == pytest.approx(-0.3)
    assert down.mach_tangential_absolute == pytest.approx(-0.3)
    assert system.flow_nonuniformity < 1e-15


def test_the_earlier_field_names_still_read_and_replace():
    system = configuration_II()
    row = system[0]
    assert row.radius_gyration == row.radius_of_gyration == 0.4
    assert row.frequency_ratio == row.natural_frequency_ratio == 1.0
    detuned = system.replace_row(0, frequency_ratio=1.5, radius_gyration=0.5)
    assert detuned[0].natural_frequency_ratio == 1.5 and detuned[0].radius_of_gyration == 0.5


# --- row indices of the configurations ---------------------------------------------

def test_row_index_constants_name_the_rows_they_claim():
    """Each configuration's index constants point at the row of that name and kind."""
    from rowcouple.flow import configurations as cf

    cases = [
        (configuration_I(), {"stator 1": cf.I_STATOR_1, "rotor": cf.I_ROTOR, "stator 2": cf.I_STATOR_2}),
        (configuration_II(), {"rotor 1": cf.II_ROTOR_1, "stator": cf.II_STATOR, "rotor 3": cf.II_ROTOR_3}),
        (kaji_okazaki_pair(0.5, 0.5), {"rotor": cf.PAIR_ROTOR, "stator": cf.PAIR_STATOR}),
    ]
    for system, indices in cases:
        assert sorted(indices.values()) == list(range(len(system)))
        for name, k in indices.items():
            assert system[k].name == name and system.index(name) == k
            # a rotor moves (U != 0), a stator does not
            assert (system[k].blade_mach != 0.0) == name.startswith("rotor")
    # upstream first: the pair's rotor sheds the wakes onto the stator downstream of it
    pair = kaji_okazaki_pair(0.5, 0.5)
    assert pair[cf.PAIR_ROTOR].te_x <= pair[cf.PAIR_STATOR].le_x
    # the row studied in Figs. 3-10 is the middle one of both configurations
    assert cf.I_ROTOR == cf.II_STATOR == 1


def test_no_other_module_defines_row_indices():
    """Row indices are defined once, in rowcouple.flow.configurations, named after their system:
    no module keeps its own ROTOR/STATOR/MIDDLE integer (two once meant different systems)."""
    import ast
    import pathlib

    import rowcouple
    from rowcouple.response import forced
    from rowcouple.response import noise
    from rowcouple.paper import data as paper
    from rowcouple.paper import reconstruction
    from rowcouple.pictures import widgets

    pattern = ("ROTOR", "STATOR", "MIDDLE")
    found = []
    for path in sorted(pathlib.Path(rowcouple.__file__).parent.rglob("*.py")):
        for node in ast.parse(path.read_text()).body:
            if not isinstance(node, ast.Assign):
                continue
            values = node.value.elts if isinstance(node.value, ast.Tuple) else [node.value]
            if not all(isinstance(v, ast.Constant) and type(v.value) is int for v in values):
                continue
            for target in node.targets:
                names = target.elts if isinstance(target, ast.Tuple) else [target]
                found += [(path.name, n.id) for n in names
                          if isinstance(n, ast.Name) and any(p in n.id for p in pattern)]
    assert found and {f for f, _ in found} == {"configurations.py"}, found
    for module in (forced, noise, paper, reconstruction, widgets):
        for old in ("ROTOR", "STATOR", "MIDDLE"):
            assert not hasattr(module, old), f"{module.__name__}.{old}"


def test_row_system_index_by_name():
    system = configuration_I()
    assert [system.index(r.name) for r in system] == [0, 1, 2]
    with pytest.raises(ValueError, match=r"'stator 1' \(row 0\), 'rotor' \(row 1\), 'stator 2' \(row 2\); got 'stator'"):
        system.index("stator")
    twins = RowSystem.of(stator(le_x=0.0), stator(le_x=2.0))
    with pytest.raises(ValueError, match="2 rows are called 'stator'"):
        twins.index("stator")
