r"""The coupled-mode system of many row positions at once, for one excitation wave.

:func:`rowcouple.coupling.system.couple` with ``modes=`` and the coupled-mode sweeps
(:mod:`rowcouple.coupling.sweep`) both come here; a single solve is the batch of one.
What does not depend on where the rows stand is done once per excitation wave:

* the kept waves (:mod:`rowcouple.flow.lattice`) and their kinematics, which depend
  on the rows' pitches, speeds and flow only;
* every row's isolated response in each of its classes
  (:func:`rowcouple.coupling.mode_kernel.local_modes`, from the isolated-row cache), the
  same for every gap and clocking;

and per position only the conversions to global amplitudes (a phase per slot), the
convected remainder between rows of one frame (:mod:`rowcouple.coupling.convected`)
and the solve (:func:`rowcouple.coupling.mode_kernel.solve_mode_systems`, by
elimination: :math:`(n-1)W` unknowns, each row's matrix class block by class block). The positions are solved in chunks of at most
:data:`CHUNK_BYTES` of row matrices, so a gap study of a hundred positions needs no
more memory than a few.

Which cut-off acoustic waves a position keeps depends on its narrowest gap
(:data:`NEGLIGIBLE_DECAY`): each position keeps exactly
the slots a single solve of it keeps, and the isolated rows are asked once for the
union, so the answer for one position does not depend on which others share its
batch (``tests/test_sweep.py``).
"""

from __future__ import annotations

import functools

import numpy as np

from rowcouple.base import progress
from rowcouple.isolated import interface as _isolated
from rowcouple.isolated.cascade import check_size
from rowcouple.base.errors import DomainError
from .convected import remainder_couplings, remainder_terms, summed_pairs
from .mode_kernel import local_modes, mode_scattering, row_scattering, solve_mode_systems

__all__ = ["CHUNK_BYTES", "kept_acoustic", "log_scales", "check_classes", "solve_positions"]

#: Most bytes of row scattering matrices held at once by :func:`solve_positions`, [B].
CHUNK_BYTES = 48 * 2**20

#: A kept cut-off wave whose amplitude falls by more than exp(-NEGLIGIBLE_DECAY) over
#: the narrowest gap (4e-18 of what left the row) has its acoustic slots dropped, [-].
NEGLIGIBLE_DECAY = 40.0
#: Largest decay rate |Im k| of a kept cut-off wave, [1/c_ref]: beyond it the isolated
#: row's outgoing amplitudes, referred to the leading edge, overflow (rows that touch).
MAX_DECAY_RATE = 200.0


def kept_acoustic(system, cut, k_down, k_up, include_decaying, several):
    """(W,) bool: the waves whose acoustic slots ``system`` keeps (cut on, or decaying and
    kept: ``include_decaying``, and with several waves not negligible across the narrowest gap)."""
    acoustic = cut | include_decaying
    if several and include_decaying:
        # a cut-off wave that dies out over the narrowest gap cannot reach a neighbour
        rate = np.maximum(np.abs(k_down.imag), np.abs(k_up.imag))
        n = len(system)
        g_min = float(np.min(system.gaps)) if n > 1 else np.inf
        acoustic = cut | ((rate * g_min <= NEGLIGIBLE_DECAY) & (rate <= MAX_DECAY_RATE))
    return acoustic


def check_classes(system, lattice, lam, model, n_points, allow_large):
    """Refuse, before any cascade is built, a kept wave that takes a row beyond the supported domain.

    Every class of every row (its frame reduced frequency) is held to the flat-plate
    cascade's domain and kernel budget (:func:`rowcouple.isolated.cascade.check_size`,
    nothing built: :mod:`rowcouple.base.domain`), so a
    coupled-mode computation that would reach a limit says so at once, not after the
    cascades before it. Only for the flat-plate model (another model checks its own).

    Raises
    ------
    DomainError
        Naming the row and the limit.
    """
    if model is not None and model is not _isolated.FLAT_PLATE:
        return
    for l, row in enumerate(system):
        for c in lattice.row_classes(row):
            lam_c = abs(float(lam[l, c[0]]))
            try:
                _check_size(row.spacing / row.chord, row.mach, lam_c, n_points, bool(allow_large))
            except DomainError as exc:
                raise DomainError(f"{row.label(l)}, scattered wave at reduced frequency {lam_c:.4g} in its frame "
                                  f"(coupled modes, {len(lattice)} waves): {exc}", parameter=exc.parameter,
                                  value=exc.value, limit=exc.limit) from None


@functools.lru_cache(maxsize=4096)
def _check_size(space_chord, mach, reduced_frequency, n_points, allow_large):
    """The cascade's domain and budget checks (:func:`rowcouple.isolated.cascade.check_size`),
    cached: a sweep asks again for the same rows and frequencies."""
    check_size(space_chord, mach, reduced_frequency, n_points, allow_large=allow_large)


def log_scales(systems, k_down, k_up):
    r"""(log d_in, log d_out), each (G, n, 3, W): log of the magnitude of each incoming slot's
    phase factor :math:`|e^{ikx}|` where the wave first reaches its row (A+ at the leading
    edge, A- at the trailing edge, G never evanescent: 0), and of each outgoing slot, scaled
    as the slot it feeds (:func:`rowcouple.coupling.system.couple`)."""
    le = np.array([[row.le_x for row in s] for s in systems])[:, :, None]       # (G, n, 1)
    te = np.array([[row.te_x for row in s] for s in systems])[:, :, None]
    G, n = le.shape[:2]
    W = k_down.size
    ls_in = np.stack([-k_down.imag[None, None, :] * le, -k_up.imag[None, None, :] * te,
                      np.zeros((G, n, W))], axis=2)
    ls_out = np.zeros_like(ls_in)
    ls_out[:, :-1, 0] = ls_in[:, 1:, 0]
    ls_out[:, -1, 0] = -k_down.imag * te[:, -1]
    ls_out[:, 1:, 1] = ls_in[:, :-1, 1]
    ls_out[:, 0, 1] = -k_up.imag * le[:, 0]
    return ls_in, ls_out


