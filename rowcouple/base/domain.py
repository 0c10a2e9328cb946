r"""The supported domain of rowcouple, in one place.

Every limit below is checked at the public entry points (the isolated cascade
:class:`~rowcouple.isolated.cascade.FlatPlateCascade` and so :func:`~rowcouple.isolated.linsub.linsub_table`,
:func:`~rowcouple.coupling.system.couple` for every row of a system, and the noise
functions), before any large array is allocated. An input outside it is
refused with a :class:`~rowcouple.base.errors.DomainError` (a :class:`ValueError`)
that names the parameter, the limit and the reason.

=====================  =========================  =====================================
quantity               supported                  why
=====================  =========================  =====================================
Mach number M          0 <= M <= ``MAX_MACH``     the work grows like 1/(1 - M^2); the
                                                  theory is subsonic (M < 1)
reduced frequency λ    0 <= λ <= ``MAX_REDUCED_   the collocation points grow like
                       FREQUENCY``                λ/(1 - M), the modes like λ s
space/chord s/c        ``MIN_SPACE_CHORD`` ..     below, the kernel overflows (modes
                       ``MAX_SPACE_CHORD``        m = β/s beyond 1e4); above, the
                                                  modes to sum grow like λ s
collocation points N   4 .. ``MAX_POINTS``        the influence matrix is N x N and
                                                  its quadrature N x (N + 48)
exact modes R          0 .. ``MAX_MODES``         the kernel sums 2R + 1 modes
kernel work            N·2Q·(2R+1) <=             the modal sums of the kernel at
                       ``MAX_KERNEL_ELEMENTS``    every quadrature point (set when the
                                                  reference rule formed them as one
                                                  array, ~1 GB; it now samples them on
                                                  panels, and the limit is kept)
=====================  =========================  =====================================

Q = max(40, N/2 + 24) is the number of Gauss points on each side of a
collocation point. In :func:`~rowcouple.coupling.system.couple` each row sees its own
reduced frequency (Eq. (11)), which grows with the tangential wavenumber m:
a large ``m`` is refused through the row's λ. The limits on λ, N and R and the
work budget can be lifted with ``allow_large=True`` for a user who really wants a
bigger computation: a keyword of :class:`~rowcouple.isolated.cascade.FlatPlateCascade`,
:func:`~rowcouple.isolated.linsub.linsub_table`, :func:`~rowcouple.coupling.system.couple` (and
so of everything that passes couple options on: the sweeps of
:mod:`rowcouple.coupling.sweep` and :mod:`rowcouple.response.stability`, :mod:`rowcouple.response.forced`,
:mod:`rowcouple.response.noise`, :func:`~rowcouple.pictures.wavefield.wave_field`), of
:func:`rowcouple.isolated.interface.respond` and of :func:`rowcouple.coupling.tandem.solve`; on the
command line ``rowcouple demo --allow-large``. The Mach number and s/c limits
cannot be lifted (outside them the results are not accurate), nor is an acoustic
resonance ever skipped.

On top of these limits every cascade, table and sweep is held to the work budget
of :mod:`rowcouple.base.budget` (10 s and 2 GiB by default, estimated from the
inputs); ``allow_large=True`` lifts both, but never beyond the memory the machine
has.

Measured on the development machine (2 shared cores): the largest default
cascade inside the domain (N = 320, R = 236, λ = 100, M = 0.8, s/c = 0.71)
takes about 5 s of CPU and 1 GB; the peak memory is about 16 bytes per kernel
entry plus 70 MB, so 2 GB is reached near 1.2e8 entries.

Examples
--------
>>> check_cascade(1.0, 0.5, 1.0, 24, 9)
>>> check_cascade(1.0, 0.5, 1e3, 320, 3000)  # doctest: +ELLIPSIS
Traceback (most recent call last):
...
rowcouple.base.errors.DomainError: reduced_frequency = 1000 exceeds the supported maximum 100: ...
"""

from __future__ import annotations

from .errors import DomainError

__all__ = [
    "MAX_MACH",
    "MAX_REDUCED_FREQUENCY",
    "MIN_SPACE_CHORD",
    "MAX_SPACE_CHORD",
    "MAX_POINTS",
    "MAX_MODES",
    "MAX_KERNEL_ELEMENTS",
    "quadrature_points",
    "kernel_elements",
    "check_cascade",
    "OVERRIDE_HINT",
]

