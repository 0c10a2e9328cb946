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

Result types
------------
The roots come in two layers. :mod:`rowcouple.response.structure` solves the equations
for given coefficients, with no notion of an IBPA: ``RowRoots`` (Eqs. (23),
(24)), ``CoupledRoots`` (Eq. (9), a batch) and ``StabilityRoot`` (one case of
it). This module sweeps row j's IBPA and returns :class:`SingleRowRoots` (NC,
AC) and :class:`DCRoots`; both carry ``beta_deg``, ``cut_on``, ``root``,
``stable`` and ``frequency_ratio`` on the IBPA axis, and ``least_stable()``
returns ``(root, beta_deg)`` for both (and for the widgets' ``LocusData``);
:meth:`DCRoots.least_stable_per_ibpa` gives the least stable root at every IBPA.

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

from dataclasses import dataclass

import numpy as np

from rowcouple.base.threads import one_blas_thread
from rowcouple.base import checks as _checks
from rowcouple.base.budget import check_sweep
from . import structure as ae
from rowcouple.coupling.system import couple
from rowcouple.flow.kinematics import row_index
from rowcouple.flow.rows import RowSystem
from rowcouple.coupling.sweep import CoupledSweep, as_systems, couple_sweeps

__all__ = [
    "ZERO_FREQUENCY",
    "ROOT_COLUMNS",
    "DC_COLUMNS",
    "concat_tables",
    "SingleRowRoots",
    "DCRoots",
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

#: Columns of :meth:`SingleRowRoots.table` (NC or AC roots over the IBPA).
ROOT_COLUMNS = ("beta_deg", "solution", "re", "im")
#: Columns of :meth:`DCRoots.table` (all DC roots of every solved IBPA).
DC_COLUMNS = ("beta_deg", "root", "re", "im", "row")

#: A row whose frame frequency satisfies :math:`|\omega_l| \le` this times
#: :math:`|\omega_j|` counts as being at zero frequency (DC skipped), [-].
ZERO_FREQUENCY = 1e-9

_HYSTERESIS = ("signed", "formal")


def _freeze(a):
    a = np.array(a)
    a.flags.writeable = False
    return a


def _betas(betas):
    b = np.atleast_1d(_checks.finite_array("betas", betas))
    if b.ndim != 1:
        raise ValueError(f"betas must be a 1-d array of IBPAs in degrees, got shape {b.shape}")
    return b


def _check_hysteresis(hysteresis):
    if hysteresis not in _HYSTERESIS:
        raise ValueError(f"hysteresis must be one of {_HYSTERESIS}, got {hysteresis!r}")
    return hysteresis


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
        ``n_points``, ``variant``, ``modes``, ...).

    Returns
    -------
    CoupledSweep
        A sequence of :class:`~rowcouple.coupling.system.CoupledSystem`, one per IBPA,
        with the stacked arrays (``C``, ``C_isolated``, ``frame_frequency`` ...).
    """
    return coupled_sweeps([system], j, reduced_frequency, betas, **couple_options)[0]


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
    systems = as_systems(systems)
    j = row_index(systems[0], j)
    lam = _checks.positive("reduced_frequency", reduced_frequency)
    b = _betas(betas)
    check_sweep("betas", len(b) * len(systems), couple_options, what="the coupled sweep")
    if couple_options.get("modes") is None:
        return couple_sweeps(systems, j, lam, b, **{k: v for k, v in couple_options.items() if k != "modes"})
    return tuple(CoupledSweep.from_couplings(
        s, j, lam, b, (couple(s, j, lam, ibpa_deg=float(x), **couple_options) for x in b)) for s in systems)


def _as_sweep(system, j, lam, b, couplings):
    """``couplings`` (a CoupledSweep or a sequence of CoupledSystem, one per beta) as a CoupledSweep."""
    if len(couplings) != len(b):
        raise ValueError(f"couplings must hold one CoupledSystem per beta ({len(b)}), got {len(couplings)}")
    if isinstance(couplings, CoupledSweep):
        return couplings
    return CoupledSweep.from_couplings(system, j, lam, b, couplings)


@dataclass(frozen=True)
class SingleRowRoots:
    r"""NC (Eq. (24)) or AC (Eq. (23)) roots of row j over an IBPA sweep.

    Attributes
    ----------
    solution : str
        ``"NC"`` or ``"AC"``.
    row : int
        Index j of the row studied.
    reduced_frequency : float
        :math:`\lambda_j`, [-].
    beta_deg : ndarray, (K,)
        IBPA of row j, [deg].
    cut_on : ndarray of bool, (K,)
        Acoustic mode propagates (Eq. (14)); where False, AC equals NC exactly.
    coefficient : ndarray of complex, (K,)
        :math:`\hat C_j` (NC) or :math:`C_{jj}` (AC), per :math:`\rho V_j^2 c_j^2`, [-].
    gamma : ndarray of complex, (K,)
        :math:`\gamma_j = \omega_{uj}^2/\omega_j^2`, [-].
    root : ndarray of complex, (K,)
        :math:`i\omega_j/\omega_{uj}`, Eq. (13), [-]; ``root.real > 0`` is flutter.
    stable : ndarray of bool, (K,)
        ``root.real <= 0``.
    frequency_ratio : ndarray, (K,)
        ``root.imag`` = :math:`\mathrm{Re}(\omega_j)/\omega_{uj}`, [-].
    """

    solution: str
    row: int
    reduced_frequency: float
    beta_deg: np.ndarray
    cut_on: np.ndarray
    coefficient: np.ndarray
    gamma: np.ndarray
    root: np.ndarray
    stable: np.ndarray
    frequency_ratio: np.ndarray

    def least_stable(self):
        """``(root, beta_deg)`` of the root with the largest real part."""
        k = int(np.argmax(self.root.real))
        return complex(self.root[k]), float(self.beta_deg[k])

    def table(self, where=None) -> dict:
        """The roots as columns :data:`ROOT_COLUMNS` (Figs. 3 and 7): ``beta_deg``,
        ``solution`` (``"NC"`` or ``"AC"``), ``re`` and ``im`` of Eq. (13); ``where``
        (a mask or indices over the IBPAs) keeps some of them."""
        k = np.arange(len(self.beta_deg)) if where is None else np.arange(len(self.beta_deg))[where]
        return {"beta_deg": np.array(self.beta_deg[k], float),
                "solution": np.array([self.solution] * len(k), dtype=object),
                "re": np.array(self.root.real[k], float), "im": np.array(self.root.imag[k], float)}


def _single_row(solution, system, j, reduced_frequency, betas, couplings, couple_options):
    if not isinstance(system, RowSystem):
        system = RowSystem(tuple(system))
    j = row_index(system, j)
    lam = _checks.positive("reduced_frequency", reduced_frequency)
    b = _betas(betas)
    if couplings is None:
        couplings = coupled_sweep(system, j, lam, b, **couple_options)
    sweep = _as_sweep(system, j, lam, b, couplings)
    coef = np.array(sweep.C_isolated[:, j] if solution == "NC" else sweep.C[:, j, j])
    row = system[j]
    res = ae.RowRoots.from_gamma(ae.single_row_gamma(coef, lam, row.radius_of_gyration, row.mass_ratio,
                                                     row.damping))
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
    return _single_row("NC", system, j, reduced_frequency, betas, couplings, couple_options)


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
    return _single_row("AC", system, j, reduced_frequency, betas, couplings, couple_options)


@dataclass(frozen=True)
class DCRoots:
    r"""Dynamic-coupling (DC) roots, Eq. (9), of a row system over row j's IBPAs.

    Axis K runs over the IBPAs, axis n over roots (sorted least stable first) or
    rows. Entries of skipped IBPAs are NaN (``dominant_row`` -1).

    Attributes
    ----------
    row : int
        Reference row j (roots are in its frequency).
    reduced_frequency : float
        :math:`\lambda_j`, [-].
    beta_deg : ndarray, (K,)
        IBPA of row j, [deg].
    cut_on : ndarray of bool, (K,)
        Acoustic mode propagates (Eq. (14)).
    coupling : tuple of str, (K,)
        ``"acoustic+vorticity"`` (cut on: two-way coupling) or
        ``"vorticity (one-way, downstream)"`` (subresonant: A lower triangular,
        roots = the rows' own isolated roots; see the module docstring).
    solved : ndarray of bool, (K,)
        False where the IBPA was skipped; ``reason`` says why.
    reason : tuple of str, (K,)
        Empty where solved.
    row_reduced_frequency : ndarray, (K, n)
        :math:`\lambda_l` of every row, Eq. (11), [-] (negative: the row vibrates
        at negative frequency in its frame).
    frequency_shift : ndarray, (K, n)
        :math:`d_l = \omega_l/\omega_j - 1`, Eq. (10), [-].
    hysteresis : str
        ``"signed"`` or ``"formal"`` damping for negative-frequency rows.
    gamma, root : ndarray of complex, (K, n)
        :math:`\gamma_j` and :math:`i\omega_j/\omega_{uj}` (Eq. (13)) of each root.
    stable : ndarray of bool, (K, n)
        ``root.real <= 0`` (False where not solved).
    frequency_ratio : ndarray, (K, n)
        ``root.imag``, [-].
    eigenvector : ndarray of complex, (K, n, n)
        Mode shape of each root (largest component exactly 1).
    dominant_row : ndarray of int, (K, n)
        Row with the largest mode-shape component of each root.
    row_gammas : ndarray of complex, (K, n, n)
        :math:`\gamma_l` of every row at each root (Eq. (12)).
    iterations : ndarray of int, (K, n)
        Frequency-ratio updates of the DC iteration.
    """

    row: int
    reduced_frequency: float
    beta_deg: np.ndarray
    cut_on: np.ndarray
    coupling: tuple
    solved: np.ndarray
    reason: tuple
    row_reduced_frequency: np.ndarray
    frequency_shift: np.ndarray
    hysteresis: str
    gamma: np.ndarray
    root: np.ndarray
    stable: np.ndarray
    frequency_ratio: np.ndarray
    eigenvector: np.ndarray
    dominant_row: np.ndarray
    row_gammas: np.ndarray
    iterations: np.ndarray

    @property
    def n_rows(self) -> int:
        return self.root.shape[-1]

    def group(self, row: int) -> np.ndarray:
        """Mask (K, n) of the roots whose mode shape is dominated by ``row``."""
        return self.dominant_row == row

    def least_stable(self, row=None):
        """``(root, beta_deg)`` of the root with the largest real part over the sweep.

        The same return as :meth:`SingleRowRoots.least_stable`; ``row`` restricts
        it to the roots whose mode shape that row dominates (Fig. 6's "DC (rotor
        roots)"). ``(nan, nan)`` if no solved root qualifies.
        """
        root, _ = self.least_stable_per_ibpa(row)
        re = np.where(np.isfinite(root.real), root.real, -np.inf)
        if not np.isfinite(re).any():
            return complex(np.nan, np.nan), float("nan")
        k = int(np.argmax(re))
        return complex(root[k]), float(self.beta_deg[k])

    def least_stable_per_ibpa(self, row=None):
        """Least stable root at each IBPA, optionally among roots dominated by ``row``.

        Returns
        -------
        root : ndarray of complex, (K,)
            NaN where the IBPA was skipped or no root is dominated by ``row``.
        index : ndarray of int, (K,)
            Root index on axis n (-1 where none).
        """
        ok = self.solved[:, None] & np.isfinite(self.root)
        if row is not None:
            ok &= self.group(row)
        re = np.where(ok, self.root.real, -np.inf)
        idx = np.argmax(re, axis=1)
        has = ok.any(axis=1)
        root = np.where(has, self.root[np.arange(len(idx)), idx], np.nan + 0j)
        return root, np.where(has, idx, -1)

    def table(self, cut_on_only=True) -> dict:
        """Every root of the solved IBPAs as columns :data:`DC_COLUMNS` (Figs. 4 and 8):
        ``beta_deg``, ``root`` (index, least stable first), ``re``, ``im`` (Eq. (13)) and
        ``row`` (the row dominating its mode shape); by default only where the acoustic
        wave is cut on (the paper draws no subresonant DC root)."""
        keep = self.solved & (self.cut_on if cut_on_only else True)
        k, i = np.nonzero(np.broadcast_to(keep[:, None], self.root.shape))
        return {"beta_deg": np.array(self.beta_deg[k], float), "root": i.astype(int),
                "re": np.array(self.root.real[k, i], float), "im": np.array(self.root.imag[k, i], float),
                "row": np.array(self.dominant_row[k, i], int)}

    def off_dominant_fraction(self):
        """Largest non-dominant mode-shape component of each root, (K, n), [-].

        The mode shapes are scaled so the dominant component is 1; a small value
        means that root belongs to one row (the rows are effectively decoupled).
        """
        mag = np.abs(self.eigenvector)
        dom = self.dominant_row
        mask = np.ones(mag.shape, bool)
        k, r = np.nonzero(dom >= 0)
        mask[k, r, dom[k, r]] = False
        out = np.where(mask, mag, 0.0).max(axis=-1)
        return np.where(dom >= 0, out, np.nan)


def concat_tables(*tables) -> dict:
    """Tables with the same columns (``SingleRowRoots.table`` ...), one after the other."""
    return {c: np.concatenate([t[c] for t in tables]) for c in tables[0]}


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
    return ae.eigen_root(gam_j)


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
    n = c.shape[-1]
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
    shift[neg] = (scale[neg] - 1.0) * ae.inertia_parameter(lam[neg], r[neg], mu[neg])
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

    solved by :func:`rowcouple.response.structure.dynamic_coupling_roots_batch` (all IBPAs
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
    if not isinstance(system, RowSystem):
        system = RowSystem(tuple(system))
    j = row_index(system, j)
    lam_j = _checks.positive("reduced_frequency", reduced_frequency)
    hysteresis = _check_hysteresis(hysteresis)
    b = _betas(betas)
    if couplings is None:
        couplings = coupled_sweep(system, j, lam_j, b, **couple_options)
    problem = _dc_problem(system, j, _as_sweep(system, j, lam_j, b, couplings), hysteresis)
    _dc_solve([problem], j, tol, max_iter)
    return _dc_result(problem, j, lam_j, b, hysteresis)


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
    systems = as_systems(systems)
    j = row_index(systems[0], j)
    lam_j = _checks.positive("reduced_frequency", reduced_frequency)
    hysteresis = _check_hysteresis(hysteresis)
    b = _betas(betas)
    if couplings is None:
        couplings = coupled_sweeps(systems, j, lam_j, b, **couple_options)
    elif len(couplings) != len(systems):
        raise ValueError(f"couplings must hold one sweep per system ({len(systems)}), got {len(couplings)}")
    problems = [_dc_problem(s, j, _as_sweep(s, j, lam_j, b, cs), hysteresis)
                for s, cs in zip(systems, couplings)]
    _dc_solve(problems, j, tol, max_iter)
    return tuple(_dc_result(p, j, lam_j, b, hysteresis) for p in problems)


def _dc_problem(system, j, sweep, hysteresis):
    """The DC inputs of one system over its IBPAs (Eqs. (9)-(12)), and room for the roots."""
    n, K = len(system), len(sweep)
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

    return ae.dynamic_coupling_roots_batch(
        cat("coeffs"), cat("lam"), cat("r"), cat("mu"), cat("g"), frequency_shift=cat("shift"),
        reference_row=j, natural_frequency=cat("nu"), tol=tol, max_iter=max_iter)


def _dc_solve(problems, j, tol, max_iter):
    """Fill the roots of every problem: all solvable cases in one batch, else system by system
    and then case by case (recording the cases that do not converge)."""
    parts = [(p, np.nonzero(p["solved"])[0]) for p in problems]
    parts = [(p, ks) for p, ks in parts if ks.size]
    if not parts:
        return
    try:
        res = _dc_batch(parts, j, tol, max_iter)
    except ae.ConvergenceError:
        if len(parts) > 1:
            for p, _ in parts:
                _dc_solve([p], j, tol, max_iter)
            return
        p, ks = parts[0]
        for k in ks:
            try:
                _dc_store(p, [k], _dc_batch([(p, np.array([k]))], j, tol, max_iter))
            except ae.ConvergenceError as exc:
                p["solved"][k] = False
                p["reasons"][k] = f"DC iteration did not converge: {exc}"
        return
    offset = 0
    for p, ks in parts:
        _dc_store(p, ks, res, offset)
        offset += len(ks)


def _dc_result(p, j, lam_j, b, hysteresis):
    solved, gamma = p["solved"], p["gamma"]
    root = np.where(solved[:, None], ae.eigen_root(np.where(solved[:, None], gamma, 1.0)), np.nan + 0j)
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
    cs = coupled_sweep(system, j, reduced_frequency, betas, **couple_options)
    out = {
        "NC": nc_roots(system, j, reduced_frequency, betas, couplings=cs),
        "AC": ac_roots(system, j, reduced_frequency, betas, couplings=cs),
        "DC": dc_roots(system, j, reduced_frequency, betas, couplings=cs, hysteresis=hysteresis)
        if dc else None,
        "couplings": cs,
    }
    return out
