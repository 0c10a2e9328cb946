r"""Flutter of one blade row in a row system, swept over interblade phase angle.

These are the system-level drivers of the paper's three stability solutions for
row *j* of a :class:`~rowcouple.flow.rows.RowSystem`, at a chosen real reduced
frequency :math:`\lambda_j = \mathrm{Re}(\bar\omega_j)` and an array of IBPAs
:math:`\beta_j`:

* **NC** (:func:`nc_roots`), the isolated row, Eq. (24):
  :math:`S_j + \hat C_j = 0` with ``CoupledSystem.C_isolated[j]``;
* **AC** (:func:`ac_roots`), aerodynamic coupling with rigid neighbours,
  Eq. (23): :math:`S_j + C_{jj} = 0` with ``CoupledSystem.C[j, j]``;
* **DC** (:func:`dc_roots`), dynamic coupling, Eq. (9): :math:`\det A = 0`,
  :math:`A = \mathrm{diag}(S_l) + C`, all n roots with their mode shapes.

For every :math:`\beta_j` one wave is followed through the system,
:math:`m = \beta_j/s_j` (Eq. (15), r = 0 for row j), and
:func:`rowcouple.coupling.system.couple` gives the influence coefficients (isolated-row
coefficients are cached there, so gap sweeps are cheap). Each row *l* then
vibrates at its own frame frequency, Eq. (10),
:math:`\omega_l = \omega_j + m(U_l - U_j)`, with the reduced frequency of
Eq. (11); the aeroelastic solver receives :math:`\lambda_l` and the real shift
:math:`d_l = \omega_l/\omega_j - 1`. Structural data come from each
:class:`~rowcouple.flow.rows.BladeRow`: ``radius_of_gyration`` :math:`r_l`,
``mass_ratio`` :math:`\mu_l`, ``damping`` :math:`g_l` and ``frequency_ratio``
:math:`\omega_{ul}/\omega_{u,\mathrm{ref}}`.

Roots are reported as Eq. (13), :math:`i\omega_j/\omega_{uj}`: the row flutters
when the real part is positive, and the imaginary part is the ratio of the
oscillation frequency to the natural frequency of row *j*.
The results, :class:`~rowcouple.response.roots.SingleRowRoots` (NC, AC) and
:class:`~rowcouple.response.roots.DCRoots`, and their tables are
:mod:`rowcouple.response.roots`; the equations for given coefficients are
:mod:`rowcouple.response.eigenproblem`. Each public function here checks its inputs
once and hands the checked values to the private helpers.

Subresonant :math:`\beta_j` in the DC solution
----------------------------------------------
Below resonance the paper's model drops the (decaying) acoustic waves, so no
wave runs upstream. The vorticity wave still convects downstream: :math:`C_{kl}`
is nonzero only for k >= l, the matrix *A* is lower triangular and
:math:`\det A = \prod_l (S_l + C_{ll})` with :math:`C_{ll} = \hat C_l` (nothing
returns to a row). The n DC roots are then exactly each row's own isolated (NC)
root at its own frame frequency, expressed in row *j*'s frequency
(:func:`reference_frame_root`). The mode shape of row l's root is not pure: the
rows downstream of l are driven by its wake (one-way forced response), the rows
upstream of l do not move. ``DCRoots.coupling`` records which case applies.

Rows at negative or zero frame frequency
----------------------------------------
Eq. (10) can make :math:`\omega_l` negative or zero for a row other than *j*
(configuration II: the rotors for stator IBPAs above 25.4 deg at
:math:`\lambda = 1`).

* **Negative**: the aerodynamic coefficients are correct (the coupling module
  solves at :math:`(-\lambda, -\beta)` and conjugates, the flow equations being
  real) and the aeroelastic module accepts :math:`\lambda_l < 0` with the sign
  of :math:`1 + d_l`. The hysteretic damping term of Eq. (1), however, is
  :math:`(1 + 2ig\,\mathrm{sgn}\,\omega)` for a real motion: a motion
  :math:`\alpha e^{i\omega t}` with :math:`\omega < 0` is the conjugate of one at
  :math:`|\omega|`, and the formal :math:`(1 + 2ig)` would feed energy *in* at
  the rate the structure should dissipate it (an uncoupled row at
  :math:`-\omega_u` would flutter with :math:`\mathrm{Re}\,(i\omega/\omega_u) = +g`).
  With ``hysteresis="signed"`` (the default) such a row's equation is solved
  with :math:`1 - 2ig_l`: since :mod:`rowcouple.response.structure` takes
  :math:`g \ge 0` only, row l of *A* is multiplied by
  :math:`\kappa_l = (1+2ig_l)/(1-2ig_l)`, i.e. the solver is given
  :math:`C'_{lk} = \kappa_l C_{lk}` and :math:`C'_{ll} = \kappa_l C_{ll} +
  (\kappa_l - 1)P_l` (:math:`P_l = (\pi/16)\lambda_l^2 r_l^2\mu_l`). That row
  scaling changes neither the roots nor the mode shapes of the intended
  equations. ``hysteresis="formal"`` uses :math:`(1 + 2ig)` everywhere, as the
  paper's equations read literally.
* **Zero** (to :data:`ZERO_FREQUENCY`): the row sees a frozen pattern; its
  structural term stays finite (a static deflection) but the frequency-ratio
  iteration and Eq. (12) are singular there. That IBPA is skipped for DC and the
  reason recorded in ``DCRoots.reason``; NC and AC (row j only) are unaffected.

Examples
--------
>>> from rowcouple.flow.configurations import configuration_I
>>> nc = nc_roots(configuration_I(), 1, 1.0, [0.0, 90.0])
>>> bool(nc.stable.all())
True
"""

