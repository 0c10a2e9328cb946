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
* :func:`solve_wave_systems`: Eq. (22) for B systems at once (dense, any W).

Its generalisation to W coupled waves, each row's matrix block diagonal over the
classes of waves it turns into each other and the system solved by elimination, is
:mod:`rowcouple.coupling.mode_kernel`; both use :func:`wave_conversions`.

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

__all__ = ["RowScattering", "reference_phase", "wave_conversions", "isolated_tables", "one_wave_scattering",
           "solve_wave_systems"]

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
    solved by elimination instead (:func:`rowcouple.coupling.mode_kernel.solve_mode_systems`: only the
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


def _forward_substitution(A, b):
    """Solve unit lower triangular systems ``A x = b``, stacked (B, N, N) and (B, N, c)."""
    x = np.array(b)
    for i in range(1, A.shape[1]):
        x[:, i] -= np.einsum("bj,bjc->bc", A[:, i, :i], x[:, :i])
    return x
