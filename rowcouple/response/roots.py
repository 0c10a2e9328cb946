r"""The flutter roots of one row's IBPA sweep, as results: NC, AC and DC, and their tables.

The roots come in two layers. :mod:`rowcouple.response.eigenproblem` solves the
equations for given coefficients, with no notion of an IBPA: ``RowRoots`` (Eqs. (23),
(24)), ``CoupledRoots`` (Eq. (9), a batch) and ``StabilityRoot`` (one case of it).
:mod:`rowcouple.response.stability` sweeps row j's IBPA and returns the results of
this module: :class:`SingleRowRoots` (NC, AC) and :class:`DCRoots`; both carry
``beta_deg``, ``cut_on``, ``root``, ``stable`` and ``frequency_ratio`` on the IBPA
axis, and ``least_stable()`` returns ``(root, beta_deg)`` for both (and for the
widgets' ``LocusData``); :meth:`DCRoots.least_stable_per_ibpa` gives the least
stable root at every IBPA. Their ``table()`` methods give the columns the figures
write (:data:`ROOT_COLUMNS`, Figs. 3 and 7; :data:`DC_COLUMNS`, Figs. 4 and 8), and
:func:`concat_tables` puts tables one after the other.

Roots are reported as Eq. (13), :math:`i\omega_j/\omega_{uj}`: the row flutters
when the real part is positive.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = [
    "ROOT_COLUMNS",
    "DC_COLUMNS",
    "SingleRowRoots",
    "DCRoots",
    "concat_tables",
]

#: Columns of :meth:`SingleRowRoots.table` (NC or AC roots over the IBPA).
ROOT_COLUMNS = ("beta_deg", "solution", "re", "im")
#: Columns of :meth:`DCRoots.table` (all DC roots of every solved IBPA).
DC_COLUMNS = ("beta_deg", "root", "re", "im", "row")

def _freeze(a):
    a = np.array(a)
    a.flags.writeable = False
    return a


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