from __future__ import annotations


import numpy as np

from rowcouple.base.threads import one_blas_thread
from rowcouple.base import checks as _checks
from rowcouple.base.budget import check_sweep
from rowcouple.flow.kinematics import row_index
from rowcouple.flow.rows import RowSystem
from rowcouple.coupling.sweep import CoupledSweep, as_systems, check_motion_classes, solve_sweeps, sweep_options

from .eigenproblem import ConvergenceError, RowRoots, _max_iter, _single_row_gamma, _solve_tracks
from .roots import DCRoots, SingleRowRoots, _freeze
from .structure import _frame_rules, _inertia, _root

__all__ = [
    "ZERO_FREQUENCY",
    "coupled_sweep",
    "coupled_sweeps",
    "nc_roots",
    "ac_roots",
    "dc_roots",
    "dc_roots_many",
    "stability_sweep",
    "reference_frame_root",
    "row_structure",
    "signed_hysteresis",
]


#: A row whose frame frequency satisfies :math:`|\omega_l| \le` this times
#: :math:`|\omega_j|` counts as being at zero frequency (DC skipped), [-].
ZERO_FREQUENCY = 1e-9

_HYSTERESIS = ("signed", "formal")


def _betas(betas):
    b = np.atleast_1d(_checks.finite_array("betas", betas))
    if b.ndim != 1:
        raise ValueError(f"betas must be a 1-d array of IBPAs in degrees, got shape {b.shape}")
    return b


def _check_hysteresis(hysteresis):
    if hysteresis not in _HYSTERESIS:
        raise ValueError(f"hysteresis must be one of {_HYSTERESIS}, got {hysteresis!r}")
    return hysteresis


def _door(systems, j, reduced_frequency, betas):
    """The inputs every sweep shares, checked and normalised once at a public function:
    ``(systems, j, lam, b)``, the systems a list of RowSystem (:func:`~rowcouple.coupling.sweep.as_systems`).

    The private functions below take these checked values and do not check them again.
    """
    systems = as_systems(systems)
    return (systems, row_index(systems[0], j), _checks.positive("reduced_frequency", reduced_frequency),
            _betas(betas))


def _dc_door(hysteresis, tol, max_iter):
    """The DC options, checked once: ``(hysteresis, tol, max_iter)``."""
    return _check_hysteresis(hysteresis), _checks.positive("tol", tol), _max_iter(max_iter)


