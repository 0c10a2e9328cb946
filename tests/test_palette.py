"""One colour per row role (rowcouple.pictures.palette) in every picture of the rows."""

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

from matplotlib.colors import same_color  # noqa: E402

from rowcouple.flow.configurations import configuration_I, configuration_II  # noqa: E402
from rowcouple.pictures import palette, schematic, wavefield  # noqa: E402


def test_roles_follow_the_motion_and_the_names():
    assert [palette.row_role(r) for r in configuration_II()] == ["rotor", "stator", "rotor"]
    assert [palette.row_role(n) for n in ("Rotor 1", "stator", "row 2")] == ["rotor", "stator", None]
    assert palette.position_names(configuration_I()) == ("stator (upstream)", "rotor", "stator (downstream)")


def test_a_role_keeps_its_colour_whatever_its_index():
    one, two = palette.row_colours(configuration_I()), palette.row_colours(configuration_II())
    assert same_color(one[1], palette.ROLE_COLOURS["rotor"]) and same_color(two[1], palette.ROLE_COLOURS["stator"])
    # the two rows of one role: two shades, neither the other role's colour nor the unstable pink
    for shades, other in ((one[::2], "rotor"), (two[::2], "stator")):
        assert not same_color(*shades)
        for c in shades:
            assert not same_color(c, palette.ROLE_COLOURS[other]) and not same_color(c, palette.UNSTABLE_COLOUR)
    assert palette.row_colours(["row 0", "row 1"]) == palette.OTHER_ROW_COLOURS[:2]


@pytest.mark.parametrize("system", [configuration_I(), configuration_II()], ids=["I", "II"])
def test_the_rows_to_scale_are_drawn_in_their_role_colours(system):
    ax = schematic.draw_system(system)
    colours = palette.row_colours(system)
    for line in ax.lines:
        gid = line.get_gid() or ""
        if gid.startswith("blade-"):
            assert same_color(line.get_color(), colours[int(gid.split("-")[1])])
    labels = {t.get_text(): t.get_color() for t in ax.texts if (t.get_gid() or "").startswith("row-label")}
    assert all(same_color(labels[row.name], c) for row, c in zip(system, colours))


def test_the_wave_field_names_its_rows():
    table = wavefield.gallery_data()
    fig = wavefield.gallery_draw(table)
    panels = [ax for ax in fig.axes if ax.images]            # the field panels, not their colour bars
    assert len(panels) == 2
    for ax in panels:
        names = [t.get_text() for t in ax.texts if (t.get_gid() or "").startswith("row-label")]
        assert names == [r.name for r in configuration_I()]
    assert np.isfinite(fig.axes[0].get_xlim()).all()
