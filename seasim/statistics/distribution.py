"""Ensemble distribution of roll: histogram, KDE, Gaussian reference, moments, maxima.

Parametric roll is non-Gaussian (the paper's Figure 40): compared here with the
Gaussian of the same mean and variance. Moments are taken over the pooled
ensemble; their standard errors come from the spread of the per-realisation
values between independent realisations (std / sqrt(n_realisations)), because
samples within one record are correlated and the iid formulas sqrt(6/N),
sqrt(24/N) would be far too small. With one realisation the standard error is
NaN.

Maxima are the largest value between consecutive zero up-crossings (one per
roll cycle). For a narrow-band Gaussian process of variance m0 they follow the
Rayleigh distribution, P(A > a) = exp(-a^2 / (2 m0)) (Longuet-Higgins 1952).

Units: whatever the input has (rad for roll); densities in 1/unit.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import stats

from .errors import StatisticsInputError, as_records

KDE_MAX_POINTS = 100_000
KDE_SEED = 20040101


@dataclass(frozen=True)
class MomentEstimate:
    """Pooled skewness and excess kurtosis with between-realisation standard errors."""

    skewness: float
    skewness_standard_error: float
    excess_kurtosis: float
    excess_kurtosis_standard_error: float

    @property
    def kurtosis(self) -> float:
        """Kurtosis (3 for a Gaussian)."""
        return self.excess_kurtosis + 3.0

    def to_dict(self) -> dict:
        return {"skewness": self.skewness, "skewness_standard_error": self.skewness_standard_error,
                "excess_kurtosis": self.excess_kurtosis, "kurtosis": self.kurtosis,
                "excess_kurtosis_standard_error": self.excess_kurtosis_standard_error}


def moments(roll) -> MomentEstimate:
    """Skewness and excess kurtosis of the pooled ensemble, with standard errors."""
    x = as_records("roll", roll)
    pooled = np.concatenate(x)
    per_skew = np.array([stats.skew(r) for r in x])
    per_kurt = np.array([stats.kurtosis(r, fisher=True) for r in x])
    n = len(x)
    se_s = float(np.std(per_skew, ddof=1) / np.sqrt(n)) if n > 1 else float("nan")
    se_k = float(np.std(per_kurt, ddof=1) / np.sqrt(n)) if n > 1 else float("nan")
    return MomentEstimate(float(stats.skew(pooled)), se_s, float(stats.kurtosis(pooled, fisher=True)), se_k)


@dataclass(frozen=True)
class PooledDensity:
    """Histogram, KDE and same-variance Gaussian of the pooled ensemble.

    ``bin_edges`` (len n_bins + 1) and ``grid`` in the input unit; ``histogram``,
    ``kde`` and ``gaussian`` are densities (1/unit). ``histogram`` is per bin,
    ``kde`` and ``gaussian`` are at ``grid`` (the bin centres).
    """

    bin_edges: np.ndarray
    grid: np.ndarray
    histogram: np.ndarray
    kde: np.ndarray
    gaussian: np.ndarray
    mean: float
    std: float


def pooled_density(roll, n_bins: int = 81, extent_std: float = 5.0) -> PooledDensity:
    """Density of the pooled ensemble over +-max(extent_std * std, max |x|) around 0.

    The KDE (scipy.stats.gaussian_kde, Scott's bandwidth) uses at most
    KDE_MAX_POINTS samples drawn with a fixed seed, for speed.
    """
    x = as_records("roll", roll)
    if int(n_bins) < 5:
        raise StatisticsInputError("n_bins", n_bins, "an integer >= 5", "Use e.g. 81 bins.")
    pooled = np.concatenate(x)
    mu, sd = float(pooled.mean()), float(pooled.std())
    half = max(extent_std * sd, float(np.max(np.abs(pooled))))
    edges = np.linspace(-half, half, int(n_bins) + 1)
    hist, _ = np.histogram(pooled, bins=edges, density=True)
    grid = 0.5 * (edges[1:] + edges[:-1])
    sample = pooled
    if pooled.size > KDE_MAX_POINTS:
        sample = np.random.default_rng(KDE_SEED).choice(pooled, KDE_MAX_POINTS, replace=False)
    kde = stats.gaussian_kde(sample)(grid)
    gauss = stats.norm.pdf(grid, loc=mu, scale=sd)
    return PooledDensity(edges, grid, hist, kde, gauss, mu, sd)


def zero_upcrossings(x: np.ndarray) -> list[np.ndarray]:
    """Per realisation, the sample indices i where x[i] < 0 <= x[i+1] (mean not removed)."""
    return [np.nonzero((r[:-1] < 0.0) & (r[1:] >= 0.0))[0] for r in as_records("roll", x)]


def maxima_between_upcrossings(roll) -> list[np.ndarray]:
    """Per realisation, the largest value in each full cycle between consecutive zero up-crossings."""
    x = as_records("roll", roll)
    out = []
    for row, ups in zip(x, zero_upcrossings(x)):
        if ups.size < 2:
            out.append(np.empty(0))
            continue
        out.append(np.maximum.reduceat(row[: ups[-1] + 1], ups[:-1] + 1)[: ups.size - 1])
    return out


@dataclass(frozen=True)
class MaximaDistribution:
    """Cycle maxima pooled over the ensemble, the largest |x| and the largest cycle maximum
    of each realisation (NaN if it has no full cycle), and the Rayleigh reference of the
    pooled variance (all in the input unit)."""

    cycle_maxima: np.ndarray
    realisation_maximum_abs: np.ndarray
    realisation_largest_cycle_maximum: np.ndarray
    cycles_per_realisation: float
    rayleigh_scale: float
    ks_distance_to_rayleigh: float

    def rayleigh_exceedance(self, a) -> np.ndarray:
        """Rayleigh P(A > a) = exp(-a^2 / (2 m0)) of the pooled variance m0."""
        a = np.asarray(a, dtype=float)
        return np.where(a > 0, np.exp(-0.5 * (a / self.rayleigh_scale) ** 2), 1.0)

    def rayleigh_largest_maximum_cdf(self, a) -> np.ndarray:
        """P(largest of n independent Rayleigh maxima < a) = (1 - exp(-a^2/(2 m0)))^n,
        n = ``cycles_per_realisation``: the Gaussian reference for
        ``realisation_largest_cycle_maximum``."""
        return (1.0 - self.rayleigh_exceedance(a)) ** self.cycles_per_realisation


def maxima_distribution(roll) -> MaximaDistribution:
    """Cycle maxima vs Rayleigh with scale sqrt(m0), m0 the pooled variance about the mean.

    ``ks_distance_to_rayleigh`` is the Kolmogorov-Smirnov distance of the
    positive pooled maxima to that Rayleigh law (a distance, not a test: maxima
    within one record are correlated through the envelope).
    """
    x = as_records("roll", roll)
    mean = float(np.mean(np.concatenate(x)))
    d = [r - mean for r in x]
    per = maxima_between_upcrossings(d)
    pooled = np.concatenate(per) if per else np.empty(0)
    scale = float(np.sqrt(np.mean(np.concatenate(d) ** 2)))
    pos = pooled[pooled > 0]
    ks = float(stats.kstest(pos, stats.rayleigh(scale=scale).cdf).statistic) if pos.size else float("nan")
    largest = np.array([m.max() if m.size else np.nan for m in per])
    cycles = float(np.mean([m.size for m in per]))
    return MaximaDistribution(pooled, np.array([np.max(np.abs(r)) for r in x]), largest, cycles, scale, ks)
