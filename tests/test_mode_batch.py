"""The coupled-mode batch (rowcouple.coupling.mode_batch): many positions per excitation wave,
solved by elimination, held to the dense solve, to the single solve and to its limits."""

import time

import numpy as np
import pytest

from rowcouple.base import progress
from rowcouple.base.errors import DomainError
from rowcouple.coupling import mode_batch, scattering, tandem
from rowcouple.coupling.sweep import CoupledSweep, couple_sweeps
from rowcouple.coupling.system import couple, kept_waves
from rowcouple.flow.configurations import configuration_I, configuration_II, kaji_okazaki_pair
from rowcouple.isolated import interface as isolated
from rowcouple.response import noise


def _dense_solution(cs):
    """The same system solved densely (3nW unknowns, :func:`solve_wave_systems`), from cs.rows."""
    rows = cs.rows
    stack = [np.stack([getattr(r, f) for r in rows])[None] for f in ("scatter", "motion", "gust", "moment_in")]
    return scattering.solve_wave_systems(*stack, cs.C_isolated[None], cs.CG_isolated[None])


@pytest.mark.parametrize("system, j, beta, K", [(configuration_I(0.3), 1, -30.0, 2),
                                                (configuration_II(0.2, 1.55), 1, 60.0, 1)])
def test_elimination_equals_the_dense_solve(system, j, beta, K):
    """Eliminating the downstream-running waves changes nothing but rounding: the (n-1)W
    system and the full 3nW system of the same rows give the same C and waves."""
    cs = couple(system, j, 1.0, ibpa_deg=beta, modes=K, include_decaying=True)
    C, CG, inc, up, down = (x[0] for x in _dense_solution(cs))
    scale = np.abs(cs.C).max()
    assert np.abs(cs.C - C).max() <= 1e-12 * scale
    assert np.abs(cs.CG - CG).max() <= 1e-12 * np.abs(cs.CG).max()
    n, W = len(system), cs.n_waves
    inc_scaled = cs.incoming_modes * np.exp(cs.log_scale[0])[:, :, :, None]
    assert np.allclose(inc_scaled.reshape(n, 3 * W, 2 * n), inc, rtol=0, atol=1e-12 * np.abs(inc).max())


def test_elimination_carries_the_convected_remainder():
    """Two rows of one frame: the remainder terms (extra couplings) enter the recursion; the
    dense solve with the same terms agrees."""
    system = tandem.tandem_system(1.0, 30.0, 0.5, 0.5, blades=(1, 2))
    cs = couple(system, 0, 1.0, ibpa_deg=20.0, modes=3, include_decaying=True, tangential_offsets=[0.0, 0.1])
    from rowcouple.coupling.convected import remainder_couplings, remainder_terms

    lam = np.real(cs.wave_kinematics.reduced_frequency)
    extra = remainder_terms(list(cs.rows), remainder_couplings(system, cs.lattice, list(cs.rows),
                                                               _refs(), np.array([0.0, 0.1]), lam))
    assert extra, "the pair is summed in closed form"
    rows = cs.rows
    stack = [np.stack([getattr(r, f) for r in rows])[None] for f in ("scatter", "motion", "gust", "moment_in")]
    C = scattering.solve_wave_systems(*stack, cs.C_isolated[None], cs.CG_isolated[None], extra)[0][0]
    assert np.abs(cs.C - C).max() <= 1e-12 * np.abs(cs.C).max()


def _refs():
    from rowcouple.coupling.reference_points import resolve_reference_points

    return resolve_reference_points("faithful")


def test_a_batch_of_positions_equals_the_single_solves_bit_for_bit():
    """Which positions share a batch (and which cut-off slots the others keep) does not change
    a bit of any one of them."""
    systems = [configuration_I(d) for d in (0.05, 0.3, 0.5, 0.9)]
    betas = [-30.0, 90.0]
    sweeps = couple_sweeps(systems, 1, 1.0, betas, modes=2, include_decaying=True)
    for s, sw in zip(systems, sweeps):
        for k, b in enumerate(betas):
            cs = couple(s, 1, 1.0, ibpa_deg=b, modes=2, include_decaying=True)
            assert np.array_equal(sw.C[k], cs.C) and np.array_equal(sw.CG[k], cs.CG)
            assert np.array_equal(sw.C_isolated[k], cs.C_isolated)


def test_sweep_items_are_not_held_but_solved_again_on_access():
    """A coupled-mode sweep keeps its stacked arrays only (a gap study of 101 positions would
    otherwise hold gigabytes of row matrices); an item is the single solve."""
    sw = couple_sweeps([configuration_I(0.4)], 1, 1.0, [45.0], modes=1, include_decaying=True)[0]
    assert isinstance(sw, CoupledSweep) and callable(sw._items)
    again = couple(configuration_I(0.4), 1, 1.0, ibpa_deg=45.0, modes=1, include_decaying=True)
    assert np.array_equal(sw[0].C, again.C)


