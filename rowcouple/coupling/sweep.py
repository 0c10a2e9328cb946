r"""The paper's one-wave system solved for many IBPAs and row positions at once.

:func:`rowcouple.coupling.system.couple` solves Eqs. (16)–(22) for one IBPA of one row
system. A flutter sweep repeats that for K IBPAs of row j, and a gap study
(Fig. 6) for G positions of the rows as well. Most of each solve does not
depend on where the rows stand:

* the kinematics of every wave (Eqs. (10), (11), (14), (15) and the axial
  wavenumbers, :func:`rowcouple.flow.kinematics.wave_kinematics`) depend on the
  rows' flow and pitch only, so they are computed once for the K waves;
* each row's isolated coefficients depend on its cascade parameters, its frame
  reduced frequency and its IBPA: one cached lookup per row and wave
  (:mod:`rowcouple.isolated.interface`), shared by every position;
* only the reference-point phases :math:`e^{i(k x_l + m y_l)}` of the global
  amplitudes (:mod:`rowcouple.coupling.system`) depend on the positions.

:func:`couple_sweep` therefore builds the row scattering matrices of
Eqs. (16)–(21) as ``(G, K, n, 3, 3)`` arrays with the one kernel of the
package (:func:`rowcouple.coupling.scattering.one_wave_scattering`, of which
:func:`~rowcouple.coupling.system.couple` is the batch of one) and solves the
:math:`G K` systems :math:`(I - T)\,x = \mathrm{src}` of Eq. (22) in one batched
call (:func:`rowcouple.coupling.scattering.solve_wave_systems`: batched LAPACK
gives each system exactly the factorisation it gets alone; the systems with no
acoustic wave kept are unit lower triangular and go through forward
substitution). Input is validated once, at the entry point. With ``modes=``
(the coupled-mode model) each IBPA is one batch of all the positions
(:func:`rowcouple.coupling.mode_batch.solve_positions`: the isolated rows once, the
positions by elimination, in chunks of bounded memory), stacked into the same
:class:`CoupledSweep`.

The result, :class:`CoupledSweep`, is a sequence of
:class:`~rowcouple.coupling.system.CoupledSystem` (one per IBPA, built on access) that
also holds the stacked arrays the stability drivers read (``C`` of shape
(K, n, n), ``C_isolated``, ``frame_frequency`` ...).

Agreement with the one-IBPA path: the same kernel and the same numbers; which
other IBPAs or gaps share the batch does not change a bit of any one of them
(``tests/test_sweep.py``).

Examples
--------
>>> from rowcouple.flow.configurations import configuration_I
>>> sw = couple_sweep(configuration_I(), 1, 1.0, [0.0, 90.0])
>>> len(sw), sw.C.shape, bool(sw.excitation_cut_on[1].all())
(2, (2, 3, 3), True)
"""

from __future__ import annotations

import dataclasses
import operator
from collections.abc import Sequence

import numpy as np

from rowcouple.base import checks as _checks
from rowcouple.base.budget import check_sweep
from rowcouple.base.errors import DomainError
from rowcouple.isolated import interface as _isolated
from rowcouple.base.threads import one_blas_thread
from .system import CoupledSystem, couple, kept_waves, one_wave_system
from .mode_batch import check_classes, solve_positions
from rowcouple.base import progress
from rowcouple.flow.kinematics import WaveKinematics, check_wave, row_index, wave_kinematics
from rowcouple.flow.lattice import build_lattice
from rowcouple.flow.rows import RowSystem
from .reference_points import reference_points_keyword
from .scattering import one_wave_scattering, solve_wave_systems

__all__ = ["CoupledSweep", "couple_sweep", "couple_sweeps", "SweepOptions", "sweep_options", "solve_sweeps",
           "check_motion_classes"]

