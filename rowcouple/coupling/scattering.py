r"""The scattering kernel of the coupling: Eqs. (16)–(22), written once.

Every coupled solve of the package goes through this module: the single
solve :func:`rowcouple.coupling.system.couple` (the paper's one-wave model and
the coupled-mode model, ``modes=K``) and the batched sweeps of
:mod:`rowcouple.coupling.sweep`. It holds

* :func:`wave_conversions`: the local ↔ global amplitude conversions of one row
  for any array of waves and reference positions (derived in
  :mod:`rowcouple.coupling.system`);
* :func:`one_wave_scattering`: every row's scattering of the paper's one-wave
  model (Eqs. (16)–(21)) for G row positions and K waves, as ``(G, K, n, 3, 3)``
  arrays; the single one-wave solve is its batch of one;
* :func:`local_modes` and :func:`mode_scattering`: one row's scattering of W
  coupled waves (its isolated answer once, then at any number of positions), block
  diagonal over the classes of waves it turns into each other;
* :func:`solve_wave_systems`: Eq. (22) for B systems at once (dense, any W), and
  :func:`solve_mode_systems`: its generalisation to W coupled waves, by elimination.

The slots of a row are ordered (A+, A-, G) and, within a slot, by kept wave.

Examples
--------
>>> from rowcouple.flow.configurations import configuration_I
>>> from rowcouple.coupling.system import couple
>>> cs = couple(configuration_I(), 1, 1.0, ibpa_deg=90.0)
>>> cs.rows[1].scatter.shape, cs.incoming.shape
((3, 3), (3, 3, 6))
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rowcouple.isolated import interface as _isolated

__all__ = ["RowScattering", "LocalModes", "reference_phase", "wave_conversions", "isolated_tables",
           "one_wave_scattering", "local_modes", "mode_scattering", "ModeRows", "row_scattering",
           "solve_wave_systems", "solve_mode_systems"]

# rows of the local coefficient table (moment, up wave, down wave, wake) feeding the
# outgoing (A+, A-, G) slots: scattered downstream wave, scattered upstream wave, shed wake
_OUT_ROWS = (2, 1, 3)
# columns of the local table (pitch, gust, incident down-running, incident up-running)
# driven by the incoming (A+, A-, G) slots
_IN_COLS = (2, 3, 1)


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

    With coupled modes (:func:`mode_scattering`) also ``classes`` (the row's
    classes of kept waves, :meth:`~rowcouple.flow.lattice.Lattice.row_classes`),
    ``class_gust`` (n_classes, 3W): outgoing slots per unit local gust upwash in
    each class, and ``to_local``/``out`` (3, W): the conversions of
    :func:`wave_conversions`, which :func:`convected_remainder` needs.
    """

    scatter: np.ndarray
    motion: np.ndarray
    gust: np.ndarray
    moment_in: np.ndarray
    moment_motion: complex
    moment_gust: complex
    classes: tuple = None
    class_gust: np.ndarray = None
    to_local: np.ndarray = None
    out: np.ndarray = None


def reference_phase(row, x_le, y0, k, m, point, log_scale=None):
    r""":math:`e^{i(k x_r + m y_r)}` at the reference blade's leading (``"LE"``) or trailing
    (``"TE"``) edge, for leading edges at axial position(s) ``x_le`` and tangential ``y0``;
    times ``exp(log_scale)`` when given (combined in the exponent). Broadcasts."""
    if point == "LE":
        arg = 1j * (k * x_le + m * y0)
    else:
        arg = 1j * (k * (x_le + row.chord * np.cos(row.stagger)) + m * (y0 + row.chord * np.sin(row.stagger)))
    return np.exp(arg if log_scale is None else arg + log_scale)