def test_chunks_bound_the_memory_of_a_gap_study(monkeypatch):
    """With a chunk of one position the answer is the same bit for bit."""
    systems = [configuration_I(d) for d in (0.2, 0.4, 0.6)]
    whole = couple_sweeps(systems, 1, 1.0, [30.0], modes=1, include_decaying=True)
    monkeypatch.setattr(mode_batch, "CHUNK_BYTES", 1)
    chunked = couple_sweeps(systems, 1, 1.0, [30.0], modes=1, include_decaying=True)
    for a, b in zip(whole, chunked):
        assert np.array_equal(a.C, b.C)


def test_a_limit_is_met_before_any_cascade_is_built():
    """Kaji-Okazaki pair at M = 0.93 with K = 4: the fourth-order waves reach the rotor at
    five times the blade-passing frequency, beyond the kernel budget. The refusal names the
    row and comes before a single isolated response is computed."""
    pair = kaji_okazaki_pair(0.93, noise.DEFAULT_GAP)
    isolated.cache_clear()
    t0 = time.perf_counter()
    with pytest.raises(DomainError, match=r"row \d .*scattered wave at reduced frequency .*kernel") as info:
        couple(pair, 1, noise.REDUCED_FREQUENCY, m=noise.COUPLING_WAVENUMBER, modes=4, include_decaying=True)
    assert time.perf_counter() - t0 < 2.0
    assert isolated.cache_info().currsize == 0
    assert info.value.parameter in ("n_points", "n_modes", "reduced_frequency")


def test_a_sweep_checks_every_wave_before_the_first_solve():
    """The last IBPA of the sweep is beyond the domain: nothing is solved before the refusal."""
    pair = kaji_okazaki_pair(0.93, noise.DEFAULT_GAP)
    waves = kept_waves(pair, 1, noise.REDUCED_FREQUENCY, None, noise.COUPLING_WAVENUMBER, 4, False)
    with pytest.raises(DomainError):
        mode_batch.check_classes(pair, waves[1], waves[3], None, None, False)
    isolated.cache_clear()
    good = noise.COUPLING_WAVENUMBER
    with pytest.raises(DomainError):
        couple_sweeps([kaji_okazaki_pair(0.93, 0.5)], 1, noise.REDUCED_FREQUENCY, m=[good, good], modes=4,
                      include_decaying=True, allow_large=False)
    assert isolated.cache_info().currsize == 0


def test_fig2_of_a_coupled_mode_model_leaves_out_only_the_mach_numbers_beyond_the_domain():
    machs = [0.5, 0.9, 0.93, 0.95]
    outside = noise.beyond_domain(machs, modes=4, include_decaying=True)
    assert outside == [0.93, 0.95]
    assert noise.beyond_domain(machs) == []
    with pytest.raises(DomainError):
        noise.fig2_data(machs=[0.93], gaps=[0.5], modes=4, include_decaying=True)
    # a caller's kernel bound (here 244 MiB; a figure run sets none) leaves out more
    assert noise.beyond_domain([0.5, 0.85], max_kernel_elements=1.6e7, modes=4, include_decaying=True) == [0.85]
    from rowcouple.paper import data as paper

    # the figure run leaves out only what is beyond the domain (no kernel bound of its own)
    note = paper.fig2_note(paper.modes_variant(4), machs=[0.5, 0.85, 0.95])
    assert note.startswith("the coupled-mode curve leaves out M >= 0.95 (1 Mach number)")
    assert "supported domain" in note
    assert paper.fig2_note("faithful") is None


def test_progress_is_reported_per_wave_only_when_asked():
    lines = []
    with progress.reporting(lines.append, interval=0.0):
        couple_sweeps([configuration_I(0.5)], 1, 1.0, [0.0, 60.0, 120.0], modes=0, include_decaying=True)
    waves = [line for line in lines if " · " not in line]
    assert waves == [f"coupled-mode waves {k}/3" for k in (0, 1, 2)]
    # each line holds every loop, outermost first: the waves, the rows, the classes of a row
    assert "coupled-mode waves 1/3 · rows done (isolated responses) 2/3 · " \
           "classes done (isolated cascades) 0/1" in lines
    assert all(line.startswith("coupled-mode waves") for line in lines)
    lines.clear()
    couple_sweeps([configuration_I(0.5)], 1, 1.0, [0.0], modes=0, include_decaying=True)
    assert lines == []