class CoupledSweep(Sequence):
    r"""The couplings of a row system over row j's IBPAs, stacked (one wave or coupled modes): the sweep type.

    Indexing gives the :class:`~rowcouple.coupling.system.CoupledSystem` of one IBPA
    (built on access); the attributes are the arrays over all K IBPAs.

    Attributes
    ----------
    system : RowSystem
    row : int
        Reference row j.
    reduced_frequency : float
        :math:`\lambda_j`, [-].
    beta_deg : ndarray, (K,)
        IBPAs of row j as given, [deg] (:math:`m s_j` where the waves were given by m).
    C, CG : ndarray of complex, (K, n, n)
        :math:`C_{kl}` and :math:`(CG)_{kl}` per IBPA (:class:`~rowcouple.coupling.system.CoupledSystem`).
    C_isolated, CG_isolated : ndarray of complex, (K, n)
    frame_frequency, row_reduced_frequency : ndarray, (K, n)
        Eqs. (10) and (11) of the excitation wave in every row.
    excitation_cut_on : ndarray of bool, (K, n)
        Eq. (14), judged in each row.
    """

    def __init__(self, system, row, reduced_frequency, beta_deg, C, CG, C_isolated, CG_isolated,
                 frame_frequency, row_reduced_frequency, excitation_cut_on, items, lattice=None):
        self.system = system
        self.row = row
        self.reduced_frequency = reduced_frequency
        self.beta_deg = _frozen(beta_deg)
        self.C = _frozen(C)
        self.CG = _frozen(CG)
        self.C_isolated = _frozen(C_isolated)
        self.CG_isolated = _frozen(CG_isolated)
        self.frame_frequency = _frozen(frame_frequency)
        self.row_reduced_frequency = _frozen(row_reduced_frequency)
        self.excitation_cut_on = _frozen(excitation_cut_on)
        self._items = items
        self._lattice = lattice

    @property
    def lattice(self):
        """The kept waves (:class:`~rowcouple.flow.lattice.Lattice`) of the first IBPA: their
        classes, which the flutter solvers check, are the same for every IBPA."""
        return self[0].lattice if self._lattice is None else self._lattice

    @classmethod
    def from_couplings(cls, system, row, reduced_frequency, beta_deg, couplings):
        """Stack solved :class:`~rowcouple.coupling.system.CoupledSystem` (one per IBPA, any ``modes``)."""
        couplings = tuple(couplings)
        n = len(system)

        def stack(get, shape, dtype):
            return np.array([get(cs) for cs in couplings], dtype).reshape((len(couplings),) + shape)

        return cls(system, row, reduced_frequency, beta_deg,
                   stack(lambda cs: cs.C, (n, n), complex), stack(lambda cs: cs.CG, (n, n), complex),
                   stack(lambda cs: cs.C_isolated, (n,), complex),
                   stack(lambda cs: cs.CG_isolated, (n,), complex),
                   stack(lambda cs: cs.frame_frequency, (n,), float),
                   stack(lambda cs: cs.row_reduced_frequency, (n,), float),
                   stack(lambda cs: cs.excitation_cut_on, (n,), bool), couplings)

    def take(self, indices) -> "CoupledSweep":
        """The sweep restricted to the IBPAs at ``indices`` (in that order), or where a mask is True."""
        sel = np.asarray(indices)
        idx = np.arange(len(self))[sel if sel.dtype == bool else sel.astype(int)]
        return CoupledSweep(self.system, self.row, self.reduced_frequency, self.beta_deg[idx], self.C[idx],
                            self.CG[idx], self.C_isolated[idx], self.CG_isolated[idx],
                            self.frame_frequency[idx], self.row_reduced_frequency[idx],
                            self.excitation_cut_on[idx], lambda k: self[int(idx[k])], self._lattice)

    def __len__(self):
        return len(self.beta_deg)

    def __getitem__(self, k):
        if isinstance(k, slice):
            return tuple(self[i] for i in range(*k.indices(len(self))))
        K = len(self)
        k = operator.index(k)
        if not -K <= k < K:
            raise IndexError(f"CoupledSweep index {k} out of range for {K} IBPAs")
        k %= K
        if isinstance(self._items, tuple):
            return self._items[k]
        return self._items(k)

    def __repr__(self):
        return (f"CoupledSweep({len(self)} IBPAs of row {self.row}, {len(self.system)} rows, "
                f"reduced_frequency={self.reduced_frequency!r})")


def _frozen(a):
    a = np.array(a)
    a.flags.writeable = False
    return a


def signature(system):
    """What a row system's isolated coefficients and kinematics depend on: every field of
    its rows but their axial positions (hashable; equal for the systems of a gap study)."""
    return tuple(tuple(getattr(row, f.name) for f in dataclasses.fields(row) if f.name != "le_x")
                 for row in system)