def row_structure(system: RowSystem):
    """Per-row structural arrays ``(r, mu, g, nu)`` of a system, shape (n,) each.

    ``r`` radius of gyration, ``mu`` mass ratio, ``g`` damping and ``nu`` the natural
    frequency over that of the reference row of the tables
    (``BladeRow.frequency_ratio``).
    """
    r = np.array([row.radius_of_gyration for row in system])
    mu = np.array([row.mass_ratio for row in system])
    g = np.array([row.damping for row in system])
    nu = np.array([row.natural_frequency_ratio for row in system])
    return r, mu, g, nu


@one_blas_thread
def coupled_sweep(system: RowSystem, j: int, reduced_frequency, betas, **couple_options) -> CoupledSweep:
    r"""The coupled system of every IBPA of row j, as one :class:`~rowcouple.coupling.sweep.CoupledSweep`.

    The paper's one-wave model (no ``modes``) is solved for all IBPAs at once
    (:func:`rowcouple.coupling.sweep.couple_sweep`); with ``modes`` each IBPA is solved by
    :func:`rowcouple.coupling.system.couple` and the results are stacked.

    Parameters
    ----------
    system : RowSystem
    j : int
        Row whose IBPA is swept (0 = most upstream).
    reduced_frequency : float
        :math:`\lambda_j = \mathrm{Re}(\bar\omega_j) > 0`, [-].
    betas : array_like
        IBPAs :math:`\beta_j` of row j, [deg].
    **couple_options
        Passed to :func:`rowcouple.coupling.system.couple` (``include_decaying``,
        ``n_points``, ``reference_points``, ``modes``, ...).

    Returns
    -------
    CoupledSweep
        A sequence of :class:`~rowcouple.coupling.system.CoupledSystem`, one per IBPA,
        with the stacked arrays (``C``, ``C_isolated``, ``frame_frequency`` ...).
    """
    return _sweeps(*_door([system], j, reduced_frequency, betas), couple_options)[0]


@one_blas_thread
def coupled_sweeps(systems, j: int, reduced_frequency, betas, **couple_options):
    r""":func:`coupled_sweep` for several systems at once (a gap study), one per system.

    Systems whose rows differ only in their axial positions share the wave
    kinematics and the isolated-row coefficients, and their one-wave systems
    are solved in one batched call (:func:`rowcouple.coupling.sweep.couple_sweeps`).

    Returns
    -------
    tuple of CoupledSweep
    """
    return _sweeps(*_door(systems, j, reduced_frequency, betas), couple_options)


def _sweeps(systems, j, lam, b, couple_options):
    """:func:`coupled_sweeps` of checked inputs (:func:`_door`)."""
    options = sweep_options(len(systems[0]), **couple_options)
    check_sweep("betas", len(b), couple_options, n_systems=len(systems), what="the coupled sweep")
    return solve_sweeps(systems, j, lam, "ibpa_deg", b, options)


def _as_sweep(system, j, lam, b, couplings):
    """``couplings`` (a CoupledSweep or a sequence of CoupledSystem, one per beta) as a CoupledSweep."""
    if len(couplings) != len(b):
        raise ValueError(f"couplings must hold one CoupledSystem per beta ({len(b)}), got {len(couplings)}")
    if isinstance(couplings, CoupledSweep):
        return couplings
    return CoupledSweep.from_couplings(system, j, lam, b, couplings)


def _single_row(solution, system, j, lam, b, couplings, couple_options):
    """NC or AC roots of checked inputs (:func:`_door`)."""
    if couplings is None:
        couplings = _sweeps([system], j, lam, b, couple_options)[0]
    sweep = _as_sweep(system, j, lam, b, couplings)
    coef = np.array(sweep.C_isolated[:, j] if solution == "NC" else sweep.C[:, j, j], dtype=complex)
    row = system[j]
    structure = (np.asarray(x, dtype=float) for x in (lam, row.radius_of_gyration, row.mass_ratio, row.damping))
    res = RowRoots.from_gamma(_single_row_gamma(coef, *structure))
    cut = np.array(sweep.excitation_cut_on[:, j], bool)
    return SingleRowRoots(solution, j, lam, _freeze(b), _freeze(cut), _freeze(coef), res.gamma,
                          res.root, res.stable, res.frequency_ratio)


