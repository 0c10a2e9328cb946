r"""The roots of the torsional equations: :math:`\det A = 0` (Eq. (9)) for one row and for all.

The equations, their coefficients :math:`C_{lk}` and the structural terms
:math:`S_l` are those of :mod:`rowcouple.response.structure`. Stability is
:math:`\det A = 0`, :math:`A = \mathrm{diag}(S_l) + C`, with the root reported as
Eq. (13), :math:`i\omega_j/\omega_{uj} = i/\sqrt{\gamma_j}`
(:func:`~rowcouple.response.structure.eigen_root`; ``root.real > 0`` is flutter).

Three levels of coupling, named as in the paper:

* **NC** -- isolated row, Eq. (24): :math:`S_j + \hat C_j = 0`;
* **AC** -- aerodynamic coupling, neighbours rigid, Eq. (23): :math:`S_j + C_{jj} = 0`;
* **DC** -- dynamic coupling, all rows flexible: :math:`\det A = 0`, where the other
  rows' :math:`\gamma_l` follow from :math:`\gamma_j` by Eq. (12),
  :math:`\gamma_l = (\omega_{ul}^2/\omega_{uj}^2)\,\gamma_j\,(\omega_j^2/\omega_l^2)`,
  and the frequency ratios from Eq. (10), :math:`\omega_l = \omega_j + m(U_l - U_j)`:
  the real parts shift by the frame motion, the imaginary parts are equal. With
  :math:`q = \omega_j/\mathrm{Re}(\omega_j)` and the known real shift
  :math:`d_l = (\mathrm{Re}\,\omega_l - \mathrm{Re}\,\omega_j)/\mathrm{Re}\,\omega_j`,
  :math:`\omega_j/\omega_l = q/(q + d_l)`.

The results: :class:`RowRoots` (NC, AC), :class:`CoupledRoots` (DC, a batch) and
:class:`StabilityRoot` (one DC case); :class:`ConvergenceError` when a DC track does
not converge. No notion of an IBPA here: :mod:`rowcouple.response.stability` sweeps it.

Conventions: row indices are 0-based; ``reference_row`` is the row *j* whose
stability (or response) is studied and in whose frequency the DC roots are given.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rowcouple.base import checks as _checks
from rowcouple.base.errors import PicklableError

from .structure import (_broadcast, _complex_array, _coupling_matrix, _frame, _inertia, _root, _row_gammas,
                        _structure)

__all__ = [
    "ConvergenceError",
    "RowRoots",
    "StabilityRoot",
    "CoupledRoots",
    "single_row_gamma",
    "isolated_roots",
    "aerodynamic_coupling_roots",
    "dynamic_coupling_roots",
    "dynamic_coupling_roots_batch",
]


def _freeze(a):
    a = np.array(a)
    a.flags.writeable = False
    return a


# ----------------------------------------------------------------------- results
class ConvergenceError(PicklableError, RuntimeError):
    """A dynamic-coupling root did not converge in the frequency-ratio iteration.

    Attributes
    ----------
    root_index : int
        Index of the root track (in the order the initial eigenvalues were found).
    case_index : tuple of int or None
        Index of the failing case in the batch, None for a single case.
    last_change : float
        Last relative change of the ratios :math:`\\omega_j/\\omega_l`, [-].
    iterations : int
        Length of the iteration history (number of ratio updates made).
    history : numpy.ndarray
        Relative change at every iteration, [-].
    tol : float
        Requested tolerance, [-].
    max_iter : int
        Iteration limit that was reached.
    """

    def __init__(self, message, *, root_index, case_index, last_change, history, tol, max_iter):
        super().__init__(message)
        self.root_index = root_index
        self.case_index = case_index
        self.last_change = last_change
        self.history = np.asarray(history)
        self.iterations = len(self.history)
        self.tol = tol
        self.max_iter = max_iter


@dataclass(frozen=True)
class RowRoots:
    """Roots of a single-row stability equation (NC, Eq. (24), or AC, Eq. (23)).

    Fields broadcast like the inputs (0-d arrays for scalar input).

    Attributes
    ----------
    gamma : numpy.ndarray of complex
        :math:`\\gamma_j = \\omega_{uj}^2/\\omega_j^2`, [-].
    root : numpy.ndarray of complex
        :math:`i\\omega_j/\\omega_{uj} = i/\\sqrt{\\gamma_j}` (Eq. (13), principal
        root), [-]. ``root.real > 0`` is flutter.
    stable : numpy.ndarray of bool
        ``root.real <= 0``.
    frequency_ratio : numpy.ndarray of float
        ``root.imag``: oscillation frequency over natural frequency, [-].
    """

    gamma: np.ndarray
    root: np.ndarray
    stable: np.ndarray
    frequency_ratio: np.ndarray

    @classmethod
    def from_gamma(cls, gamma):
        """The roots of computed (checked) values of gamma, a complex array."""
        root = _root(gamma)
        return cls(_freeze(gamma), _freeze(root), _freeze(root.real <= 0.0), _freeze(root.imag))


@dataclass(frozen=True)
class StabilityRoot:
    """One dynamic-coupling (DC) root of :math:`\\det A = 0` (Eq. (9)).

    Attributes
    ----------
    gamma : complex
        :math:`\\gamma_j` of the reference row *j*, [-].
    root : complex
        :math:`i\\omega_j/\\omega_{uj} = i/\\sqrt{\\gamma_j}` (Eq. (13), principal root),
        [-]. ``root.real > 0`` is flutter (of every row: all share Im(omega)).
    stable : bool
        ``root.real <= 0``.
    frequency_ratio : float
        ``root.imag`` = Re(omega_j)/omega_uj, [-].
    eigenvector : numpy.ndarray of complex, shape (n,)
        Mode shape :math:`x = (\\alpha_1, \\dots, \\alpha_n)`, scaled so that its
        largest component is exactly 1 (real, positive), [-].
    dominant_row : int
        Index of the largest ``abs(eigenvector)`` component.
    iterations : int
        Frequency-ratio updates made before convergence.
    omega_ratios : numpy.ndarray of complex, shape (n,)
        :math:`\\omega_j/\\omega_l` used in the final solve (Eq. (10)), [-].
    row_gammas : numpy.ndarray of complex, shape (n,)
        :math:`\\gamma_l` of every row at the root (Eq. (12)), [-].
    last_change : float
        Relative change of the ratios at the final update, [-].
    """

    gamma: complex
    root: complex
    stable: bool
    frequency_ratio: float
    eigenvector: np.ndarray
    dominant_row: int
    iterations: int
    omega_ratios: np.ndarray
    row_gammas: np.ndarray
    last_change: float


@dataclass(frozen=True)
class CoupledRoots:
    """DC roots for a batch of cases, as arrays; see :class:`StabilityRoot`.

    The batch shape ``...`` is that of the inputs; axis ``K`` (size n) runs over the
    roots of each case, sorted least stable first (largest ``root.real``).

    Attributes
    ----------
    gamma, root : numpy.ndarray of complex, shape (..., K)
    stable : numpy.ndarray of bool, shape (..., K)
    frequency_ratio : numpy.ndarray of float, shape (..., K)
    eigenvector : numpy.ndarray of complex, shape (..., K, n)
    dominant_row, iterations : numpy.ndarray of int, shape (..., K)
    omega_ratios, row_gammas : numpy.ndarray of complex, shape (..., K, n)
    last_change : numpy.ndarray of float, shape (..., K)
    """

    gamma: np.ndarray
    root: np.ndarray
    stable: np.ndarray
    frequency_ratio: np.ndarray
    eigenvector: np.ndarray
    dominant_row: np.ndarray
    iterations: np.ndarray
    omega_ratios: np.ndarray
    row_gammas: np.ndarray
    last_change: np.ndarray

    def case(self, *index):
        """The roots of one case as a tuple of :class:`StabilityRoot`, least stable first."""
        idx = tuple(index)
        return tuple(
            StabilityRoot(
                gamma=complex(self.gamma[idx + (k,)]),
                root=complex(self.root[idx + (k,)]),
                stable=bool(self.stable[idx + (k,)]),
                frequency_ratio=float(self.frequency_ratio[idx + (k,)]),
                eigenvector=_freeze(self.eigenvector[idx + (k,)]),
                dominant_row=int(self.dominant_row[idx + (k,)]),
                iterations=int(self.iterations[idx + (k,)]),
                omega_ratios=_freeze(self.omega_ratios[idx + (k,)]),
                row_gammas=_freeze(self.row_gammas[idx + (k,)]),
                last_change=float(self.last_change[idx + (k,)]),
            )
            for k in range(self.gamma.shape[-1])
        )


# --------------------------------------------------------------------- NC and AC
def single_row_gamma(coefficient, reduced_frequency, radius_of_gyration, mass_ratio, damping):
    r"""Closed-form root of :math:`S_j + C = 0` for one row.

    .. math::
        \gamma_j = \frac{1 + C/P_j}{1 + 2ig_j},\qquad P_j = \frac{\pi}{16}\lambda_j^2 r_j^2\mu_j .

    With the isolated-row coefficient :math:`\hat C_j` this is Eq. (24) (NC); with
    the coupled self coefficient :math:`C_{jj}` it is Eq. (23) (AC).

    Parameters
    ----------
    coefficient : complex or array
        Aerodynamic moment coefficient per unit torsion, [-].
    reduced_frequency : float or array
        Real reduced frequency :math:`\lambda_j > 0`, [-].
    radius_of_gyration, mass_ratio : float or array
        :math:`r_j > 0`, :math:`\mu_j > 0`, [-].
    damping : float or array
        :math:`g_j \ge 0`, [-].

    Returns
    -------
    numpy.ndarray of complex
        :math:`\gamma_j`, [-], broadcast over the inputs.

    Examples
    --------
    >>> complex(single_row_gamma(0.0, 1.0, 0.4, 200.0, 0.0))
    (1+0j)
    """
    c = _complex_array("coefficient", coefficient)
    lam, r, mu, g = _structure(reduced_frequency, radius_of_gyration, mass_ratio, damping)
    _broadcast([("coefficient", c), ("reduced_frequency", lam), ("radius_of_gyration", r),
                ("mass_ratio", mu), ("damping", g)])
    return _single_row_gamma(c, lam, r, mu, g)


def _single_row_gamma(c, lam, r, mu, g):
    """:func:`single_row_gamma` of checked arrays (no checks)."""
    return (1.0 + c / _inertia(lam, r, mu)) / (1.0 + 2j * g)


def isolated_roots(isolated_coefficient, reduced_frequency, radius_of_gyration, mass_ratio, damping):
    r"""Isolated-row (NC) stability, Eq. (24): :math:`S_j + \hat C_j = 0`.

    Vectorised: pass arrays of :math:`\hat C_j` (for example one per interblade
    phase angle) to get arrays of roots.

    Parameters
    ----------
    isolated_coefficient : complex or array
        Isolated-row moment coefficient :math:`\hat C_j` per unit torsion, [-].
    reduced_frequency : float or array
        Real reduced frequency :math:`\lambda_j > 0`, [-].
    radius_of_gyration, mass_ratio : float or array
        :math:`r_j > 0`, :math:`\mu_j > 0`, [-].
    damping : float or array
        :math:`g_j \ge 0`, [-].

    Returns
    -------
    RowRoots
        gamma, root (Eq. (13)), stable, frequency_ratio.

    Examples
    --------
    >>> res = isolated_roots(0.0, 1.0, 0.4, 200.0, 0.005)
    >>> bool(res.stable), round(float(res.frequency_ratio), 6)
    (True, 1.000012)
    """
    return RowRoots.from_gamma(single_row_gamma(isolated_coefficient, reduced_frequency,
                                                radius_of_gyration, mass_ratio, damping))


def aerodynamic_coupling_roots(self_coefficient, reduced_frequency, radius_of_gyration, mass_ratio,
                               damping):
    r"""Aerodynamic-coupling (AC) stability, Eq. (23): :math:`S_j + C_{jj} = 0`.

    The neighbours are rigid but reflect and transmit waves, all of which is in
    :math:`C_{jj}`. Same closed form as :func:`isolated_roots`.

    Parameters
    ----------
    self_coefficient : complex or array
        Coupled self influence coefficient :math:`C_{jj}`, [-].
    reduced_frequency, radius_of_gyration, mass_ratio, damping
        As in :func:`isolated_roots`.

    Returns
    -------
    RowRoots
    """
    c = _complex_array("self_coefficient", self_coefficient)
    return RowRoots.from_gamma(single_row_gamma(c, reduced_frequency, radius_of_gyration,
                                                mass_ratio, damping))


# --------------------------------------------------------------------------- DC
def _normalise(vectors):
    """Scale each column-stacked vector (..., n) so its largest component is 1."""
    dom = np.argmax(np.abs(vectors), axis=-1)
    pivot = np.take_along_axis(vectors, dom[..., None], axis=-1)
    out = vectors / pivot
    np.put_along_axis(out, dom[..., None], 1.0, axis=-1)   # exactly 1, not 1 - 1 ulp
    return out, dom


def _dc_inputs(coefficients, reduced_frequency, radius_of_gyration, mass_ratio, damping,
               reference_row, frequency_shift, natural_frequency, tol, max_iter):
    """The checked inputs of :func:`_solve_tracks`: ``(c, lam, r, mu, g, d, nu, tol, max_iter)``."""
    c = _coupling_matrix("coefficients", coefficients)
    n = c.shape[-1]
    lam, r, mu, g = _structure(reduced_frequency, radius_of_gyration, mass_ratio, damping, n)
    _, d, nu = _frame(reference_row, frequency_shift, natural_frequency, lam, n)
    return c, lam, r, mu, g, d, nu, _checks.positive("tol", tol), _max_iter(max_iter)


def _max_iter(max_iter):
    if isinstance(max_iter, bool) or not isinstance(max_iter, (int, np.integer)) or max_iter < 1:
        raise ValueError(f"max_iter must be a positive integer, got {max_iter!r}")
    return max_iter


def _solve_tracks(c, lam, r, mu, g, d, nu, tol, max_iter, accelerate, single):
    r"""The DC roots of checked inputs (:func:`_dc_inputs`; no checks here).

    ``c`` (..., n, n) complex; ``lam, r, mu, g, d`` (..., n) float, the rows' reduced
    frequencies, structure and real shifts :math:`d_l` (``d[..., j] = 0``, the signs of
    ``lam`` those of ``1 + d``); ``nu`` (..., n) :math:`\omega_{ul}/\omega_{uj}`.
    """
    n = c.shape[-1]

    names = ["coefficients", "reduced_frequency", "radius_of_gyration", "mass_ratio", "damping",
             "frequency_shift", "natural_frequency"]
    arrays = [c[..., 0], lam, r, mu, g, d, nu]
    try:
        batch = np.broadcast_shapes(*[a.shape[:-1] for a in arrays])
    except ValueError:
        desc = ", ".join(f"{nm} {a.shape}" for nm, a in zip(names, arrays))
        raise ValueError(f"batch shapes do not broadcast (last axis is the row): {desc}") from None

    def flat(a):                                                         # (..., n) -> (N, n)
        return np.broadcast_to(a, batch + a.shape[-1:]).reshape(-1, n)

    p = _inertia(flat(lam), flat(r), flat(mu))                           # (N, n)
    nu, d = flat(nu), flat(d)
    e = p * (1.0 + 2j * flat(g)) * nu**2                                 # D = e * ratio^2
    a0 = np.broadcast_to(c, batch + (n, n)).reshape(-1, n, n) + p[:, :, None] * np.eye(n)
    big_n = a0.shape[0]

    # Each track is followed in the single real unknown t = Im(q), q = omega_j/Re(omega_j)
    # = 1 + i t; the ratios omega_j/omega_l = q/(q + d_l) follow from it (Eq. (10)).
    def ratios_at(t, cases):
        qq = (1.0 + 1j * t)[:, None]
        return qq / (qq + d[cases])

    # Initial solve at real frequency (q = 1): one track per eigenvalue.
    ratio0 = 1.0 / (1.0 + d)                                             # (N, n)
    w, v = np.linalg.eig(a0 / (e * ratio0**2)[:, :, None])
    gamma = w.copy()                                                     # (N, K)
    vec = np.swapaxes(v, -1, -2).copy()                                  # (N, K, n), unit norm
    ratio = np.repeat(ratio0[:, None, :], n, axis=1).astype(complex)    # (N, K, n)
    t = np.zeros((big_n, n))
    t_old = np.full((big_n, n), np.nan)
    f_old = np.full((big_n, n), np.nan)
    done = np.zeros((big_n, n), dtype=bool)
    iters = np.zeros((big_n, n), dtype=int)
    last = np.full((big_n, n), np.nan)
    history = np.full((max_iter, big_n, n), np.nan)

    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        for it in range(max_iter):
            where = np.nonzero(~done)
            s = 1.0 / np.sqrt(gamma[where])                              # Eq. (13), principal
            t_root = s.imag / s.real                                     # q = s / Re(s)
            new = ratios_at(t_root, where[0])
            change = np.max(np.abs(new - ratio[where]) / np.abs(ratio[where]), axis=-1)
            history[it][where] = change
            iters[where] += 1
            last[where] = change
            conv = change < tol
            done[tuple(ix[conv] for ix in where)] = True
            if done.all():
                break
            idx = tuple(ix[~conv] for ix in where)
            # Next t: the plain update t = t_root (the paper's procedure), or a secant step
            # on the fixed-point residual f(t) = t_root(t) - t.
            tk = t[idx]
            fk = t_root[~conv] - tk
            step = tk + fk
            if accelerate:
                denom = fk - f_old[idx]
                secant = tk - fk * (tk - t_old[idx]) / denom
                step = np.where(np.isfinite(secant) & (denom != 0.0), secant, step)
            t_old[idx], f_old[idx], t[idx] = tk, fk, step
            ratio[idx] = ratios_at(step, idx[0])
            # Re-solve the moving tracks (Eq. (12)) and follow the same root: the one
            # nearest the Rayleigh-quotient prediction from the previous mode shape at
            # the new ratios, and best aligned with that mode shape.
            cases = idx[0]
            dk = e[cases] * ratio[idx] ** 2                               # diag of D, (M, n)
            wk, vk = np.linalg.eig(a0[cases] / dk[:, :, None])
            vk = np.swapaxes(vk, -1, -2)                                 # (M, K, n)
            v_prev = vec[idx]
            g_pred = (np.einsum("mn,mnk,mk->m", v_prev.conj(), a0[cases], v_prev)
                      / np.einsum("mn,mn,mn->m", v_prev.conj(), dk, v_prev))
            scale = np.maximum(np.abs(g_pred), np.finfo(float).tiny)
            overlap = np.abs(np.einsum("mn,mkn->mk", v_prev.conj(), vk))
            cost = np.abs(wk - g_pred[:, None]) / scale[:, None] + (1.0 - overlap)
            pick = np.argmin(np.where(np.isfinite(cost), cost, np.inf), axis=-1)
            gamma[idx] = np.take_along_axis(wk, pick[:, None], axis=-1)[:, 0]
            vec[idx] = np.take_along_axis(vk, pick[:, None, None], axis=1)[:, 0]

    if not done.all():
        bad = np.argwhere(~done)
        case, k = (int(x) for x in bad[0])
        case_index = None if single else tuple(int(x) for x in np.unravel_index(case, batch))
        hist = history[: iters[case, k], case, k]
        raise ConvergenceError(
            f"dynamic-coupling root {k} (case {case_index}) did not converge in {max_iter} "
            f"iterations: last relative change of omega_j/omega_l = {last[case, k]:.3g} "
            f"(tol {tol:g}); {len(bad)} of {done.size} roots unconverged",
            root_index=k, case_index=case_index, last_change=float(last[case, k]),
            history=hist, tol=tol, max_iter=int(max_iter))

    root = _root(gamma)
    order = np.argsort(-root.real, axis=-1, kind="stable")               # least stable first

    def take(a):
        return np.take_along_axis(a, order if a.ndim == 2 else order[..., None], axis=1)

    def shape(a):                                                        # (N, ...) -> batch + ...
        return _freeze(a.reshape(batch + a.shape[1:]))

    gamma, root, vec, ratio, iters, last = map(take, (gamma, root, vec, ratio, iters, last))
    vec, dom = _normalise(vec)
    gl = _row_gammas(gamma, ratio, nu[:, None, :])                       # Eq. (12)
    return CoupledRoots(
        gamma=shape(gamma), root=shape(root), stable=shape(root.real <= 0.0),
        frequency_ratio=shape(root.imag), eigenvector=shape(vec), dominant_row=shape(dom),
        iterations=shape(iters), omega_ratios=shape(ratio), row_gammas=shape(gl),
        last_change=shape(last))


def dynamic_coupling_roots_batch(coefficients, reduced_frequency, radius_of_gyration, mass_ratio,
                                 damping, *, reference_row, frequency_shift, natural_frequency=None,
                                 tol=1e-10, max_iter=100, accelerate=True):
    r"""Dynamic-coupling (DC) flutter roots, :math:`\det A = 0` (Eq. (9)), for a batch.

    For fixed ratios :math:`\omega_j/\omega_l`, Eq. (12) makes :math:`A` linear in
    :math:`\gamma_j`,

    .. math::
        A(\gamma_j) = A_0 - \gamma_j D,\quad A_0 = \mathrm{diag}(P_l) + C,\quad
        D = \mathrm{diag}\!\left(P_l (1 + 2ig_l)\frac{\omega_{ul}^2}{\omega_{uj}^2}
            \frac{\omega_j^2}{\omega_l^2}\right),

    so the n roots are the eigenvalues of :math:`D^{-1}A_0` and the mode shapes its
    eigenvectors. Each root is then followed through the fixed-point iteration of the
    paper: from :math:`\gamma_j`, :math:`q = \omega_j/\mathrm{Re}(\omega_j) =
    (1/\sqrt{\gamma_j})/\mathrm{Re}(1/\sqrt{\gamma_j})` (Eq. (13)); Eq. (10) updates
    :math:`\omega_j/\omega_l = q/(q + d_l)`; the eigenproblem is solved again and the
    same root is picked (smallest relative distance from the Rayleigh-quotient
    estimate :math:`v^H A_0 v / v^H D v` of the previous mode shape :math:`v` at the new
    ratios, plus misalignment with :math:`v`). It stops when the ratios implied by the root differ from those it
    was computed with by less than ``tol`` (relative, every row): the update would
    change every :math:`\omega_j/\omega_l` by less than ``tol``. The start is real
    frequency, :math:`q = 1`.

    Parameters
    ----------
    coefficients : array of complex, shape (..., n, n)
        Influence coefficients :math:`C_{lk}` at the rows' real reduced frequencies, [-].
    reduced_frequency : array, shape (..., n)
        :math:`\lambda_l = \mathrm{Re}(\bar\omega_l)` of every row (Eq. (11)), [-];
        the reference row's must be > 0, the others nonzero with the sign of
        :math:`1 + d_l`.
    radius_of_gyration, mass_ratio : float or array (..., n)
        :math:`r_l > 0`, :math:`\mu_l > 0`, [-].
    damping : float or array (..., n)
        Structural damping :math:`g_l \ge 0`, [-].
    reference_row : int
        Row *j* whose frequency the roots are expressed in (0-based).
    frequency_shift : float or array (..., n)
        :math:`d_l = (\mathrm{Re}\,\omega_l - \mathrm{Re}\,\omega_j)/\mathrm{Re}\,\omega_j`
        from the frame speeds, [-]; ``d[j]`` must be 0.
    natural_frequency : float or array (..., n), optional
        Undamped natural frequencies :math:`\omega_{ul}` in any common unit; only the
        ratios to row *j* enter. Default: all equal.
    tol : float, optional
        Relative convergence tolerance on :math:`\omega_j/\omega_l`, [-].
    max_iter : int, optional
        Maximum number of ratio updates per root.
    accelerate : bool, optional
        Take secant steps on :math:`t = \mathrm{Im}(q)` instead of the plain update
        (same converged root, same stopping test); see Notes. ``False`` is the
        paper's plain iteration.

    Returns
    -------
    CoupledRoots
        Arrays of shape (..., n) (roots sorted least stable first per case).

    Raises
    ------
    ConvergenceError
        If any root has not converged after ``max_iter`` updates (never a silent
        last iterate).
    ValueError
        For invalid or mismatched inputs (the message names the parameter).

    Notes
    -----
    The aerodynamic coefficients, :math:`P_l` and :math:`d_l` are held at the chosen
    real frequency; only the ratio :math:`\mathrm{Im}(\omega_j)/\mathrm{Re}(\omega_j)`
    carried by :math:`\gamma_j` feeds back into Eq. (10). With no frame motion
    (:math:`d_l = 0`) all ratios are 1 and one update confirms convergence. Two
    tracks may in principle converge onto one root; check ``eigenvector`` if roots
    coincide. Cost: one n x n eigenproblem per case, root and iteration, vectorised
    over the batch.

    Because :math:`\mathrm{Re}(q) = 1`, each track is a fixed point in one real
    unknown :math:`t = \mathrm{Im}(q) = \mathrm{Im}(\omega_j)/\mathrm{Re}(\omega_j)`.
    For a root that belongs mainly to row :math:`l \ne j` the plain update contracts
    by about :math:`|d_l/(1 + d_l)|`: slow for large :math:`d_l` (about 100 updates
    for :math:`d_l = 5`) and divergent for :math:`d_l < -1/2`, which occurs for the
    rotors of configuration II near the cut-on limits. The secant step converges in a
    handful of updates in both cases. With :math:`d = 0` the ratios do not depend on
    :math:`t` and either scheme stops after one update.
    """
    return _solve_tracks(*_dc_inputs(coefficients, reduced_frequency, radius_of_gyration, mass_ratio,
                                     damping, reference_row, frequency_shift, natural_frequency, tol,
                                     max_iter), accelerate, single=False)


def dynamic_coupling_roots(coefficients, reduced_frequency, radius_of_gyration, mass_ratio, damping,
                           *, reference_row, frequency_shift, natural_frequency=None, tol=1e-10,
                           max_iter=100, accelerate=True):
    r"""Dynamic-coupling (DC) flutter roots of one case, Eqs. (9), (10), (12), (13).

    Same method and parameters as :func:`dynamic_coupling_roots_batch`, with
    ``coefficients`` of shape (n, n) and per-row parameters of shape (n,) or scalar.

    Returns
    -------
    tuple of StabilityRoot
        The n roots, least stable (largest ``root.real``) first.

    Raises
    ------
    ConvergenceError, ValueError
        As for :func:`dynamic_coupling_roots_batch`.

    Examples
    --------
    Two uncoupled identical rows at rest relative to each other give the structural
    root twice:

    >>> roots = dynamic_coupling_roots(np.zeros((2, 2)), [1.0, 1.0], 0.4, 200.0, 0.0,
    ...                                reference_row=0, frequency_shift=[0.0, 0.0])
    >>> [complex(rt.root) for rt in roots]
    [1j, 1j]
    """
    checked = _dc_inputs(coefficients, reduced_frequency, radius_of_gyration, mass_ratio, damping,
                         reference_row, frequency_shift, natural_frequency, tol, max_iter)
    c = checked[0]
    if c.ndim != 2:
        raise ValueError(f"coefficients must have shape (n, n) here, got {c.shape}; "
                         "use dynamic_coupling_roots_batch for a batch")
    res = _solve_tracks(*checked, accelerate, single=True)
    if res.gamma.ndim != 1:
        raise ValueError("per-row parameters must have shape (n,) or be scalars here; "
                         "use dynamic_coupling_roots_batch for a batch")
    return res.case()
