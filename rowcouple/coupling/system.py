r"""Coupled blade rows: the n-row wave system, Eqs. (16)–(22).

Each row scatters the waves that reach it into outgoing waves and adds what its
own motion (or an imposed gust) generates; outgoing waves of one row are
incoming to its neighbour. Solving that linear system gives the influence
coefficients :math:`C_{kj}` (moment on row k per unit torsion of row j) and
:math:`(CG)_{kj}` (moment on row k per unit gust upwash on row j).

Global wave amplitudes (one definition for every row)
------------------------------------------------------
One tangential wavenumber m travels through the system at one absolute
frequency :math:`\omega_a` (:mod:`rowcouple.flow.kinematics`). With a = ρ = 1 and
one global origin (x = 0, y = 0, t = 0 in the absolute frame) each wave is

* :math:`A^\pm`: acoustic pressure :math:`A^\pm e^{i(\omega_a t + k^\pm x + m y)}`
  over :math:`\rho a^2`, :math:`k^+` downstream-running, :math:`k^-` upstream-running;
* :math:`G`: vorticity wave whose velocity is
  :math:`G\,\hat e_\perp e^{i(\omega_a t + k_v x + m y)}` over a, with
  :math:`\hat e_\perp = (-m, k_v)/\sqrt{k_v^2 + m^2}` (perpendicular to its wavevector).

Because the amplitudes carry one global phase origin, a wave needs no transfer
factor across a gap: the gap lengths enter only through the phase of each row's
own reference point.

From a row's own (LINSUB) normalisation
---------------------------------------
Row l's coefficients (:mod:`rowcouple.isolated.cascade`) are in its own frame, per its own
:math:`\rho V_l^2` and :math:`V_l = M_l`, referred to its reference blade's
leading edge at :math:`(x_l, y_l)` (``y_l`` the tangential clocking). With
:math:`\varphi = k x_l + m y_l` for the wave's own k:

* incident acoustic wave: local amplitude :math:`= A\,e^{i\varphi}/M_l^2`;
  outgoing: :math:`A = M_l^2\,e^{-i\varphi}\times` local;
* incident gust: its local upwash (normal to row l's chord, over :math:`V_l`) is
  :math:`G\,(\hat e_\perp\cdot\mathbf n_l)\,e^{i\varphi_v}/M_l`,
  :math:`\mathbf n_l = (-\sin\xi_l, \cos\xi_l)`;
* shed wake: the sheets of strength :math:`W V_l e^{-i\lambda_l z}` of all blades
  (phase nβ) form the vorticity wave :math:`\omega_z = i\kappa G e^{i(k_v x+my)}`,
  :math:`\kappa = |(k_v, m)|`, so :math:`G = W M_l e^{-i\varphi_v}/(i\kappa s_l\cos\xi_l)`.

Referring a row's waves to another point (variants)
----------------------------------------------------
The local amplitude of a wave :math:`e^{i(kx + my)}` at a point
:math:`(x_r, y_r)` is its global amplitude times :math:`e^{i(kx_r + my_r)}`, so
the local amplitudes of one wave at two points differ by
:math:`e^{i(k\Delta x + m\Delta y)}`. Taking a row's coefficient for a slot as
referred to the reference blade's trailing edge,
:math:`(x_l + c_l\cos\xi_l,\; y_l + c_l\sin\xi_l)`, instead of its leading
edge therefore multiplies the conversion above by

.. math:: e^{\pm i(k\,c_l\cos\xi_l + m\,c_l\sin\xi_l)}

(``+`` for an incident wave, ``-`` for an outgoing one, with that wave's own k):
:math:`\varphi` is evaluated at the trailing edge. Only these per-row phase
factors change; the isolated coefficients (cached) are the same.
``variant`` (:mod:`rowcouple.coupling.reference_points`) chooses the point for each of the six
slots. The default ``"faithful"`` refers every slot to the leading edge, where
the cascade solver computes them; any other choice is *inconsistent* with the
solver and is offered only to reconstruct what a program with that slip
would print (``"paper"``: both A+ slots at the trailing edge). On the 60°
staggered rotor the tangential offset :math:`c\sin\xi = 0.87c` carries most of
that phase: :math:`m\,c\sin\xi = \beta\,\sigma\sin\xi`, 109° at
:math:`\beta = 90°` (configuration I, σ = 1.4), against :math:`k^+ c\cos\xi =
-8°` there.

A row whose frame frequency is negative (possible through Eq. (10)) is solved
at :math:`(-\lambda, -\beta)` and conjugated: the flow equations are real.

The paper's model keeps one m and neglects decaying acoustic waves (then the
acoustic coupling vanishes below resonance, and AC = NC); ``include_decaying``
keeps the cut-off acoustic waves of the same m as well. The vorticity wave is
never cut off.

Coupled modes (``modes=K`` or an array)
---------------------------------------
A row is periodic with its own pitch and steady in its own frame, so it turns a
wave (m, ω) into every (m + 2πq/s_l, ω − 2πqU_l/s_l) (:mod:`rowcouple.flow.lattice`):
the paper's single m is the truncation to q = 0. With W kept waves every gap
carries 3W amplitudes, each wave with its own k's and its own global amplitude
as above; row l couples only the waves it sees at one frame frequency and one
reduced IBPA (a class), through one isolated-row response per class
(:mod:`rowcouple.isolated.interface`, any incident mode r to any outgoing mode r′), and
the 3nW system is solved once for all 2n sources. ``C`` and ``CG`` stay the
moments in the excitation wave's class; the other waves' amplitudes are in
``incoming_modes`` and ``leaving_*_modes``. ``modes=None`` goes through the
scalar one-wave branch and reproduces the paper's model bit for bit.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
import scipy.linalg

from rowcouple.base import checks as _checks
from rowcouple.isolated import interface as _isolated
from rowcouple.base.threads import one_blas_thread
from rowcouple.flow.kinematics import check_wave, wave_kinematics
from rowcouple.flow.lattice import Lattice, build_lattice
from rowcouple.flow.rows import RowSystem
from .reference_points import resolve_variant

__all__ = ["isolated_row_coefficients", "CoupledSystem", "couple"]

#: Relative size below which a kept wave's frame reduced frequency counts as exactly zero, [-].
ZERO_FRAME_FREQUENCY = 1e-12

#: A kept cut-off wave whose amplitude falls by more than exp(-NEGLIGIBLE_DECAY) over
#: the narrowest gap (4e-18 of what left the row) has its acoustic slots dropped, [-].
NEGLIGIBLE_DECAY = 40.0
#: Largest decay rate |Im k| of a kept cut-off wave, [1/c_ref]: beyond it the isolated
#: row's outgoing amplitudes, referred to the leading edge, overflow (rows that touch).
MAX_DECAY_RATE = 200.0

# Local coefficient table: rows (moment about EA, up wave, down wave, wake),
# columns (torsion about EA, gust, incident downstream-running wave,
# incident upstream-running wave).
_EXC = ("pitch", "gust", "acoustic_down", "acoustic_up")


def isolated_row_coefficients(space_chord, stagger_deg, mach, reduced_frequency, m_times_s,
                              elastic_axis, n_points=None, *, allow_large=False):
    """Isolated-row coefficients for the mode with phase ``m s`` [rad] between blades.

    Returns a (4, 4) complex array: rows (moment about the elastic axis per
    ρV²c², scattered upstream wave, scattered downstream wave, shed wake),
    columns (unit torsion about the elastic axis, unit gust, unit incident
    downstream-running wave, unit incident upstream-running wave) in the
    cascade's own normalisation (:mod:`rowcouple.isolated.cascade`). The acoustic
    quantities are those of the mode whose tangential wavenumber is
    ``m_times_s / s`` (any mode index, cut on or off).

    A thin view of the flat-plate :class:`rowcouple.isolated.interface.FlatPlateRowModel`
    for one mode in and out (:func:`rowcouple.isolated.interface.respond_raw`), whose
    cache it uses (the one :func:`couple` uses): the result does not depend on
    the row's axial position, so gap sweeps reuse it.
    ``isolated_row_coefficients.cache_info()`` and ``.cache_clear()`` are that
    cache's; to time a real cascade solve, clear it first. ``allow_large`` lifts
    the work limits (:mod:`rowcouple.base.domain`).
    """
    res = _isolated.respond_raw(_isolated.FLAT_PLATE, space_chord, stagger_deg, mach, reduced_frequency,
                                elastic_axis, (m_times_s,), (m_times_s,), n_points, allow_large=allow_large)
    out = np.empty((4, 4), complex)
    out[0] = res.moment
    out[1], out[2], out[3] = res.up[0], res.down[0], res.wake
    out.setflags(write=False)
    return out


# one cache only: the isolated-row interface's
isolated_row_coefficients.cache_info = _isolated.cache_info
isolated_row_coefficients.cache_clear = _isolated.cache_clear


@dataclass(frozen=True)
class RowScattering:
    r"""One row's behaviour in global wave amplitudes.

    Slots are ordered (A+, A-, G) and, within a slot, by kept wave: entry
    ``w * W + i`` is slot w of wave i (W kept waves; with one wave the slots are
    just (A+, A-, G)).

    ``scatter[o, i]``: outgoing slot o per unit incoming slot i, the incident
    wave itself included in the transmitted entries (so T and G_G are
    ``1 + scattered``); ``motion``/``gust``: outgoing waves per unit torsion /
    unit local gust upwash of the row in the excitation's class (scattered
    only); ``moment_in``: moment on the row's reference blade in the
    excitation's class per unit incoming slot (zero for waves the row sees at
    another frame frequency or IBPA); ``moment_motion``/``moment_gust``: the
    isolated row's own moment coefficients.
    """

    scatter: np.ndarray
    motion: np.ndarray
    gust: np.ndarray
    moment_in: np.ndarray
    moment_motion: complex
    moment_gust: complex


def _reference_phase(row, k, m, y0, point, log_scale=None):
    """exp(i(k x_r + m y_r)) at the reference blade's leading ("LE") or trailing ("TE") edge,
    times exp(log_scale) when given (combined in the exponent)."""
    if point == "LE":
        arg = 1j * (k * row.le_x + m * y0)
    else:
        arg = 1j * (k * (row.le_x + row.chord * np.cos(row.stagger))
                    + m * (y0 + row.chord * np.sin(row.stagger)))
    return np.exp(arg if log_scale is None else arg + log_scale)


def _row_scattering(row, lam, m, k_down, k_up, k_vort, y0, acoustic, n_points, variant=None,
                    classes=None, model=None, log_scale_in=None, log_scale_out=None, allow_large=False):
    r"""Row l's scattering matrix, sources and moments in global amplitudes, Eqs. (16)–(21).

    For one wave (the paper's model) the row's isolated coefficients, in its own
    normalisation and referred to its reference point, become (module
    docstring): with :math:`\ell` the local/global conversions

    .. math::
        \begin{pmatrix}A^+\\A^-\\G\end{pmatrix}_\mathrm{out} =
        \underbrace{\Big[\mathrm{diag}(1,1,1) + \ell_\mathrm{out}\,
        \mathsf L\,\ell_\mathrm{in}\Big]}_{\texttt{scatter}}
        \begin{pmatrix}A^+\\A^-\\G\end{pmatrix}_\mathrm{in}
        + \ell_\mathrm{out}\mathsf L_\alpha\,\alpha + \ell_\mathrm{out}\mathsf L_w\,\frac{w}{V},
        \qquad M = \hat C\alpha + (CG)\frac{w}{V} + \mathsf m\,\ell_\mathrm{in}
        \begin{pmatrix}A^+\\A^-\\G\end{pmatrix}_\mathrm{in},

    i.e. the transmission coefficients :math:`T^{\pm} = 1 + \ldots` and
    :math:`G_G = 1 + \ldots`, the reflection :math:`R^\pm`, the acoustic/vortical
    conversions and the motion-generated waves of Eqs. (16)–(21) (with the
    paper's three-row Eq. (22) assembled in :func:`_solve`).

    Generalisation (coupled modes). ``m``, ``k_*`` and ``acoustic`` are arrays
    over the W kept waves; ``classes`` groups the waves this row turns into
    each other (same frame frequency λ, wavenumbers a multiple of
    :math:`2\pi/s_l` apart; excitation's class first). For each class one
    isolated response (:mod:`rowcouple.isolated.interface`) gives
    :math:`\mathsf L_{r'r}` for every incoming mode r and outgoing mode r′ in
    the class, and the scattering matrix is block diagonal over classes (in
    slot-major order, entry ``w W + i``). Waves of other classes do not mix:
    the row is steady and periodic in its own frame. The sources and the
    moment are those of the excitation's class (the row's own frame frequency
    and IBPA of the excitation wave).

    ``lam`` is the row's reduced frequency of each class (a float for one wave).
    Cut-off acoustic waves enter only where ``acoustic`` is true (the vorticity
    wave always does).

    ``log_scale_in`` and ``log_scale_out`` (shape (3, W), default zero) state
    the amplitudes the matrices act on: incoming slot i is taken as
    :math:`d_i A_i` and outgoing slot o as :math:`d'_o A_o`, :math:`\log d` given
    (see :func:`_solve`); the factors are combined in the exponent, so a
    decaying wave's :math:`e^{|\mathrm{Im}\,k|\,x}` never appears on its own.

    ``allow_large`` goes to the isolated rows (:func:`rowcouple.isolated.interface.respond`).
    """
    model = _isolated.FLAT_PLATE if model is None else model
    m = np.atleast_1d(np.asarray(m, float))
    W = m.size
    if W == 1:
        return _one_wave_scattering(row, float(np.ravel(lam)[0]), float(m[0]),
                                    *(complex(np.ravel(k)[0]) for k in (k_down, k_up, k_vort)), y0,
                                    bool(np.ravel(acoustic)[0]), n_points, variant, model, allow_large)
    k_down, k_up, k_vort = (np.atleast_1d(np.asarray(k, complex)) for k in (k_down, k_up, k_vort))
    a = np.where(np.atleast_1d(acoustic), 1.0, 0.0) * np.ones(W)
    if classes is None:
        classes = [tuple(range(W))]
    lam = np.atleast_1d(np.asarray(lam, float)) * np.ones(len(classes))
    M = row.mach
    xi = row.stagger
    kappa = np.hypot(k_vort.real, m)
    e_n = (m * np.sin(xi) + k_vort * np.cos(xi)) / kappa
    v = resolve_variant(variant)
    ls_in = np.zeros((3, W)) if log_scale_in is None else np.asarray(log_scale_in, float)
    ls_out = np.zeros((3, W)) if log_scale_out is None else np.asarray(log_scale_out, float)
    # phase / d_in and d_out / phase, with d in the exponent; a dropped acoustic slot
    # (a = 0) is given phase 1 (its decaying factor may not even be representable)
    with np.errstate(over="ignore", invalid="ignore"):
        ph_d, ph_u, ph_v = (_reference_phase(row, k, m, y0, p, -ls)
                            for k, p, ls in ((k_down, v.in_down, ls_in[0]), (k_up, v.in_up, ls_in[1]),
                                             (k_vort, v.in_gust, ls_in[2])))
        ph_d_out, ph_u_out, ph_v_out = (_reference_phase(row, k, m, y0, p, -ls)
                                        for k, p, ls in ((k_down, v.out_down, ls_out[0]),
                                                         (k_up, v.out_up, ls_out[1]),
                                                         (k_vort, v.out_wake, ls_out[2])))
    ph_d, ph_u, ph_d_out, ph_u_out = (np.where(a > 0, ph, 1.0) for ph in (ph_d, ph_u, ph_d_out, ph_u_out))
    # (scaled) global incoming (A+, A-, G) -> local excitation amplitudes
    to_local = np.array([a * ph_d / M**2, a * ph_u / M**2, e_n * ph_v / M])          # (3, W)
    # local outgoing (down, up, wake) -> (scaled) global (A+, A-, G)
    out = np.array([a * M**2 / ph_d_out, a * M**2 / ph_u_out,
                    M / (1j * kappa * row.spacing * np.cos(xi) * ph_v_out)])            # (3, W)

    scatter = np.zeros((3, W, 3, W), complex)
    motion = np.zeros((3, W), complex)
    gust = np.zeros((3, W), complex)
    moment_in = np.zeros((3, W), complex)
    for c, idx in enumerate(classes):
        idx = np.asarray(idx)
        p = len(idx)
        # the isolated row is asked only for the modes whose acoustic slots are kept (the
        # gust and the wake are the same for every mode); if none, for the least-decaying one
        ac = np.nonzero(a[idx])[0]
        ask = ac if ac.size else np.array([int(np.argmin(np.abs(m[idx])))])
        phases = tuple(float(x) for x in m[idx[ask]] * row.spacing)
        res = _isolated.respond(model, row, float(lam[c]), phases, phases, n_points, allow_large=allow_large)
        n_col = 2 + 2 * p
        take = np.concatenate([[0, 1], np.ravel(np.column_stack([2 + 2 * ask, 3 + 2 * ask]))])
        full = [np.zeros((p, n_col), complex), np.zeros((p, n_col), complex), np.zeros(n_col, complex)]
        if ac.size:
            full[0][np.ix_(ac, take)] = res.down
            full[1][np.ix_(ac, take)] = res.up
        full[2][take] = res.wake
        moment = np.zeros(n_col, complex)
        moment[take] = res.moment
        cols_down = 2 + 2 * np.arange(p)
        # local outgoing per excitation column: (3, p_out, n_col)
        loc = np.stack([full[0], full[1], np.broadcast_to(full[2], (p, n_col))])
        glob = out[:, idx, None] * loc                                                  # (3, p, n_col)
        block = np.stack([glob[:, :, cols_down] * to_local[0, idx],
                          glob[:, :, cols_down + 1] * to_local[1, idx],
                          glob[:, :, 1:2] * to_local[2, idx]], axis=2)                  # (3, p, 3, p)
        scatter[:, idx[:, None], :, idx[None, :]] = np.moveaxis(block, (0, 2), (2, 3))
        if c == 0:
            motion[:, idx] = glob[:, :, 0]
            gust[:, idx] = glob[:, :, 1]
            moment_in[:, idx] = np.stack([moment[cols_down] * to_local[0, idx],
                                          moment[cols_down + 1] * to_local[1, idx],
                                          moment[1] * to_local[2, idx]])
            moment_motion, moment_gust = complex(moment[0]), complex(moment[1])
    # the incident wave itself is transmitted: d_out/d_in in the scaled amplitudes
    through = np.concatenate([a, a, np.ones(W)]) * np.exp(np.where(np.concatenate([a, a, np.ones(W)]) > 0,
                                                                   (ls_out - ls_in).reshape(-1), 0.0))
    scatter = scatter.reshape(3 * W, 3 * W) + np.diag(through)
    return RowScattering(scatter, motion.reshape(-1), gust.reshape(-1), moment_in.reshape(-1),
                         moment_motion, moment_gust)


def _one_wave_scattering(row, lam, m, k_down, k_up, k_vort, y0, acoustic, n_points, variant, model,
                         allow_large=False):
    """:func:`_row_scattering` for one wave, in scalar arithmetic.

    The same formulas as the general branch with W = 1; written with scalars so
    that the paper's model keeps its numbers bit for bit (array and scalar
    complex products may round differently in the last place).
    """
    phase = float(m * row.spacing)
    res = _isolated.respond(model, row, float(lam), (phase,), (phase,), n_points, allow_large=allow_large)
    loc = np.empty((4, 4), complex)
    loc[0] = res.moment
    loc[1], loc[2], loc[3] = res.up[0], res.down[0], res.wake
    M = row.mach
    xi = row.stagger
    kappa = np.hypot(k_vort.real, m)
    e_n = (m * np.sin(xi) + k_vort * np.cos(xi)) / kappa
    v = resolve_variant(variant)
    ph_d, ph_u, ph_v = (_reference_phase(row, k, m, y0, p)
                        for k, p in ((k_down, v.in_down), (k_up, v.in_up), (k_vort, v.in_gust)))
    ph_d_out, ph_u_out, ph_v_out = (_reference_phase(row, k, m, y0, p)
                                    for k, p in ((k_down, v.out_down), (k_up, v.out_up), (k_vort, v.out_wake)))
    a = 1.0 if acoustic else 0.0
    to_local = np.array([a * ph_d / M**2, a * ph_u / M**2, e_n * ph_v / M])
    out_down = a * M**2 / ph_d_out
    out_up = a * M**2 / ph_u_out
    out_wake = M / (1j * kappa * row.spacing * np.cos(xi) * ph_v_out)

    def to_global(col):
        return np.array([out_down * col[2], out_up * col[1], out_wake * col[3]])

    scatter = np.column_stack([to_global(loc[:, 2]) * to_local[0],
                               to_global(loc[:, 3]) * to_local[1],
                               to_global(loc[:, 1]) * to_local[2]])
    scatter = scatter + np.diag([a, a, 1.0])
    moment_in = np.array([loc[0, 2] * to_local[0], loc[0, 3] * to_local[1], loc[0, 1] * to_local[2]])
    return RowScattering(scatter, to_global(loc[:, 0]), to_global(loc[:, 1]), moment_in,
                         complex(loc[0, 0]), complex(loc[0, 1]))


@dataclass(frozen=True)
class CoupledSystem:
    r"""Solution of the n-row wave system for the kept waves.

    Attributes
    ----------
    C : (n, n) complex
        :math:`C_{kj}`, moment on row k's reference blade over
        :math:`\rho V_k^2 c_k^2` per unit torsion of row j about its elastic
        axis, both in the excitation wave's class (row k's frame frequency and
        IBPA of the excitation wave), Eq. (3).
    CG : (n, n) complex
        :math:`(CG)_{kj}`, moment on row k per unit gust upwash :math:`w_j/V_j`
        (normal to row j's chord, LINSUB normalisation, the excitation's IBPA)
        imposed on row j. The source is what row j scatters from the gust; the
        imposed gust itself is not passed on to the rows behind j (in the
        paper's uses it has another tangential wavenumber than the coupling
        wave: a rotor wake harmonic).
    C_isolated, CG_isolated : (n,) complex
        Each row's isolated coefficients (:math:`\hat C` of Eq. (24)).
    incoming : (n, 3, 2n) complex
        Incoming global waves (A+, A-, G) of the excitation wave at each row for
        each source (columns: torsion of rows 0..n-1, then gusts on rows 0..n-1).
    leaving_upstream, leaving_downstream : (2n,) and (2, 2n) complex
        Excitation-wave waves leaving the system: A- upstream of row 0; A+ and G
        downstream.
    kinematics : WaveKinematics
        Of the excitation wave (scalar m).
    rows : tuple of RowScattering
    lattice : Lattice
        The kept waves (:mod:`rowcouple.flow.lattice`); one for the paper's model.
    wave_kinematics : WaveKinematics
        Of every kept wave (arrays over the waves, excitation first).
    incoming_modes : (n, 3, W, 2n) complex
        Incoming (A+, A-, G) of every kept wave at every row.
    leaving_upstream_modes, leaving_downstream_modes : (W, 2n) and (2, W, 2n) complex
        Every kept wave leaving the system.
    acoustic : (W,) bool
        Whether each wave's acoustic slots were kept (cut on, or ``include_decaying``).
    log_scale : tuple of two (n, 3, W) arrays or None
        With several waves, log of the scales of every row's incoming and outgoing
        slots in which ``rows`` are written (:func:`_solve`); None for one wave.
    """

    C: np.ndarray
    CG: np.ndarray
    C_isolated: np.ndarray
    CG_isolated: np.ndarray
    incoming: np.ndarray
    leaving_upstream: np.ndarray
    leaving_downstream: np.ndarray
    kinematics: object
    rows: tuple
    lattice: Lattice = None
    wave_kinematics: object = None
    incoming_modes: np.ndarray = None
    leaving_upstream_modes: np.ndarray = None
    leaving_downstream_modes: np.ndarray = None
    acoustic: np.ndarray = None
    log_scale: tuple = None

    @property
    def n_waves(self) -> int:
        """Number of kept waves W."""
        return 1 if self.lattice is None else len(self.lattice)

    @property
    def frame_frequency(self) -> np.ndarray:
        """(n,) frequency of the excitation wave in each row's frame, Eq. (10), [a/c_ref]."""
        return np.asarray(self.kinematics.omega).reshape(len(self.rows))

    @property
    def row_reduced_frequency(self) -> np.ndarray:
        """(n,) reduced frequency of the excitation wave in each row, Eq. (11), [-]."""
        return np.asarray(self.kinematics.reduced_frequency).reshape(len(self.rows))

    @property
    def excitation_cut_on(self) -> np.ndarray:
        """(n,) bool: the excitation wave's acoustic mode propagates, Eq. (14), judged in each row."""
        return np.asarray(self.kinematics.cut_on).reshape(len(self.rows))