@one_blas_thread
def nc_roots(system, j, reduced_frequency, betas, *, couplings=None, **couple_options):
    r"""Isolated-row (NC) roots of row j, Eq. (24): :math:`S_j + \hat C_j = 0`.

    .. math:: \gamma_j = \frac{1 + \hat C_j/P_j}{1 + 2ig_j},\qquad
              \frac{i\omega_j}{\omega_{uj}} = \frac{i}{\sqrt{\gamma_j}}

    Parameters
    ----------
    system : RowSystem
    j : int
        Row studied.
    reduced_frequency : float
        :math:`\lambda_j > 0`, [-].
    betas : array_like
        IBPAs of row j, [deg].
    couplings : sequence of CoupledSystem, optional
        Precomputed ``coupled_sweep(system, j, reduced_frequency, betas)``.
    **couple_options
        Passed to :func:`rowcouple.coupling.system.couple`.

    Returns
    -------
    SingleRowRoots
    """
    (system,), j, lam, b = _door([system], j, reduced_frequency, betas)
    return _single_row("NC", system, j, lam, b, couplings, couple_options)


@one_blas_thread
def ac_roots(system, j, reduced_frequency, betas, *, couplings=None, **couple_options):
    r"""Aerodynamic-coupling (AC) roots of row j, Eq. (23): :math:`S_j + C_{jj} = 0`.

    The neighbours are rigid; every reflection they cause is in :math:`C_{jj}`.
    Same parameters and closed form as :func:`nc_roots`, with :math:`C_{jj}`
    in place of :math:`\hat C_j`.

    Returns
    -------
    SingleRowRoots
    """
    (system,), j, lam, b = _door([system], j, reduced_frequency, betas)
    return _single_row("AC", system, j, lam, b, couplings, couple_options)


def reference_frame_root(row_gamma, frequency_shift, natural_frequency_ratio=1.0):
    r"""A row's own root expressed in the reference row's frequency.

    Row l oscillates with :math:`\gamma_l = \omega_{ul}^2/\omega_l^2`; its real
    frame frequency is :math:`(1 + d_l)\,\mathrm{Re}(\omega_j)` and its imaginary
    part equals that of :math:`\omega_j` (Eq. (10)). With
    :math:`t = \mathrm{Im}\,\omega/\mathrm{Re}\,\omega_j = (1 + d_l)\,
    \mathrm{Im}(1/\sqrt{\gamma_l})/\mathrm{Re}(1/\sqrt{\gamma_l})` and
    :math:`q = 1 + it`, Eq. (12) inverts to
    :math:`\gamma_j = \gamma_l\,(\omega_{uj}/\omega_{ul})^2\,((q + d_l)/q)^2`,
    reported as Eq. (13), :math:`i/\sqrt{\gamma_j}`.

    Parameters
    ----------
    row_gamma : complex or array
        :math:`\gamma_l` of row l, [-].
    frequency_shift : float or array
        :math:`d_l`, [-], not -1.
    natural_frequency_ratio : float or array, optional
        :math:`\omega_{ul}/\omega_{uj}`, [-].

    Returns
    -------
    ndarray of complex
        :math:`i\omega_j/\omega_{uj}`, [-].

    Examples
    --------
    An undamped row at rest relative to the reference row keeps its root:

    >>> complex(reference_frame_root(1.0, 0.0))
    1j
    """
    gl = np.asarray(row_gamma, dtype=complex)
    d = np.asarray(frequency_shift, dtype=float)
    nu = np.asarray(natural_frequency_ratio, dtype=float)
    s = 1.0 / np.sqrt(gl)
    t = (1.0 + d) * s.imag / s.real
    q = 1.0 + 1j * t
    gam_j = gl / nu**2 * ((q + d) / q) ** 2
    return _root(gam_j)


