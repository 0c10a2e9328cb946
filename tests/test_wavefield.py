"""The wave field of rowcouple.pictures.wavefield, checked against the physics it must obey.

None of these checks reads the field's own formulas back: the convected wave and
convection equations are evaluated by finite differences of the field; the
frequency in a row's frame is read from the field's time series and compared with
Eq. (10) (rowcouple.flow.kinematics.row_frequency); continuity across a gap compares
the field with what the row upstream sends (its scattering matrix applied to
what it receives); and the field sampled at each row's reference point, converted
to that row's own (LINSUB) normalisation, is fed through the isolated-row table to
give back the moment that the coupled system computed.
"""

from __future__ import annotations

import math

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

from rowcouple.flow.configurations import configuration_I, configuration_II, kaji_okazaki_pair  # noqa: E402
from rowcouple.coupling.system import couple, isolated_row_coefficients  # noqa: E402
from rowcouple.flow.kinematics import row_frequency  # noqa: E402
from rowcouple.pictures import wavefield as wf  # noqa: E402

CASES = {
    "I-90": (configuration_I(), 1, 1.0, dict(ibpa_deg=90.0)),
    "I-0": (configuration_I(), 1, 1.0, dict(ibpa_deg=0.0)),
    "II-10": (configuration_II(), 1, 1.0, dict(ibpa_deg=10.0)),
    "KO": (kaji_okazaki_pair(0.5, 0.5), 1, 2 * math.pi, dict(m=0.0)),
    "I-decaying": (configuration_I(), 1, 1.0, dict(ibpa_deg=-60.0, include_decaying=True)),
}


def solved(case):
    system, j, lam, kw = CASES[case]
    return system, couple(system, j, lam, **kw)


def gap_points(system, per_region=3, seed=0):
    """Points strictly inside every region outside the rows: (x, y, region)."""
    rng = np.random.default_rng(seed)
    edges = [system[0].le_x - 1.0] + [v for r in system for v in (r.le_x, r.te_x)] + [system[-1].te_x + 1.0]
    pts = []
    for reg in range(len(system) + 1):
        a, b = edges[2 * reg], edges[2 * reg + 1]
        if b - a < 0.05:
            continue
        for x in a + (b - a) * rng.uniform(0.2, 0.8, per_region):
            pts.append((x, rng.uniform(0.0, 2.0), reg))
    return pts


def frames(system):
    return ["absolute"] + list(range(len(system)))


# ------------------------------------------------------------------ the PDEs
@pytest.mark.parametrize("case", list(CASES))
def test_pressure_obeys_the_convected_wave_equation_in_every_gap_and_frame(case):
    system, cs = solved(case)
    for source in range(2 * len(system)):
        field = wf.wave_field(system, cs, source)
        for frame in frames(system):
            mx, my = field.mean_flow(frame)
            h = 2e-3
            worst = 0.0
            for x, y, _ in gap_points(system):
                t = 0.37

                def p(dx=0.0, dy=0.0, dt=0.0):
                    return complex(field.complex_pressure(x + dx, y + dy, t + dt, frame))

                p0 = p()
                # D = d/dt + M . grad, applied twice with central differences on a stencil
                def D(dx, dy, dt):
                    return (p(dx, dy, dt + h) - p(dx, dy, dt - h)
                            + mx * (p(dx + h, dy, dt) - p(dx - h, dy, dt))
                            + my * (p(dx, dy + h, dt) - p(dx, dy - h, dt))) / (2 * h)

                DD = (D(0, 0, h) - D(0, 0, -h) + mx * (D(h, 0, 0) - D(-h, 0, 0))
                      + my * (D(0, h, 0) - D(0, -h, 0))) / (2 * h)
                lap = (p(h, 0) + p(-h, 0) + p(0, h) + p(0, -h) - 4 * p0) / h**2
                scale = (abs(field.k[:2]).max() ** 2 + field.m**2) * max(abs(field.amplitudes[:, :2]).max(), 1e-30)
                scale *= math.exp(max(abs(field.k[:2].imag)) * 4.0)   # decaying waves grow upstream
                worst = max(worst, abs(DD - lap) / scale)
            assert worst < 2e-4, (case, source, frame, worst)


