r"""The structure of flexible blade rows: the torsional equations of motion, Eqs. (1)-(8), (10)-(13).

Each row is a row of identical blades vibrating in torsion, one degree of freedom
per row. The unsteady aerodynamic moments come in as nondimensional influence
coefficients, so this module is pure structural dynamics and linear algebra:

* ``C[l, k]`` -- moment coefficient on row *l* per unit torsion of row *k*,
  normalised by row *l*'s :math:`\rho V_l^2 c_l^2` and taken about row *l*'s
  elastic axis; it carries all wave reflections by the (rigid) other rows;
* ``CG[l, k]`` -- moment coefficient on row *l* per unit gust upwash ratio
  :math:`w_k/V_k` acting on rigid row *k*.

Equation of motion (Eqs. (1)-(2)): for harmonic motion :math:`\alpha e^{i\omega t}`,

.. math::
    \left[-I\omega^2 + (1 + 2ig) I\omega_u^2\right]\alpha = M ,
    \qquad
    M_j = \rho V_j^2 c_j^2 \Big[\sum_k C_{jk}\alpha_k
          + \sum_k (CG)_{jk}\, w_k/V_k\Big] \quad \text{(Eq. (3))}.

Dividing by :math:`\rho V_j^2 c_j^2`, with :math:`I = m r^2 (c/2)^2` and
:math:`m = \mu\pi\rho(c/2)^2`, gives Eq. (5),

.. math::
    \sum_{k\neq j} C_{jk}\alpha_k + (S_j + C_{jj})\alpha_j
        = -\sum_k \frac{w_k}{V_k}(CG)_{jk},\qquad
    S_j = P_j\left[1 - (1 + 2ig_j)\gamma_j\right],\quad
    P_j = \frac{\pi}{16}\lambda_j^2 r_j^2\mu_j,\quad
    \gamma_j = \frac{\omega_{uj}^2}{\omega_j^2},

and for all rows at once :math:`A x = B` (Eqs. (6)-(8)) with
:math:`A = \mathrm{diag}(S_l) + C`. Here :math:`\lambda_j = \mathrm{Re}(\bar\omega_j)`
is the chosen *real* reduced frequency (the aerodynamic coefficients are evaluated at
real frequency); the complex root is carried by :math:`\gamma_j` alone.

The roots of :math:`\det A = 0` (NC, AC, DC flutter) are
:mod:`rowcouple.response.eigenproblem`; the forced response :math:`A x = B` at a real
excitation frequency is :mod:`rowcouple.response.amplitudes`. Both take their inputs
through the checks of this module, once, at their public functions.

The root (Eq. (13))
-------------------
The stability of a row is read from :math:`\gamma_j`, reported as

.. math::
    \frac{i\omega_j}{\omega_{uj}} = \frac{i}{\sqrt{\gamma_j}}

with the **principal** square root, so :math:`\mathrm{Im}(i/\sqrt{\gamma_j}) =
\mathrm{Re}(1/\sqrt{\gamma_j}) > 0` is the (positive) ratio of the oscillation
frequency to the natural frequency, and the row flutters when
:math:`\mathrm{Re}(i/\sqrt{\gamma_j}) = -\mathrm{Im}(\omega_j)/\omega_{uj} > 0`.

Eq. (10) links the rows' frequencies, :math:`\omega_l = \omega_j + m(U_l - U_j)`:
the real parts shift by the frame motion, the imaginary parts are equal. With
:math:`q = \omega_j/\mathrm{Re}(\omega_j)` and the known real shift
:math:`d_l = (\mathrm{Re}\,\omega_l - \mathrm{Re}\,\omega_j)/\mathrm{Re}\,\omega_j`,
:math:`\omega_j/\omega_l = q/(q + d_l)` (:func:`frequency_ratios`), and Eq. (12) gives
every row's :math:`\gamma_l` from :math:`\gamma_j` (:func:`row_gammas`).

Conventions: row indices are 0-based; ``reference_row`` is the row *j* whose
stability (or response) is studied and in whose frequency the DC roots are given.
"""

from __future__ import annotations

import math

import numpy as np

from rowcouple.base import checks as _checks

__all__ = [
    "inertia_parameter",
    "structural_coefficient",
    "eigen_root",
    "frequency_ratios",
    "row_gammas",
    "system_matrix",
]


