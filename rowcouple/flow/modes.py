r"""Acoustic and vortical duct-free modes of a uniform subsonic stream.

A disturbance :math:`\exp i(\omega t + k x + m y)` in a uniform stream with Mach
components :math:`(M_x, M_y)` (x axial and downstream, y tangential) is either

* convected vorticity, :math:`\omega + V_x k + V_y m = 0`, so
  :math:`k_v = -(\omega/a + M_y m)/M_x`, pressure free; or
* an acoustic wave, :math:`(\omega/a + M_x k + M_y m)^2 = k^2 + m^2`, with roots

.. math::
    k^\pm = \frac{M_x W \mp R_s}{1 - M_x^2},\qquad
    W = \omega/a + M_y m,\qquad R_s^2 = W^2 - (1 - M_x^2) m^2 .

The mode is *cut on* (propagates unattenuated, Eq. (14) of Buffum 1995) when
:math:`R_s^2 > 0`. The branch of :math:`R_s` is fixed by causality
(:math:`\omega \to \omega - i\epsilon`): the downstream wave :math:`k^+` must have
:math:`\mathrm{Im}\,k^+ > 0` when cut off and positive axial group velocity when
cut on, which gives :math:`R_s = \mathrm{sign}(W)\sqrt{R_s^2}` (cut on) and
:math:`R_s = -i\sqrt{-R_s^2}` (cut off). :math:`R_s^2 = 0` is an acoustic
resonance: the linear theory is singular there.

The same relations hold in any frame (k and m are frame invariant, ω and
:math:`M_y` change together), so the axial wavenumbers of a wave are the same
seen from every blade row.
"""

from __future__ import annotations

import numpy as np


def acoustic_discriminant(omega_over_a, m, mach_x, mach_y):
    r"""Return :math:`R_s^2 = (\omega/a + M_y m)^2 - (1 - M_x^2) m^2` (cut on if > 0)."""
    w = np.asarray(omega_over_a) + mach_y * np.asarray(m)
    return w * w - (1.0 - mach_x * mach_x) * np.asarray(m) ** 2


def branch_root(omega_over_a, m, mach_x, mach_y):
    r"""Causal square root :math:`R_s` (see module docstring) and the cut-on flag."""
    w = np.asarray(omega_over_a, dtype=complex) + mach_y * np.asarray(m)
    disc = acoustic_discriminant(np.real(omega_over_a), np.real(m), mach_x, mach_y)
    disc = np.asarray(disc, dtype=float)
    cut_on = disc > 0.0
    root = np.sqrt(np.abs(disc))
    rs = np.where(cut_on, np.sign(w.real) * root, -1j * root)
    return rs, cut_on


def axial_wavenumbers(omega_over_a, m, mach_x, mach_y):
    r"""Axial wavenumbers of the acoustic and vortical modes.

    Parameters
    ----------
    omega_over_a : float or array
        Frequency in the frame considered divided by the speed of sound, [1/length].
    m : float or array
        Tangential wavenumber, [1/length].
    mach_x, mach_y : float
        Axial and tangential Mach numbers of the stream in that frame, [-].

    Returns
    -------
    k_down, k_up, k_vort : complex arrays
        Downstream-running acoustic, upstream-running acoustic and convected
        vorticity wavenumbers for the time factor :math:`\exp(i\omega t)` and
        disturbances :math:`\exp i(kx + my)`.
    cut_on : bool array
        True where the acoustic pair propagates.

    Examples
    --------
    >>> kd, ku, kv, on = axial_wavenumbers(1.0, 0.0, 0.5, 0.0)
    >>> round(float(kd.real), 6), round(float(ku.real), 6), bool(on)
    (-0.666667, 2.0, True)
    """
    rs, cut_on = branch_root(omega_over_a, m, mach_x, mach_y)
    w = np.asarray(omega_over_a) + mach_y * np.asarray(m)
    den = 1.0 - mach_x * mach_x
    k_down = (mach_x * w - rs) / den
    k_up = (mach_x * w + rs) / den
    if mach_x <= 0.0:
        raise ValueError("mach_x must be > 0: the mean flow must have an axial component")
    k_vort = np.asarray(-w / mach_x, dtype=complex)
    return k_down, k_up, k_vort, cut_on


def resonant_ibpa_rad(space_chord, stagger_rad, mach, reduced_frequency):
    r"""The two IBPAs bounding the r = 0 cut-on window of a flat-plate cascade.

    With the blade chord along the relative stream (Mach M, stagger ξ, axial
    component :math:`M\cos\xi`, tangential :math:`M\sin\xi`), chord-based
    :math:`\lambda = \omega c/V`, so :math:`\omega/a = \lambda M / c`, and
    :math:`\beta = m s`, setting :math:`R_s^2 = 0` gives

    .. math:: \beta_{1,2} = \frac{M\sin\xi \mp \sqrt{1 - M^2\cos^2\xi}}{1 - M^2}\,
              M\lambda\,\frac{s}{c}.
    """
    root = np.sqrt(1.0 - (mach * np.cos(stagger_rad)) ** 2)
    scale = mach * reduced_frequency * space_chord / (1.0 - mach * mach)
    return (mach * np.sin(stagger_rad) - root) * scale, (mach * np.sin(stagger_rad) + root) * scale