@pytest.mark.parametrize("case", ["I-90", "II-10", "KO"])
def test_vorticity_is_convected_by_the_mean_flow(case):
    system, cs = solved(case)
    field = wf.wave_field(system, cs, 1)
    for frame in frames(system):
        mx, my = field.mean_flow(frame)
        h = 1e-4
        for x, y, reg in gap_points(system):
            def w(dx=0.0, dy=0.0, dt=0.0):
                return complex(field.complex_vorticity(x + dx, y + dy, 0.2 + dt, frame))

            Dw = (w(dt=h) - w(dt=-h) + mx * (w(h) - w(-h)) + my * (w(0, h) - w(0, -h))) / (2 * h)
            assert abs(Dw) <= 1e-6 * (abs(field.k[2]) + 1) * max(abs(w()), 1e-12), (case, frame, reg)
        # and its velocity is divergence free with the curl that complex_vorticity reports
        x, y = gap_points(system)[-1][:2]
        u = lambda dx=0.0, dy=0.0: field.complex_velocity(x + dx, y + dy, 0.0, frame)  # noqa: E731
        div = (u(h)[0] - u(-h)[0] + u(0, h)[1] - u(0, -h)[1]) / (2 * h)
        curl = (u(h)[1] - u(-h)[1] - u(0, h)[0] + u(0, -h)[0]) / (2 * h)
        assert abs(div) < 1e-6 * abs(curl)
        assert abs(curl - field.complex_vorticity(x, y, 0.0, frame)) < 1e-6 * abs(curl)


# ------------------------------------------------------- the gaps' bookkeeping
@pytest.mark.parametrize("case", list(CASES))
def test_the_waves_a_row_sends_are_the_waves_in_the_gap_behind_and_in_front(case):
    system, cs = solved(case)
    n = len(system)
    rng = np.random.default_rng(3)
    for source in [rng.normal(size=n) + 1j * rng.normal(size=n)] + list(range(2 * n)):
        field = wf.wave_field(system, cs, source)
        for l in range(n):
            out = field.row_outgoing(l)                                # (A+, A-, G) leaving row l
            behind = field.amplitudes[l + 1]
            front = field.amplitudes[l]
            tol = 1e-10 * max(1.0, abs(field.amplitudes).max())
            assert abs(out[0] - behind[0]) < tol and abs(out[2] - behind[2]) < tol
            assert abs(out[1] - front[1]) < tol
            # the field just behind the trailing edge is the A+ that row l sends
            x, y = system[l].te_x + 1e-9, 0.3
            direct = out[0] * np.exp(1j * (field.k[0] * x + field.m * y))
            assert abs(field.complex_pressure(x, y, waves=(0,)) - direct) < 1e-8 * max(1.0, abs(direct))


def test_nothing_enters_from_outside_and_rows_are_blank():
    system, cs = solved("I-90")
    field = wf.wave_field(system, cs)
    assert field.amplitudes[0, 0] == 0 and field.amplitudes[0, 2] == 0    # upstream: only A- leaves
    assert field.amplitudes[-1, 1] == 0                                    # downstream: no A-
    for row in system:
        xs = np.linspace(row.le_x, row.te_x, 7)[1:-1]
        assert np.all(np.isnan(field.pressure(xs, 0.4)))
        assert np.all(np.isnan(field.value("vorticity", xs, 0.4)))
    assert np.all(np.isfinite(field.pressure([system[0].le_x, system[0].te_x], 0.0)))