#: Largest relative Mach number, [-].
MAX_MACH = 0.99
#: Largest chord-based reduced frequency of a row, [-].
MAX_REDUCED_FREQUENCY = 100.0
#: Smallest and largest blade spacing over chord, [-].
MIN_SPACE_CHORD = 0.01
MAX_SPACE_CHORD = 1000.0
#: Largest number of collocation points N.
MAX_POINTS = 640
#: Largest number of exactly summed modes R (``|r| <= R``).
MAX_MODES = 2000
#: Largest kernel work N * 2Q * (2R + 1): modal terms at every quadrature point (6e7; the
#: reference rule once formed them as one complex array of ~1 GB, and now samples the kernel
#: on panels, :mod:`rowcouple.isolated.panels`: the limit is kept, so the domain is unchanged).
MAX_KERNEL_ELEMENTS = 6.0e7


def quadrature_points(n_points: int) -> int:
    """Gauss points on each side of a collocation point, Q (as in the cascade solver)."""
    return max(40, n_points // 2 + 24)


def kernel_elements(n_points: int, n_modes: int) -> int:
    """Entries of the largest kernel array for N points and R modes: N * 2Q * (2R + 1).

    >>> kernel_elements(24, 9)
    36480
    """
    return int(n_points) * 2 * quadrature_points(int(n_points)) * (2 * int(n_modes) + 1)


def _refuse(parameter, value, limit, relation, why, hint=""):
    raise DomainError(f"{parameter} = {value:.6g} {relation} {limit:.6g}: {why}{hint}",
                      parameter=parameter, value=value, limit=limit)


#: Appended to the message of every limit that ``allow_large=True`` lifts; each entry
#: point that can print it takes that keyword.
OVERRIDE_HINT = " (pass allow_large=True to compute it anyway)"
_OVERRIDE = OVERRIDE_HINT


def check_mach(mach, name="mach"):
    """Refuse a Mach number above :data:`MAX_MACH` (a number already checked < 1)."""
    if mach > MAX_MACH:
        _refuse(name, mach, MAX_MACH, "exceeds the supported maximum",
                "the cascade work grows like 1/(1 - M^2) and the collocation needed "
                "like 1/(1 - M)")
    return mach


def check_cascade(space_chord, mach, reduced_frequency, n_points, n_modes, *, allow_large=False):
    """Refuse an isolated-cascade computation outside the supported domain.

    The arguments are already validated numbers (s/c > 0, 0 <= M < 1, λ >= 0,
    integers N and R). Raises :class:`~rowcouple.base.errors.DomainError`. With
    ``allow_large`` only the Mach number and s/c are held here; the cascade's time and
    memory are held to the work budget either way
    (:func:`rowcouple.base.budget.check_cascade_budget`).
    """
    check_mach(mach)
    if not MIN_SPACE_CHORD <= space_chord <= MAX_SPACE_CHORD:
        limit = MIN_SPACE_CHORD if space_chord < MIN_SPACE_CHORD else MAX_SPACE_CHORD
        _refuse("space_chord", space_chord, limit,
                "is below the supported minimum" if limit == MIN_SPACE_CHORD
                else "exceeds the supported maximum",
                f"s/c must lie in [{MIN_SPACE_CHORD:g}, {MAX_SPACE_CHORD:g}] (closer blades "
                "overflow the modal kernel; wider ones need ever more modes)")
    if allow_large:
        return
    if reduced_frequency > MAX_REDUCED_FREQUENCY:
        _refuse("reduced_frequency", reduced_frequency, MAX_REDUCED_FREQUENCY,
                "exceeds the supported maximum",
                "the collocation points grow like lambda/(1 - M) and the modes like "
                "lambda s/c", _OVERRIDE)
    if n_points > MAX_POINTS:
        _refuse("n_points", n_points, MAX_POINTS, "exceeds the supported maximum",
                "the influence matrix and its quadrature grow like N^2", _OVERRIDE)
    if n_modes > MAX_MODES:
        _refuse("n_modes", n_modes, MAX_MODES, "exceeds the supported maximum",
                "the kernel sums 2R + 1 modes at every quadrature point", _OVERRIDE)
    work = kernel_elements(n_points, n_modes)
    if work > MAX_KERNEL_ELEMENTS:
        raise DomainError(
            f"the cascade kernel's work N 2Q (2R + 1) would be {work:.3g} modal terms "
            f"for n_points = {n_points} and n_modes = {n_modes} (mach = {mach:.6g}, "
            f"reduced_frequency = {reduced_frequency:.6g}, space_chord = {space_chord:.6g}), more "
            f"than the supported {MAX_KERNEL_ELEMENTS:.3g}: lower the reduced frequency, Mach "
            f"number or s/c{_OVERRIDE}",
            parameter="n_points", value=work, limit=MAX_KERNEL_ELEMENTS)
