"""rowcouple.pictures.schematic draws the rows where the geometry puts them.

The expected numbers are the geometry's own facts (axial extent c cos(stagger),
the paper's leading-edge stations, pitch c/solidity), not read back from the
drawing code.
"""

from __future__ import annotations

import math

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from rowcouple.pictures import schematic  # noqa: E402
from rowcouple.flow.configurations import configuration_I, configuration_II, kaji_okazaki_pair  # noqa: E402


def axes():
    fig = Figure()
    FigureCanvasAgg(fig)
    return fig.add_subplot(1, 1, 1)


def blades(ax):
    out = {}
    for line in ax.lines:
        gid = line.get_gid() or ""
        if gid.startswith("blade-"):
            _, l, n = gid.split("-", 2)
            out[(int(l), int(n))] = (np.asarray(line.get_xdata(), float), np.asarray(line.get_ydata(), float))
    return out


# (system, leading edges, chords * cos(stagger), staggers [deg], pitches, gaps)
CASES = {
    "I": (configuration_I(), [-1.0, 0.1, 1.5], [1.0, 0.5, 1.0], [0, 60, 0], [1 / 1.5, 1 / 1.4, 1 / 1.5], [0.1, 0.9]),
    "II": (configuration_II(), [-1.0, 0.0, 1.5], [0.5, 1.0, 0.5], [60, 0, 60], [1 / 1.5, 1 / 1.3, 1 / 1.5],
           [0.5, 0.5]),
    "Kaji-Okazaki": (kaji_okazaki_pair(0.5, 0.25), [0.0, math.cos(math.radians(30)) + 0.25],
                     [math.cos(math.radians(30))] * 2, [30, -30], [1.0, 1.0], [0.25]),
}


@pytest.mark.parametrize("case", list(CASES))
def test_blades_at_their_true_stations_stagger_and_pitch(case):
    system, le, extent, stagger, pitch, _ = CASES[case]
    ax = schematic.draw_system(system, axes(), n_blades=3)
    drawn = blades(ax)
    for l in range(len(system)):
        mine = sorted((n, xy) for (k, n), xy in drawn.items() if k == l)
        assert len(mine) >= 3
        for n, (x, y) in mine:
            assert x[0] == pytest.approx(le[l], abs=1e-12)
            assert x[1] - x[0] == pytest.approx(extent[l], abs=1e-12)
            assert math.degrees(math.atan2(y[1] - y[0], x[1] - x[0])) == pytest.approx(stagger[l], abs=1e-9)
        ys = np.array([xy[1][0] for _, xy in mine])
        np.testing.assert_allclose(np.diff(ys), pitch[l], atol=1e-12)


@pytest.mark.parametrize("case", list(CASES))
def test_gaps_are_dimensioned_with_system_gaps(case):
    system, le, extent, _, _, gaps = CASES[case]
    ax = schematic.draw_system(system, axes())
    labels = {t.get_gid(): t.get_text() for t in ax.texts if (t.get_gid() or "").startswith("gap-label")}
    assert labels == {f"gap-label-{k}": f"{g:.2f} c" for k, g in enumerate(gaps)}
    np.testing.assert_allclose(system.gaps, gaps, atol=1e-12)
    arrows = {a.get_gid(): a for a in ax.texts if (a.get_gid() or "").startswith("gap-") and
              not a.get_gid().startswith("gap-label")}
    for k, g in enumerate(gaps):
        a = arrows[f"gap-{k}"]
        (x0, _), (x1, _) = a.xyann, a.xy
        assert x0 == pytest.approx(le[k] + extent[k], abs=1e-12)
        assert x1 - x0 == pytest.approx(g, abs=1e-12)


def test_frame_velocities_are_arrows_of_the_frame_speed():
    system = configuration_I()
    ax = schematic.draw_system(system, axes())
    arrows = {a.get_gid(): a for a in ax.texts if (a.get_gid() or "").startswith("frame-velocity")}
    assert set(arrows) == {"frame-velocity-1"}                # only the rotor moves
    a = arrows["frame-velocity-1"]
    assert a.xy[1] - a.xyann[1] == pytest.approx(system[1].blade_mach, abs=1e-12)
    # seen from the rotor, the stators move at +0.693 and the rotor stands still
    ax = schematic.draw_system(system, axes(), frame=1)
    arrows = {a.get_gid(): a for a in ax.texts if (a.get_gid() or "").startswith("frame-velocity")}
    assert set(arrows) == {"frame-velocity-0", "frame-velocity-2"}
    assert arrows["frame-velocity-0"].xy[1] - arrows["frame-velocity-0"].xyann[1] == pytest.approx(
        -system[1].blade_mach, abs=1e-12)


def test_blades_move_with_their_frame_and_are_clocked():
    system = configuration_I()
    t = 0.3
    seg = {(l, n): p for l, n, p, _ in schematic.blade_segments(system, (-5, 5), t=t, frame="absolute",
                                                              tangential_offsets=[0.0, 0.1, 0.0])}
    assert seg[(1, 0)][1] == pytest.approx(0.1 + system[1].blade_mach * t)
    assert seg[(0, 1)][1] == pytest.approx(system[0].spacing)
    seg = {(l, n): p for l, n, p, _ in schematic.blade_segments(system, (-5, 5), t=t, frame=1)}
    assert seg[(1, 0)][1] == pytest.approx(0.0) and seg[(0, 0)][1] == pytest.approx(-system[1].blade_mach * t)


def test_bad_input():
    with pytest.raises(ValueError, match="n_blades"):
        schematic.draw_system(configuration_I(), axes(), n_blades=0)
    with pytest.raises(ValueError, match="frame"):
        schematic.draw_system(configuration_I(), axes(), frame=3)
    with pytest.raises(ValueError, match="frame"):
        schematic.frame_speed(configuration_I(), "rotor")


def test_gallery_geometry_table_rebuilds_the_configurations():
    table = schematic.gallery_data()
    assert tuple(table) == schematic.GEOMETRY_COLUMNS
    assert schematic.system_from_table(table, "I").gaps.round(12).tolist() == [0.1, 0.9]
    for label, system in (("I", configuration_I()), ("II", configuration_II())):
        rebuilt = schematic.system_from_table(table, label)
        assert [(r.le_x, r.stagger_deg, r.spacing, r.blade_mach) for r in rebuilt] == \
            [(r.le_x, r.stagger_deg, r.spacing, r.blade_mach) for r in system]
    fig = Figure()
    FigureCanvasAgg(fig)
    schematic.gallery_draw(table, fig)
    assert len(fig.axes) == 2
    with pytest.raises(ValueError, match="configuration"):
        schematic.system_from_table(table, "III")


@pytest.mark.parametrize("module", ["rowcouple.pictures.schematic", "rowcouple.pictures.wavefield", "rowcouple.pictures.linked_explorer"])
def test_docstring_examples(module):
    import doctest
    import importlib

    result = doctest.testmod(importlib.import_module(module), optionflags=doctest.ELLIPSIS, verbose=False)
    assert result.attempted > 0 and result.failed == 0
