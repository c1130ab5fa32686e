"""Brute force: rates of upcrossings and of capsize per hour, counted over an ensemble.

The rate of upcrossings of |phi| through an angle a is N_a / T, N_a the number of
upcrossings counted in all analysed records and T their total exposure time; a record
that capsized is exposed up to its capsize time only (the ship is not at risk once it
is over), and its capsize is one failure at that time. The capsize rate is
N_capsize / T, the maximum-likelihood hazard of a constant-rate (exponential) model.

Interval: Garwood's exact Poisson interval on the count,
[chi2(alpha/2; 2N) / 2, chi2(1 - alpha/2; 2N + 2) / 2] / T (``scipy.stats.chi2``),
which holds for any N including 0 (then the lower bound is 0).

Assumptions and where it fails:

* the events form a Poisson flow over the exposure: true of rare upcrossings of a
  stationary process (they become independent), false at low angles, where
  upcrossings come in wave groups (over-dispersion: the interval is too narrow there;
  :func:`dispersion_index` measures it over realisations, and is ~1 for a Poisson flow);
* the records are stationary: the start-up transient is excluded from the exposure;
* the rate is per hour of exposure in the one sea state, speed and heading simulated.
It cannot reach rates much below 1 / T: with no event the upper bound is 3.7 / T
(95 %), which is what brute force says about rarer events.

Counting conventions: an upcrossing of a by |phi| (either side of upright) between
samples k and k+1 is |phi_k| < a <= |phi_k+1|; an envelope upcrossing likewise with
the Hilbert envelope |phi + i H[phi]| (``scipy.signal.hilbert``) of the record, which
marks the wave groups in which the roll reaches a (the quantity EPOT extrapolates).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from scipy import signal, stats

from seasim.risk.errors import RiskInputError, require_confidence

__all__ = ["PoissonRate", "poisson_rate", "garwood_interval", "upcrossings_of_abs", "roll_envelope",
           "dispersion_index", "RecordCounts", "count_record"]


def garwood_interval(count: int, confidence: float = 0.95) -> tuple[float, float]:
    """Exact (Garwood) interval of a Poisson mean from one observed count."""
    c = require_confidence(confidence)
    n = int(count)
    if n < 0:
        raise RiskInputError("count", count, "an integer >= 0", "Give the number of events observed.")
    a = 1.0 - c
    lo = 0.0 if n == 0 else 0.5 * float(stats.chi2.ppf(0.5 * a, 2 * n))
    hi = 0.5 * float(stats.chi2.ppf(1.0 - 0.5 * a, 2 * n + 2))
    return lo, hi


@dataclasses.dataclass(frozen=True)
class PoissonRate:
    """A rate per second (``per_s``) with its interval, from ``count`` events over ``exposure_s``."""

    count: int
    exposure_s: float
    per_s: float
    interval_per_s: tuple[float, float]
    confidence: float

    @property
    def per_hour(self) -> float:
        return 3600.0 * self.per_s

    @property
    def interval_per_hour(self) -> tuple[float, float]:
        return 3600.0 * self.interval_per_s[0], 3600.0 * self.interval_per_s[1]

    def to_dict(self) -> dict:
        return {"count": self.count, "exposure_h": self.exposure_s / 3600.0, "rate_per_hour": self.per_hour,
                "interval_per_hour": list(self.interval_per_hour), "rate_per_s": self.per_s,
                "interval_per_s": list(self.interval_per_s), "confidence": self.confidence,
                "method": "Poisson count over exposure, Garwood exact interval"}


def poisson_rate(count: int, exposure_s: float, confidence: float = 0.95) -> PoissonRate:
    """Rate = count / exposure with Garwood's exact interval."""
    t = float(exposure_s)
    if not (math.isfinite(t) and t > 0.0):
        raise RiskInputError("exposure_s", exposure_s, "a total exposure time > 0 s",
                             "Simulate at least one record past its transient.")
    lo, hi = garwood_interval(count, confidence)
    return PoissonRate(int(count), t, int(count) / t, (lo / t, hi / t), float(confidence))


def upcrossings_of_abs(x: np.ndarray, level: float) -> np.ndarray:
    """Indices k with |x_k| < level <= |x_k+1|."""
    a = np.abs(np.asarray(x, dtype=float))
    return np.nonzero((a[:-1] < level) & (a[1:] >= level))[0]


def roll_envelope(phi: np.ndarray) -> np.ndarray:
    """|analytic signal| of the roll record (Hilbert transform of its mean-removed values)."""
    x = np.asarray(phi, dtype=float)
    return np.abs(signal.hilbert(x - x.mean()))


def dispersion_index(counts_per_record, exposure_per_record) -> float:
    """Variance / mean of the per-record counts scaled to equal exposure (1 for a Poisson
    flow; > 1: events cluster and the Garwood interval is too narrow)."""
    n = np.asarray(counts_per_record, dtype=float)
    t = np.asarray(exposure_per_record, dtype=float)
    keep = t > 0
    n, t = n[keep], t[keep]
    if n.size < 2 or n.sum() == 0:
        return math.nan
    lam = n.sum() / t.sum()
    return float(np.sum((n - lam * t) ** 2 / (lam * t)) / (n.size - 1))


@dataclasses.dataclass(frozen=True)
class RecordCounts:
    """Counts of one record at each angle of ``angles``."""

    exposure_s: float
    capsized: bool
    roll_upcrossings: np.ndarray
    envelope_upcrossings: np.ndarray
    max_roll: float


def count_record(record, angles: np.ndarray) -> RecordCounts:
    """Upcrossings of |phi| and of its envelope at each angle in one record."""
    phi = record.phi
    env = roll_envelope(phi) if phi.size > 8 else np.abs(phi)
    a = np.abs(phi)
    up = np.array([np.count_nonzero((a[:-1] < c) & (a[1:] >= c)) for c in angles], dtype=np.int64)
    eu = np.array([np.count_nonzero((env[:-1] < c) & (env[1:] >= c)) for c in angles], dtype=np.int64)
    return RecordCounts(record.exposure_s, bool(record.capsize_s >= 0.0 and math.isfinite(record.capsize_s)),
                        up, eu, float(a.max()) if a.size else 0.0)