@one_blas_thread
def couple_sweep(system, j, reduced_frequency, ibpa_deg=None, *, m=None, modes=None, include_decaying=False,
                 tangential_offsets=None, n_points=None, reference_points=None, model=None,
                 allow_large=False, vortical="all", variant=None) -> CoupledSweep:
    r"""The system of :func:`~rowcouple.coupling.system.couple` for an array of row j's IBPAs.

    Parameters
    ----------
    system : RowSystem
    j : int
        Reference row whose IBPA is swept.
    reduced_frequency : float
        :math:`\lambda_j > 0`, [-].
    ibpa_deg : array_like, (K,)
        IBPAs of row j, [deg]. Or give ``m``.
    m : array_like, (K,), optional
        Tangential wavenumbers of the excitation, [1/c_ref] (:func:`couple_sweeps`).
    modes, include_decaying, tangential_offsets, n_points, reference_points, model, allow_large, vortical
        As in :func:`rowcouple.coupling.system.couple`. ``modes=None`` (the paper's
        one-wave model) is solved in one batch; with ``modes`` each IBPA is one
        coupled-mode solve.
    variant : str or ReferencePoints, optional
        The old name of ``reference_points`` (deprecated).

    Returns
    -------
    CoupledSweep

    Raises
    ------
    ValueError
        As :func:`~rowcouple.coupling.system.couple` for the first IBPA that it would refuse.
    """
    refs = reference_points_keyword(reference_points, variant, "couple_sweep")
    return couple_sweeps([system], j, reduced_frequency, ibpa_deg, m=m, modes=modes,
                         include_decaying=include_decaying, tangential_offsets=tangential_offsets,
                         n_points=n_points, reference_points=refs, model=model, allow_large=allow_large,
                         vortical=vortical)[0]


@one_blas_thread
def couple_sweeps(systems, j, reduced_frequency, ibpa_deg=None, *, m=None, modes=None, include_decaying=False,
                  tangential_offsets=None, n_points=None, reference_points=None, model=None,
                  allow_large=False, vortical="all", variant=None):
    r""":func:`couple_sweep` for several row systems, solved together.

    Systems whose rows differ only in their axial positions (a gap study) share
    the kinematics and the isolated coefficients, and all their IBPAs are
    solved in one batched call; other systems are grouped likewise.

    Parameters
    ----------
    systems : sequence of RowSystem
    j, reduced_frequency, ibpa_deg, ...
        As in :func:`couple_sweep` (the same for every system).
    m : array_like, optional
        Tangential wavenumbers of the excitation [1/c_ref], instead of ``ibpa_deg``
        (as ``couple(..., m=)``); ``beta_deg`` of the result is then row j's
        :math:`m s_j` in degrees.

    Returns
    -------
    tuple of CoupledSweep
        One per system, in the order given.
    """
    systems = as_systems(systems)
    j = row_index(systems[0], j)
    lam = _checks.positive("reduced_frequency", reduced_frequency)
    if (ibpa_deg is None) == (m is None):
        raise ValueError("give exactly one of ibpa_deg and m")
    name = "ibpa_deg" if m is None else "m"
    waves = np.atleast_1d(_checks.finite_array(name, ibpa_deg if m is None else m))
    if waves.ndim != 1 or waves.size == 0:
        raise ValueError(f"{name} must be a non-empty 1-d array, got shape {waves.shape}")
    options = sweep_options(len(systems[0]), modes=modes, include_decaying=include_decaying,
                            tangential_offsets=tangential_offsets, n_points=n_points,
                            reference_points=reference_points, model=model, allow_large=allow_large,
                            vortical=vortical, variant=variant, caller="couple_sweeps")
    check_sweep(name, waves.size, {"modes": modes, "allow_large": options.allow_large}, n_systems=len(systems),
                what="the coupled sweep")
    return solve_sweeps(systems, j, lam, name, waves, options)


