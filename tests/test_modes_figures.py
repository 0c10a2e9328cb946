"""The paper's figures with the coupled-mode model (``rowcouple figures --modes K``)."""

import numpy as np
import pytest

from rowcouple.paper import data as paper
from rowcouple.flow.configurations import I_ROTOR, configuration_I
from rowcouple.response.stability import ac_roots


def test_modes_variant_names_and_refuses_bad_orders():
    assert paper.modes_variant(2) == "modes2"
    assert paper._variant("modes3") == "modes3"
    assert paper.VARIANTS["modes2"]["couple"] == {"modes": 2, "include_decaying": True}
    for bad in (-1, paper.MAX_FIGURE_MODES + 1, 1.5, True, "2"):
        with pytest.raises(ValueError, match="modes"):
            paper.modes_variant(bad)
    with pytest.raises(ValueError, match="modesK"):
        paper._variant("modes")


def test_order_zero_is_the_one_mode_model_with_its_decaying_waves():
    """K = 0 keeps only the excitation's wave: Fig. 3 equals the one-mode model with
    decaying waves, computed directly."""
    table = paper.fig3(variant=paper.modes_variant(0))
    ac = table["solution"] == "AC"
    direct = ac_roots(configuration_I(), I_ROTOR, paper.LAMBDA, paper.FIG3_BETAS,
                      include_decaying=True).root
    np.testing.assert_allclose(table["re"][ac], direct.real, rtol=0, atol=1e-12)
    np.testing.assert_allclose(table["im"][ac], direct.imag, rtol=0, atol=1e-12)


def test_fig3_converges_in_the_scattering_order():
    """Each order adds waves scattered into modes further from cut-on, which decay faster
    across the gaps: the change from K = 1 to 2 is under a tenth of that from 0 to 1.

    Fig. 3's AC roots with the options ``paper.fig3(variant=modes_variant(K))`` passes to
    the sweep, at seven of its IBPAs around the circle (order 2 costs 3 s there instead of
    11 s for all 25): measured 2.1e-2 then 4.3e-4 (over all 25: 2.1e-2, 8.0e-4, then
    4.0e-4 to K = 3)."""
    betas = np.array([-165.0, -135.0, -90.0, -30.0, 30.0, 90.0, 150.0])
    assert set(betas) <= set(paper.FIG3_BETAS)
    roots = [ac_roots(configuration_I(), I_ROTOR, paper.LAMBDA, betas,
                      **paper._couple_options(paper.modes_variant(order))).root for order in (0, 1, 2)]
    first, second = (np.abs(b - a).max() for a, b in zip(roots, roots[1:]))
    assert 1e-3 < first and second < 0.1 * first


def test_the_wave_field_picture_refuses_several_kept_waves():
    """The field is drawn for one kept wave; with more it says so instead of drawing part."""
    from rowcouple.pictures import wavefield

    with pytest.raises(ValueError, match="one kept wave"):
        wavefield.gallery_data(modes=1, include_decaying=True)
    assert paper._reference_point_options("modes2") == {}
    assert paper._reference_point_options("paper") == {"reference_points": "paper"}


GALLERY4 = __import__("pathlib").Path(__file__).resolve().parent.parent / "docs" / "figures" / "modes4"


@pytest.mark.parametrize("name", list(paper.COLUMNS))
def test_the_four_mode_gallery_records_its_data(name):
    """docs/figures/modes4 (``rowcouple figures --modes 4``, notebook 12 section 2.3): every
    PNG was drawn from the committed CSV beside it."""
    from PIL import Image

    from rowcouple.paper import figures

    png, data = GALLERY4 / f"{name}.png", GALLERY4 / f"{name}.csv"
    assert png.exists() and data.exists()
    assert Image.open(png).text.get("Description", "") == f"{figures.DATA_TAG} {figures.file_sha256(data)}"


def test_the_four_mode_gallery_is_the_codes():
    """Its numbers are the current code's: Fig. 9 at resonance and the least stable root of
    Fig. 6 at delta/c = 0.8 computed again with K = 4 (the whole gallery takes about 1.5 minutes)."""
    import csv

    from rowcouple.flow.configurations import configuration_II
    from rowcouple.response import forced
    from rowcouple.response.stability import dc_roots

    with open(GALLERY4 / "fig9.csv") as fh:
        rows = [r for r in csv.DictReader(fh) if r["solution"] == "AC"]
    k = len(rows) // 2
    ratio = float(rows[k]["frequency_ratio"])
    opts = dict(modes=4, include_decaying=True)
    live = forced.forced_response(configuration_II(), [ratio], **opts).ratio_ac[0]
    assert abs(live - float(rows[k]["response_ratio"])) < 1e-9
    with open(GALLERY4 / "fig6.csv") as fh:
        dc_all = {r["delta_over_c"]: r for r in csv.DictReader(fh) if r["solution"] == "DC_all"}
    row = dc_all["0.8"]
    live = dc_roots(configuration_I(0.8), I_ROTOR, paper.LAMBDA, [float(row["beta_deg"])], **opts).root
    assert abs(float(np.max(live.real)) - float(row["re"])) < 1e-9


def test_the_four_mode_gallerys_fig2_reaches_the_limit_of_the_domain():
    """Fig. 2's coupled-mode curve leaves out only the Mach numbers beyond the supported
    domain (M >= 0.92 at K = 4): the figure run no longer bounds its cascades' kernels, whose
    modal sums the reference rule now samples on panels instead of forming as one array."""
    import csv

    from rowcouple.response import noise

    with open(GALLERY4 / "fig2.csv") as fh:
        rows = list(csv.DictReader(fh))
    gap = str(noise.DEFAULT_GAP)
    coupled = {float(r["relative_mach"]) for r in rows if r["solution"] == "coupled" and r["gap_over_c"] == gap}
    isolated = {float(r["relative_mach"]) for r in rows if r["solution"] == "isolated" and r["gap_over_c"] == gap}
    outside = set(noise.beyond_domain(sorted(isolated), modes=4, include_decaying=True))
    assert outside and min(outside) >= 0.92
    assert coupled == isolated - outside
    assert paper.fig2_note(paper.modes_variant(4)).startswith(f"the coupled-mode curve leaves out M >= {min(outside):.4g}")