# --------------------------------------------------------------------------- checks
def _real_array(name, value, *, rule=None):
    """Finite float array; ``rule`` in {None, 'positive', 'nonnegative', 'nonzero'}."""
    try:
        if np.iscomplexobj(value):
            raise TypeError
        np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number or array, got {value!r}") from None
    a = _checks.finite_array(name, value)
    if rule == "positive" and np.any(a <= 0.0):
        raise ValueError(f"{name} must be > 0 everywhere, got min {a.min()!r}")
    if rule == "nonnegative" and np.any(a < 0.0):
        raise ValueError(f"{name} must be >= 0 everywhere, got min {a.min()!r}")
    if rule == "nonzero" and np.any(a == 0.0):
        raise ValueError(f"{name} must be nonzero everywhere, got a zero")
    return a


def _complex_array(name, value):
    """Finite complex array (rejects NaN and inf in either part)."""
    try:
        a = np.asarray(value, dtype=complex)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a complex number or array, got {value!r}") from None
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite everywhere (no NaN or inf)")
    return a


def _broadcast(names_values):
    """Broadcast arrays together, or raise ValueError naming them and their shapes."""
    try:
        return np.broadcast_arrays(*[v for _, v in names_values])
    except ValueError:
        desc = ", ".join(f"{n} {np.shape(v)}" for n, v in names_values)
        raise ValueError(f"shapes do not broadcast: {desc}") from None


def _coupling_matrix(name, value):
    c = _complex_array(name, value)
    if c.ndim < 2 or c.shape[-1] != c.shape[-2]:
        raise ValueError(f"{name} must have shape (..., n, n), got {c.shape}")
    return c


def _per_row(name, value, n, rule=None):
    """Per-row real parameter: a scalar (same for every row) or shape (..., n)."""
    a = _real_array(name, value, rule=rule)
    if a.ndim == 0:
        a = np.full(n, float(a))
    if a.shape[-1] != n:
        raise ValueError(f"{name} must be a scalar or have shape (..., {n}) (one value per row), got {a.shape}")
    return a


def _structure(reduced_frequency, radius_of_gyration, mass_ratio, damping, n=None):
    """Validated (lam, r, mu, g); per row when ``n`` is given, else elementwise."""
    if n is None:
        lam = _real_array("reduced_frequency", reduced_frequency, rule="positive")
        r = _real_array("radius_of_gyration", radius_of_gyration, rule="positive")
        mu = _real_array("mass_ratio", mass_ratio, rule="positive")
        g = _real_array("damping", damping, rule="nonnegative")
    else:
        lam = _per_row("reduced_frequency", reduced_frequency, n, rule="nonzero")
        r = _per_row("radius_of_gyration", radius_of_gyration, n, rule="positive")
        mu = _per_row("mass_ratio", mass_ratio, n, rule="positive")
        g = _per_row("damping", damping, n, rule="nonnegative")
    return lam, r, mu, g


def _frame(reference_row, frequency_shift, natural_frequency, lam, n):
    """Validate the reference row, the real shifts d_l and the natural frequencies.

    Returns ``(j, d, nu)`` with ``nu = omega_ul/omega_uj``.
    """
    j = _checks.index("reference_row", reference_row, n)
    d = _per_row("frequency_shift", frequency_shift, n)
    wu = _per_row("natural_frequency", 1.0 if natural_frequency is None else natural_frequency,
                  n, rule="positive")
    return j, d, _frame_rules(j, d, lam, wu)


def _frame_rules(j, d, lam, wu):
    """The frame of checked arrays (j an index, d, lam, wu float (..., n)) obeys Eqs. (10)-(12):
    ``d_j = 0``, no row at zero frequency, ``lam_l`` with the sign of ``1 + d_l``;
    returns ``nu = omega_ul/omega_uj``."""
    if np.any(d[..., j] != 0.0):
        raise ValueError(
            "frequency_shift must be 0 for the reference row (d_j = 0 by definition), "
            f"got {d[..., j].tolist()!r}")
    if np.any(1.0 + d == 0.0):
        raise ValueError("frequency_shift must not equal -1 (a row at zero real frequency)")
    if np.any(lam[..., j] <= 0.0):
        raise ValueError(
            "reduced_frequency of the reference row must be > 0, "
            f"got {lam[..., j].tolist()!r}")
    lam_b, d_b = _broadcast([("reduced_frequency", lam), ("frequency_shift", d)])
    if np.any(np.sign(lam_b) != np.sign(1.0 + d_b)):
        raise ValueError(
            "reduced_frequency and frequency_shift disagree in sign: Re(omega_l) has "
            "the sign of 1 + d_l, so lam_l must too")
    return wu / wu[..., j:j + 1]


