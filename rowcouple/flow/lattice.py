r"""Mode and frequency bookkeeping of the coupled-mode model: which waves a system makes.

A wave is a tangential wavenumber m [1/c_ref] and an absolute frequency ω
[a/c_ref]: :math:`\exp i(\omega t + kx + my)` in the absolute frame.

Scattering by a row (Eq. (10) generalised)
-------------------------------------------
Row l moves at :math:`U_l` along +y. With :math:`y_l = y - U_l t` the wave reads
:math:`\exp i((\omega + mU_l)t + kx + my_l)` in the row's frame: its frame
frequency is :math:`\omega_l = \omega + mU_l`. The row is periodic in
:math:`y_l` with pitch :math:`s_l` and steady in its own frame, so it scatters a
disturbance :math:`(m, \omega_l)` into :math:`(m + 2\pi q/s_l, \omega_l)`, q any
integer, at the *same frame frequency*. Back in the absolute frame,

.. math:: m' = m + \frac{2\pi q}{s_l},\qquad
          \omega' = \omega_l - m'U_l = \omega - \frac{2\pi q\,U_l}{s_l}.

(A stator, U = 0, keeps the absolute frequency; a rotor shifts it by q blade
passings, with the sign fixed by :math:`\exp i(\omega t + my)` and U along +y.)
The paper's Eq. (10), :math:`\omega_l = \omega_j + m(U_l - U_j)`, is the q = 0
case seen from two frames.

Every wave the system can generate from the excitation :math:`(m_0, \omega_0)`
is therefore

.. math:: (m, \omega) = \Big(m_0 + \sum_g \frac{2\pi q_g}{s_g},\;
          \omega_0 - \sum_g \frac{2\pi q_g U_g}{s_g}\Big),

one integer :math:`q_g` per *generator* g: rows with the same pitch and frame
speed (rotor 1 and rotor 3 of configuration II, the two stators of
configuration I) scatter by the same steps and share one generator.
:func:`build_lattice` keeps every combination with :math:`|q_g| \le K`
(``modes=K``) or exactly the requested wavenumbers (``modes=array``); two
combinations that land on the same (m, ω) (commensurate pitches) are one wave,
and the combination m = 0, ω = 0 (a steady, uniform change of the mean flow,
which the rows cannot scatter: no frame sees it unsteady) is left out.

Row l couples two kept waves when it can turn one into the other: same frame
frequency :math:`\omega_l` and :math:`(m' - m)s_l/2\pi` an integer
(:meth:`Lattice.row_classes`).

Examples
--------
>>> from rowcouple.flow.configurations import configuration_II
>>> lat = build_lattice(configuration_II(), m0=1.0, omega0=2.0, modes=1)
>>> len(lat), lat.generators
(9, ((0, 2), (1,)))
>>> lat.waves[lat.excitation].orders
(0, 0)
"""

from __future__ import annotations

import itertools
import numbers
from dataclasses import dataclass

import numpy as np

from rowcouple.base import checks as _checks

__all__ = ["LatticeWave", "Lattice", "build_lattice", "row_generators"]

#: Relative tolerance for two (m, ω) to count as one wave, [-].
SAME_WAVE = 1e-9


@dataclass(frozen=True)
class LatticeWave:
    """One kept wave.

    Attributes
    ----------
    m : float
        Tangential wavenumber, [1/c_ref].
    omega : float
        Absolute frequency, [a/c_ref].
    orders : tuple of int
        Scattering index :math:`q_g` of each generator (:attr:`Lattice.generators`)
        in the lowest-order combination that produces the wave; all zero for the
        excitation.
    """

    m: float
    omega: float
    orders: tuple

    @property
    def order(self) -> int:
        """Largest :math:`|q_g|`: the lattice order of the wave."""
        return max((abs(q) for q in self.orders), default=0)


@dataclass(frozen=True)
class Lattice:
    """The kept set of waves.

    Attributes
    ----------
    waves : tuple of LatticeWave
        The excitation first, then by order and m.
    excitation : int
        Index of the excitation wave (0).
    generators : tuple of tuple of int
        Rows sharing each scattering generator (same pitch and frame speed).
    steps : tuple of (float, float)
        :math:`(2\\pi/s_g, -2\\pi U_g/s_g)` of each generator.
    """

    waves: tuple
    excitation: int
    generators: tuple
    steps: tuple

    def __len__(self):
        return len(self.waves)

    @property
    def m(self) -> np.ndarray:
        return np.array([w.m for w in self.waves])

    @property
    def omega(self) -> np.ndarray:
        return np.array([w.omega for w in self.waves])

    def frame_frequency(self, row) -> np.ndarray:
        """:math:`\\omega_l = \\omega + m U_l` of every wave in ``row``'s frame, [a/c_ref]."""
        return self.omega + self.m * row.blade_mach

    def row_classes(self, row) -> list:
        """Groups of wave indices that ``row`` scatters into each other, excitation's group first.

        Two waves are in one group when they have the same frame frequency in
        the row and their wavenumbers differ by a multiple of :math:`2\\pi/s_l`.
        """
        om = self.frame_frequency(row)
        m = self.m
        s = row.spacing
        groups = []
        for i in range(len(self)):
            for g in groups:
                k = g[0]
                q = (m[i] - m[k]) * s / (2 * np.pi)
                scale = 1.0 + abs(om[k]) + abs(m[k]) * s
                if abs(om[i] - om[k]) <= SAME_WAVE * scale and abs(q - round(q)) <= SAME_WAVE * (1 + abs(q)):
                    g.append(i)
                    break
            else:
                groups.append([i])
        return [tuple(g) for g in groups]

    def motion_classes(self, row) -> list:
        """The groups of :meth:`row_classes` that ``row`` sees at the excitation's frame frequency.

        Each is an IBPA class in which the row's blades would be driven at the frequency
        of their own motion: one (the excitation's) unless two rows of one frame have
        unequal pitches, when a neighbour's scattering reaches this row at the same
        frequency with another reduced IBPA.
        """
        om = self.frame_frequency(row)
        classes = self.row_classes(row)
        k = classes[0][0]
        scale = 1.0 + abs(om[k]) + abs(self.m[k]) * row.spacing
        return [c for c in classes if abs(om[c[0]] - om[k]) <= SAME_WAVE * scale]