def wave_conversions(row, x_le, y0, m, k_down, k_up, k_vort, refs, a, log_scale_in=None, log_scale_out=None):
    r"""Row l's conversions between global amplitudes and its own (LINSUB) normalisation.

    With :math:`\varphi = k x_r + m y_r` at the slot's reference point (``refs``,
    a :class:`~rowcouple.coupling.reference_points.ReferencePoints`) and
    :math:`\kappa = |(k_v, m)|` (module docstring of :mod:`rowcouple.coupling.system`):

    * incoming (A+, A-, G) → local excitation amplitudes
      :math:`(a e^{i\varphi^+}/M^2,\; a e^{i\varphi^-}/M^2,\;
      (\hat e_\perp\cdot\mathbf n)e^{i\varphi_v}/M)`;
    * local outgoing (down wave, up wave, wake) → global (A+, A-, G)
      :math:`(a M^2 e^{-i\varphi^+},\; a M^2 e^{-i\varphi^-},\;
      M e^{-i\varphi_v}/(i\kappa s\cos\xi))`;

    ``a`` is 1 where a wave's acoustic slots are kept, 0 where not (a dropped
    slot is given phase 1: its decaying factor may not even be representable).
    ``log_scale_in``/``log_scale_out`` (last axis the three slots) state scaled
    amplitudes: incoming slot i taken as :math:`d_i A_i`, outgoing as :math:`d'_o
    A_o`, log d given and combined in the exponent (:func:`solve_wave_systems`).

    Every argument broadcasts (``x_le`` over row positions, the wave arrays over
    waves). Returns ``(to_local, out)``, each with a last axis of the three slots.
    """
    M, xi = row.mach, row.stagger
    kappa = np.hypot(k_vort.real, m)
    e_n = (m * np.sin(xi) + k_vort * np.cos(xi)) / kappa
    ls_in = (None,) * 3 if log_scale_in is None else tuple(-np.asarray(log_scale_in)[..., i] for i in range(3))
    ls_out = (None,) * 3 if log_scale_out is None else tuple(-np.asarray(log_scale_out)[..., i] for i in range(3))
    with np.errstate(over="ignore", invalid="ignore"):
        ph_d, ph_u, ph_v = (reference_phase(row, x_le, y0, k, m, p, ls)
                            for k, p, ls in ((k_down, refs.in_down, ls_in[0]), (k_up, refs.in_up, ls_in[1]),
                                             (k_vort, refs.in_gust, ls_in[2])))
        ph_d_out, ph_u_out, ph_v_out = (reference_phase(row, x_le, y0, k, m, p, ls)
                                        for k, p, ls in ((k_down, refs.out_down, ls_out[0]),
                                                         (k_up, refs.out_up, ls_out[1]),
                                                         (k_vort, refs.out_wake, ls_out[2])))
    kept = a > 0
    ph_d, ph_u, ph_d_out, ph_u_out = (np.where(kept, ph, 1.0) for ph in (ph_d, ph_u, ph_d_out, ph_u_out))
    to_local = np.stack(np.broadcast_arrays(a * ph_d / M**2, a * ph_u / M**2, e_n * ph_v / M), axis=-1)
    out = np.stack(np.broadcast_arrays(a * M**2 / ph_d_out, a * M**2 / ph_u_out,
                                       M / (1j * kappa * row.spacing * np.cos(xi) * ph_v_out)), axis=-1)
    return to_local, out


def isolated_tables(model, row, lam, phase, n_points, allow_large=False):
    """(K, 4, 4) local coefficient tables of one row for K one-mode waves (rows: moment, up,
    down, wake; columns: pitch, gust, incident downstream-running, incident upstream-running),
    each from the isolated-row interface's cache (:func:`rowcouple.isolated.interface.respond`)."""
    loc = np.empty((len(lam), 4, 4), complex)
    for k, (lk, pk) in enumerate(zip(lam, phase)):
        res = _isolated.respond(model, row, float(lk), (float(pk),), (float(pk),), n_points,
                                allow_large=allow_large)
        loc[k, 0] = res.moment
        loc[k, 1], loc[k, 2], loc[k, 3] = res.up[0], res.down[0], res.wake
    return loc


