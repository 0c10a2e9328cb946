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

Referring a row's waves to another point (reference points)
------------------------------------------------------------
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
``reference_points`` (:mod:`rowcouple.coupling.reference_points`) chooses the point for each of the six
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
``incoming_modes`` and ``leaving_*_modes``. Between adjacent rows of one frame
the convected waves beyond the kept ones are added in closed form
(:mod:`rowcouple.coupling.convected`, ``vortical="all"``), so that only the
acoustic waves are truncated. ``modes=None`` is the paper's model: the batch of one of the sweeps'
kernel (:func:`rowcouple.coupling.scattering.one_wave_scattering`), so a
single solve and a sweep give the same numbers bit for bit.

The formulas live once, in :mod:`rowcouple.coupling.scattering`; this module
checks the input, builds the kept waves and hands them to it.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from rowcouple.base import checks as _checks
from rowcouple.isolated import interface as _isolated
from rowcouple.base.threads import one_blas_thread
from rowcouple.flow.kinematics import check_wave, wave_kinematics
from rowcouple.flow.lattice import Lattice, build_lattice
from rowcouple.flow.rows import RowSystem
from .reference_points import reference_points_keyword
from .convected import VORTICAL, summed_pairs
from .mode_batch import MAX_DECAY_RATE, NEGLIGIBLE_DECAY, kept_acoustic, solve_positions
from .scattering import RowScattering, one_wave_scattering, solve_wave_systems

__all__ = ["isolated_row_coefficients", "CoupledSystem", "RowScattering", "couple", "kept_waves", "mode_system"]

