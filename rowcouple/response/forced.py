r"""Forced response of the configuration-II stator to the wakes of rotor 1, Eq. (7).

The excitation
--------------
Rotor 1's wakes are steady in its own frame and repeat every blade spacing
:math:`s_r`, so their harmonics have :math:`m = 2\pi n/s_r` at zero frequency in
that frame. The first harmonic, :math:`m_g = 2\pi/s_r`, reaches the stator
(frame speed 0) at, by Eq. (10),

.. math:: \omega_s = 0 + m_g (U_s - U_r) = m_g |U_r|,\qquad
          \bar\omega_s = \frac{\omega_s c_s}{V_s} = \frac{2\pi\sigma_r |U_r|}{M_s}
          = \frac{2\pi \cdot 1.5 \cdot 0.6928}{0.4} = 16.32 .

From blade to blade of the stator the gust phase is :math:`m_g s_s =
2\pi\sigma_r/\sigma_s = 415.4^\circ`, i.e. the stator IBPA is
:math:`\beta_s = 55.4^\circ` with mode index r = 1 (Eq. (15)). In the stator frame
the stream is axial (:math:`M_y = 0`), so a wave of tangential wavenumber m is
cut on (Eq. (14)) when :math:`|m| < \omega_s/\sqrt{1 - M_x^2} = 7.12`: the gust's own
wavenumber :math:`m_g = 9.42` is cut off. The stator's response radiates in all
its modes :math:`m_g + 2\pi r'/s_s`; the r = 0 mode of :math:`\beta_s`,

.. math:: m' = m_g - \frac{2\pi}{s_s} = 2\pi(\sigma_r - \sigma_s) = 1.257,\qquad
          m' s_s = 55.4^\circ ,

is cut on, and it is the wave that couples the rows (:func:`wake_excitation`).
Rotor 1 and rotor 3 see it at :math:`\omega_r = \omega_s + m'(U_r - 0) =
2\pi\sigma_s|U_r|`, the stator-passing frequency (reduced frequency 7.07), with
IBPA :math:`m' s_r = 48^\circ`.

Two waves are left out, as in the paper. The mode :math:`m' - 2\pi/s_s = -6.91`
(stator IBPA :math:`55.4^\circ - 360^\circ`) is cut on as well, but the paper's
model follows one tangential wavenumber. And the incident harmonic itself,
convected through the stator, reaches rotor 3 at frequency
:math:`\omega_s + m_g(U_r - 0) = 0` in rotor 3's frame (the rotors co-rotate): a
frozen pattern that exerts no unsteady force.

The equations
-------------
With the gust of upwash :math:`w/V` acting on the stator (row 2 of the paper,
index 1 here) and :math:`(CG)_{l2}` from
:func:`rowcouple.coupling.system.couple` at :math:`m'`:

* isolated (NC): :math:`(S_2 + \hat C_2)\alpha_2 = -(w/V)\,\widehat{CG}_2`;
* AC: :math:`(S_2 + C_{22})\alpha_2 = -(w/V)\,(CG)_{22}` (neighbours rigid);
* DC: :math:`A x = B`, :math:`B_l = -(w/V)\,(CG)_{l2}` (Eqs. (6)-(8)).

The excitation frequency is fixed and real; the natural frequency is swept
through :math:`\omega_2/\omega_{u2}` (all rows' natural frequencies in the
tables' ratios). Fig. 9 plots :math:`|\alpha_2|/|\alpha_{2,\mathrm{isolated}}|`
at each ratio. The *peak ratio* of Fig. 10 is defined here as

.. math:: \frac{\max_{\omega_2/\omega_{u2}} |\alpha_2|}
               {\max_{\omega_2/\omega_{u2}} |\alpha_{2,\mathrm{isolated}}|},

the natural reading of "peak stator forced response" (each maximum at its own
resonance). For NC and AC the maximum over real :math:`\gamma = (\omega_u/\omega)^2`
is in closed form (:func:`single_row_peak`); for DC it is found numerically.

Examples
--------
>>> from rowcouple.flow.configurations import configuration_II
>>> exc = wake_excitation(configuration_II())
>>> round(exc.reduced_frequency, 2), round(exc.stator_ibpa_deg, 1)
(16.32, 55.4)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.optimize

from rowcouple.base.threads import one_blas_thread
from rowcouple.base import checks as _checks
from rowcouple.base import progress
from rowcouple.base.budget import check_sweep, gap_cost
from . import amplitudes
from .amplitudes import _dc_response, _gamma_sweep, _one_row
from .structure import _frame_rules, inertia_parameter
from rowcouple.flow.configurations import II_ROTOR_1, II_STATOR, configuration_II
from rowcouple.coupling.system import CoupledSystem, couple
from rowcouple.flow.kinematics import row_index, wave_kinematics
from rowcouple.flow.rows import RowSystem
from .stability import row_structure, signed_hysteresis

__all__ = [
    "WakeExcitation",
    "ForcedResponse",
    "wake_excitation",
    "wake_excitations",
    "single_row_peak",
    "forced_response",
    "peak_ratio",
    "peak_ratio_vs_gap",
    "coupling_wave",
]


@dataclass(frozen=True)
class WakeExcitation:
    r"""The wake harmonic of rotor 1 and the wave that couples the rows.

    Attributes
    ----------
    harmonic_wavenumber : float
        :math:`m_g = 2\pi n/s_r`, [1/c_ref].
    frequency : float
        Stator-frame frequency :math:`\omega_s = m_g (U_s - U_r)`, [a/c_ref].
    reduced_frequency : float
        :math:`\bar\omega_s = \omega_s c_s / V_s`, [-] (16.32 for Table 2).
    coupling_wavenumber : float
        :math:`m' = m_g - 2\pi/s_s`, [1/c_ref]: the stator's r = 0 mode.
    stator_ibpa_deg : float
        :math:`m' s_s`, the stator IBPA, [deg] (55.4).
    harmonic_cut_on, coupling_cut_on : bool
        Eq. (14) for :math:`m_g` and :math:`m'`.
    harmonic_frequency_rotor3 : float
        Frequency of the :math:`m_g` harmonic in rotor 3's frame, [a/c_ref]
        (zero when the rotors co-rotate: no unsteady force).
    coupled : CoupledSystem
        ``couple(system, stator, reduced_frequency, m=coupling_wavenumber)``.
    """

    harmonic_wavenumber: float
    frequency: float
    reduced_frequency: float
    coupling_wavenumber: float
    stator_ibpa_deg: float
    harmonic_cut_on: bool
    coupling_cut_on: bool
    harmonic_frequency_rotor3: float
    coupled: CoupledSystem


@one_blas_thread
def wake_excitation(system: RowSystem, *, harmonic: int = 1, source: int = II_ROTOR_1,
                    stator: int = II_STATOR, **couple_options) -> WakeExcitation:
    r"""Wake harmonic ``harmonic`` of row ``source`` forcing row ``stator``.

    Parameters
    ----------
    system : RowSystem
        Configuration II (or any system with a wake source upstream of the row forced).
    harmonic : int, optional
        Wake harmonic n (1 = blade-passing), [-].
    source, stator : int, optional
        Indices of the wake-shedding row and of the row whose response is wanted;
        default configuration II's rotor 1 and stator
        (:data:`~rowcouple.flow.configurations.II_ROTOR_1`,
        :data:`~rowcouple.flow.configurations.II_STATOR`).
    **couple_options
        Passed to :func:`rowcouple.coupling.system.couple`.

    Returns
    -------
    WakeExcitation
    """
    if not isinstance(system, RowSystem):
        system = RowSystem(tuple(system))
    return _wake_excitation(system, *_wake_door(system, harmonic, source, stator), couple_options)


def _wake_excitation(system, harmonic, source, stator, couple_options):
    """:func:`wake_excitation` of checked inputs (:func:`_wake_door`)."""
    wave = _wake_wave(system, harmonic, source, stator)
    return _excitation(wave, couple(system, wave["stator"], wave["lam"], m=wave["m_c"], **couple_options))


@one_blas_thread
def wake_excitations(systems, *, harmonic: int = 1, source: int = II_ROTOR_1, stator: int = II_STATOR,
                     **couple_options):
    r""":func:`wake_excitation` of several systems, e.g. configuration II at many gaps.

    The wake harmonic, the stator's frequency and the coupling wave depend on the
    rows' pitch and speeds, not on where they stand; systems that agree in them are
    coupled in one batched solve (:func:`rowcouple.coupling.sweep.couple_sweeps`), with the
    coupled-mode model (``modes``) one by one.

    Returns
    -------
    tuple of WakeExcitation
        One per system, equal to :func:`wake_excitation` of it up to the last-place
        rounding of the batched products.
    """
    from rowcouple.coupling.sweep import as_systems, couple_sweeps, signature

    systems = as_systems(systems)
    harmonic, source, stator = _wake_door(systems[0], harmonic, source, stator)   # all have n rows
    by_rows, waves = {}, []          # the wave does not see the positions: once per set of rows
    for s in systems:
        key = signature(s)
        if key not in by_rows:
            by_rows[key] = _wake_wave(s, harmonic, source, stator)
        waves.append(by_rows[key])
    if couple_options.get("modes") is not None:
        out = []
        for k, (s, w) in enumerate(zip(systems, waves)):
            progress.step("row systems done", k, len(systems))
            out.append(_excitation(w, couple(s, w["stator"], w["lam"], m=w["m_c"], **couple_options)))
        return tuple(out)
    opts = {k: v for k, v in couple_options.items() if k != "modes"}
    out = [None] * len(systems)
    groups = {}
    for i, w in enumerate(waves):
        groups.setdefault((w["stator"], w["lam"], w["m_c"]), []).append(i)
    for (st, lam, m_c), members in groups.items():
        sweeps = couple_sweeps([systems[i] for i in members], st, lam, m=[m_c], **opts)
        for i, sw in zip(members, sweeps):
            out[i] = _excitation(waves[i], sw[0])
    return tuple(out)


def coupling_wave(system: RowSystem, *, harmonic: int = 1, source: int = II_ROTOR_1,
                  stator: int = II_STATOR) -> dict:
    """The wave through which the wake harmonic couples the rows, without solving anything.

    Returns a dict: ``stator`` (its index), ``lam`` (the stator's reduced frequency),
    ``m_c`` (the coupling wavenumber, [1/c_ref]) and the other quantities of
    :class:`WakeExcitation` (Eqs. (10), (11), (15)); what :func:`wake_excitation` solves for.
    """
    if not isinstance(system, RowSystem):
        system = RowSystem(tuple(system))
    harmonic, source, stator = _wake_door(system, harmonic, source, stator)
    return dict(_wake_wave(system, harmonic, source, stator))


def _wake_door(system, harmonic, source, stator):
    """``(harmonic, source, stator)`` of a public function, checked once."""
    if isinstance(harmonic, bool) or int(harmonic) != harmonic or harmonic < 1:
        raise ValueError(f"harmonic must be a positive integer, got {harmonic!r}")
    return harmonic, row_index(system, source, "source"), row_index(system, stator, "stator")


def _wake_wave(system, harmonic, source, stator):
    """The wake harmonic and the wave it couples through, Eqs. (10), (11), (15) (no solve;
    checked inputs, :func:`_wake_door`)."""
    src, st = system[source], system[stator]
    m_g = 2.0 * np.pi * harmonic / src.spacing
    omega = m_g * (st.blade_mach - src.blade_mach)                      # Eq. (10), source frame at 0
    if omega <= 0.0:
        raise ValueError(f"the wake harmonic reaches {st.label(stator)} at frequency {omega!r} <= 0; "
                         "the forced row must move relative to the wake source")
    lam = omega * st.chord / st.relative_speed
    m_c = m_g - 2.0 * np.pi / st.spacing * np.round(m_g * st.spacing / (2.0 * np.pi))
    cut_g = bool(np.ravel(wave_kinematics(system, stator, lam, m=m_g).cut_on[stator])[0])
    last = system[len(system) - 1]
    omega_3 = omega + m_g * (last.blade_mach - st.blade_mach)
    return {"stator": stator, "m_g": float(m_g), "omega": float(omega), "lam": float(lam), "m_c": float(m_c),
            "ibpa": float(np.degrees(m_c * st.spacing)), "cut_g": cut_g, "omega_3": float(omega_3)}


def _excitation(wave, cs):
    return WakeExcitation(wave["m_g"], wave["omega"], wave["lam"], wave["m_c"], wave["ibpa"], wave["cut_g"],
                          bool(cs.excitation_cut_on[wave["stator"]]), wave["omega_3"], cs)


def single_row_peak(coefficient, forcing, reduced_frequency, radius_of_gyration, mass_ratio, damping):
    r"""Maximum over the natural frequency of :math:`|\alpha| = |B/(S + C)|`.

    With :math:`a = P + C` and :math:`b = P(1 + 2ig)`, :math:`S + C = a - \gamma b` is a
    straight line in the complex plane as the real :math:`\gamma = (\omega_u/\omega)^2`
    varies; its point nearest the origin is at :math:`\gamma^* = \mathrm{Re}(a\bar b)/|b|^2`,
    where :math:`|S + C| = |\mathrm{Im}(a\bar b)|/|b|`.

    Returns
    -------
    peak : float
        :math:`\max|\alpha|`, [rad per unit forcing].
    frequency_ratio : float
        :math:`\omega/\omega_u = 1/\sqrt{\gamma^*}` at the peak, [-].
    """
    p = float(inertia_parameter(reduced_frequency, radius_of_gyration, mass_ratio))
    a = p + complex(coefficient)
    b = p * (1.0 + 2j * damping)
    gam = (a * np.conj(b)).real / abs(b) ** 2
    if gam <= 0.0:
        raise ValueError("no resonance at positive natural frequency (gamma* <= 0)")
    dist = abs((a * np.conj(b)).imag) / abs(b)
    return abs(complex(forcing)) / dist, 1.0 / np.sqrt(gam)


@dataclass(frozen=True)
class ForcedResponse:
    r"""Forced response of the stator over a sweep of :math:`\omega_2/\omega_{u2}`.

    Attributes
    ----------
    frequency_ratio : ndarray, (K,)
        :math:`\omega_2/\omega_{u2}`, [-].
    isolated, ac : ndarray of complex, (K,)
        :math:`\alpha_2` of the isolated stator and with rigid neighbours, [rad per unit w/V].
    dc : ndarray of complex, (K, n)
        :math:`\alpha_l` of every row with all rows flexible, [rad per unit w/V].
    ratio_ac, ratio_dc : ndarray, (K,)
        :math:`|\alpha_2|/|\alpha_{2,\mathrm{isolated}}|`, [-] (Fig. 9).
    excitation : WakeExcitation
    """

    frequency_ratio: np.ndarray
    isolated: np.ndarray
    ac: np.ndarray
    dc: np.ndarray
    ratio_ac: np.ndarray
    ratio_dc: np.ndarray
    excitation: WakeExcitation


def _dc_problem(system, exc, upwash, stator):
    """(C', B', lam, d, r, mu, g, nu) for the DC solve, rows at negative frequency signed."""
    cs = exc.coupled
    n = len(system)
    omega = cs.frame_frequency
    lam = cs.row_reduced_frequency
    d = omega / omega[stator] - 1.0
    d[stator] = 0.0
    r, mu, g, nu = row_structure(system)
    w = np.zeros(n, complex)
    w[stator] = upwash
    b = amplitudes.gust_forcing(cs.CG, w)                               # Eq. (8c)
    c, scale = signed_hysteresis(cs.C, lam, r, mu, g)
    return c, b * scale, lam, d, r, mu, g, nu


def _dc_solve(x, gam, c, b, lam, d, r, mu, g, nu, stator):
    """DC amplitudes of every row over ``x`` (checked, ``gam = 1/x^2``) for :func:`_dc_problem`'s
    arrays: the frame's rules are applied to them, nothing else is checked again."""
    lam, d = np.asarray(lam, float), np.asarray(d, float)
    nu = _frame_rules(stator, d, lam, np.asarray(nu, float))
    return _dc_response(x, gam, np.asarray(c, complex), np.asarray(b, complex), lam, r, mu, g, d, nu)


@one_blas_thread
def forced_response(system: RowSystem, frequency_ratio, *, upwash=1.0, excitation=None,
                    stator: int = II_STATOR, **couple_options) -> ForcedResponse:
    r"""Isolated, AC and DC response of the stator over :math:`\omega_2/\omega_{u2}`.

    Parameters
    ----------
    system : RowSystem
        Configuration II.
    frequency_ratio : array_like
        :math:`\omega_2/\omega_{u2} > 0`, [-].
    upwash : complex, optional
        Gust upwash :math:`w/V` on the stator, [-] (ratios do not depend on it).
    excitation : WakeExcitation, optional
        Precomputed :func:`wake_excitation` of ``system``.
    stator : int, optional
        Index of the forced row; default configuration II's stator
        (:data:`~rowcouple.flow.configurations.II_STATOR`).

    Returns
    -------
    ForcedResponse
    """
    if not isinstance(system, RowSystem):
        system = RowSystem(tuple(system))
    x = np.atleast_1d(_checks.finite_array("frequency_ratio", frequency_ratio))
    gam = _gamma_sweep(x)
    harmonic, source, stator = _wake_door(system, 1, II_ROTOR_1, stator)
    if _checks.finite_complex("upwash", upwash) == 0:
        raise ValueError("upwash must be nonzero: the ratios divide by the response it drives, got 0")
    exc = _wake_excitation(system, harmonic, source, stator, couple_options) if excitation is None else excitation
    cs = exc.coupled
    row = system[stator]
    args = tuple(np.asarray(v, dtype=float) for v in (exc.reduced_frequency, row.radius_of_gyration,
                                                       row.mass_ratio, row.damping))
    w = np.asarray(upwash, dtype=complex)
    iso = _one_row(x, gam, np.asarray(cs.C_isolated[stator], complex),
                   -w * np.asarray(cs.CG_isolated[stator], complex), *args)
    ac = _one_row(x, gam, np.asarray(cs.C[stator, stator], complex),
                  np.asarray(-upwash * cs.CG[stator, stator], complex), *args)
    c, b, lam, d, r, mu, g, nu = _dc_problem(system, exc, upwash, stator)
    dc = _dc_solve(x, gam, c, b, lam, d, r, mu, g, nu, stator)
    return ForcedResponse(x, iso, ac, dc, np.abs(ac) / np.abs(iso), np.abs(dc[:, stator]) / np.abs(iso),
                          exc)


def _dc_peak(system, exc, stator, guess, upwash=1.0):
    r"""Maximum of :math:`|\alpha_{\rm stator}|` (DC) near ``guess``, in closed form.

    The excitation frequency is fixed, so only :math:`\gamma = (\omega_{u}/\omega)^2`
    of the stator varies and every row's structural term is linear in it
    (:math:`S_l = P_l(1 - (1 + 2ig_l)\nu_l^2 r_l^2\gamma)`, Eq. (12)): the DC matrix is
    :math:`A_0 - \gamma D` with D diagonal. With :math:`D^{-1}A_0 = V\Lambda V^{-1}`,

    .. math:: \alpha_s(\gamma) = \sum_k \frac{u_k w_k}{\lambda_k - \gamma}
              = \frac{p(\gamma)}{q(\gamma)},\qquad u = e_s^T V,\quad
              w = V^{-1} D^{-1} B,

    and the stationary points of :math:`|p|^2/|q|^2` on the real axis are the real roots
    of the real polynomial :math:`(|p|^2)'|q|^2 - |p|^2(|q|^2)'`. The peak is the
    largest :math:`|\alpha_s|` among those roots and the ends of the window
    ``guess * (1 +- 20 max(g, 1e-3))`` (the window of :func:`_dc_peak_search`, the
    grid-and-minimiser version this replaces, kept to check it).
    """
    c, b, lam, d, r, mu, g, nu = _dc_problem(system, exc, upwash, stator)
    n = len(lam)
    p_in = np.asarray(inertia_parameter(lam, r, mu), dtype=complex)
    ratio2 = np.asarray(nu, dtype=float) ** 2 / (1.0 + d) ** 2
    A0 = np.asarray(c, dtype=complex) + np.diag(p_in)
    Dg = p_in * (1.0 + 2j * np.asarray(g)) * ratio2
    lam_k, V = np.linalg.eig(A0 / Dg[:, None])
    u = V[stator]
    w = np.linalg.solve(V, np.asarray(b, dtype=complex) / Dg)
    # p/q with q = prod (lambda_k - gamma), coefficients highest power first
    q = np.poly(lam_k) * (-1.0) ** n
    pnum = np.zeros(n, complex)
    for k in range(n):
        others = np.delete(lam_k, k)
        pnum = pnum + u[k] * w[k] * np.poly(others) * (-1.0) ** (n - 1)
    pp = np.polymul(pnum, np.conj(pnum)).real
    qq = np.polymul(q, np.conj(q)).real
    crit = np.polysub(np.polymul(np.polyder(pp), qq), np.polymul(pp, np.polyder(qq)))
    width = 20.0 * max(system[stator].damping, 1e-3)
    x_lo, x_hi = guess * (1.0 - width), guess * (1.0 + width)
    g_lo, g_hi = 1.0 / x_hi**2, 1.0 / x_lo**2
    roots = np.roots(crit)
    real = roots[np.abs(roots.imag) <= 1e-9 * np.maximum(np.abs(roots), 1.0)].real
    cand_g = np.concatenate([real[(real >= g_lo) & (real <= g_hi)], [g_lo, g_hi]])
    xs = 1.0 / np.sqrt(cand_g)
    amp = np.abs(_dc_solve(xs, 1.0 / xs**2, c, b, lam, d, r, mu, g, nu, stator)[:, stator])
    k = int(np.argmax(amp))
    return float(amp[k]), float(xs[k])


def _dc_peak_search(system, exc, stator, guess, upwash=1.0):
    """Maximum of |alpha_stator| (DC) near ``guess``: grid, then bounded refinement
    (the former method, kept as the check of :func:`_dc_peak`)."""
    c, b, lam, d, r, mu, g, nu = _dc_problem(system, exc, upwash, stator)

    def amp(x):
        x = np.atleast_1d(x)
        return np.abs(_dc_solve(x, _gamma_sweep(x), c, b, lam, d, r, mu, g, nu, stator)[:, stator])

    width = 20.0 * max(system[stator].damping, 1e-3)
    xs = guess * (1.0 + np.linspace(-width, width, 801))
    ys = amp(xs)
    k = int(np.argmax(ys))
    lo, hi = xs[max(k - 1, 0)], xs[min(k + 1, len(xs) - 1)]
    res = scipy.optimize.minimize_scalar(lambda x: -amp(x)[0], bounds=(lo, hi), method="bounded",
                                         options={"xatol": 1e-12 * guess})
    return max(float(-res.fun), float(ys[k])), float(res.x)


@one_blas_thread
def peak_ratio(system: RowSystem, *, stator: int = II_STATOR, excitation=None, dc: bool = True,
               **couple_options):
    r"""Peak stator response over the natural-frequency sweep, coupled over isolated.

    ``dc=False`` leaves out the (numerical) DC peak search: only the closed-form
    NC and AC peaks are computed.

    Returns
    -------
    dict
        ``{"AC": ratio, "DC": ratio, "NC_peak": (amplitude, ratio at peak),
        "AC_peak": ..., "DC_peak": ...}``; ratios as defined in the module docstring
        (no ``"DC"`` entries when ``dc`` is False).
    """
    if not isinstance(system, RowSystem):
        system = RowSystem(tuple(system))
    harmonic, source, stator = _wake_door(system, 1, II_ROTOR_1, stator)
    exc = _wake_excitation(system, harmonic, source, stator, couple_options) if excitation is None else excitation
    cs = exc.coupled
    row = system[stator]
    args = (exc.reduced_frequency, row.radius_of_gyration, row.mass_ratio, row.damping)
    nc = single_row_peak(cs.C_isolated[stator], cs.CG_isolated[stator], *args)
    ac = single_row_peak(cs.C[stator, stator], cs.CG[stator, stator], *args)
    if not _checks.flag("dc", dc):
        return {"AC": ac[0] / nc[0], "NC_peak": nc, "AC_peak": ac}
    dc = _dc_peak(system, exc, stator, ac[1])
    return {"AC": ac[0] / nc[0], "DC": dc[0] / nc[0], "NC_peak": nc, "AC_peak": ac, "DC_peak": dc}


#: Normalisations of :func:`peak_ratio_vs_gap`.
NORMALISATIONS = ("own", "baseline")
#: Rotor solidity of the baseline configuration II (the ``"baseline"`` normalisation), [-].
BASELINE_ROTOR_SOLIDITY = 1.5


@one_blas_thread
def peak_ratio_vs_gap(gaps, rotor_solidity=1.5, normalisation="own", **couple_options):
    r"""Fig. 10: peak ratio (AC and DC) against the rotor-1/stator gap of configuration II.

    Parameters
    ----------
    gaps : array_like
        Upstream gap, [chord], 0..1 (rotors fixed; :func:`configuration_II`).
    rotor_solidity : float, optional
        Solidity of both rotors, [-].
    normalisation : {"own", "baseline"}, optional
        ``"own"`` (default): each coupled peak over the isolated stator peak of the
        same configuration (:func:`peak_ratio`). ``"baseline"``: over the isolated
        stator peak of the baseline configuration (rotor solidity
        :data:`BASELINE_ROTOR_SOLIDITY`), the same number for every curve, at the
        same gust upwash :math:`w/V`. The isolated peak itself changes with rotor
        solidity (the wake harmonic sets the stator's frequency and IBPA), so the
        two readings of "greater response than the isolated stator" differ.

    Returns
    -------
    dict of ndarray
        ``{"gap": gaps, "AC": ratios, "DC": ratios}``.
    """
    if normalisation not in NORMALISATIONS:
        raise ValueError(f"normalisation must be one of {NORMALISATIONS}, got {normalisation!r}")
    gaps = np.atleast_1d(_checks.finite_array("gaps", gaps))
    check_sweep("gaps", len(gaps), couple_options, cost=gap_cost, what="the gap study")
    ac, dc = np.empty(len(gaps)), np.empty(len(gaps))
    base = None
    if normalisation == "baseline":
        # only the isolated (NC) peak is used: no DC peak search
        base = peak_ratio(configuration_II(0.5, BASELINE_ROTOR_SOLIDITY), dc=False, **couple_options)["NC_peak"][0]
    systems = [configuration_II(float(gap), rotor_solidity) for gap in gaps]
    # one batched solve of the coupled rows for every gap (the wake wave does not see the gap)
    excitations = wake_excitations(systems, **couple_options)
    for k, (system, exc) in enumerate(zip(systems, excitations)):
        res = peak_ratio(system, excitation=exc, **couple_options)
        if base is None:
            ac[k], dc[k] = res["AC"], res["DC"]
        else:
            ac[k], dc[k] = res["AC_peak"][0] / base, res["DC_peak"][0] / base
    return {"gap": gaps, "AC": ac, "DC": dc}