def signed_hysteresis(coefficients, reduced_frequency, radius_of_gyration, mass_ratio, damping):
    r"""Row-scaled coefficients giving rows at negative frequency the damping :math:`1 - 2ig`.

    :mod:`rowcouple.response.structure` builds :math:`S_l = P_l[1 - (1 + 2ig_l)\gamma_l]` for
    every row. For a row with :math:`\lambda_l < 0` the physical hysteretic term is
    :math:`1 - 2ig_l` (module docstring). Multiplying row l of *A* by
    :math:`\kappa_l = (1 + 2ig_l)/(1 - 2ig_l)` turns the intended row into one the
    solver can build: :math:`C'_{lk} = \kappa_l C_{lk}`,
    :math:`C'_{ll} = \kappa_l C_{ll} + (\kappa_l - 1)P_l`. Roots and mode shapes are
    unchanged; a right-hand side :math:`B_l` must be scaled by the same factor.

    Parameters
    ----------
    coefficients : array, (..., n, n)
        :math:`C_{lk}`, [-]; a stack of systems is scaled case by case.
    reduced_frequency : array, (..., n)
        :math:`\lambda_l` (sign = sign of the frame frequency), [-].
    radius_of_gyration, mass_ratio, damping : array, (n,) or (..., n)
        Per-row structure, [-].

    Returns
    -------
    coefficients : ndarray of complex, (..., n, n)
        :math:`C'`.
    row_scale : ndarray of complex, (..., n)
        :math:`\kappa_l` (1 for rows at positive frequency).

    Examples
    --------
    >>> c, k = signed_hysteresis(np.zeros((2, 2)), [1.0, -1.0], 0.4, 200.0, 0.0)
    >>> float(np.abs(c).max()), k.tolist()
    (0.0, [(1+0j), (1+0j)])
    """
    c = np.array(coefficients, dtype=complex)
    batch = c.shape[:-1]
    lam = np.broadcast_to(np.asarray(reduced_frequency, dtype=float), batch)
    r = np.broadcast_to(np.asarray(radius_of_gyration, dtype=float), batch)
    mu = np.broadcast_to(np.asarray(mass_ratio, dtype=float), batch)
    g = np.broadcast_to(np.asarray(damping, dtype=float), batch)
    scale = np.ones(batch, complex)
    neg = lam < 0.0
    if not np.any(neg):
        return c, scale
    scale[neg] = (1.0 + 2j * g[neg]) / (1.0 - 2j * g[neg])
    shift = np.zeros(batch, complex)
    shift[neg] = (scale[neg] - 1.0) * _inertia(lam[neg], r[neg], mu[neg])
    rows = np.nonzero(neg)
    c[rows] *= scale[rows][..., None]                      # row l of A times kappa_l
    c[rows + (rows[-1],)] += shift[rows]                   # C'_ll = kappa_l C_ll + (kappa_l - 1) P_l
    return c, scale


@one_blas_thread
def dc_roots(system, j, reduced_frequency, betas, *, couplings=None, hysteresis="signed",
             tol=1e-10, max_iter=300, **couple_options) -> DCRoots:
    r"""Dynamic-coupling (DC) roots of the whole system, Eq. (9), over row j's IBPAs.

    .. math:: \det\left[\mathrm{diag}(S_l) + C\right] = 0,\qquad
              S_l = P_l\left[1 - (1 + 2ig_l)\gamma_l\right],\quad
              \gamma_l = \frac{\omega_{ul}^2}{\omega_{uj}^2}\gamma_j
                         \frac{\omega_j^2}{\omega_l^2}\ \text{(Eq. (12))}

    solved as :func:`rowcouple.response.eigenproblem.dynamic_coupling_roots_batch` solves it (all IBPAs
    at once; one case at a time if the batch fails to converge, recording the
    failure).

    Parameters
    ----------
    system : RowSystem
    j : int
        Reference row: its IBPA is swept and the roots are in its frequency.
    reduced_frequency : float
        :math:`\lambda_j > 0`, [-].
    betas : array_like
        IBPAs of row j, [deg].
    couplings : sequence of CoupledSystem, optional
        Precomputed ``coupled_sweep(system, j, reduced_frequency, betas)``.
    hysteresis : {"signed", "formal"}
        Damping of rows at negative frame frequency: ``"signed"``
        :math:`1 + 2ig\,\mathrm{sgn}\,\omega_l` (physical; default) or
        ``"formal"`` :math:`1 + 2ig` (the equations read literally).
    tol, max_iter
        Passed to the DC iteration. The iteration converges slowly where a neighbour's
        frame frequency is small (configuration II at beta_2 = 25 deg, rotor frame
        frequency 2 % of the stator's: 71 to 177 iterations, depending on the last
        digits of the coefficients), so the cap is 300.
    **couple_options
        Passed to :func:`rowcouple.coupling.system.couple`.

    Returns
    -------
    DCRoots

    Notes
    -----
    IBPAs at which some row's frame frequency is zero are skipped with a
    reason; see the module docstring for that case, for negative frame
    frequencies and for the (one-way) subresonant coupling.
    """
    systems, j, lam_j, b = _door([system], j, reduced_frequency, betas)
    return _dc(systems, j, lam_j, b, None if couplings is None else [couplings],
               *_dc_door(hysteresis, tol, max_iter), couple_options)[0]


