r"""Two stationary flat-plate rows solved together: a reference for the wave models.

Two rows of flat plates of the same chord (c = 1), the same stagger ξ and the
same relative Mach number M, both at rest (one frequency, one frame), row B
downstream of row A. Their pitches are commensurate: over a common period S row
A has :math:`n_A` blades and row B has :math:`n_B` (``blades=(1, 1)`` is
:math:`s_B = s_A`, ``(1, 2)`` is :math:`s_B = s_A/2`). Both rows' loadings are
unknowns of one linear system, collocated on both rows, with the periodic
kernel of the force sheets over the common period (the method of Kaji and
Okazaki). No wave bookkeeping enters: it is the reference that the one-mode
model of :mod:`rowcouple.coupling.system` and any coupled-mode model must approach.

Conventions are those of :mod:`rowcouple.isolated.cascade` (time factor
:math:`e^{i\omega t}`, λ = ωc/V, x axial downstream, y tangential, stream
:math:`(\cos\xi, \sin\xi)` in units of V, loading f = pressure below minus
above, lengths by c, pressures by ρV²). Row A's reference blade has its leading
edge at (0, 0); row B's at :math:`(X_B, Y_B) = (\cos\xi + g, y_B)`, g the axial
gap, :math:`y_B` the tangential offset (``tangential_offsets[1]`` of
:func:`rowcouple.coupling.system.couple`). The excitation is row A vibrating with IBPA
:math:`\beta_A` (reduced to (−180°, 180°]), tangential wavenumber
:math:`m = \beta_A/s_A`.

The kernels (force sheets, mode sums and their convergence, the loading
transform: sections 1–4) are derived in :mod:`rowcouple.coupling.tandem_kernels`;
this module assembles the two rows (sections 5–6) and solves them.

5. Commensurate pitches: Bloch components
-----------------------------------------
Over the common period each row's loading is one Bloch wave of phase mS, but a
row with :math:`n_l > 1` blades per period splits into :math:`n_l` Bloch waves
of its own pitch, component j with phase :math:`ms_l + 2\pi j/n_l` and the modes
:math:`m + 2\pi p/S`, :math:`p \equiv j \pmod{n_l}`. Row B at :math:`s_A/2`
therefore responds at :math:`ms_B` *and* :math:`ms_B + \pi` (excited by the odd
modes p of row A). Component u of one row sees component v of the other through
the modes they share, :math:`p \equiv j_u \pmod{n_u}`, :math:`p \equiv j_v
\pmod{n_v}`. The self-kernel of each component is the isolated cascade
(:class:`~rowcouple.isolated.cascade.FlatPlateCascade` at that pitch and phase, its
influence matrix applied through :meth:`~FlatPlateCascade.solve_upwash`):

.. math:: c_u - \mathcal M_u^{-1}\Bigl(-\sum_v X_{uv}c_v\Bigr) = \mathcal M_u^{-1}(-w_u),

one system for all components of both rows, :math:`X_{uv}` the cross upwash
matrix. The moment of A's component in the excitation's Bloch phase is
:math:`C_{AA}` (for :math:`n_A = 1` the reference blade's moment); ΔC is it minus
the isolated row's moment at the same N.

6. What the wave models are, seen from here
-------------------------------------------
Keeping in both cross-kernels only a set of tangential modes (``modes=``),
acoustic and convected, while each row's self-kernel stays complete, is a wave
model that carries exactly those modes: a row's response to an incident wave is
its isolated cascade's, and what reaches the other row is its loading's
transform at that mode's wavenumbers. With ``modes=0`` it is the one-mode model
of :func:`rowcouple.coupling.system.couple` with ``include_decaying=True`` (equal to
rounding at every gap, tested). The full solution differs from it by the other
modes: the decaying acoustic ones, which vanish as :math:`e^{-|\mathrm{Im}\,k|g}`,
and the convected ones, which do not decay at all; the latter converge only
algebraically in the number of kept modes (:math:`V_p \sim 1/p^2`), which is
why the reference sums them in closed form. ``vortical="mode0"`` keeps every
acoustic mode but only the p = 0 convected one: at large gaps that, and not
the full solution, tends to the one-mode model. ``vortical="all"`` with
``modes=K`` keeps the convected modes complete and truncates only the acoustic
ones: that converges exponentially in K (a wave model could add the convected
remainder in closed form the same way). See ``tests/test_tandem.py``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from rowcouple.base import checks as _checks
from rowcouple.isolated.cascade import FlatPlateCascade, default_points
from rowcouple.flow.kinematics import reduce_ibpa_deg
from rowcouple.flow.rows import BladeRow, RowSystem
from .tandem_kernels import (_modal, acoustic_modes, cross_kernel, loading_transform,  # noqa: F401
                             vortical_mode_sum, vortical_sum, vortical_tail_bound)

__all__ = ["TandemSolution", "solve", "delta_moment", "tandem_system", "acoustic_modes",
           "vortical_sum", "vortical_mode_sum", "vortical_tail_bound", "loading_transform", "cross_kernel"]


# ---------------------------------------------------------------------------
# the tandem solution
# ---------------------------------------------------------------------------

@dataclass(frozen=True)
class TandemSolution:
    r"""Result of :func:`solve`.

    Attributes
    ----------
    moving : str
        The vibrating row, ``"A"`` or ``"B"``.
    moment_A, moment_B : complex
        Moment on each row about its elastic axis over ρV²c², per unit motion of
        the moving row. On the moving row: its loading in the excitation's Bloch
        phase (with one blade per common period, its reference blade); on the
        other row: its reference blade (leading edge at (0, 0) for A, at
        :math:`(X_B, y_B)` for B), the sum of its components. With ``moving="A"``
        they are :math:`C_{AA}` and :math:`C_{BA}` (``couple(...).C[:, 0]``).
    isolated : complex
        The isolated moving row's moment at the same N (:math:`\hat C`).
    delta : complex
        The moving row's moment minus ``isolated`` (ΔC).
    components : tuple
        ``(row, j, phase_rad)`` of each Bloch component, row A's first.
    coefficients : list of arrays
        Loading coefficients of each component (the reference blade's loading of
        a row is the sum of its components).
    component_moments : tuple of complex
        Moment of each component's loading about the elastic axis.
    upstream_wave, downstream_wave : complex
        Acoustic pressure (over ρV²) of the excitation's mode m leaving the pair
        upstream and downstream, :math:`e^{i(k^\mp x + my)}` referred to row A's
        reference leading edge: the sum of both rows' force-sheet fields
        (:meth:`~rowcouple.isolated.cascade.FlatPlateCascade.waves` of each row, row B's
        moved by :math:`e^{-i(kX_B + mY_B)}`). Times M² they are the global
        amplitudes of :mod:`rowcouple.coupling.system` (``leaving_upstream``,
        ``leaving_downstream[0]``).
    n_modes : dict
        Acoustic modes kept in each cross sum, keyed (receiver, source).
    """

    moving: str
    moment_A: complex
    moment_B: complex
    isolated: complex
    delta: complex
    components: tuple
    coefficients: list = field(repr=False)
    component_moments: tuple = ()
    upstream_wave: complex = 0j
    downstream_wave: complex = 0j
    n_modes: dict = field(repr=False, default_factory=dict)


def _kept_modes(modes, m, step):
    """Global lattice indices p (m_p = m + p step) kept, or None for all."""
    if modes is None:
        return None
    if np.ndim(modes) == 0:
        x = _checks.finite("modes", modes)
        if x != int(x) or x < 0:
            raise ValueError(f"modes must be None, an integer >= 0 or an array of tangential "
                             f"wavenumbers, got {modes!r}")
        return np.arange(-int(x), int(x) + 1)
    mm = _checks.finite_array("modes", modes).ravel()
    p = np.round((mm - m) / step)
    if np.any(np.abs(p * step + m - mm) > 1e-9 * (1.0 + np.abs(mm))):
        raise ValueError(f"modes must lie on the lattice m + 2 pi p / S = {m!r} + p * {step!r}, "
                         f"got {modes!r}")
    return np.unique(p.astype(int))


def _select(modal, keep):
    out = {k: (v[keep] if isinstance(v, np.ndarray) else v) for k, v in modal.items()
           if k not in ("down", "up")}
    for side in ("down", "up"):
        out[side] = {a: b[keep] for a, b in modal[side].items()}
    return out


@lru_cache(maxsize=64)
def _cascade(space_chord, stagger_deg, mach, reduced_frequency, ibpa_deg, n_points, allow_large=False):
    """An isolated row (its influence matrix factorised once; gap sweeps reuse it)."""
    return FlatPlateCascade(space_chord, stagger_deg, mach, reduced_frequency, ibpa_deg,
                            n_points=n_points, allow_large=allow_large)


def _blades(blades):
    if len(blades) != 2:
        raise ValueError(f"blades must be a pair (n_A, n_B) of blades per common period, got {blades!r}")
    out = []
    for name, b in zip(("n_A", "n_B"), blades):
        x = _checks.finite(f"blades ({name})", b)
        if x != int(x) or x < 1:
            raise ValueError(f"blades ({name}) must be an integer >= 1, got {b!r}")
        out.append(int(x))
    return tuple(out)


def solve(space_chord, stagger_deg, mach, reduced_frequency, ibpa_deg, gap, *, blades=(1, 1),
          tangential_offset=0.0, elastic_axis=0.5, excitation="pitch", n_points=None,
          vortical="modes", modes=None, moving="A", tol=1e-14, allow_large=False) -> TandemSolution:
    r"""Direct simultaneous solution of two stationary rows (module docstring).

    Parameters
    ----------
    space_chord : float
        Pitch of row A over chord, :math:`s_A`, [-], > 0.
    stagger_deg : float
        Stagger of both rows, [deg], in (−90, 90).
    mach : float
        Relative Mach number of both rows, [-], in (0, 1).
    reduced_frequency : float
        λ = ωc/V, [-], > 0.
    ibpa_deg : float
        IBPA of the moving row's vibration, [deg] (reduced to (−180, 180]);
        :math:`m = \beta/s` of that row.
    gap : float
        Axial gap between A's trailing edge and B's leading edge, [c], > 0.
    blades : (int, int)
        Blades of rows A and B per common period S; :math:`s_B = s_A n_A/n_B`.
        ``(1, 1)``: equal pitches; ``(1, 2)``: :math:`s_B = s_A/2`.
    tangential_offset : float
        y of row B's reference leading edge, [c].
    elastic_axis : float
        Pitch axis and moment axis of both rows, chord fraction from the LE.
    excitation : str
        ``"pitch"`` (unit torsion about the elastic axis) or ``"plunge"``.
    n_points : int, optional
        Collocation points per row (default :func:`~rowcouple.isolated.cascade.default_points`).
    vortical : str
        Convected terms of the cross-kernel: ``"modes"`` (default) the modes kept
        by ``modes`` (all of them, in closed form, when ``modes=None``);
        ``"all"`` every mode in closed form whatever ``modes`` keeps of the
        acoustic ones; ``"mode0"`` only p = 0, as the one-mode model (diagnostics).
    modes : None, int or array of float
        Tangential modes kept in the cross-kernels (acoustic and convected), the
        self-kernels staying complete: ``None`` keeps all (the reference);
        an int K keeps :math:`m + 2\pi p/S` for ``|p| <= K``; an array keeps exactly
        those tangential wavenumbers [1/c] (each must lie on that lattice). The
        truncated solution is what a wave model that carries exactly those
        modes (with their decaying waves) must reproduce to rounding.
    moving : str
        Which row vibrates: ``"A"`` (default) or ``"B"``.
    tol : float
        Truncation of the acoustic cross sums (:func:`acoustic_modes`).
    allow_large : bool, optional
        Lift the work limits of the rows' cascades (:mod:`rowcouple.base.domain`).

    Returns
    -------
    TandemSolution

    Examples
    --------
    Equal pitches, half a chord apart, row A in torsion at β = 20° (its only
    cut-on mode); the truncation to that one mode is the one-mode model:

    >>> r = solve(1.0, 30.0, 0.5, 1.0, 20.0, 0.5, n_points=16)
    >>> complex(round(r.delta.real, 6), round(r.delta.imag, 6))
    (-0.002732-0.002718j)
    >>> one = solve(1.0, 30.0, 0.5, 1.0, 20.0, 0.5, n_points=16, modes=0)
    >>> from rowcouple.coupling.system import couple
    >>> cs = couple(tandem_system(1.0, 30.0, 0.5, 0.5), 0, 1.0, ibpa_deg=20.0,
    ...             include_decaying=True, n_points=16)
    >>> bool(abs(one.delta - (cs.C[0, 0] - cs.C_isolated[0])) < 1e-12)
    True
    """
    s_a = _checks.positive("space_chord", space_chord)
    xi_deg = _checks.in_open_interval("stagger_deg", stagger_deg, -90.0, 90.0)
    M = _checks.in_open_interval("mach", mach, 0.0, 1.0)
    lam = _checks.positive("reduced_frequency", reduced_frequency)
    g = _checks.positive("gap", gap)
    y_b = _checks.finite("tangential_offset", tangential_offset)
    ea = _checks.finite("elastic_axis", elastic_axis)
    if excitation not in ("pitch", "plunge"):
        raise ValueError(f"excitation must be 'pitch' or 'plunge', got {excitation!r}")
    if vortical not in ("modes", "all", "mode0"):
        raise ValueError(f"vortical must be 'modes', 'all' or 'mode0', got {vortical!r}")
    if moving not in ("A", "B"):
        raise ValueError(f"moving must be 'A' or 'B', got {moving!r}")
    allow_large = _checks.flag("allow_large", allow_large)
    n_a, n_b = _blades(blades)
    S = n_a * s_a
    s_b = S / n_b
    beta = math.radians(float(reduce_ibpa_deg(_checks.finite("ibpa_deg", ibpa_deg))[0]))
    m = beta / (s_a if moving == "A" else s_b)
    xi = math.radians(xi_deg)
    kept = _kept_modes(modes, m, 2 * np.pi / S)
    if n_points is None:
        n_points = default_points(M, lam)
    N = int(n_points)
    X_b, Y_b = math.cos(xi) + g, y_b
    step = 2 * np.pi / S

    comps = []  # (row, j, base_m, pitch, cascade)
    for row, n_l, s_l in (("A", n_a, s_a), ("B", n_b, s_b)):
        for j in range(n_l):
            base = m + j * step
            cas = _cascade(s_l, xi_deg, M, lam, math.degrees(base * s_l), N, allow_large)
            comps.append((row, j, base, s_l, n_l, cas))
    z = comps[0][5].collocation_points
    nc = len(comps)
    G = np.zeros((nc * N, nc * N), complex)
    rhs = np.zeros(nc * N, complex)
    n_modes = {}
    T, ls = loading_transform(np.array([-lam]), N)   # the shed wake's loading transform (any pair)
    for u, (row_u, j_u, _, _, n_u, cas_u) in enumerate(comps):
        if row_u == moving and j_u == 0:
            u0 = u
            rhs[u * N:(u + 1) * N] = cas_u.solve_upwash(cas_u.upwash(excitation, axis=ea))
        for v, (row_v, j_v, _, s_v, n_v, _) in enumerate(comps):
            if row_u == row_v:
                continue
            # shared modes p = j_u (mod n_u) = j_v (mod n_v): p = p0 + lcm q
            lcm = n_u * n_v // math.gcd(n_u, n_v)
            p0 = [p for p in range(lcm) if p % n_u == j_u and p % n_v == j_v]
            if not p0:
                continue
            base = m + p0[0] * step
            dstep = lcm * step
            pre = 1.0 / s_v
            if row_u == "B":   # receiver downstream of the source
                dx0, dy0, side = X_b, Y_b, "down"
            else:
                dx0, dy0, side = -X_b, -Y_b, "up"
            modal = acoustic_modes(base, dstep, lam, M, xi_deg, g, side, pre, tol)
            if kept is not None:
                keep = np.isin(p0[0] + lcm * modal["p"], kept)
                modal = _select(modal, keep)
            n_modes[(u, v)] = modal["p"].size
            X = cross_kernel(z, dx0, dy0, modal, side, pre, N)
            if side == "down":
                eta = dy0 - dx0 * math.tan(xi)
                s_sub = S / lcm
                if vortical == "modes":
                    conv = kept
                elif vortical == "all":
                    conv = None
                else:
                    conv = np.array([0]) if kept is None else np.intersect1d(kept, [0])
                if conv is None:
                    vs = pre * s_sub * vortical_sum(eta, s_sub, base * s_sub, lam, xi_deg)
                else:
                    pc = conv[(conv - p0[0]) % lcm == 0]
                    mc = m + pc * step
                    V = lam * lam * math.cos(xi) / ((mc + lam * math.sin(xi)) ** 2
                                                     + (lam * math.cos(xi)) ** 2)
                    vs = pre * np.sum(V * np.exp(1j * mc * eta))
                X = X + vs * np.exp(-1j * lam * (dx0 / math.cos(xi) + z))[:, None] \
                    * (T[0] * np.exp(ls[0]))[None, :]
            # c_u = M_u^{-1}(-(w_u + X c_v))  ->  c_u - solve_upwash(X) c_v = solve_upwash(w_u)
            G[u * N:(u + 1) * N, v * N:(v + 1) * N] = cas_u.solve_upwash(X)
    c = np.linalg.solve(np.eye(nc * N) - G, rhs)
    coeffs = [c[u * N:(u + 1) * N] for u in range(nc)]
    moments = tuple(complex(cm[5].loads(cc, ea)[1]) for cm, cc in zip(comps, coeffs))
    iso = complex(comps[u0][5].loads(rhs[u0 * N:(u0 + 1) * N], ea)[1])
    total = {row: complex(sum(mo for cm, mo in zip(comps, moments) if cm[0] == row))
             for row in ("A", "B")}
    total[moving] = moments[u0]
    # the excitation's mode m (p = 0) lives in component j = 0 of each row
    up = down = 0j
    k0 = _modal(np.array([m]), lam, M, xi)
    for (row, j, base, s_l, n_l, cas), cc in zip(comps, coeffs):
        if j != 0:
            continue
        r = int(reduce_ibpa_deg(math.degrees(m * s_l))[1])
        _, w_up, w_down = cas.waves(cc, r)
        if row == "A":
            up, down = up + w_up, down + w_down
        else:
            up = up + w_up * np.exp(-1j * (k0["up"]["k"][0] * X_b + m * Y_b))
            down = down + w_down * np.exp(-1j * (k0["down"]["k"][0] * X_b + m * Y_b))
    return TandemSolution(moving, total["A"], total["B"], iso, total[moving] - iso,
                          tuple((cm[0], cm[1], cm[2] * cm[3]) for cm in comps), coeffs, moments,
                          complex(up), complex(down), n_modes)


def delta_moment(space_chord, stagger_deg, mach, reduced_frequency, ibpa_deg, gap, *,
                 blades=(1, 1), tangential_offset=0.0, elastic_axis=0.5, n_points=None,
                 modes=None, moving="A") -> complex:
    r""":math:`\Delta C = C_{AA} - \hat C_A` of row A in torsion (see :func:`solve`).

    The quantity a coupled-mode model must reproduce: compare with
    ``cs = couple(tandem_system(space_chord, stagger_deg, mach, gap, blades=blades,
    elastic_axis=elastic_axis), 0, reduced_frequency, ibpa_deg=ibpa_deg,
    include_decaying=True, tangential_offsets=[0, tangential_offset], ...)`` as
    ``cs.C[0, 0] - cs.C_isolated[0]`` (``moving="B"``: row index 1 for both). With
    ``modes`` (int K or an array of tangential wavenumbers [1/c]) the cross-kernels
    keep only those modes: the exact counterpart of a wave model that carries
    them; ``modes=None`` is the converged reference.
    """
    return solve(space_chord, stagger_deg, mach, reduced_frequency, ibpa_deg, gap, blades=blades,
                 tangential_offset=tangential_offset, elastic_axis=elastic_axis,
                 n_points=n_points, modes=modes, moving=moving).delta


def tandem_system(space_chord, stagger_deg, mach, gap, *, blades=(1, 1), elastic_axis=0.5) -> RowSystem:
    """The same two rows as a :class:`~rowcouple.flow.rows.RowSystem` (both at rest) for
    :func:`rowcouple.coupling.system.couple`."""
    n_a, n_b = _blades(blades)
    s_a = _checks.positive("space_chord", space_chord)
    s_b = s_a * n_a / n_b
    a = BladeRow(chord=1.0, solidity=1.0 / s_a, stagger_deg=stagger_deg, mach=mach, blade_mach=0.0,
                 le_x=0.0, elastic_axis=elastic_axis, name="A")
    b = BladeRow(chord=1.0, solidity=1.0 / s_b, stagger_deg=stagger_deg, mach=mach, blade_mach=0.0,
                 le_x=a.te_x + _checks.positive("gap", gap), elastic_axis=elastic_axis, name="B")
    return RowSystem.of(a, b)