# ------------------------------------------------------------------ structural terms
def inertia_parameter(reduced_frequency, radius_of_gyration, mass_ratio):
    r"""Blade inertia over aerodynamic stiffness, :math:`P = (\pi/16)\lambda^2 r^2 \mu`.

    This is the factor in front of :math:`S_j` (Eq. (5)); it is the blade inertia
    moment :math:`I\omega^2` divided by :math:`\rho V^2 c^2`.

    Parameters
    ----------
    reduced_frequency : float or array
        Real reduced frequency :math:`\lambda = \mathrm{Re}(\omega) c/V`, [-].
    radius_of_gyration : float or array
        :math:`r = \sqrt{I/(m (c/2)^2)}` about the elastic axis, [-].
    mass_ratio : float or array
        :math:`\mu = m/(\pi\rho(c/2)^2)`, [-].

    Returns
    -------
    numpy.ndarray
        P, [-].

    Examples
    --------
    >>> round(float(inertia_parameter(1.0, 0.4, 200.0)), 6)
    6.283185
    """
    lam = _real_array("reduced_frequency", reduced_frequency, rule="nonzero")
    r = _real_array("radius_of_gyration", radius_of_gyration, rule="positive")
    mu = _real_array("mass_ratio", mass_ratio, rule="positive")
    return _inertia(lam, r, mu)


def _inertia(lam, r, mu):
    """:func:`inertia_parameter` of checked float arrays (no checks)."""
    return (math.pi / 16.0) * lam**2 * r**2 * mu


def structural_coefficient(gamma, reduced_frequency, radius_of_gyration, mass_ratio, damping):
    r"""Structural term :math:`S_j` of Eq. (5).

    .. math::
        S_j = \frac{\pi}{16}\lambda_j^2 r_j^2 \mu_j\left[1 - (1 + 2ig_j)\gamma_j\right],
        \qquad \gamma_j = \omega_{uj}^2/\omega_j^2 .

    Parameters
    ----------
    gamma : complex or array
        :math:`\gamma_j`, [-].
    reduced_frequency : float or array
        Real reduced frequency :math:`\lambda_j = \mathrm{Re}(\bar\omega_j)`, [-].
    radius_of_gyration : float or array
        :math:`r_j`, [-].
    mass_ratio : float or array
        :math:`\mu_j`, [-].
    damping : float or array
        Structural damping coefficient :math:`g_j` (0.005 for 0.5 %), [-].

    Returns
    -------
    numpy.ndarray of complex
        :math:`S_j`, [-], broadcast over the inputs.

    Notes
    -----
    It is Eq. (2) divided by :math:`\rho V^2 c^2` with :math:`I = m r^2 (c/2)^2`,
    :math:`m = \mu\pi\rho(c/2)^2`, with the sign chosen so that Eq. (2) reads
    :math:`-S_j\alpha_j = M_j/(\rho V^2 c^2)`.

    Examples
    --------
    >>> complex(structural_coefficient(1.0, 1.0, 0.4, 200.0, 0.0))
    0j
    """
    gam = _complex_array("gamma", gamma)
    g = _real_array("damping", damping, rule="nonnegative")
    p = inertia_parameter(reduced_frequency, radius_of_gyration, mass_ratio)
    return p * (1.0 - (1.0 + 2j * g) * gam)


def _structural(gamma, lam, r, mu, g):
    """:func:`structural_coefficient` of checked arrays (no checks), Eq. (5)."""
    return _inertia(lam, r, mu) * (1.0 - (1.0 + 2j * g) * gamma)


def eigen_root(gamma):
    r"""Root :math:`i\omega_j/\omega_{uj} = i/\sqrt{\gamma_j}`, Eq. (13).

    The principal square root is used, so ``Im(root) = Re(1/sqrt(gamma)) >= 0`` is the
    frequency ratio :math:`\mathrm{Re}(\omega_j)/\omega_{uj}` and ``Re(root) =
    -Im(omega_j)/omega_uj``; ``Re(root) > 0`` means flutter.

    Parameters
    ----------
    gamma : complex or array
        :math:`\gamma_j = \omega_{uj}^2/\omega_j^2`, [-].

    Returns
    -------
    numpy.ndarray of complex
        :math:`i/\sqrt{\gamma_j}`, [-].

    Examples
    --------
    >>> complex(eigen_root(1.0))
    1j
    """
    gam = _complex_array("gamma", gamma)
    return _root(gam)


