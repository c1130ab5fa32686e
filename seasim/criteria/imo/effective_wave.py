"""Grim's effective wave: the irregular wave along the ship replaced by a regular wave of
length L (the ship length) with its crest amidships, of random amplitude zeta_eff(t).

What this follows. Grim (1961) fits the wave elevation along the ship, at each instant,
by least squares with zeta_0(t) + zeta_eff(t) cos(2 pi x / L) over -L/2 <= x <= L/2
(Grim, O. (1961), "Beitrag zu dem Problem der Sicherheit des Schiffes im Seegang",
Schiff und Hafen 6 - citation as recalled). The concept is the basis of the IMO
level-2 parametric-roll second check and of recent work on parametric roll in
irregular seas, e.g. Katsumura, Dostal, Kono, Maruyama, Sakai, Maki (2024), "Validation
of theoretical estimation methods ... parametric roll amplitude in long-crested
irregular waves", arXiv:2407.02728 (its formula text was not available to compare
with). Nor was the Circular's own text: the formula below is derived from Grim's
definition, not copied, and should be checked against MSC.1/Circ.1627 before a C2 is
built on it.

Derivation. The constant and cos(2 pi x/L) are orthogonal on -L/2..L/2, so
zeta_eff = (2/L) int zeta(x) cos(2 pi x/L) dx. For a long-crested component
a cos(k x - omega t) in deep water the odd part drops out and, with s = k L / 2 =
omega^2 L / (2 g),

    zeta_eff / a = (2/L) int cos(k x) cos(2 pi x / L) dx = 2 s sin(s) / (pi^2 - s^2)
                 = (omega^2 L / g) sin(omega^2 L / 2g) / (pi^2 - (omega^2 L / 2g)^2)

which is 1 at s = pi (a regular wave of length L is reproduced exactly), tends to 0 as
2 s^2 / pi^2 for a ship short against the waves (the fitted cosine of length L sees an
almost uniform elevation, which goes into zeta_0, the heave part), and to 0 as
2 sin(s)/s for a ship long against the waves. zeta_eff is a Gaussian process of variance

    sigma_eff^2 = int S(omega) (zeta_eff / a)^2 d omega.

SI units: omega in rad/s, S in m^2 s/rad (one-sided), lengths in m.
"""

from __future__ import annotations

import math

import numpy as np
from seasim.criteria.errors import CriteriaInputError, require_positive
from seasim.criteria.imo.constants import G_IMO

__all__ = ["grim_transfer", "grim_sine_transfer", "grim_effective_wave_variance",
           "grim_effective_wave_std"]


def _transfer_argument(omega, length, g):
    """Checked s = omega^2 L / (2 g), s - pi, where |s - pi| < 1e-6, and pi^2 - s^2 (1 there)."""
    L = require_positive("length", length, "m")
    g = require_positive("g", g, "m/s^2")
    w = np.asarray(omega, dtype=float)
    if np.any(~np.isfinite(w)) or np.any(w < 0):
        raise CriteriaInputError("omega", w.ravel()[:3].tolist(), "finite frequencies >= 0 "
                                 "in rad/s", "Give angular frequencies.")
    s = w * w * L / (2.0 * g)
    e = s - math.pi
    near = np.abs(e) < 1e-6
    return s, e, near, np.where(near, 1.0, math.pi**2 - s * s)


def grim_transfer(omega, length: float, g: float = G_IMO):
    """zeta_eff / a for a deep-water component of frequency ``omega`` (rad/s, array) and
    a ship of ``length`` L (m): 2 s sin(s) / (pi^2 - s^2), s = omega^2 L / (2 g)."""
    s, e, near, den = _transfer_argument(omega, length, g)
    # 0/0 at s = pi: there T = 1 + (s - pi) / (2 pi) + O((s - pi)^2)
    t = np.where(near, 1.0 + e / (2.0 * math.pi), 2.0 * s * np.sin(s) / den)
    return t if t.ndim else float(t)


def grim_sine_transfer(omega, length: float, g: float = G_IMO):
    """The odd counterpart of :func:`grim_transfer`, for the fit of sin(2 pi x / L):
    (2/L) int sin(k x) sin(2 pi x / L) dx over -L/2..L/2 = 2 pi sin(s) / (pi^2 - s^2),
    s = omega^2 L / (2 g); 1 at s = pi. With it the effective wave of a long-crested
    component a cos(k x - theta) along the ship is a T cos(theta) cos(2 pi x / L) +
    a T_s sin(theta) sin(2 pi x / L): a wave of length L whose crest can sit anywhere
    (the "moving_crest" model of the second check; Grim's own fit keeps the cosine)."""
    s, e, near, den = _transfer_argument(omega, length, g)
    # 0/0 at s = pi: T_s = 1 - (s - pi) / (2 pi) + O((s - pi)^2)
    t = np.where(near, 1.0 - e / (2.0 * math.pi), 2.0 * math.pi * np.sin(s) / den)
    return t if t.ndim else float(t)


def grim_effective_wave_variance(spectrum, length: float, *, g: float = G_IMO,
                                 omega_max: float | None = None) -> float:
    """sigma_eff^2 = int S(omega) T(omega)^2 d omega, m^2, for a ``spectrum`` callable
    S(omega) on arrays (m^2 s/rad, e.g. a :class:`spectra.Spectrum`) and a ship of
    ``length`` m, up to ``omega_max`` (default max(12 rad/s, the frequency of s = 40 pi,
    where |T| <= 0.016)). 8-point Gauss-Legendre on intervals no wider than 0.01 rad/s,
    split also at the transfer's zeros s = n pi (while there are fewer than 20,000)."""
    L = require_positive("length", length, "m")
    if not callable(spectrum):
        raise CriteriaInputError("spectrum", type(spectrum).__name__, "a callable S(omega)",
                                 "Pass a spectra.Spectrum or a function of omega (rad/s).")
    w_hi = omega_max if omega_max is not None else max(12.0, math.sqrt(2 * g * 40 * math.pi / L))
    w_hi = require_positive("omega_max", w_hi, "rad/s")
    edges = np.linspace(0.0, w_hi, int(math.ceil(w_hi / 0.01)) + 1)
    n_zero = int(w_hi**2 * L / (2 * g * math.pi))
    if n_zero < 20_000:
        zeros = np.sqrt(2 * g * math.pi * np.arange(1, n_zero + 1) / L)
        edges = np.unique(np.concatenate([edges, zeros[zeros < w_hi]]))
    x, wq = np.polynomial.legendre.leggauss(8)
    a, b = edges[:-1, None], edges[1:, None]
    nodes = (0.5 * (b - a) * x + 0.5 * (a + b)).ravel()
    weights = (0.5 * (b - a) * wq).ravel()
    sv = np.asarray(spectrum(nodes), dtype=float)
    return float(np.sum(weights * sv * grim_transfer(nodes, L, g) ** 2))


def grim_effective_wave_std(spectrum, length: float, *, g: float = G_IMO) -> float:
    """sigma_eff, m: the standard deviation of Grim's effective wave amplitude."""
    return math.sqrt(grim_effective_wave_variance(spectrum, length, g=g))
