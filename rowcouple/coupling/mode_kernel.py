r"""The coupled-mode kernel: one row's scattering of W coupled waves, and the system by elimination.

The generalisation of the one-wave kernel (:mod:`rowcouple.coupling.scattering`, whose
conversions :func:`~rowcouple.coupling.scattering.wave_conversions` it uses) to the
coupled-mode model (``couple(..., modes=K)``):

* :func:`local_modes`: a row's isolated answer in each of its classes of waves (same
  frame frequency, wavenumbers a multiple of :math:`2\pi/s_l` apart), once;
* :func:`mode_scattering`: that answer in global amplitudes at any number of row
  positions, kept as one block per class (:class:`ModeRows`);
* :func:`solve_mode_systems`: Eq. (22) generalised to W waves, the downstream-running
  waves eliminated first, each row's matrix taken class block by class block.

The slots of a row are ordered (A+, A-, G) and, within a slot, by kept wave (entry
``w W + i``), as in :mod:`rowcouple.coupling.scattering`.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from rowcouple.base import progress
from rowcouple.isolated import interface as _isolated
from .scattering import RowScattering, wave_conversions

__all__ = ["LocalModes", "local_modes", "mode_scattering", "ModeRows", "row_scattering", "solve_mode_systems"]


@dataclass(frozen=True)
class LocalModes:
    r"""One row's answer to W coupled waves in its own normalisation: no position enters.

    ``block[o, p, i, q]``: local outgoing slot o (down wave, up wave, wake) of wave p per
    local incoming slot i (incident down-running, up-running, gust) of wave q, zero
    between waves of different classes; ``motion``, ``gust`` (3, W): local outgoing per
    unit torsion / gust in the excitation's class; ``class_gust`` (n_classes, 3, W): per
    unit gust in each class; ``moment`` (3, W): moment per unit local incoming slot
    (excitation's class only); ``moment_motion``, ``moment_gust``: the isolated
    coefficients; ``classes`` as :meth:`~rowcouple.flow.lattice.Lattice.row_classes`.
    The gap and clocking of the row enter only through :func:`~rowcouple.coupling.scattering.wave_conversions`
    (:func:`mode_scattering`), so one :class:`LocalModes` serves every position.
    """

    block: np.ndarray
    motion: np.ndarray
    gust: np.ndarray
    class_gust: np.ndarray
    moment: np.ndarray
    moment_motion: complex
    moment_gust: complex
    classes: tuple

    @functools.cached_property
    def class_blocks(self):
        """Each class's block of ``block``, (3p, 3p), its slots in the order of :func:`_class_slots`."""
        W = self.motion.shape[1]
        flat = self.block.reshape(3 * W, 3 * W)
        return tuple(flat[np.ix_(_class_slots(idx, W), _class_slots(idx, W))] for idx in self.classes)


def _class_slots(idx, W):
    """The slots of the class of waves ``idx`` in the full slot-major order ``w W + i``: its
    upstream-running ones (A-) first, then A+ and G, so that a class block's A- rows and
    columns are its first p and its downstream-running ones (A+, G) the other 2p."""
    idx = np.asarray(idx)
    return np.concatenate([W + idx, idx, 2 * W + idx])


def local_modes(row, lam, m, asked, classes, model, n_points, allow_large=False) -> LocalModes:
    r"""The :class:`LocalModes` of ``row`` for the kept waves ``m`` (W,) grouped in ``classes``.

    For each class one isolated response (:mod:`rowcouple.isolated.interface`, cached)
    gives :math:`\mathsf L_{r'r}` for every incoming mode r and outgoing mode r′ in the
    class; ``lam`` is the row's reduced frequency of each class. The isolated row is
    asked only for the modes whose acoustic slots are kept somewhere (``asked``, (W,)
    bool: in any of the positions the blocks will serve; the gust and the wake are the
    same for every mode); if none, for the least-decaying one. A slot that a position
    drops is zeroed there by its conversions (:func:`mode_scattering`).
    """
    W = m.size
    a = np.where(np.atleast_1d(asked), 1.0, 0.0) * np.ones(W)
    block = np.zeros((3, W, 3, W), complex)
    motion = np.zeros((3, W), complex)
    gust = np.zeros((3, W), complex)
    moment_loc = np.zeros((3, W), complex)
    class_gust = np.zeros((len(classes), 3, W), complex)
    moment_motion = moment_gust = 0j
    for c, idx in enumerate(classes):
        idx = np.asarray(idx)
        p = len(idx)
        ac = np.nonzero(a[idx])[0]
        ask = ac if ac.size else np.array([int(np.argmin(np.abs(m[idx])))])
        phases = tuple(float(x) for x in m[idx[ask]] * row.spacing)
        progress.step("classes done (isolated cascades)", c, len(classes))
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
        part = np.stack([loc[:, :, cols_down], loc[:, :, cols_down + 1],
                         np.broadcast_to(loc[:, :, 1:2], (3, p, p))], axis=2)               # (3, p, 3, p)
        block[:, idx[:, None], :, idx[None, :]] = np.moveaxis(part, (0, 2), (2, 3))
        class_gust[c][:, idx] = loc[:, :, 1]
        if c == 0:
            motion[:, idx] = loc[:, :, 0]
            gust[:, idx] = loc[:, :, 1]
            moment_loc[:, idx] = np.stack([moment[cols_down], moment[cols_down + 1],
                                           np.broadcast_to(moment[1], (p,))])
            moment_motion, moment_gust = complex(moment[0]), complex(moment[1])
    for x in (block, motion, gust, class_gust, moment_loc):
        x.setflags(write=False)
    return LocalModes(block, motion, gust, class_gust, moment_loc, moment_motion, moment_gust,
                      tuple(tuple(int(i) for i in c) for c in classes))


def mode_scattering(row, local: LocalModes, x_le, y0, m, k_down, k_up, k_vort, acoustic, refs,
                    log_scale_in=None, log_scale_out=None):
    r"""One row's scattering of W coupled waves at G positions (the generalisation of
    :func:`~rowcouple.coupling.scattering.one_wave_scattering`), as one block per class.

    ``local`` is the row's :class:`LocalModes` (:func:`local_modes`): block diagonal over
    the classes of waves the row turns into each other (same frame frequency λ,
    wavenumbers a multiple of :math:`2\pi/s_l` apart; the excitation's class first).
    Waves of other classes do not mix: the row is steady and periodic in its own frame,
    so the row's matrix is kept as its class blocks (a ninth of the entries for nine
    classes of nine waves). The sources and the moment are those of the excitation's
    class (the row's own frame frequency and IBPA of the excitation wave). Cut-off
    acoustic waves enter only where ``acoustic`` is true (the vorticity wave always
    does). With :math:`\ell` the conversions of
    :func:`~rowcouple.coupling.scattering.wave_conversions` the global
    matrices are :math:`\ell_\mathrm{out}\mathsf L\,\ell_\mathrm{in}` plus the
    transmitted incident waves, as for one wave.

    ``x_le`` (G,) are the leading-edge positions of the row's reference blade and
    ``acoustic`` (W,) or (G, W) the kept acoustic slots at each;
    ``log_scale_in`` and ``log_scale_out`` (shape (G, 3, W), default zero) state the
    scaled amplitudes the matrices act on (:func:`~rowcouple.coupling.scattering.wave_conversions`,
    :func:`solve_mode_systems`); a decaying wave's :math:`e^{|\mathrm{Im}\,k|\,x}` never
    appears on its own.

    Returns
    -------
    ModeRows
        ``blocks`` (one (G, 3p, 3p) array per class of p waves, on the slots
        ``slots[c]`` of the full slot-major order ``w W + i``, A- first: :func:`_class_slots`), ``motion``, ``gust``,
        ``moment_in`` (G, 3W), ``class_gust`` (G, n_classes, 3W), ``to_local`` and ``out``
        (G, 3, W); :meth:`ModeRows.dense` gives the full (G, 3W, 3W) matrix.
    """
    W = m.size
    x_le = np.atleast_1d(np.asarray(x_le, float))
    G = x_le.size
    a = np.where(acoustic, 1.0, 0.0) * np.ones((G, W))
    ls_in = np.zeros((G, 3, W)) if log_scale_in is None else np.asarray(log_scale_in, float)
    ls_out = np.zeros((G, 3, W)) if log_scale_out is None else np.asarray(log_scale_out, float)
    to_local, out = wave_conversions(row, x_le[:, None], y0, m, k_down, k_up, k_vort, refs, a,
                                     np.swapaxes(ls_in, 1, 2), np.swapaxes(ls_out, 1, 2))
    to_local, out = np.swapaxes(to_local, 1, 2), np.swapaxes(out, 1, 2)                 # (G, 3, W)
    # the incident wave itself is transmitted: d_out/d_in in the scaled amplitudes
    kept = np.concatenate([a, a, np.ones((G, W))], axis=1)
    diff = (ls_out - ls_in).reshape(G, 3 * W)
    through = kept * np.exp(np.where(kept > 0, diff, 0.0))
    out_flat, to_flat = out.reshape(G, 3 * W), to_local.reshape(G, 3 * W)
    blocks = []
    for idx, Lc in zip(local.classes, local.class_blocks):
        full = _class_slots(idx, W)
        blk = (out_flat[:, full, None] * Lc[None]) * to_flat[:, None, full]
        blk[:, np.arange(full.size), np.arange(full.size)] += through[:, full]
        blocks.append(blk)
    slots = tuple(_class_slots(idx, W) for idx in local.classes)
    return ModeRows(tuple(blocks), slots, W, (out * local.motion[None]).reshape(G, -1),
                    (out * local.gust[None]).reshape(G, -1), (local.moment[None] * to_local).reshape(G, -1),
                    (out[:, None] * local.class_gust[None]).reshape(G, len(local.classes), 3 * W), to_local, out)


@dataclass(frozen=True)
class ModeRows:
    """One row's coupled-mode scattering at G positions, kept as class blocks (:func:`mode_scattering`)."""

    blocks: tuple
    slots: tuple
    n_waves: int
    motion: np.ndarray
    gust: np.ndarray
    moment_in: np.ndarray
    class_gust: np.ndarray
    to_local: np.ndarray
    out: np.ndarray

    def dense(self, g=None):
        """The full matrix, (G, 3W, 3W), or (3W, 3W) of position g."""
        G = self.motion.shape[0]
        N = 3 * self.n_waves
        pick = slice(None) if g is None else slice(g, g + 1)
        full = np.zeros((len(range(G)[pick]), N, N), complex)
        for blk, sl in zip(self.blocks, self.slots):
            full[:, sl[:, None], sl[None, :]] = blk[pick]
        return full if g is None else full[0]

    def from_down(self, XD, Y, k, nu, rows=None):
        """Write the matrix's downstream-running columns (A+, G) times ``XD`` (B, 2W, k + m) into
        ``Y`` (B, 3W, c), class block by class block: XD's first k columns go to Y's first k,
        its other m to Y's last m (from column ``nu``); with ``rows="up"`` only the A- rows.
        The A- rows are one product whichever is asked, so both give them bit for bit alike."""
        W = self.n_waves
        for blk, sl in zip(self.blocks, self.slots):
            p = sl.size // 3
            Xc = XD[:, np.concatenate([sl[p:2 * p], sl[2 * p:] - W])]           # A+ then G of the class
            parts = [(sl[:p], np.matmul(blk[:, :p, p:], Xc))]
            if rows != "up":
                parts.append((sl[p:], np.matmul(blk[:, p:, p:], Xc)))
            for out_rows, res in parts:
                Y[:, out_rows, :k] = res[:, :, :k]
                Y[:, out_rows, nu:] = res[:, :, k:]

    def put_up_columns(self, Y, col):
        """Write the matrix's upstream-running (A-) columns into ``Y`` (B, 3W, c) from column ``col``:
        the matrix times the identity on them."""
        W = self.n_waves
        for blk, sl in zip(self.blocks, self.slots):
            p = sl.size // 3
            Y[:, sl[:, None], col + sl[None, :p] - W] = blk[:, :, :p]


def row_scattering(local: LocalModes, rows: "ModeRows", g=0) -> RowScattering:
    """The :class:`RowScattering` (full matrices) of position g of :func:`mode_scattering`'s result."""
    return RowScattering(rows.dense(g), rows.motion[g], rows.gust[g], rows.moment_in[g], local.moment_motion,
                         local.moment_gust, local.classes, rows.class_gust[g], rows.to_local[g], rows.out[g])


def solve_mode_systems(rows, iso_C, iso_CG, extra=(), waves=True):
    r"""Eq. (22) generalised to W > 1 waves, for B positions: the downstream-running waves
    eliminated first. Same returns as :func:`~rowcouple.coupling.scattering.solve_wave_systems`
    (with ``waves=False`` only C and CG, the rest None: what a sweep keeps).

    ``rows`` holds each row's :class:`ModeRows` (its class blocks at the B positions).
    Let :math:`u_l` be the upstream-running waves (A-) reaching row l from row l + 1
    (l = 0 .. n-2) and :math:`d_l` the downstream-running ones (A+, G) reaching row l
    from row l - 1 (:math:`d_0 = 0`: nothing enters from upstream; :math:`u_{n-1} = 0`).
    Row l's incoming waves are then affine in u, :math:`x_l = X_l\,[u; 1]`, and the
    downstream equations run one way only,

    .. math:: d_{l+1} = \big[S_l X_l\big]^D + e_l^D\;(+\ \text{remainder terms}),

    so the :math:`X_l` follow by forward recursion, exactly (the downstream block of
    :math:`I - T` is unit lower triangular), and the upstream equations
    :math:`u_{l-1} = [S_l X_l]^U + e_l^U` are one :math:`(n-1)W` system per position
    (LAPACK, partial pivoting) where the full system has 3nW unknowns.

    Only what is not zero is multiplied. The upstream part of :math:`X_l` is the identity
    on :math:`u_l`, so :math:`S_l` times it is :math:`S_l`'s own A- columns, copied; the
    downstream part :math:`d_l` depends on :math:`u_0 .. u_{l-1}` and the sources only,
    so :math:`S_l` multiplies those columns, class block by class block; of the last
    row only the upstream-running rows enter the system (its downstream-running ones
    are formed for the leaving waves, ``waves=True``, the same way). Each class block's
    products are written straight into the row's outgoing waves, and :math:`d_{l+1}` is
    cut from them without a temporary: the solve is bound by memory traffic more than by
    arithmetic (``benchmarks/README.md``). The moment of
    row l is :math:`\hat C_l X_l` contracted before the solve (one row, not the 3W slots
    of :math:`x_l`). The remainder terms (``extra``, :mod:`rowcouple.coupling.convected`:
    dense) enter the same recursion.
    """
    n = len(rows)
    W = rows[0].n_waves
    N = 3 * W
    B = rows[0].motion.shape[0]
    D = np.r_[0:W, 2 * W:3 * W]
    U = np.arange(W, 2 * W)
    nu = (n - 1) * W
    c = nu + 2 * n                                  # columns: u, then the 2n sources
    by_b = {}
    for a, b, P, p_src, _, _ in extra:
        by_b.setdefault(b, []).append((a, P, p_src))

    def dense(l):
        """Row l's incoming waves X_l, (B, 3W, c)."""
        XD, k = downs[l]
        X = np.zeros((B, N, c), complex)
        for rows_, part in ((slice(0, W), XD[:, :W]), (slice(2 * W, N), XD[:, W:])):
            X[:, rows_, :k] = part[:, :, :k]
            X[:, rows_, nu:] = part[:, :, k:]
        if l < n - 1:
            X[:, U, l * W:(l + 1) * W] = np.eye(W)
        return X

    def contract(vec, l):
        """vec (B, 3W) times X_l: (B, c)."""
        XD, k = downs[l]
        out = np.zeros((B, c), complex)
        vX = np.matmul(np.concatenate([vec[:, None, :W], vec[:, None, 2 * W:]], axis=2), XD)[:, 0]
        out[:, :k], out[:, nu:] = vX[:, :k], vX[:, k:]
        if l < n - 1:
            out[:, l * W:(l + 1) * W] += vec[:, U]
        return out

    # d_l of each row on its live columns: u_0 .. u_{l-1} (the first k = lW) and the sources
    downs = [(np.zeros((B, 2 * W, 2 * n), complex), 0)]      # row 0: nothing from upstream
    ups = []                                        # [S_l X_l]^U (+ sources) of rows 1 .. n-1: (B, W, c)
    for l in range(n):
        XD, k = downs[l]
        final = l == n - 1
        Yl = np.zeros((B, N, c), complex)
        if l > 0:                                   # row 0: d_0 = 0
            rows[l].from_down(XD, Yl, k, nu, rows=None if (waves or not final) else "up")
        if not final:
            rows[l].put_up_columns(Yl, l * W)
        Yl[:, :, nu + l] += rows[l].motion
        Yl[:, :, nu + n + l] += rows[l].gust
        for a, P, p_src in by_b.get(l, ()):
            Yl += np.matmul(P, dense(a))
            Yl[:, :, nu:] += p_src
        if l > 0:
            ups.append(Yl[:, U])
        else:
            first_up = Yl[:, U]
        if not final:
            k = (l + 1) * W
            XD = np.empty((B, 2 * W, k + 2 * n), complex)
            for half, rows_ in ((slice(0, W), slice(0, W)), (slice(W, 2 * W), slice(2 * W, N))):
                XD[:, half, :k] = Yl[:, rows_, :k]
                XD[:, half, k:] = Yl[:, rows_, nu:]
            downs.append((XD, k))
        last = Yl
    if nu:
        M = np.concatenate(ups, axis=1)                                          # (B, nu, c)
        A = np.negative(M[:, :, :nu])
        A[:, np.arange(nu), np.arange(nu)] += 1.0
        u = np.linalg.solve(A, M[:, :, nu:])
    else:
        u = np.zeros((B, 0, 2 * n), complex)

    def value(Z):
        return np.matmul(Z[:, :, :nu], u) + Z[:, :, nu:]

    mX = np.stack([contract(rows[l].moment_in, l) for l in range(n)], axis=1)   # (B, n, c)
    for a, b, _, _, m_row, m_src in extra:
        mX[:, b] += contract(m_row, a)
        mX[:, b, nu:] += m_src
    moments = value(mX)
    eye = np.eye(n, dtype=bool)
    C = moments[:, :, :n] + np.where(eye, iso_C[:, :, None], 0.0)
    CG = moments[:, :, n:] + np.where(eye, iso_CG[:, :, None], 0.0)
    if not waves:
        return C, CG, None, None, None
    inc = np.stack([value(dense(l)) for l in range(n)], axis=1)                 # (B, n, 3W, 2n)
    up = value(first_up)
    down = value(last[:, D])
    return C, CG, inc, up, down.reshape(B, 2, W, 2 * n)