@one_blas_thread
def couple(system: RowSystem, j: int, reduced_frequency, ibpa_deg=None, m=None, *,
           modes=None, include_decaying=False, tangential_offsets=None, n_points=None,
           variant="faithful", model=None, allow_large=False) -> CoupledSystem:
    r"""Influence coefficients of a row system, Eqs. (16)–(22), for one or many coupled waves.

    Parameters
    ----------
    system : RowSystem
        Rows, upstream first.
    j : int
        Reference row whose real reduced frequency (and IBPA) is given.
    reduced_frequency : float
        :math:`\mathrm{Re}(\bar\omega_j)`, chord based, [-].
    ibpa_deg : float, optional
        IBPA of row j [deg]; sets the excitation :math:`m_0 = \beta_j/s_j`. Or give ``m``.
    m : float, optional
        Excitation tangential wavenumber [1/c_ref].
    modes : None, int or array_like, optional
        Kept waves (:func:`rowcouple.flow.lattice.build_lattice`). None (default): the
        excitation wave only, the paper's model. K: every wave the rows
        generate up to order K in each row's scattering index (coupled modes,
        each at its own absolute frequency). An array: exactly these tangential
        wavenumbers [1/c_ref] (must contain :math:`m_0`).
    include_decaying : bool
        Keep the cut-off acoustic waves of the kept wavenumbers (default: the
        paper's model, which drops them).
    tangential_offsets : sequence of float, optional
        Tangential position of each row's reference blade at t = 0 [c_ref].
    n_points : int, optional
        Collocation points for the isolated rows.
    variant : str or Variant, optional
        Reference point of each wave slot (:mod:`rowcouple.coupling.reference_points`):
        ``"faithful"`` (default, every wave at the leading edge, as the cascade
        solver refers them) or ``"paper"`` (the labelled reconstruction of the
        paper's program: A+ at the trailing edge), or any
        :class:`~rowcouple.coupling.reference_points.Variant`.
    model : IsolatedRowModel, optional
        The isolated-row model (:mod:`rowcouple.isolated.interface`; default the flat-plate
        cascade).
    allow_large : bool, optional
        Lift the work limits of :mod:`rowcouple.base.domain` (a row's reduced frequency
        beyond :data:`~rowcouple.base.domain.MAX_REDUCED_FREQUENCY`, the collocation
        points, modes and kernel budget of its cascade); passed to a custom
        ``model`` only when True. Acoustic resonances are refused all the same.

    Returns
    -------
    CoupledSystem

    Raises
    ------
    ValueError
        For bad input; :class:`~rowcouple.base.errors.ResonanceError` or
        :class:`~rowcouple.base.errors.DomainError` (naming the row) when a kept wave
        puts a row on an acoustic resonance or beyond the supported reduced
        frequency (the latter unless ``allow_large``).

    Examples
    --------
    >>> from rowcouple.flow.configurations import configuration_II
    >>> one = couple(configuration_II(), 1, 1.0, ibpa_deg=60.0)
    >>> many = couple(configuration_II(), 1, 1.0, ibpa_deg=60.0, modes=1, include_decaying=True)
    >>> one.n_waves, many.n_waves
    (1, 9)
    """
    if not isinstance(system, RowSystem):
        system = RowSystem(tuple(system))
    n = len(system)
    if (ibpa_deg is None) == (m is None):
        raise ValueError("give exactly one of ibpa_deg and m")
    variant = resolve_variant(variant)
    if model is not None and not isinstance(model, _isolated.IsolatedRowModel):
        raise ValueError(f"model must implement rowcouple.isolated.interface.IsolatedRowModel, got {model!r}")
    allow_large = _checks.flag("allow_large", allow_large)
    kin = wave_kinematics(system, j, reduced_frequency, ibpa_deg_j=ibpa_deg, m=m)
    if kin.m.ndim:
        if kin.m.size != 1:
            raise ValueError("couple() takes one wave at a time; loop over ibpa_deg")
    # names the row on a resonance or beyond the domain
    check_wave(system, kin, ibpa_deg, allow_large=allow_large)
    mm = float(kin.m.reshape(-1)[0])
    y0 = np.zeros(n) if tangential_offsets is None else _checks.finite_array(
        "tangential_offsets", tangential_offsets)
    if y0.shape != (n,):
        raise ValueError(f"tangential_offsets must have one entry per row ({n}), got shape {y0.shape}")
    include_decaying = _checks.flag("include_decaying", include_decaying)
    ref = system[kin.reference_row]
    lattice = build_lattice(system, mm, float(np.ravel(kin.omega_abs)[0]), modes)
    if len(lattice) == 1:
        kins = kin
        lam = np.real(kin.reduced_frequency).reshape(n, 1)
    else:
        # every kept wave seen from the reference row's frame (the excitation first, as given)
        lam_j = (lattice.omega + lattice.m * ref.blade_mach) * ref.chord / ref.relative_speed
        lam_j[0] = np.ravel(kin.reduced_frequency[kin.reference_row])[0]
        kins = wave_kinematics(system, kin.reference_row, lam_j, m=lattice.m)
        lam = np.real(kins.reduced_frequency)
        # a wave at rest in some row's frame (a rotor's steady pattern seen by the other rotor)
        # arrives there at zero frequency up to rounding: make it exactly steady
        lam = np.where(np.abs(lam) <= ZERO_FRAME_FREQUENCY * (1.0 + np.max(np.abs(lam))), 0.0, lam)
        lam[:, 0] = np.real(kin.reduced_frequency).reshape(n)
        # every other kept wave, as the rows will see it (the excitation was checked above)
        check_wave(system, dataclasses.replace(kins, m=kins.m[1:], reduced_frequency=lam[:, 1:],
                                               ibpa_reduced_deg=kins.ibpa_reduced_deg[:, 1:]),
                   allow_large=allow_large)
    cut = np.all(np.asarray(kins.cut_on).reshape(n, -1), axis=0)
    kd, ku, kv = (np.asarray(k, complex).reshape(-1) for k in (kins.k_down, kins.k_up, kins.k_vort))
    acoustic = cut | include_decaying
    if len(lattice) > 1 and include_decaying:
        # a cut-off wave that dies out over the narrowest gap cannot reach a neighbour
        rate = np.maximum(np.abs(kd.imag), np.abs(ku.imag))
        g_min = float(np.min(system.gaps)) if n > 1 else np.inf
        acoustic = cut | ((rate * g_min <= NEGLIGIBLE_DECAY) & (rate <= MAX_DECAY_RATE))
    W = len(lattice)
    if W > 1:
        # log of each incoming slot's |phase factor| where the wave first reaches its row:
        # A+ at the leading edge, A- at the trailing edge, G (never evanescent) 0
        le = np.array([row.le_x for row in system])[:, None]
        te = np.array([row.te_x for row in system])[:, None]
        ls_in = np.stack([-kd.imag[None, :] * le, -ku.imag[None, :] * te, np.zeros((n, W))], axis=1)
        # outgoing slots are scaled as the slot they feed; waves leaving the system at the edge row
        ls_out = np.zeros_like(ls_in)
        ls_out[:-1, 0] = ls_in[1:, 0]
        ls_out[-1, 0] = -kd.imag * te[-1]
        ls_out[1:, 1] = ls_in[:-1, 1]
        ls_out[0, 1] = -ku.imag * le[0]
    rows = []
    for l, row in enumerate(system):
        classes = lattice.row_classes(row)
        scales = (ls_in[l], ls_out[l]) if W > 1 else (None, None)
        rows.append(_row_scattering(row, [lam[l, c[0]] for c in classes], lattice.m, kd, ku, kv, y0[l],
                                    acoustic, n_points, variant, classes, model, *scales, allow_large))
    scale = (ls_in, ls_out) if W > 1 else None
    return _solve(tuple(rows), kin, lattice, kins, acoustic, scale)