def one_wave_scattering(rows, le, y0, lam_rows, m, k_down, k_up, k_vort, acoustic, refs, model, n_points,
                        allow_large=False):
    r"""Every row's one-wave scattering, Eqs. (16)–(21), for G row positions and K waves.

    For one wave (the paper's model) row l's isolated coefficients
    :math:`\mathsf L` (its own normalisation, referred to its reference point)
    become, with :math:`\ell` the conversions of :func:`wave_conversions`,

    .. math::
        \begin{pmatrix}A^+\\A^-\\G\end{pmatrix}_\mathrm{out} =
        \underbrace{\Big[\mathrm{diag}(a,a,1) + \ell_\mathrm{out}\,
        \mathsf L\,\ell_\mathrm{in}\Big]}_{\texttt{scatter}}
        \begin{pmatrix}A^+\\A^-\\G\end{pmatrix}_\mathrm{in}
        + \ell_\mathrm{out}\mathsf L_\alpha\,\alpha + \ell_\mathrm{out}\mathsf L_w\,\frac{w}{V},
        \qquad M = \hat C\alpha + (CG)\frac{w}{V} + \mathsf m\,\ell_\mathrm{in}
        \begin{pmatrix}A^+\\A^-\\G\end{pmatrix}_\mathrm{in},

    i.e. the transmission coefficients :math:`T^{\pm} = 1 + \ldots` and
    :math:`G_G = 1 + \ldots`, the reflection :math:`R^\pm`, the acoustic/vortical
    conversions and the motion-generated waves of Eqs. (16)–(21).

    Parameters
    ----------
    rows : sequence of BladeRow
        The n rows (their axial positions are given by ``le``).
    le : (G, n) array
        Leading-edge axial position of every row's reference blade in each of G layouts.
    y0 : (n,) array
        Tangential offsets of the reference blades.
    lam_rows : (n, K) array
        Each row's reduced frequency of each wave, Eq. (11).
    m, k_down, k_up, k_vort : (K,) arrays
        Tangential and axial wavenumbers of the waves (the same in every row).
    acoustic : (K,) bool
        Whether each wave's acoustic slots are kept.
    refs : ReferencePoints
    model, n_points, allow_large
        The isolated-row model and its options.

    Returns
    -------
    scatter : (G, K, n, 3, 3); motion, gust, moment_in : (G, K, n, 3); iso_C, iso_CG : (K, n)
    """
    G, n = le.shape
    K = len(m)
    a = np.where(acoustic, 1.0, 0.0)
    scatter = np.empty((G, K, n, 3, 3), complex)
    motion = np.empty((G, K, n, 3), complex)
    gust = np.empty((G, K, n, 3), complex)
    moment_in = np.empty((G, K, n, 3), complex)
    iso_C = np.empty((K, n), complex)
    iso_CG = np.empty((K, n), complex)
    for l, row in enumerate(rows):
        loc = isolated_tables(model, row, lam_rows[l], m * row.spacing, n_points, allow_large)   # (K, 4, 4)
        to_local, out = wave_conversions(row, le[:, l:l + 1], y0[l], m, k_down, k_up, k_vort, refs, a)
        glob = out[..., :, None] * loc[:, _OUT_ROWS, :]                                         # (G, K, 3, 4)
        scatter[:, :, l] = glob[..., list(_IN_COLS)] * to_local[..., None, :]
        scatter[:, :, l, 0, 0] += a
        scatter[:, :, l, 1, 1] += a
        scatter[:, :, l, 2, 2] += 1.0
        motion[:, :, l] = glob[..., 0]
        gust[:, :, l] = glob[..., 1]
        moment_in[:, :, l] = loc[:, 0, list(_IN_COLS)] * to_local
        iso_C[:, l] = loc[:, 0, 0]
        iso_CG[:, l] = loc[:, 0, 1]
    return scatter, motion, gust, moment_in, iso_C, iso_CG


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
    The gap and clocking of the row enter only through :func:`wave_conversions`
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
    :func:`one_wave_scattering`), as one block per class.

    ``local`` is the row's :class:`LocalModes` (:func:`local_modes`): block diagonal over
    the classes of waves the row turns into each other (same frame frequency λ,
    wavenumbers a multiple of :math:`2\pi/s_l` apart; the excitation's class first).
    Waves of other classes do not mix: the row is steady and periodic in its own frame,
    so the row's matrix is kept as its class blocks (a ninth of the entries for nine
    classes of nine waves). The sources and the moment are those of the excitation's
    class (the row's own frame frequency and IBPA of the excitation wave). Cut-off
    acoustic waves enter only where ``acoustic`` is true (the vorticity wave always
    does). With :math:`\ell` the conversions of :func:`wave_conversions` the global
    matrices are :math:`\ell_\mathrm{out}\mathsf L\,\ell_\mathrm{in}` plus the
    transmitted incident waves, as for one wave.

    ``x_le`` (G,) are the leading-edge positions of the row's reference blade and
    ``acoustic`` (W,) or (G, W) the kept acoustic slots at each;
    ``log_scale_in`` and ``log_scale_out`` (shape (G, 3, W), default zero) state the
    scaled amplitudes the matrices act on (:func:`wave_conversions`,
    :func:`solve_wave_systems`); a decaying wave's :math:`e^{|\mathrm{Im}\,k|\,x}` never
    appears on its own.

    Returns
    -------
    ModeRows
        ``blocks`` (one (G, 3p, 3p) array per class of p waves, on the slots
        ``slots[c]`` of the full slot-major order ``w W + i``), ``motion``, ``gust``,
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
    blocks, slots = [], []
    for idx in local.classes:
        idx = np.asarray(idx)
        p = len(idx)
        full = (np.arange(3)[:, None] * W + idx[None, :]).ravel()                       # (3p,)
        Lc = local.block[:, idx][:, :, :, idx].reshape(3 * p, 3 * p)
        blk = (out_flat[:, full, None] * Lc[None]) * to_flat[:, None, full]
        blk[:, np.arange(3 * p), np.arange(3 * p)] += through[:, full]
        blocks.append(blk)
        slots.append(full)
    return ModeRows(tuple(blocks), tuple(slots), W, (out * local.motion[None]).reshape(G, -1),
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

    def apply(self, X, rows=None):
        """The matrix times X (B, 3W, c) for the first B positions (or the positions ``rows``)."""
        Y = np.zeros(X.shape, complex)
        for blk, sl in zip(self.blocks, self.slots):
            b = blk if rows is None else blk[rows]
            Y[:, sl] = np.matmul(b, X[:, sl])
        return Y


def row_scattering(local: LocalModes, rows: "ModeRows", g=0) -> RowScattering:
    """The :class:`RowScattering` (full matrices) of position g of :func:`mode_scattering`'s result."""
    return RowScattering(rows.dense(g), rows.motion[g], rows.gust[g], rows.moment_in[g], local.moment_motion,
                         local.moment_gust, local.classes, rows.class_gust[g], rows.to_local[g], rows.out[g])


def solve_wave_systems(scatter, motion, gust, moment_in, iso_C, iso_CG, extra=()):
    r"""Assemble and solve B n-row wave systems of W waves each, Eq. (22) and its generalisation.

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
    substitution keeps the rows upstream of a source exactly unaffected. The
    other systems go to one batched LAPACK call, which gives each system exactly
    the factorisation it gets alone.

    The paper's one-wave model is solved here. The coupled-mode model (W > 1) is
    solved by elimination instead (:func:`solve_mode_systems`: only the
    upstream-running waves are unknowns, a :math:`(n-1)W` system in place of
    :math:`3nW`, each row's matrix taken class block by class block); this dense form
    works for any W and is its independent check (``tests/test_mode_batch.py``).

    ``extra`` adds couplings that skip the gap structure: each ``(a, b, P, p_src,
    m_row, m_src)`` makes row b = a + 1 send, besides its own outgoing waves,
    ``P x_a + p_src`` (row a's incoming waves and the sources) and adds
    ``m_row x_a + m_src`` to its moment (the convected remainder,
    :mod:`rowcouple.coupling.convected`).

    Parameters
    ----------
    scatter : (B, n, 3W, 3W); motion, gust, moment_in : (B, n, 3W); iso_C, iso_CG : (B, n)
        Every row's :class:`RowScattering`, stacked.
    extra : sequence of (int, int, (B, 3W, 3W), (B, 3W, 2n), (B, 3W), (B, 2n))

    Returns
    -------
    C, CG : (B, n, n)
    incoming : (B, n, 3W, 2n)
    upstream : (B, W, 2n)
        A- leaving row 0 upstream.
    downstream : (B, 2, W, 2n)
        A+ and G leaving the last row downstream.
    """
    B, n, N = motion.shape
    W = N // 3
    T = np.zeros((B, n * N, n * N), complex)
    src = np.zeros((B, n * N, 2 * n), complex)
    down_slots = np.r_[0:W, 2 * W:3 * W]
    up_slots = np.arange(W, 2 * W)
    for l in range(n):
        if l + 1 < n:  # A+ and G leaving row l enter row l+1
            T[:, N * (l + 1) + down_slots, N * l:N * l + N] = scatter[:, l][:, down_slots]
            src[:, N * (l + 1) + down_slots, l] = motion[:, l][:, down_slots]
            src[:, N * (l + 1) + down_slots, n + l] = gust[:, l][:, down_slots]
        if l > 0:  # A- leaving row l enters row l-1
            T[:, N * (l - 1) + up_slots, N * l:N * l + N] = scatter[:, l][:, up_slots]
            src[:, N * (l - 1) + up_slots, l] = motion[:, l][:, up_slots]
            src[:, N * (l - 1) + up_slots, n + l] = gust[:, l][:, up_slots]
    for a, b, P, p_src, _, _ in extra:
        if b + 1 < n:
            T[:, N * (b + 1) + down_slots, N * a:N * a + N] += P[:, down_slots]
            src[:, N * (b + 1) + down_slots] += p_src[:, down_slots]
        T[:, N * a + up_slots, N * a:N * a + N] += P[:, up_slots]
        src[:, N * a + up_slots] += p_src[:, up_slots]
    up_rows = (N * np.arange(n)[:, None] + up_slots[None, :]).ravel()
    lower = ~np.any(T[:, up_rows] != 0, axis=(1, 2))
    A = np.eye(n * N) - T
    x = np.empty_like(src)
    if lower.any():
        x[lower] = _forward_substitution(A[lower], src[lower])
    if (~lower).any():
        x[~lower] = np.linalg.solve(A[~lower], src[~lower])
    inc = x.reshape(B, n, N, 2 * n)
    return _moments_and_leaving(scatter, motion, gust, moment_in, iso_C, iso_CG, extra, inc)


def _moments_and_leaving(scatter, motion, gust, moment_in, iso_C, iso_CG, extra, inc):
    """C, CG and the waves leaving the system from the solved incoming waves ``inc`` (B, n, 3W, 2n)."""
    B, n, N = motion.shape
    W = N // 3
    down_slots = np.r_[0:W, 2 * W:3 * W]
    up_slots = np.arange(W, 2 * W)
    moments = np.einsum("bls,blsc->blc", moment_in, inc)
    for a, b, _, _, m_row, m_src in extra:
        moments[:, b] += np.einsum("bs,bsc->bc", m_row, inc[:, a]) + m_src
    eye = np.eye(n, dtype=bool)
    C = moments[:, :, :n] + np.where(eye, iso_C[:, :, None], 0.0)
    CG = moments[:, :, n:] + np.where(eye, iso_CG[:, :, None], 0.0)
    up = np.einsum("bos,bsc->boc", scatter[:, 0][:, up_slots], inc[:, 0])
    up[:, :, 0] += motion[:, 0][:, up_slots]
    up[:, :, n] += gust[:, 0][:, up_slots]
    down = np.einsum("bos,bsc->boc", scatter[:, -1][:, down_slots], inc[:, -1])
    down[:, :, n - 1] += motion[:, -1][:, down_slots]
    down[:, :, 2 * n - 1] += gust[:, -1][:, down_slots]
    for a, b, P, p_src, _, _ in extra:
        if b == n - 1:
            down += np.einsum("bos,bsc->boc", P[:, down_slots], inc[:, a]) + p_src[:, down_slots]
    return C, CG, inc, up, down.reshape(B, 2, W, 2 * n)


def solve_mode_systems(rows, iso_C, iso_CG, extra=()):
    r"""Eq. (22) generalised to W > 1 waves, for B positions: the downstream-running waves
    eliminated first. Same returns as :func:`solve_wave_systems`.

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
    (LAPACK, partial pivoting) where the full system has 3nW unknowns. Each
    :math:`S_l X_l` is taken class block by class block. The remainder terms
    (``extra``, :mod:`rowcouple.coupling.convected`: dense) enter the same recursion.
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
    X = []                                          # incoming waves of each row: X_l [u; 1]
    Y = []                                          # outgoing waves of each row: Y_l [u; 1]
    Xl = np.zeros((B, N, c), complex)
    if n > 1:
        Xl[:, U, 0:W] = np.eye(W)
    for l in range(n):
        hi = min(nu, (l + 1) * W)                   # u_0 .. u_l can reach row l
        used = np.r_[0:hi, nu:c]
        Yl = np.zeros((B, N, c), complex)
        Yl[:, :, used] = rows[l].apply(np.ascontiguousarray(Xl[:, :, used]))
        Yl[:, :, nu + l] += rows[l].motion
        Yl[:, :, nu + n + l] += rows[l].gust
        for a, P, p_src in by_b.get(l, ()):
            Yl += np.matmul(P, X[a])
            Yl[:, :, nu:] += p_src
        X.append(Xl)
        Y.append(Yl)
        if l < n - 1:
            Xl = np.zeros((B, N, c), complex)
            Xl[:, D] = Yl[:, D]
            if l + 1 < n - 1:
                Xl[:, U, (l + 1) * W:(l + 2) * W] = np.eye(W)
    if nu:
        M = np.concatenate([Y[l][:, U] for l in range(1, n)], axis=1)          # (B, nu, c)
        A = -M[:, :, :nu]
        A[:, np.arange(nu), np.arange(nu)] += 1.0
        u = np.linalg.solve(A, M[:, :, nu:])
    else:
        u = np.zeros((B, 0, 2 * n), complex)

    def value(Z):
        return np.matmul(Z[:, :, :nu], u) + Z[:, :, nu:]

    inc = np.stack([value(Xl) for Xl in X], axis=1)                             # (B, n, 3W, 2n)
    moment_in = np.stack([r.moment_in for r in rows], axis=1)
    moments = np.matmul(moment_in[:, :, None, :], inc)[:, :, 0]
    for a, b, _, _, m_row, m_src in extra:
        moments[:, b] += np.einsum("bs,bsc->bc", m_row, inc[:, a]) + m_src
    eye = np.eye(n, dtype=bool)
    C = moments[:, :, :n] + np.where(eye, iso_C[:, :, None], 0.0)
    CG = moments[:, :, n:] + np.where(eye, iso_CG[:, :, None], 0.0)
    up = value(Y[0][:, U])
    down = value(Y[-1][:, D])
    return C, CG, inc, up, down.reshape(B, 2, W, 2 * n)


def _forward_substitution(A, b):
    """Solve unit lower triangular systems ``A x = b``, stacked (B, N, N) and (B, N, c)."""
    x = np.array(b)
    for i in range(1, A.shape[1]):
        x[:, i] -= np.einsum("bj,bjc->bc", A[:, i, :i], x[:, :i])
    return x