def _root(gamma):
    """:func:`eigen_root` of a checked complex array (no checks)."""
    return 1j / np.sqrt(gamma)


# --------------------------------------------------------------------------- DC
def frequency_ratios(q, frequency_shift):
    r"""Ratios :math:`\omega_j/\omega_l = q/(q + d_l)` from Eq. (10).

    Eq. (10), :math:`\omega_l = \omega_j + m(U_l - U_j)`, shifts the real parts by
    the (real) frame motion and leaves the imaginary parts equal.

    Parameters
    ----------
    q : complex or array
        :math:`\omega_j/\mathrm{Re}(\omega_j)` of the reference row, [-];
        ``q = 1`` for real frequency. Broadcast against ``frequency_shift[..., 0]``.
    frequency_shift : array, shape (..., n)
        :math:`d_l = (\mathrm{Re}\,\omega_l - \mathrm{Re}\,\omega_j)/\mathrm{Re}\,\omega_j`, [-].

    Returns
    -------
    numpy.ndarray of complex, shape (..., n)

    Examples
    --------
    >>> frequency_ratios(1.0, [0.0, 1.0]).real.tolist()
    [1.0, 0.5]
    """
    q = _complex_array("q", q)
    d = _real_array("frequency_shift", frequency_shift)
    q = q[..., None]
    return q / (q + d)


def row_gammas(gamma, omega_ratios, natural_frequency_ratio=1.0):
    r"""Every row's :math:`\gamma_l` from the reference row's :math:`\gamma_j`, Eq. (12).

    .. math::
        \gamma_l = \frac{\omega_{ul}^2}{\omega_{uj}^2}\,\gamma_j\,\frac{\omega_j^2}{\omega_l^2}.

    Parameters
    ----------
    gamma : complex or array
        :math:`\gamma_j`, [-].
    omega_ratios : array, shape (..., n)
        :math:`\omega_j/\omega_l`, [-].
    natural_frequency_ratio : float or array, shape (..., n)
        :math:`\omega_{ul}/\omega_{uj}`, [-].

    Returns
    -------
    numpy.ndarray of complex, shape (..., n)

    Examples
    --------
    >>> row_gammas(1.0, [1.0, 0.5], [1.0, 2.0]).real.tolist()
    [1.0, 1.0]
    """
    gam = _complex_array("gamma", gamma)
    ratios = _complex_array("omega_ratios", omega_ratios)
    nu = _real_array("natural_frequency_ratio", natural_frequency_ratio, rule="positive")
    return _row_gammas(gam, ratios, nu)


def _row_gammas(gamma, omega_ratios, nu):
    """:func:`row_gammas` of checked arrays (no checks), Eq. (12)."""
    return nu**2 * gamma[..., None] * omega_ratios**2


def system_matrix(gamma, coefficients, omega_ratios, reduced_frequency, radius_of_gyration,
                  mass_ratio, damping, natural_frequency_ratio=1.0):
    r"""Coefficient matrix :math:`A` of Eq. (8a) at a given :math:`\gamma_j`.

    :math:`A_{lk} = \delta_{lk} S_l + C_{lk}` (Eq. (6)), with :math:`S_l` from
    :func:`structural_coefficient` at :math:`\gamma_l` of Eq. (12).

    Parameters
    ----------
    gamma : complex or array
        :math:`\gamma_j` of the reference row, [-].
    coefficients : array, shape (..., n, n)
        Influence coefficients :math:`C_{lk}`, [-].
    omega_ratios : array, shape (..., n)
        :math:`\omega_j/\omega_l`, [-].
    reduced_frequency, radius_of_gyration, mass_ratio, damping : float or array (..., n)
        Per-row structure, as in :func:`structural_coefficient`.
    natural_frequency_ratio : float or array (..., n)
        :math:`\omega_{ul}/\omega_{uj}`, [-].

    Returns
    -------
    numpy.ndarray of complex, shape (..., n, n)
    """
    c = _coupling_matrix("coefficients", coefficients)
    n = c.shape[-1]
    lam, r, mu, g = _structure(reduced_frequency, radius_of_gyration, mass_ratio, damping, n)
    gl = row_gammas(gamma, omega_ratios, natural_frequency_ratio)
    s = _structural(gl, lam, r, mu, g)
    return c + s[..., :, None] * np.eye(n)