def row_generators(system):
    """Rows grouped by (pitch, frame speed): ``(groups, steps)``, see :class:`Lattice`."""
    groups, keys = [], []
    for l, row in enumerate(system):
        key = (row.spacing, row.blade_mach)
        for g, k in enumerate(keys):
            if abs(k[0] - key[0]) <= SAME_WAVE * k[0] and abs(k[1] - key[1]) <= SAME_WAVE:
                groups[g].append(l)
                break
        else:
            keys.append(key)
            groups.append([l])
    steps = tuple((2 * np.pi / s, -2 * np.pi * U / s) for s, U in keys)
    return tuple(tuple(g) for g in groups), steps


def _combinations(m0, omega0, steps, K):
    waves = []
    for q in itertools.product(range(-K, K + 1), repeat=len(steps)):
        m = m0 + sum(qg * st[0] for qg, st in zip(q, steps))
        om = omega0 + sum(qg * st[1] for qg, st in zip(q, steps))
        waves.append((max((abs(x) for x in q), default=0), sum(abs(x) for x in q), m, om, tuple(q)))
    waves.sort(key=lambda w: (w[0], w[1], w[2], w[3]))
    kept = []
    for w in waves:
        scale_m = 1.0 + abs(w[2])
        scale_o = 1.0 + abs(w[3])
        if any(abs(w[2] - v.m) <= SAME_WAVE * scale_m and abs(w[3] - v.omega) <= SAME_WAVE * scale_o
               for v in kept):
            continue
        if kept and abs(w[2]) <= SAME_WAVE * scale_m and abs(w[3]) <= SAME_WAVE * (1.0 + abs(omega0)):
            continue  # m = 0 at zero frequency: a steady uniform change of the mean flow, not a wave
        kept.append(LatticeWave(float(w[2]), float(w[3]), w[4]))
    return kept


def build_lattice(system, m0, omega0, modes=None) -> Lattice:
    r"""The kept waves generated from the excitation :math:`(m_0, \omega_0)`.

    Parameters
    ----------
    system : RowSystem
    m0 : float
        Excitation tangential wavenumber, [1/c_ref].
    omega0 : float
        Excitation absolute frequency, [a/c_ref].
    modes : None, int or array_like
        None: the excitation only (the paper's model). K (int >= 0): every
        combination with :math:`|q_g| \le K` for each generator. An array:
        exactly these tangential wavenumbers [1/c_ref], each at the frequency
        the lattice gives it; it must contain :math:`m_0`, and every entry must
        be :math:`m_0` plus an integer combination of the generators' steps
        :math:`2\pi/s_g` (found up to order 64).

    Returns
    -------
    Lattice

    Raises
    ------
    ValueError
        For a negative or non-integer K, or a wavenumber the rows cannot reach.
    """
    m0 = float(m0)
    omega0 = float(omega0)
    groups, steps = row_generators(system)
    if modes is None:
        return Lattice((LatticeWave(m0, omega0, (0,) * len(steps)),), 0, groups, steps)
    if isinstance(modes, numbers.Integral) and not isinstance(modes, bool):
        K = int(modes)
        if K < 0:
            raise ValueError(f"modes must be None, an integer K >= 0 or an array of wavenumbers, got {modes!r}")
        return Lattice(tuple(_combinations(m0, omega0, steps, K)), 0, groups, steps)
    if isinstance(modes, (bool, float)) or isinstance(modes, str):
        raise ValueError(f"modes must be None, an integer K >= 0 or an array of wavenumbers, got {modes!r}")
    wanted = _checks.finite_array("modes", modes).ravel()
    if wanted.size == 0:
        raise ValueError("modes must hold at least the excitation wavenumber m0")
    if not np.any(np.abs(wanted - m0) <= SAME_WAVE * (1.0 + abs(m0))):
        raise ValueError(f"modes must contain the excitation wavenumber m0 = {m0!r} [1/c_ref]")
    reach = max(np.max(np.abs(wanted - m0)) * max(2 * np.pi / st[0] for st in steps) / (2 * np.pi), 0.0)
    K = min(64, int(np.ceil(reach)) + 2)
    pool = _combinations(m0, omega0, steps, K)
    kept = [pool[0]]
    for m in wanted:
        hits = [w for w in pool if abs(w.m - m) <= SAME_WAVE * (1.0 + abs(m))]
        if not hits:
            raise ValueError(f"modes: m = {m!r} [1/c_ref] is not m0 plus a combination of the rows' "
                             f"steps 2 pi/s (up to order {K}): no row scatters into it")
        w = hits[0]
        if any(abs(h.omega - w.omega) > SAME_WAVE * (1.0 + abs(w.omega)) for h in hits[1:]):
            raise ValueError(f"modes: m = {m!r} [1/c_ref] is reached at several frequencies "
                             f"({sorted({h.omega for h in hits})!r}); give modes=K instead")
        if all(w is not v for v in kept):
            kept.append(w)
    return Lattice(tuple(kept), 0, groups, steps)
