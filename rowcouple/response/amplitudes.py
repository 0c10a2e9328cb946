r"""The forced torsion amplitudes of coupled rows: :math:`A x = B`, Eqs. (5)-(8).

A gust of upwash :math:`w_k/V_k` on the rows forces them at a real, fixed
frequency; the moment it exerts is the right-hand side
:math:`B_l = -\sum_k (w_k/V_k)(CG)_{lk}` (Eq. (8c), :func:`gust_forcing`), and the
torsion amplitudes solve :math:`A x = B` with :math:`A = \mathrm{diag}(S_l) + C`
(:mod:`rowcouple.response.structure`). The natural frequency is swept through
:math:`\omega_j/\omega_{uj}`, so :math:`\gamma_j` is real. Three levels of coupling,
as for the roots (:mod:`rowcouple.response.eigenproblem`): the isolated row (NC,
:func:`isolated_response`), rigid neighbours (AC, :func:`aerodynamic_coupling_response`)
and all rows flexible (DC, :func:`dynamic_coupling_response`). The configuration-II
case (the wake of rotor 1 on the stator, Figs. 9 and 10) is
:mod:`rowcouple.response.forced`.

Conventions: row indices are 0-based; ``reference_row`` is the row *j* whose
stability (or response) is studied and in whose frequency the DC roots are given.
"""

from __future__ import annotations

import numpy as np

from .structure import (_broadcast, _complex_array, _coupling_matrix, _frame, _real_array, _row_gammas,
                        _structural, _structure)

__all__ = [
    "gust_forcing",
    "isolated_response",
    "aerodynamic_coupling_response",
    "dynamic_coupling_response",
]


def gust_forcing(gust_coefficients, upwash):
    r"""Right-hand side :math:`B_l = -\sum_k (w_k/V_k)(CG)_{lk}`, Eq. (8c).

    Parameters
    ----------
    gust_coefficients : array of complex, shape (..., n, n)
        :math:`(CG)_{lk}`: moment coefficient on row *l* per unit gust on row *k*, [-].
    upwash : array of complex, shape (..., n)
        Gust upwash ratios :math:`w_k/V_k` (complex amplitudes), [-].

    Returns
    -------
    numpy.ndarray of complex, shape (..., n)

    Examples
    --------
    >>> gust_forcing([[2.0, 0.0], [1.0, 3.0]], [1.0, 0.0]).real.tolist()
    [-2.0, -1.0]
    """
    cg = _coupling_matrix("gust_coefficients", gust_coefficients)
    w = _complex_array("upwash", upwash)
    if w.ndim == 0 or w.shape[-1] != cg.shape[-1]:
        raise ValueError(f"upwash must have shape (..., {cg.shape[-1]}), got {w.shape}")
    return -np.einsum("...lk,...k->...l", cg, w)


def _gamma_sweep(frequency_ratio):
    x = _real_array("frequency_ratio", frequency_ratio, rule="positive")
    return 1.0 / x**2


def isolated_response(frequency_ratio, isolated_coefficient, isolated_gust_coefficient, upwash,
                      reduced_frequency, radius_of_gyration, mass_ratio, damping):
    r"""Isolated-row (NC) forced response, from Eq. (5) with one row.

    .. math::
        (S_j + \hat C_j)\,\alpha_j = -\frac{w_j}{V_j}\,\widehat{CG}_j,\qquad
        \gamma_j = (\omega_{uj}/\omega_j)^2 \text{ real}.

    The excitation frequency (hence :math:`\lambda_j` and the coefficients) is fixed
    and real; the natural frequency is swept through ``frequency_ratio``.

    Parameters
    ----------
    frequency_ratio : float or array
        :math:`\omega_j/\omega_{uj} > 0`, [-].
    isolated_coefficient : complex
        Isolated-row moment coefficient per unit torsion :math:`\hat C_j`, [-].
    isolated_gust_coefficient : complex
        Isolated-row moment coefficient per unit gust :math:`\widehat{CG}_j`, [-].
    upwash : complex
        :math:`w_j/V_j`, [-].
    reduced_frequency : float
        :math:`\lambda_j > 0`, [-].
    radius_of_gyration, mass_ratio : float
        :math:`r_j > 0`, :math:`\mu_j > 0`, [-].
    damping : float
        :math:`g_j \ge 0`, [-].

    Returns
    -------
    numpy.ndarray of complex
        Torsion amplitude :math:`\alpha_j` [rad], broadcast over the inputs.
    """
    cg = _complex_array("isolated_gust_coefficient", isolated_gust_coefficient)
    w = _complex_array("upwash", upwash)
    return _one_row_response(frequency_ratio, "isolated_coefficient", isolated_coefficient,
                             -w * cg, reduced_frequency, radius_of_gyration, mass_ratio, damping)


