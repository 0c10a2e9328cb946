"""The coupled-mode model against the direct two-row solution (issue's acceptance test).

Two stationary rows (s_A/c = 1, stagger 30 deg, M = 0.5, row A in torsion at
lambda = 1, beta_A = 20 deg, one mode cut on). :func:`rowcouple.coupling.tandem.delta_moment`
solves both rows' loadings in one linear system with the periodic kernel (no wave
model); ``couple(..., modes=K, include_decaying=True)`` is the coupled-mode wave model.
``benchmarks/tandem_vs_modes.py 32`` prints all 24 cases (3 excitations, s_B = s_A and
s_A/2, gaps 0.25 to 2): every one is within 1e-3 for all K >= 18; against the direct
solution truncated to the same modes the two agree to 8e-13 at every K.
"""

import pytest

from rowcouple.coupling import tandem
from rowcouple.coupling.system import couple

CASE = dict(space_chord=1.0, stagger_deg=30.0, mach=0.5)
LAM, BETA, K = 1.0, 20.0, 18


def _delta(cs):
    return cs.C[0, 0] - cs.C_isolated[0]


@pytest.mark.parametrize("blades, gap", [((1, 1), 0.25), ((1, 1), 1.0), ((1, 2), 0.5)])
def test_coupled_modes_reach_the_direct_solution(blades, gap):
    direct = tandem.delta_moment(CASE["space_chord"], CASE["stagger_deg"], CASE["mach"], LAM, BETA, gap,
                                 blades=blades)
    system = tandem.tandem_system(CASE["space_chord"], CASE["stagger_deg"], CASE["mach"], gap, blades=blades)
    one_mode = _delta(couple(system, 0, LAM, ibpa_deg=BETA, include_decaying=True))
    coupled = _delta(couple(system, 0, LAM, ibpa_deg=BETA, modes=K, include_decaying=True))
    assert abs(coupled - direct) < 1e-3 * abs(direct)
    assert abs(one_mode - direct) > 10 * abs(coupled - direct)   # what one mode misses


def test_same_modes_same_answer():
    """Restricted to the kept modes, the direct solution is the wave model to rounding."""
    gap = 0.5
    system = tandem.tandem_system(CASE["space_chord"], CASE["stagger_deg"], CASE["mach"], gap)
    for k in (0, 3):
        wave = _delta(couple(system, 0, LAM, ibpa_deg=BETA, modes=k, include_decaying=True))
        direct = tandem.delta_moment(CASE["space_chord"], CASE["stagger_deg"], CASE["mach"], LAM, BETA, gap,
                                     modes=k)
        assert abs(wave - direct) < 1e-10 * abs(direct)