def solve_positions(systems, lattice, lam, k_down, k_up, k_vort, cut, *, y0, include_decaying, refs, model,
                    n_points, allow_large, vortical, keep_rows=False, checked=False, waves=True):
    r"""The coupled-mode system of every row system of ``systems`` (equal but for the rows'
    axial positions) for one excitation wave.

    Parameters
    ----------
    systems : sequence of RowSystem
    lattice : Lattice
        The kept waves (W), the excitation first.
    lam : (n, W) array
        Each row's reduced frequency of each kept wave.
    k_down, k_up, k_vort : (W,) complex
    cut : (W,) bool
        Cut on in every row.
    y0 : (n,) array
        Tangential offsets.
    include_decaying, refs, model, n_points, allow_large, vortical
        As in :func:`rowcouple.coupling.system.couple` (checked there).
    checked : bool
        The classes were checked already (:func:`check_classes`); else they are checked
        here, before any cascade is built.
    keep_rows : bool
        Also return each position's :class:`~rowcouple.coupling.scattering.RowScattering`
        (a single solve's ``rows``).
    waves : bool
        Also the waves (``inc``, ``up``, ``down``); else those are None and only the
        coefficients are formed (a sweep's need: the same C and CG, bit for bit).

    Returns
    -------
    dict
        ``C``, ``CG`` (G, n, n); ``iso_C``, ``iso_CG`` (n,); ``inc`` (G, n, 3W, 2n),
        ``up`` (G, W, 2n), ``down`` (G, 2, W, 2n) in scaled amplitudes; ``acoustic``
        (G, W); ``log_scale`` (the two (G, n, 3, W) arrays); ``rows`` (a tuple per
        position, or None).
    """
    base = systems[0]
    n, G, W = len(base), len(systems), len(lattice)
    model = _isolated.FLAT_PLATE if model is None else model
    several = W > 1
    if not checked:
        check_classes(base, lattice, lam, model, n_points, allow_large)
    acoustic = np.array([kept_acoustic(s, cut, k_down, k_up, include_decaying, several) for s in systems])
    asked = np.any(acoustic, axis=0)
    locals_ = []
    for l, row in enumerate(base):
        classes = lattice.row_classes(row)
        progress.step("rows done (isolated responses)", l, n)
        locals_.append(local_modes(row, np.array([lam[l, c[0]] for c in classes]), lattice.m, asked, classes,
                                   model, n_points, allow_large))
    ls_in, ls_out = log_scales(systems, k_down, k_up)
    pairs = summed_pairs(base) if vortical == "all" else []
    # bytes per position: the class blocks (dense rows with the remainder) and, as an upper bound
    # of the recursion's two (3W, (n-1)W + 2n) arrays per row, two (3W, (n+1)W)
    blocks = sum(3 * len(c) for c in lattice.row_classes(base[0]))
    per_position = 16 * (n * 3 * W * (3 * W if pairs else blocks) + 2 * n * 3 * W * (n + 1) * W)
    chunk = max(1, int(CHUNK_BYTES // max(per_position, 1)))
    out = {k: [] for k in (("C", "CG", "inc", "up", "down") if waves else ("C", "CG"))}
    rows_out = []
    for start in range(0, G, chunk):
        sl = slice(start, min(G, start + chunk))
        parts = [mode_scattering(row, locals_[l], [s[l].le_x for s in systems[sl]], y0[l], lattice.m, k_down,
                                 k_up, k_vort, acoustic[sl], refs, ls_in[sl, l], ls_out[sl, l])
                 for l, row in enumerate(base)]
        B = parts[0].motion.shape[0]
        iso_C = np.broadcast_to(np.array([lo.moment_motion for lo in locals_]), (B, n))
        iso_CG = np.broadcast_to(np.array([lo.moment_gust for lo in locals_]), (B, n))
        extra = ()
        if pairs:
            terms = []
            for g in range(B):
                rows_g = [row_scattering(locals_[l], parts[l], g) for l in range(n)]
                system = systems[start + g]
                terms.append(remainder_terms(rows_g, remainder_couplings(system, lattice, rows_g, refs, y0,
                                                                         lam)))
            extra = tuple((terms[0][i][0], terms[0][i][1])
                          + tuple(np.concatenate([tg[i][k] for tg in terms]) for k in range(2, 6))
                          for i in range(len(terms[0])))
        for k, v in zip(("C", "CG", "inc", "up", "down"), solve_mode_systems(parts, iso_C, iso_CG, extra,
                                                                            waves=waves)):
            if k in out:
                out[k].append(v)
        if keep_rows:
            rows_out += [tuple(row_scattering(locals_[l], parts[l], g) for l in range(n)) for g in range(B)]
    res = {k: (np.concatenate(out[k]) if k in out else None) for k in ("C", "CG", "inc", "up", "down")}
    res["iso_C"] = np.array([lo.moment_motion for lo in locals_])
    res["iso_CG"] = np.array([lo.moment_gust for lo in locals_])
    res["acoustic"] = acoustic
    res["log_scale"] = (ls_in, ls_out)
    res["rows"] = tuple(rows_out) if keep_rows else None
    return res