@dataclasses.dataclass(frozen=True)
class SweepOptions:
    """The options of a coupled sweep, checked once (:func:`sweep_options`).

    The fields are those of :func:`~rowcouple.coupling.system.couple`, normalised:
    ``tangential_offsets`` an array with one entry per row, ``reference_points`` a
    :class:`~rowcouple.coupling.reference_points.ReferencePoints`, ``model`` an
    :class:`~rowcouple.isolated.interface.IsolatedRowModel`.
    """

    modes: object
    include_decaying: bool
    tangential_offsets: np.ndarray
    n_points: object
    reference_points: object
    model: object
    allow_large: bool
    vortical: str


def sweep_options(n_rows, *, modes=None, include_decaying=False, tangential_offsets=None, n_points=None,
                  reference_points=None, model=None, allow_large=False, vortical="all", variant=None,
                  caller="couple_sweeps") -> SweepOptions:
    """Check the options of a sweep of a system of ``n_rows`` rows once, at a public function.

    A layer above that sweeps (the flutter solvers) calls this at its own door and
    then :func:`solve_sweeps`, so that nothing is checked twice on one call.
    """
    y0 = np.zeros(n_rows) if tangential_offsets is None else _checks.finite_array(
        "tangential_offsets", tangential_offsets)
    if y0.shape != (n_rows,):
        raise ValueError(f"tangential_offsets must have one entry per row ({n_rows}), got shape {y0.shape}")
    model = _isolated.FLAT_PLATE if model is None else model
    if not isinstance(model, _isolated.IsolatedRowModel):
        raise ValueError(f"model must implement rowcouple.isolated.interface.IsolatedRowModel, got {model!r}")
    return SweepOptions(modes=modes, include_decaying=_checks.flag("include_decaying", include_decaying),
                        tangential_offsets=y0, n_points=n_points,
                        reference_points=reference_points_keyword(reference_points, variant, caller),
                        model=model, allow_large=_checks.flag("allow_large", allow_large), vortical=vortical)


def solve_sweeps(systems, j, lam, given, waves, options: SweepOptions):
    """:func:`couple_sweeps` of checked inputs: no input is checked again here.

    ``systems`` a list of RowSystem (:func:`as_systems`), ``j`` a checked row index,
    ``lam`` the checked reduced frequency, ``given`` ``"ibpa_deg"`` or ``"m"`` (what
    ``waves``, a non-empty 1-d float array, holds), ``options`` from :func:`sweep_options`.
    """
    o = options
    if o.modes is not None:
        return _solve_mode_sweeps(systems, j, lam, given, waves, o)
    groups = {}
    for i, s in enumerate(systems):
        groups.setdefault(signature(s), []).append(i)
    out = [None] * len(systems)
    for members in groups.values():
        group = [systems[i] for i in members]
        for i, sw in zip(members, _solve_group(group, j, lam, given, waves, o.include_decaying,
                                               o.tangential_offsets, o.n_points, o.reference_points, o.model,
                                               o.allow_large)):
            out[i] = sw
    return tuple(out)