@one_blas_thread
def dc_roots_many(systems, j, reduced_frequency, betas, *, couplings=None, hysteresis="signed",
                  tol=1e-10, max_iter=300, **couple_options):
    r""":func:`dc_roots` of several systems (a gap study), with one DC iteration for all.

    Parameters
    ----------
    systems : sequence of RowSystem
    couplings : sequence of CoupledSweep, optional
        One per system (:func:`coupled_sweeps`); solved here if None.
    j, reduced_frequency, betas, hysteresis, tol, max_iter, **couple_options
        As in :func:`dc_roots`.

    Returns
    -------
    tuple of DCRoots
        One per system; each equal to what :func:`dc_roots` gives for that system
        (the iteration follows every root on its own; if the joint iteration
        fails to converge, each system is solved as :func:`dc_roots` does).
    """
    systems, j, lam_j, b = _door(systems, j, reduced_frequency, betas)
    if couplings is not None and len(couplings) != len(systems):
        raise ValueError(f"couplings must hold one sweep per system ({len(systems)}), got {len(couplings)}")
    return _dc(systems, j, lam_j, b, couplings, *_dc_door(hysteresis, tol, max_iter), couple_options)


def _dc(systems, j, lam_j, b, couplings, hysteresis, tol, max_iter, couple_options):
    """DC roots of checked inputs (:func:`_door`, :func:`_dc_door`), one DC iteration for all systems."""
    if couplings is None:
        for s in systems:   # refused before the work
            check_motion_classes(s, j, lam_j, b, couple_options.get("modes"))
        couplings = _sweeps(systems, j, lam_j, b, couple_options)
    problems = [_dc_problem(s, j, _as_sweep(s, j, lam_j, b, cs), hysteresis)
                for s, cs in zip(systems, couplings)]
    _dc_solve(problems, j, tol, max_iter)
    return tuple(_dc_result(p, j, lam_j, b, hysteresis) for p in problems)


def _dc_problem(system, j, sweep, hysteresis):
    """The DC inputs of one system over its IBPAs (Eqs. (9)-(12)), and room for the roots."""
    n, K = len(system), len(sweep)
    check_motion_classes(system, j, None, None, lattice=sweep.lattice)
    r, mu, g, nu = row_structure(system)
    omega = np.asarray(sweep.frame_frequency, float)
    lam = np.array(sweep.row_reduced_frequency, float)
    shift = omega / omega[:, j:j + 1] - 1.0
    shift[:, j] = 0.0
    reasons = [""] * K
    coeffs = np.array(sweep.C, dtype=complex)
    for k in np.nonzero(np.any(np.abs(omega) <= ZERO_FREQUENCY * np.abs(omega[:, j:j + 1]), axis=1))[0]:
        reasons[k] = "; ".join(
            f"{system[l].label(l)} is at zero frame frequency (omega_l = {omega[k, l]:.3g}, "
            f"Eq. (10)): Eq. (12) is singular"
            for l in range(n) if abs(omega[k, l]) <= ZERO_FREQUENCY * abs(omega[k, j]))
    if hysteresis == "signed":
        coeffs = signed_hysteresis(coeffs, lam, r, mu, g)[0]
    return dict(lam=lam, shift=shift, cut=np.array(sweep.excitation_cut_on[:, j], bool), reasons=reasons,
                coeffs=coeffs, **{k: np.broadcast_to(v, (K, n)) for k, v in zip(("r", "mu", "g", "nu"),
                                                                                   (r, mu, g, nu))},
                solved=np.array([not x for x in reasons], bool),
                gamma=np.full((K, n), np.nan + 0j), vec=np.full((K, n, n), np.nan + 0j),
                dom=np.full((K, n), -1, int), rg=np.full((K, n, n), np.nan + 0j), iters=np.zeros((K, n), int))