#: Relative size below which a kept wave's frame reduced frequency counts as exactly zero, [-].
ZERO_FRAME_FREQUENCY = 1e-12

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
           reference_points=None, model=None, allow_large=False, vortical="all",
           variant=None) -> CoupledSystem:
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
        wavenumbers [1/c_ref] (must contain :math:`m_0`). How many to keep:
        :func:`rowcouple.coupling.truncation.modes_for` gives the smallest K for a
        tolerance (the package's recommendation: K = 1 to 11 for 1e-3 on the
        benchmark cases, growing with pitch and Mach number as the gaps shrink).
    include_decaying : bool
        Keep the cut-off acoustic waves of the kept wavenumbers (default: the
        paper's model, which drops them).
    tangential_offsets : sequence of float, optional
        Tangential position of each row's reference blade at t = 0 [c_ref].
    n_points : int, optional
        Collocation points for the isolated rows.
    reference_points : str or ReferencePoints, optional
        Reference point of each wave slot (:mod:`rowcouple.coupling.reference_points`):
        ``"faithful"`` (default, every wave at the leading edge, as the cascade
        solver refers them) or ``"paper"`` (the labelled reconstruction of the
        paper's program: A+ at the trailing edge), or any
        :class:`~rowcouple.coupling.reference_points.ReferencePoints`.
    model : IsolatedRowModel, optional
        The isolated-row model (:mod:`rowcouple.isolated.interface`; default the flat-plate
        cascade).
    allow_large : bool, optional
        Lift the work limits of :mod:`rowcouple.base.domain` (a row's reduced frequency
        beyond :data:`~rowcouple.base.domain.MAX_REDUCED_FREQUENCY`, the collocation
        points, modes and kernel budget of its cascade); passed to a custom
        ``model`` only when True. Acoustic resonances are refused all the same.
    vortical : {"all", "modes"}, optional
        With ``modes``: ``"all"`` (default) adds, between adjacent rows of one frame
        and one stream, every convected wave beyond the kept ones in closed form
        (:mod:`rowcouple.coupling.convected`), so that only the acoustic waves are
        truncated and the model converges exponentially in K; ``"modes"`` keeps
        only the convected waves of the kept modes (the exact counterpart of
        :func:`rowcouple.coupling.tandem.solve` with the same ``modes``). No effect on
        the one-wave model (``modes=None``).
    variant : str or ReferencePoints, optional
        The old name of ``reference_points`` (deprecated: a :class:`DeprecationWarning`).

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
    refs = reference_points_keyword(reference_points, variant, "couple")
    if vortical not in VORTICAL:
        raise ValueError(f"vortical must be one of {VORTICAL}, got {vortical!r}")
    if model is not None and not isinstance(model, _isolated.IsolatedRowModel):
        raise ValueError(f"model must implement rowcouple.isolated.interface.IsolatedRowModel, got {model!r}")
    allow_large = _checks.flag("allow_large", allow_large)
    y0 = np.zeros(n) if tangential_offsets is None else _checks.finite_array(
        "tangential_offsets", tangential_offsets)
    if y0.shape != (n,):
        raise ValueError(f"tangential_offsets must have one entry per row ({n}), got shape {y0.shape}")
    include_decaying = _checks.flag("include_decaying", include_decaying)
    kin, lattice, kins, lam, cut, kd, ku, kv = kept_waves(system, j, reduced_frequency, ibpa_deg, m, modes,
                                                          allow_large)
    W = len(lattice)
    if W == 1 and (modes is None or vortical != "all" or not summed_pairs(system)):
        # the paper's model: the sweeps' kernel, a batch of one
        acoustic = kept_acoustic(system, cut, kd, ku, include_decaying, False)
        le = np.array([[row.le_x for row in system]])
        tables = one_wave_scattering(tuple(system), le, y0, lam, lattice.m, kd, ku, kv, acoustic, refs,
                                     _isolated.FLAT_PLATE if model is None else model, n_points, allow_large)
        return one_wave_system(tables, 0, 0, kin, lattice, acoustic[0])
    res = solve_positions([system], lattice, lam, kd, ku, kv, cut, y0=y0, include_decaying=include_decaying,
                          refs=refs, model=model, n_points=n_points, allow_large=allow_large, vortical=vortical,
                          keep_rows=True)
    return mode_system(res, 0, kin, lattice, kins)


def kept_waves(system, j, reduced_frequency, ibpa_deg, m, modes, allow_large):
    """The kept waves of one excitation and their kinematics, checked (:func:`couple`'s first step).

    Depends on the rows' pitches, speeds and flow, not on their positions: a gap study
    shares it. Returns ``(kin, lattice, kins, lam, cut, k_down, k_up, k_vort)``: the
    excitation's kinematics, the :class:`~rowcouple.flow.lattice.Lattice`, the kinematics of
    every kept wave, each row's reduced frequency of each wave (n, W), whether each is cut
    on in every row (W,), and the axial wavenumbers (W,).

    Raises
    ------
    ResonanceError, DomainError
        Naming the row, when a kept wave puts a row on an acoustic resonance or beyond the
        supported domain (:func:`rowcouple.flow.kinematics.check_wave`).
    """
    n = len(system)
    kin = wave_kinematics(system, j, reduced_frequency, ibpa_deg_j=ibpa_deg, m=m)
    if kin.m.ndim:
        if kin.m.size != 1:
            raise ValueError("couple() takes one wave at a time; loop over ibpa_deg")
    # names the row on a resonance or beyond the domain
    check_wave(system, kin, ibpa_deg, allow_large=allow_large)
    mm = float(kin.m.reshape(-1)[0])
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
    return kin, lattice, kins, lam, cut, kd, ku, kv


def one_wave_system(tables, g, k, kin, lattice, acoustic, solved=None) -> CoupledSystem:
    """The :class:`CoupledSystem` of layout g and wave k of ``tables`` (the output of
    :func:`~rowcouple.coupling.scattering.one_wave_scattering`), ``kin`` that wave's kinematics.

    ``solved`` is the tables' solution by :func:`~rowcouple.coupling.scattering.solve_wave_systems`
    (reshaped to (G, K, ...)); if None, that one system is solved here.
    """
    scatter, motion, gust, moment_in, iso_C, iso_CG = tables
    n = scatter.shape[2]
    if solved is None:
        C, CG, inc, up, down = solve_wave_systems(scatter[g, k][None], motion[g, k][None], gust[g, k][None],
                                                  moment_in[g, k][None], iso_C[k][None], iso_CG[k][None])
        C, CG, inc, up, down = C[0], CG[0], inc[0], up[0], down[0]
    else:
        C, CG, inc, up, down = (x[g, k] for x in solved)
    rows = tuple(RowScattering(scatter[g, k, l], motion[g, k, l], gust[g, k, l], moment_in[g, k, l],
                               complex(iso_C[k, l]), complex(iso_CG[k, l])) for l in range(n))
    return CoupledSystem(C, CG, iso_C[k], iso_CG[k], inc, up[0], down[:, 0], kin, rows, lattice, kin,
                         inc[:, :, None, :], up, down, np.array([acoustic]), None)


def mode_system(res, g, kin, lattice, kins) -> CoupledSystem:
    r"""The :class:`CoupledSystem` of position g of a coupled-mode batch (the output of
    :func:`rowcouple.coupling.mode_batch.solve_positions`, with ``keep_rows``), its waves
    referred back to global amplitudes.

    The rows' matrices act on :math:`d\,A`, d the magnitude of each incoming wave's
    phase factor :math:`|e^{ikx}|` at the point where it first reaches its row
    (A+ at the leading edge, A- at the trailing edge; outgoing slots scaled as
    the slot they feed; ``log_scale`` = (log d_in, log d_out)): a cut-off wave's global
    amplitude grows like :math:`e^{|\mathrm{Im}\,k|\,|x|}` away from the origin, and
    without this diagonal scaling the system loses every digit for gaps of a chord (the
    answer would depend on the axial origin) and overflows at high orders.
    ``rows[l].scatter`` etc. are then in these scaled amplitudes; the reported
    ``incoming_modes`` and ``leaving_*_modes`` are global again.
    """
    rows = res["rows"][g]
    n = len(rows)
    W = len(lattice)
    C, CG, inc, up, down = (res[k][g] for k in ("C", "CG", "inc", "up", "down"))
    inc_modes = inc.reshape(n, 3, W, 2 * n)
    ls_in, ls_out = (x[g] for x in res["log_scale"])
    # back to global amplitudes (a decaying wave's may overflow to inf: it is then nil in the rows)
    with np.errstate(over="ignore", invalid="ignore"):
        inc_modes = inc_modes * np.exp(-ls_in)[:, :, :, None]
        up = up * np.exp(-ls_out[0, 1])[:, None]
        down = down * np.exp(-ls_out[-1][[0, 2]])[:, :, None]
    return CoupledSystem(C, CG, res["iso_C"], res["iso_CG"], np.ascontiguousarray(inc_modes[:, :, 0, :]),
                         up[0], down[:, 0, :], kin, rows, lattice, kins, inc_modes, up, down,
                         np.asarray(res["acoustic"][g]), (ls_in, ls_out))