def _solve_mode_sweeps(systems, j, lam, given, waves, o):
    """The coupled-mode sweeps: per excitation wave, every system of one signature in one
    batch (:func:`rowcouple.coupling.mode_batch.solve_positions`), the isolated rows shared.

    Only the stacked arrays are kept; an item (``sweep[k]``, a whole
    :class:`~rowcouple.coupling.system.CoupledSystem` with its row matrices) is solved again
    when asked for, by :func:`~rowcouple.coupling.system.couple`, which gives the same
    numbers. Every wave is set up and its rows' classes checked against the supported
    domain first (:func:`~rowcouple.coupling.mode_batch.check_classes`), so a limit is met
    before the work, not after it. Progress is reported per wave
    (:mod:`rowcouple.base.progress`).
    """
    n = len(systems[0])
    K = len(waves)
    kw = dict(modes=o.modes, include_decaying=o.include_decaying, tangential_offsets=o.tangential_offsets,
              n_points=o.n_points, reference_points=o.reference_points, model=o.model,
              allow_large=o.allow_large, vortical=o.vortical)
    one = (lambda x: {"ibpa_deg": float(x)}) if given == "ibpa_deg" else (lambda x: {"m": float(x)})
    betas = waves if given == "ibpa_deg" else np.degrees(waves * systems[0][j].spacing)
    groups = {}
    for i, s in enumerate(systems):
        groups.setdefault(signature(s), []).append(i)
    G = len(systems)
    C = np.empty((G, K, n, n), complex)
    CG = np.empty((G, K, n, n), complex)
    iso_C = np.empty((G, K, n), complex)
    iso_CG = np.empty((G, K, n), complex)
    omega = np.empty((G, K, n))
    lam_rows = np.empty((G, K, n))
    cut_rows = np.empty((G, K, n), bool)
    # every wave of every group set up and checked before any cascade is built
    plans = []
    for members in groups.values():
        group = [systems[i] for i in members]
        for k, x in enumerate(waves):
            w = one(x)
            waves_k = kept_waves(group[0], j, lam, w.get("ibpa_deg"), w.get("m"), o.modes, o.allow_large)
            check_classes(group[0], waves_k[1], waves_k[3], o.model, o.n_points, o.allow_large)
            plans.append((members, group, k, waves_k))
    for done, (members, group, k, (kin, lattice, kins, lam_w, cut, kd, ku, kv)) in enumerate(plans):
        progress.step("coupled-mode waves", done, len(plans))
        res = solve_positions(group, lattice, lam_w, kd, ku, kv, cut, y0=o.tangential_offsets,
                              include_decaying=o.include_decaying, refs=o.reference_points, model=o.model,
                              n_points=o.n_points, allow_large=o.allow_large, vortical=o.vortical, checked=True,
                              waves=False)
        C[members, k] = res["C"]
        CG[members, k] = res["CG"]
        iso_C[members, k] = res["iso_C"]
        iso_CG[members, k] = res["iso_CG"]
        omega[members, k] = np.asarray(kin.omega).reshape(n)
        lam_rows[members, k] = np.real(np.asarray(kin.reduced_frequency)).reshape(n)
        cut_rows[members, k] = np.asarray(kin.cut_on).reshape(n)
    first = {tuple(members): waves_k[1] for members, _, k, waves_k in plans if k == 0}
    lattice_of = {i: lat for members, lat in first.items() for i in members}
    out = []
    for g, s in enumerate(systems):
        def item(k, s=s):
            return couple(s, j, lam, **one(waves[k]), **kw)

        out.append(CoupledSweep(s, j, lam, betas, C[g], CG[g], iso_C[g], iso_CG[g], omega[g], lam_rows[g],
                                cut_rows[g], item, lattice_of[g]))
    return tuple(out)


def as_systems(systems):
    """``systems`` as a non-empty list of RowSystem with one number of rows (else ValueError)."""
    systems = [s if isinstance(s, RowSystem) else RowSystem(tuple(s)) for s in systems]
    if not systems:
        raise ValueError("systems must hold at least one RowSystem")
    n = len(systems[0])
    if any(len(s) != n for s in systems):
        raise ValueError(f"every system must have the same number of rows ({n})")
    return systems


def _solve_group(systems, j, lam_j, given, waves, include_decaying, y0, n_points, refs, model,
                 allow_large=False):
    """Every system of one signature (rows equal but for their axial positions), all waves
    (``given`` says whether ``waves`` are row j's IBPAs or the wavenumbers m)."""
    base = systems[0]
    n, G, K = len(base), len(systems), len(waves)
    if given == "ibpa_deg":
        kin = wave_kinematics(base, j, lam_j, ibpa_deg_j=waves)          # arrays (n, K)
        betas = waves
        check_wave(base, kin, betas, allow_large=allow_large)
    else:
        kin = wave_kinematics(base, j, lam_j, m=waves)
        betas = np.degrees(waves * base[j].spacing)
        check_wave(base, kin, allow_large=allow_large)
    m = np.asarray(kin.m, float)
    kd, ku, kv = (np.asarray(x, complex) for x in (kin.k_down, kin.k_up, kin.k_vort))
    acoustic = np.all(np.asarray(kin.cut_on), axis=0) | include_decaying
    lam_rows = np.real(kin.reduced_frequency)                         # (n, K)
    le = np.array([[row.le_x for row in s] for s in systems])         # (G, n)
    # every row's scattering in global amplitudes, Eqs. (16)-(21), over (G, K)
    tables = one_wave_scattering(tuple(base), le, y0, lam_rows, m, kd, ku, kv, acoustic, refs, model, n_points,
                                 allow_large)
    scatter, motion, gust, moment_in, iso_C, iso_CG = tables
    solved = solve_wave_systems(scatter.reshape(G * K, n, 3, 3), motion.reshape(G * K, n, 3),
                                gust.reshape(G * K, n, 3), moment_in.reshape(G * K, n, 3),
                                np.broadcast_to(iso_C, (G, K, n)).reshape(G * K, n),
                                np.broadcast_to(iso_CG, (G, K, n)).reshape(G * K, n))
    solved = tuple(x.reshape((G, K) + x.shape[1:]) for x in solved)
    C, CG = solved[:2]
    omega = np.asarray(kin.omega).T
    lam_t = lam_rows.T
    cut_t = np.asarray(kin.cut_on).T

    sweeps = []
    for g, system in enumerate(systems):
        def item(k, g=g, system=system):
            one = _one_kinematics(kin, k)
            lattice = build_lattice(system, float(m[k]), float(np.ravel(one.omega_abs)[0]), None)
            return one_wave_system(tables, g, k, one, lattice, acoustic[k], solved)

        sweeps.append(CoupledSweep(system, j, lam_j, betas, C[g], CG[g], iso_C, iso_CG, omega, lam_t, cut_t, item))
    return sweeps