def _dc_store(p, ks, res, offset=0):
    sl = slice(offset, offset + len(ks))
    p["gamma"][ks] = res.gamma[sl]
    p["vec"][ks] = res.eigenvector[sl]
    p["dom"][ks] = res.dominant_row[sl]
    p["rg"][ks] = res.row_gammas[sl]
    p["iters"][ks] = res.iterations[sl]


def _dc_batch(parts, j, tol, max_iter):
    """One DC iteration over the cases ``parts`` [(problem, case indices)]."""
    def cat(key):
        return np.concatenate([p[key][ks] for p, ks in parts])

    lam, shift = cat("lam"), cat("shift")
    nu = _frame_rules(j, shift, lam, cat("nu"))   # natural frequencies over row j's (Eq. (12))
    return _solve_tracks(cat("coeffs"), lam, cat("r"), cat("mu"), cat("g"), shift, nu, tol, max_iter,
                         accelerate=True, single=False)


def _dc_solve(problems, j, tol, max_iter):
    """Fill the roots of every problem: all solvable cases in one batch, else system by system
    and then case by case (recording the cases that do not converge)."""
    parts = [(p, np.nonzero(p["solved"])[0]) for p in problems]
    parts = [(p, ks) for p, ks in parts if ks.size]
    if not parts:
        return
    try:
        res = _dc_batch(parts, j, tol, max_iter)
    except ConvergenceError:
        if len(parts) > 1:
            for p, _ in parts:
                _dc_solve([p], j, tol, max_iter)
            return
        p, ks = parts[0]
        for k in ks:
            try:
                _dc_store(p, [k], _dc_batch([(p, np.array([k]))], j, tol, max_iter))
            except ConvergenceError as exc:
                p["solved"][k] = False
                p["reasons"][k] = f"DC iteration did not converge: {exc}"
        return
    offset = 0
    for p, ks in parts:
        _dc_store(p, ks, res, offset)
        offset += len(ks)


def _dc_result(p, j, lam_j, b, hysteresis):
    solved, gamma = p["solved"], p["gamma"]
    root = np.where(solved[:, None], _root(np.where(solved[:, None], gamma, 1.0)), np.nan + 0j)
    coupling = tuple("acoustic+vorticity" if c else "vorticity (one-way, downstream)" for c in p["cut"])
    return DCRoots(
        row=j, reduced_frequency=lam_j, beta_deg=_freeze(b), cut_on=_freeze(p["cut"]), coupling=coupling,
        solved=_freeze(solved), reason=tuple(p["reasons"]), row_reduced_frequency=_freeze(p["lam"]),
        frequency_shift=_freeze(p["shift"]), hysteresis=hysteresis, gamma=_freeze(gamma),
        root=_freeze(root), stable=_freeze(solved[:, None] & (root.real <= 0.0)),
        frequency_ratio=_freeze(root.imag), eigenvector=_freeze(p["vec"]), dominant_row=_freeze(p["dom"]),
        row_gammas=_freeze(p["rg"]), iterations=_freeze(p["iters"]))


@one_blas_thread
def stability_sweep(system, j, reduced_frequency, betas, *, hysteresis="signed", dc=True,
                    **couple_options):
    """NC, AC and (optionally) DC roots from one :func:`coupled_sweep`.

    Returns
    -------
    dict
        ``{"NC": SingleRowRoots, "AC": SingleRowRoots, "DC": DCRoots or None,
        "couplings": CoupledSweep}``.
    """
    (system,), j, lam, b = _door([system], j, reduced_frequency, betas)
    dc_options = _dc_door(hysteresis, 1e-10, 300)   # dc_roots' defaults
    if dc:   # refused before the work
        check_motion_classes(system, j, lam, b, couple_options.get("modes"))
    cs = _sweeps([system], j, lam, b, couple_options)[0]
    out = {
        "NC": _single_row("NC", system, j, lam, b, cs, {}),
        "AC": _single_row("AC", system, j, lam, b, cs, {}),
        "DC": _dc([system], j, lam, b, [cs], *dc_options, {})[0] if dc else None,
        "couplings": cs,
    }
    return out