def aerodynamic_coupling_response(frequency_ratio, self_coefficient, forcing, reduced_frequency,
                                  radius_of_gyration, mass_ratio, damping):
    r"""Aerodynamic-coupling (AC) forced response, neighbours rigid (Eq. (5) with
    :math:`\alpha_k = 0`, :math:`k \ne j`).

    .. math::
        (S_j + C_{jj})\,\alpha_j = B_j = -\sum_k \frac{w_k}{V_k}(CG)_{jk}.

    The forcing is still the full :math:`B_j`: the gusts on the rigid neighbours
    reach row *j* through the waves they scatter.

    Parameters
    ----------
    frequency_ratio : float or array
        :math:`\omega_j/\omega_{uj} > 0`, [-].
    self_coefficient : complex or array
        :math:`C_{jj}`, [-].
    forcing : complex or array
        :math:`B_j`, e.g. ``gust_forcing(CG, upwash)[j]``, [-].
    reduced_frequency, radius_of_gyration, mass_ratio, damping : float or array
        As in :func:`isolated_response`.

    Returns
    -------
    numpy.ndarray of complex
        :math:`\alpha_j` [rad], broadcast over the inputs.
    """
    return _one_row_response(frequency_ratio, "self_coefficient", self_coefficient, forcing,
                             reduced_frequency, radius_of_gyration, mass_ratio, damping)


def _one_row_response(frequency_ratio, name, coefficient, forcing, reduced_frequency,
                      radius_of_gyration, mass_ratio, damping):
    """Solve ``(S_j + coefficient) alpha_j = forcing`` over the swept frequency ratio."""
    gam = _gamma_sweep(frequency_ratio)
    c = _complex_array(name, coefficient)
    b = _complex_array("forcing", forcing)
    lam, r, mu, g = _structure(reduced_frequency, radius_of_gyration, mass_ratio, damping)
    _broadcast([("frequency_ratio", gam), (name, c), ("forcing", b), ("reduced_frequency", lam),
                ("radius_of_gyration", r), ("mass_ratio", mu), ("damping", g)])
    return _one_row(frequency_ratio, gam, c, b, lam, r, mu, g)


def _one_row(frequency_ratio, gam, c, b, lam, r, mu, g):
    """``(S_j + c) alpha_j = b`` of checked arrays (``gam`` = 1/frequency_ratio^2, no checks)."""
    den = _structural(gam, lam, r, mu, g) + c
    _refuse_unbounded(np.abs(den) == 0.0, frequency_ratio)
    return b / den


def _refuse_unbounded(singular, frequency_ratio):
    """Refuse a forced response exactly at an undamped resonance (S + C = 0): unbounded."""
    if np.any(singular):
        raise ValueError(
            "the forced response is unbounded at frequency_ratio "
            f"{np.ravel(np.broadcast_to(frequency_ratio, np.shape(singular))[singular])[:3].tolist()!r}: "
            "S + C = 0 there (zero total damping exactly at resonance); give damping > 0 or move "
            "frequency_ratio off the resonance")