def _one_kinematics(kin: WaveKinematics, k):
    """The k-th wave of an array :class:`~rowcouple.flow.kinematics.WaveKinematics` (as couple() holds it)."""
    fields = {}
    for f in dataclasses.fields(kin):
        v = getattr(kin, f.name)
        fields[f.name] = np.asarray(v[..., k]) if isinstance(v, np.ndarray) and v.ndim else v
    return WaveKinematics(**fields)


def check_motion_classes(system, j, reduced_frequency, ibpa_deg, modes=None, *, lattice=None):
    r"""Refuse a coupled-mode eigenproblem that would drop IBPA classes of a row's own motion.

    The flutter eigenproblems (AC, Eq. (23); DC, Eq. (9)) give each row one degree
    of freedom: its motion in the excitation's class (frame frequency and reduced
    IBPA). With coupled modes a row l is also driven, at the frequency of its own
    motion, in every other class of :meth:`~rowcouple.flow.lattice.Lattice.motion_classes`;
    there its blades would move too, and those motions are not unknowns of the
    eigenproblem. That happens exactly when two rows of one frame have unequal
    pitches (a neighbour's scattering order 1 reaches the row at the same frequency
    with another reduced IBPA: stator 2 of configuration I at solidity 3.0, half
    stator 1's pitch, is driven at :math:`\hateta` and :math:`\hateta + 180°`).
    Rather than return roots with those classes dropped, this raises.

    The class structure does not depend on the IBPA (it is set by the pitches and
    frame speeds), so one wave, the first of ``ibpa_deg``, is enough: the check runs
    before any coupling is solved. Give ``lattice`` (of a solved coupling) instead
    of ``modes`` to check that.

    Raises
    ------
    DomainError
        (a ValueError) with ``parameter="modes"``, ``value`` the number of classes of the
        first such row and ``limit`` 1, naming the row and the pitches.
    """
    if lattice is None:
        if modes is None:
            return
        beta = float(np.ravel(np.asarray(ibpa_deg, float))[0])
        kin = wave_kinematics(system, j, reduced_frequency, ibpa_deg_j=beta)
        lattice = build_lattice(system, float(np.ravel(kin.m)[0]), float(np.ravel(kin.omega_abs)[0]), modes)
    if len(lattice) == 1:
        return
    for l, row in enumerate(system):
        classes = lattice.motion_classes(row)
        if len(classes) > 1:
            same = [f"{r.label(k)} s = {r.spacing:.4g}" for k, r in enumerate(system)
                    if abs(r.blade_mach - row.blade_mach) <= 1e-12]
            what = f"modes={modes!r}" if modes is not None else f"coupled modes ({len(lattice)} waves)"
            raise DomainError(
                f"{what}: {row.label(l)} is driven in {len(classes)} IBPA classes at the frequency of "
                f"its own motion (rows of one frame with unequal pitches: {', '.join(same)}); the AC and DC "
                "eigenproblems carry one class per row, so they would drop the others. Use modes=None, or "
                "rows of one pitch in each frame", parameter="modes", value=len(classes), limit=1)