# ---------------------------------------------------------------- frames: Eq. (10)
@pytest.mark.parametrize("case", ["I-90", "II-10", "KO"])
def test_the_frequency_read_in_each_frame_is_eq_10(case):
    system, cs = solved(case)
    kin = cs.kinematics
    j = kin.reference_row
    field = wf.wave_field(system, cs)
    x, y = gap_points(system)[2][:2]
    dt = 1e-3
    for l in range(len(system)):
        # phase advance of the field at a point fixed in row l's frame
        ratio = field.complex_pressure(x, y, dt, l) / field.complex_pressure(x, y, 0.0, l)
        measured = np.angle(ratio) / dt
        eq10 = float(row_frequency(np.ravel(kin.omega[j])[0], field.m, system[j].blade_mach,
                                   system[l].blade_mach))
        assert measured == pytest.approx(eq10, rel=1e-6, abs=1e-9)
        assert field.frequency(l) == pytest.approx(eq10, rel=1e-12, abs=1e-12)
        assert field.frequency(l) == pytest.approx(float(np.ravel(kin.omega[l])[0]), rel=1e-12, abs=1e-12)
    # the same field, the same instant, two frames: equal where the frames coincide (t = 0)
    xs, ys = np.meshgrid(np.linspace(-2, 3, 9), np.linspace(0, 2, 5))
    a, b = field.pressure(xs, ys, 0.0, "absolute"), field.pressure(xs, ys, 0.0, j)
    np.testing.assert_array_equal(np.isnan(a), np.isnan(b))
    np.testing.assert_allclose(a[np.isfinite(a)], b[np.isfinite(b)], atol=1e-12)
    # one period later the picture in each frame repeats
    for frame in frames(system):
        T = field.period(frame)
        if math.isfinite(T):
            np.testing.assert_allclose(np.nan_to_num(field.pressure(xs, ys, T, frame)),
                                       np.nan_to_num(field.pressure(xs, ys, 0.0, frame)), atol=1e-9)


def test_config_I_rotor_and_stator_frames_see_two_frequencies():
    system, cs = solved("I-90")
    field = wf.wave_field(system, cs)
    # the rotor vibrates at Re(omega_bar) = 1: omega = 0.8 a/c in its own frame
    assert field.frequency(1) == pytest.approx(0.8, rel=1e-12)
    # the stators (absolute frame) see omega_2 - m U_rotor = 0.8 + 2.199 * 0.693
    m = math.radians(90.0) * 1.4
    assert field.frequency("absolute") == pytest.approx(0.8 - m * system[1].blade_mach, rel=1e-12)
    assert field.frequency(0) == field.frequency("absolute") == field.frequency(2)


# ------------------------------------------------- the rows' own normalisation
@pytest.mark.parametrize("case", ["I-90", "I-0", "II-10", "I-decaying"])
def test_field_at_each_reference_point_gives_back_the_coupled_moment(case):
    system, j, lam, kw = CASES[case]
    offsets = np.array([0.0, 0.21, -0.13])
    cs = couple(system, j, lam, tangential_offsets=offsets, **kw)
    kin = cs.kinematics
    n = len(system)
    for source in range(2 * n):
        field = wf.wave_field(system, cs, source)
        for l, row in enumerate(system):
            x, y = row.le_x, offsets[l]
            # what reaches row l: the waves of the region in front (A+, G) and behind (A-)
            pa = field.amplitudes[l, 0] * np.exp(1j * (field.k[0] * x + field.m * y))
            pb = field.amplitudes[l + 1, 1] * np.exp(1j * (field.k[1] * x + field.m * y))
            # the field evaluated at the leading edge (it belongs to the region in front)
            assert abs(field.complex_pressure(x, y, waves=(0,)) - pa) < 1e-12 * max(1, abs(pa))
            ux, uy = field.complex_velocity(x, y)
            upwash = (-math.sin(row.stagger) * ux + math.cos(row.stagger) * uy) / row.mach
            lam_l = float(np.ravel(kin.reduced_frequency[l])[0])
            loc = isolated_row_coefficients(row.spacing / row.chord, row.stagger_deg, row.mach, lam_l,
                                            float(field.m * row.spacing), row.elastic_axis, None)
            local = np.array([pa, pb]) / row.mach**2          # per row l's own rho V^2
            moment = loc[0, 2] * local[0] + loc[0, 3] * local[1] + loc[0, 1] * upwash
            expected = (cs.C if source < n else cs.CG)[l, source % n]
            own = (cs.C_isolated if source < n else cs.CG_isolated)[l] if l == source % n else 0.0
            assert abs(moment - (expected - own)) < 1e-9 * max(1.0, abs(expected)), (case, source, l)