def dynamic_coupling_response(frequency_ratio, coefficients, forcing, reduced_frequency,
                              radius_of_gyration, mass_ratio, damping, *, reference_row,
                              frequency_shift, natural_frequency=None):
    r"""Dynamic-coupling (DC) forced response: solve :math:`A x = B` (Eq. (7)).

    The excitation frequency is real and fixed, so :math:`\omega_j/\omega_l =
    1/(1 + d_l)` is real and known; :math:`\gamma_j = (\omega_{uj}/\omega_j)^2` is
    swept and the other rows follow by Eq. (12) (all natural frequencies scale
    together).

    Parameters
    ----------
    frequency_ratio : float or array
        :math:`\omega_j/\omega_{uj} > 0` of the reference row, [-]. Broadcast against
        the batch shape of ``coefficients``.
    coefficients : array of complex, shape (..., n, n)
        :math:`C_{lk}`, [-].
    forcing : array of complex, shape (..., n)
        :math:`B_l`, Eq. (8c) (see :func:`gust_forcing`), [-].
    reduced_frequency : array (..., n)
        :math:`\lambda_l` of every row, [-] (reference row > 0).
    radius_of_gyration, mass_ratio, damping : float or array (..., n)
        Per-row structure, [-].
    reference_row : int
        Row *j* (0-based).
    frequency_shift : float or array (..., n)
        :math:`d_l`, [-], ``d[j] = 0``.
    natural_frequency : float or array (..., n), optional
        :math:`\omega_{ul}` (only ratios to row *j* matter). Default: all equal.

    Returns
    -------
    numpy.ndarray of complex, shape broadcast(frequency_ratio, batch) + (n,)
        Torsion amplitude :math:`\alpha_l` of every row [rad].

    Examples
    --------
    >>> x = dynamic_coupling_response([0.5], np.zeros((2, 2)), [1.0, 0.0], [1.0, 1.0],
    ...                               0.4, 200.0, 0.0, reference_row=0,
    ...                               frequency_shift=[0.0, 0.0])
    >>> x.shape
    (1, 2)
    """
    gam = _gamma_sweep(frequency_ratio)
    c = _coupling_matrix("coefficients", coefficients)
    n = c.shape[-1]
    b = _complex_array("forcing", forcing)
    if b.ndim == 0 or b.shape[-1] != n:
        raise ValueError(f"forcing must have shape (..., {n}) (one value per row), got {b.shape}")
    lam, r, mu, g = _structure(reduced_frequency, radius_of_gyration, mass_ratio, damping, n)
    _, d, nu = _frame(reference_row, frequency_shift, natural_frequency, lam, n)
    return _dc_response(frequency_ratio, gam, c, b, lam, r, mu, g, d, nu)


def _dc_response(frequency_ratio, gam, c, b, lam, r, mu, g, d, nu):
    """``A x = B`` of checked arrays (``gam`` = 1/frequency_ratio^2; ``d``, ``nu`` the frame of
    :func:`~rowcouple.response.structure._frame`; no checks)."""
    n = c.shape[-1]
    try:
        gl = _row_gammas(gam, 1.0 / (1.0 + d), nu)                      # Eq. (12), real ratios
        s = _structural(gl, lam, r, mu, g)
        a = c + s[..., :, None] * np.eye(n)
        b = np.broadcast_to(b, a.shape[:-1])
    except ValueError:
        raise ValueError(
            "shapes do not broadcast: frequency_ratio "
            f"{np.shape(gam)}, coefficients {c.shape}, forcing {np.shape(b)}, "
            f"reduced_frequency {lam.shape}, radius_of_gyration {r.shape}, "
            f"mass_ratio {mu.shape}, damping {g.shape}, frequency_shift {d.shape}, "
            f"natural_frequency {nu.shape}") from None
    try:
        return np.linalg.solve(a, b[..., None])[..., 0]
    except np.linalg.LinAlgError:
        singular = np.abs(np.linalg.det(a)) == 0.0
        _refuse_unbounded(singular, np.broadcast_to(frequency_ratio, singular.shape))
        raise