def _solve(rows, kin, lattice=None, kins=None, acoustic=None, scale=None) -> CoupledSystem:
    r"""Assemble and solve the n-row wave system, Eq. (22) and its generalisation.

    Unknowns are the waves *incoming* to every row: slot w (A+, A-, G) of wave i
    at row l is ``x[(3 l + w) W + i]``. Row l's outgoing waves (its
    :class:`RowScattering`, Eqs. (16)–(21)) are

    .. math:: o_l = S_l\,x_l + s_l,

    and the gaps connect them (nothing enters from outside, the outermost sides
    do not reflect; a wave needs no transfer factor because its amplitude is
    global, the gaps entering through each row's reference phase):

    .. math::
        x_{l+1}^{A^+} = o_l^{A^+},\quad x_{l+1}^{G} = o_l^{G},\quad
        x_{l-1}^{A^-} = o_l^{A^-},

    so :math:`(I - T)\,x = \mathrm{src}`, a :math:`3nW` system with one column per
    source (unit torsion of each row, then unit gust on each row). For n = 3,
    W = 1 and the motion of row j as the only source this is the paper's
    Eq. (22). The moment on row k is then its isolated moment (for its own
    source) plus ``moment_in`` applied to its incoming waves, which gives
    :math:`C_{kj}` and :math:`(CG)_{kj}`. When no acoustic slot is kept every wave
    runs downstream and :math:`I - T` is unit lower triangular: forward
    substitution keeps the rows upstream of a source exactly unaffected.

    With several waves (``scale`` = (log d_in, log d_out) given) the rows'
    matrices act on :math:`d\,A`, d the magnitude of each incoming wave's
    phase factor :math:`|e^{ikx}|` at the point where it first reaches its row
    (A+ at the leading edge, A- at the trailing edge; outgoing slots scaled as
    the slot they feed): a cut-off wave's global amplitude grows like
    :math:`e^{|\mathrm{Im}\,k|\,|x|}` away from the origin, and without this
    diagonal scaling the system loses every digit for gaps of a chord (the
    answer would depend on the axial origin) and overflows at high orders.
    ``rows[l].scatter`` etc. are then in these scaled amplitudes; the reported
    ``incoming_modes`` and ``leaving_*_modes`` are global again.
    """
    n = len(rows)
    W = 1 if lattice is None else len(lattice)
    N = 3 * W
    T = np.zeros((n * N, n * N), complex)
    src = np.zeros((n * N, 2 * n), complex)
    down_slots = np.r_[0:W, 2 * W:3 * W]
    up_slots = np.arange(W, 2 * W)
    for l, rs in enumerate(rows):
        if l + 1 < n:  # A+ and G leaving row l enter row l+1
            T[N * (l + 1) + down_slots, N * l:N * l + N] = rs.scatter[down_slots]
            src[N * (l + 1) + down_slots, l] = rs.motion[down_slots]
            src[N * (l + 1) + down_slots, n + l] = rs.gust[down_slots]
        if l > 0:  # A- leaving row l enters row l-1
            T[N * (l - 1) + up_slots, N * l:N * l + N] = rs.scatter[up_slots]
            src[N * (l - 1) + up_slots, l] = rs.motion[up_slots]
            src[N * (l - 1) + up_slots, n + l] = rs.gust[up_slots]
    up_rows = (N * np.arange(n)[:, None] + up_slots[None, :]).ravel()
    if not np.any(T[up_rows]):
        # no acoustic waves kept: waves only run downstream and I - T is unit lower
        # triangular; forward substitution keeps the upstream rows exactly unaffected
        x = scipy.linalg.solve_triangular(np.eye(n * N) - T, src, lower=True, unit_diagonal=True)
    else:
        x = np.linalg.solve(np.eye(n * N) - T, src)
    inc = x.reshape(n, N, 2 * n)
    moments = np.array([rs.moment_in @ inc[l] for l, rs in enumerate(rows)])
    iso_C = np.array([rs.moment_motion for rs in rows])
    iso_CG = np.array([rs.moment_gust for rs in rows])
    C = moments[:, :n] + np.diag(iso_C)
    CG = moments[:, n:] + np.diag(iso_CG)
    first, last = rows[0], rows[-1]
    e0 = np.eye(1, n, 0)[0]
    src_first = np.concatenate([e0[None, :] * first.motion[up_slots, None],
                                e0[None, :] * first.gust[up_slots, None]], axis=1)
    up = first.scatter[up_slots] @ inc[0] + src_first                         # (W, 2n)
    src_last = np.zeros((2 * W, 2 * n), complex)
    src_last[:, n - 1] = last.motion[down_slots]
    src_last[:, 2 * n - 1] = last.gust[down_slots]
    down = (last.scatter[down_slots] @ inc[-1] + src_last).reshape(2, W, 2 * n)
    inc_modes = inc.reshape(n, 3, W, 2 * n)
    if scale is not None:
        # back to global amplitudes (a decaying wave's may overflow to inf: it is then nil in the rows)
        ls_in, ls_out = scale
        with np.errstate(over="ignore", invalid="ignore"):
            inc_modes = inc_modes * np.exp(-ls_in)[:, :, :, None]
            up = up * np.exp(-ls_out[0, 1])[:, None]
            down = down * np.exp(-ls_out[-1][[0, 2]])[:, :, None]
    return CoupledSystem(C, CG, iso_C, iso_CG, np.ascontiguousarray(inc_modes[:, :, 0, :]), up[0],
                         down[:, 0, :], kin, rows, lattice, kin if kins is None else kins, inc_modes, up, down,
                         np.ones(W, bool) if acoustic is None else np.asarray(acoustic), scale)