def test_decaying_waves_decay_away_from_their_row():
    system, cs = solved("I-decaying")
    field = wf.wave_field(system, cs)
    assert not field.cut_on and np.all(np.abs(field.k[:2].imag) > 0.1)
    rotor = system[1]
    # A- in front of the rotor shrinks upstream, A+ behind it shrinks downstream
    xa = np.linspace(0.02, 0.09, 5)
    assert np.all(np.diff(np.abs(field.complex_pressure(xa, 0.0, waves=(1,)))) > 0)
    xb = np.linspace(rotor.te_x + 0.05, 1.45, 5)
    assert np.all(np.diff(np.abs(field.complex_pressure(xb, 0.0, waves=(0,)))) < 0)
    # the paper's model (decaying waves dropped) keeps only the vorticity wave
    plain = wf.wave_field(system, couple(system, 1, 1.0, ibpa_deg=-60.0))
    assert not np.any(plain.amplitudes[:, :2]) and np.any(plain.amplitudes[:, 2])


# ----------------------------------------------------------------- inputs, drawing
def test_bad_input_names_the_parameter():
    system, cs = solved("I-90")
    with pytest.raises(ValueError, match="source"):
        wf.wave_field(system, cs, 7)
    with pytest.raises(ValueError, match="source"):
        wf.wave_field(system, cs, [1.0, 2.0])
    field = wf.wave_field(system, cs)
    with pytest.raises(ValueError, match="frame"):
        field.pressure(0.0, 0.0, frame="rotor")
    with pytest.raises(ValueError, match="quantity"):
        wf.draw_field(field, "entropy")
    with pytest.raises(ValueError, match="n_frames"):
        wf.animate_field(field, n_frames=1)


def test_static_figure_and_small_animation():
    from matplotlib.figure import Figure
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    system, cs = solved("I-90")
    field = wf.wave_field(system, cs)
    fig = Figure(constrained_layout=True)
    FigureCanvasAgg(fig)
    wf.plot_field(field, fig=fig)
    images = [ax.images[0] for ax in fig.axes if ax.images]
    assert len(images) == 2 and all(np.ma.count_masked(im.get_array()) > 0 for im in images)
    anim = wf.animate_field(field, frame=1, n_frames=4)
    assert anim.times[-1] == pytest.approx(0.75 * field.period(1))
    assert anim.to_jshtml().count("data:image/png;base64") == 4
    # notebook 04 embeds 24 frames; 6 of them here, each frame about the same size:
    # the 24-frame page stays under 2 MB
    html = wf.field_animation_html(field, n_frames=6)
    assert html.count("data:image/jpeg;base64") == 6 and 4 * len(html) < 2_000_000


def test_gallery_table_round_trip_gives_the_same_field():
    table = wf.gallery_data()
    assert tuple(table) == wf.FIELD_COLUMNS and len(table["region"]) == 3 * 4
    system, cs = solved("I-90")
    direct = wf.wave_field(system, cs)
    rebuilt = wf.field_from_table(system, table)
    x, y = np.meshgrid(np.linspace(-2, 3.5, 23), np.linspace(0, 2, 7))
    np.testing.assert_array_equal(np.isnan(direct.pressure(x, y)), np.isnan(rebuilt.pressure(x, y)))
    for q in wf.QUANTITIES:
        a, b = direct.value(q, x, y, 0.3, 1), rebuilt.value(q, x, y, 0.3, 1)
        np.testing.assert_allclose(a[np.isfinite(a)], b[np.isfinite(b)], atol=1e-13)
    with pytest.raises(ValueError, match="regions"):
        wf.field_from_table(kaji_okazaki_pair(0.5, 0.5), table)
