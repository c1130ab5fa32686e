"""Variance of one realisation and its confidence interval under autocorrelation.

A roll record of N samples is not N independent observations: neighbouring
samples of a narrow-band process are strongly correlated, and the iid
chi-square interval of the variance (N - 1 degrees of freedom) is far too
narrow. For a zero-mean stationary Gaussian process with autocovariance R(k)
(lag k in samples) the sample variance s^2 has (Bartlett 1946; Priestley 1981,
eq. 5.3.22)

    Var[s^2] = (2/N) * sum_{|k|<N} (1 - |k|/N) R(k)^2 .

Here R is estimated from the record itself (biased, positive-definite estimator
by FFT) and the sum is taken under a Parzen lag window of width M, chosen by
Sokal's self-consistent rule applied to the integrated squared correlation
time

    tau2(M) = 1 + 2 sum_{k=1}^{M} rho(k)^2      (rho = R / R(0), in samples)

M is the smallest lag with M >= c * tau2(M) (c = ``window_factor``, default 8:
on narrow-band Gaussian test processes it puts the median n_eff within ~3 % of
the exact value; c = 6 over-states n_eff by ~7 %, c = 10 under-states it).
Because rho^2 >= 0, tau2 grows monotonically and the rule always has one
answer; the sum of squares is what enters Var[s^2], so the truncation is
stated on exactly that quantity (a first-zero-crossing rule would cut a
narrow-band ACF after a quarter period and miss most of its envelope). When no
M <= N/2 satisfies the rule the record is too short to resolve its own
correlation time; the interval is then computed with M = N/2 and the result is
flagged ``window_resolved = False``.

The equivalent number of independent samples is n_eff = 2 s^4 / Var[s^2]
(n_eff = N for white noise). Two intervals are offered:

* ``"normal"``: s^2 +- k * sqrt(Var[s^2]); the paper's closure uses "six-sigma"
  intervals, i.e. k = 3, confidence 99.73 %.
* ``"chi2"``: s^2 * nu / chi2_{nu} quantiles with nu = n_eff (Satterthwaite);
  asymmetric, better for short records where s^2 is skewed.

Units: the variance has the square of the input's unit (rad^2 for roll in rad).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np
from scipy import special, stats

from .errors import StatisticsInputError, as_ensemble, as_records, require_positive, require_probability

DEFAULT_WINDOW_FACTOR = 8.0
INTERVAL_METHODS = ("normal", "chi2")


def confidence_of_k_sigma(k_sigma: float) -> float:
    """Two-sided Gaussian probability of +-k_sigma (3 -> 0.9973, the paper's "six sigma")."""
    return float(special.erf(k_sigma / math.sqrt(2.0)))


def k_sigma_of_confidence(confidence: float) -> float:
    """Half-width in standard deviations of a two-sided Gaussian interval (0.95 -> 1.96)."""
    return float(stats.norm.ppf(0.5 + 0.5 * confidence))


def resolve_confidence(confidence: float | None, k_sigma: float | None) -> tuple[float, float]:
    """(confidence, k_sigma) from exactly one of them; the default is confidence 0.95."""
    if confidence is not None and k_sigma is not None:
        raise StatisticsInputError("confidence / k_sigma", (confidence, k_sigma), "only one of them",
                                   "Give either confidence=0.9973 or k_sigma=3, not both.")
    if k_sigma is not None:
        k = require_positive("k_sigma", k_sigma, "standard deviations (half-width)")
        return confidence_of_k_sigma(k), k
    c = require_probability("confidence", 0.95 if confidence is None else confidence)
    return c, k_sigma_of_confidence(c)


def autocovariance(x: np.ndarray) -> np.ndarray:
    """Biased autocovariance R(k), k = 0..N-1, along the last axis (mean removed).

    R(k) = (1/N) sum_{t=0}^{N-1-k} (x_t - xbar)(x_{t+k} - xbar); unit: input unit
    squared. Computed by FFT with zero padding (no circular wrap-around).
    """
    x = np.asarray(x, dtype=float)
    n = x.shape[-1]
    d = x - x.mean(axis=-1, keepdims=True)
    nfft = 1 << int(math.ceil(math.log2(2 * n)))
    f = np.fft.rfft(d, n=nfft, axis=-1)
    r = np.fft.irfft(f * np.conj(f), n=nfft, axis=-1)[..., :n]
    return r / n


def parzen_weights(lags: np.ndarray, width: np.ndarray) -> np.ndarray:
    """Parzen lag window w(k/M): 1 - 6u^2 + 6u^3 (u <= 1/2), 2(1-u)^3 (u <= 1), 0 beyond."""
    u = np.abs(lags) / np.maximum(width, 1.0)
    return np.where(u <= 0.5, 1.0 - 6.0 * u**2 + 6.0 * u**3, np.where(u <= 1.0, 2.0 * (1.0 - u) ** 3, 0.0))


def sokal_window_width(rho: np.ndarray, window_factor: float) -> tuple[np.ndarray, np.ndarray]:
    """Per row of rho (lags 0..N-1): the smallest M with M >= c*tau2(M), and whether it exists <= N/2."""
    n = rho.shape[-1]
    half = max(n // 2, 1)
    tau2 = 1.0 + 2.0 * np.cumsum(rho[..., 1:half + 1] ** 2, axis=-1)  # tau2(M) for M = 1..half
    m = np.arange(1, tau2.shape[-1] + 1)
    ok = m >= window_factor * tau2
    resolved = ok.any(axis=-1)
    first = np.where(resolved, np.argmax(ok, axis=-1) + 1, half)
    return first.astype(float), resolved


BLOCK_ROWS = 64  # realisations per FFT block: bounds memory for long, finely sampled ensembles


def _block_sums(x: np.ndarray, window_factor: float):
    """For a block of realisations: R(0), Var[s^2], Var[mean], tau2 (samples), M, resolved."""
    n = x.shape[1]
    r = autocovariance(x)
    r0 = r[:, 0]
    rho = r / r0[:, None]
    width, resolved = sokal_window_width(rho, window_factor)
    lmax = int(width.max())
    lags = np.arange(1, lmax + 1)
    w = parzen_weights(lags[None, :], width[:, None]) * (1.0 - lags[None, :] / n)
    rk = r[:, 1:lmax + 1]
    var_s2 = (2.0 / n) * (r0**2 + 2.0 * np.sum(w * rk**2, axis=1))
    var_mean = np.maximum((1.0 / n) * (r0 + 2.0 * np.sum(w * rk, axis=1)), 0.0)
    tau2 = 1.0 + 2.0 * np.sum(w * rho[:, 1:lmax + 1] ** 2, axis=1)
    return r0, var_s2, var_mean, tau2, width, resolved


@dataclass(frozen=True)
class VarianceEstimate:
    """Mean and variance of each realisation with autocorrelation-aware intervals.

    Arrays have one entry per realisation. ``variance`` and its bounds are in the
    input unit squared (rad^2 for roll in rad); ``mean`` and ``mean_standard_error``
    in the input unit; ``correlation_time_s`` (tau2 * dt, the integrated squared
    correlation time) and ``window_s`` (Parzen width M * dt) in seconds.
    """

    mean: np.ndarray
    mean_standard_error: np.ndarray
    variance: np.ndarray
    variance_standard_error: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    equivalent_independent_samples: np.ndarray
    correlation_time_s: np.ndarray
    window_s: np.ndarray
    window_resolved: np.ndarray
    n_samples: np.ndarray
    dt: float
    confidence: float
    k_sigma: float
    method: str

    def to_dict(self) -> dict:
        """JSON-safe dict (lists of floats)."""
        out = {}
        for key, value in asdict(self).items():
            out[key] = value.tolist() if isinstance(value, np.ndarray) else value
        return out


def realisation_variance(roll, dt: float, *, confidence: float | None = None, k_sigma: float | None = None,
                         method: str = "normal", window_factor: float = DEFAULT_WINDOW_FACTOR) -> VarianceEstimate:
    """Per-realisation mean, variance and confidence interval of the variance.

    roll: 2-D array (realisation, time) or a list of 1-D records, each of its own
    length (any unit; rad for roll); ``n_samples`` is each record's length. dt: sampling step, s. confidence (default 0.95) or
    k_sigma (half-width in sigmas; the paper's six-sigma interval is k_sigma=3).
    method: "normal" (s^2 +- k sigma) or "chi2" (equivalent-dof chi-square).
    window_factor: Sokal's c in M >= c * tau2(M). See the module docstring.
    """
    records = as_records("roll", roll)
    dt = require_positive("dt", dt, "s")
    conf, k = resolve_confidence(confidence, k_sigma)
    if method not in INTERVAL_METHODS:
        raise StatisticsInputError("method", method, f"one of {INTERVAL_METHODS}",
                                   "Use 'normal' (the paper's k-sigma interval) or 'chi2'.")
    c = require_positive("window_factor", window_factor, "multiples of the correlation time")
    constant = [i for i, r in enumerate(records) if np.ptp(r) == 0.0]
    if constant:
        raise StatisticsInputError("roll", f"constant realisations {constant[:5]}",
                                   "a varying time series",
                                   "A constant record has no variance to estimate; check the simulation.")
    # records of one length are stacked and transformed together (each record keeps its own length)
    m = len(records)
    r0, var_s2, var_mean, tau2, width = (np.empty(m) for _ in range(5))
    resolved, n = np.empty(m, dtype=bool), np.empty(m, dtype=np.int64)
    by_length: dict[int, list[int]] = {}
    for i, r in enumerate(records):
        by_length.setdefault(r.size, []).append(i)
    for size, rows in by_length.items():
        x = np.stack([records[i] for i in rows])
        parts = [_block_sums(x[j:j + BLOCK_ROWS], c) for j in range(0, x.shape[0], BLOCK_ROWS)]
        for target, values in zip((r0, var_s2, var_mean, tau2, width, resolved), zip(*parts)):
            target[rows] = np.concatenate(values)
        n[rows] = size
    s2 = r0 * n / (n - 1)
    se = np.sqrt(var_s2)
    n_eff = 2.0 * s2**2 / var_s2
    if method == "normal":
        lower, upper = s2 - k * se, s2 + k * se
    else:
        lower = s2 * n_eff / stats.chi2.ppf(0.5 + 0.5 * conf, n_eff)
        upper = s2 * n_eff / stats.chi2.ppf(0.5 - 0.5 * conf, n_eff)
    return VarianceEstimate(
        mean=np.array([r.mean() for r in records]), mean_standard_error=np.sqrt(var_mean), variance=s2,
        variance_standard_error=se, lower=lower, upper=upper, equivalent_independent_samples=n_eff,
        correlation_time_s=tau2 * dt, window_s=width * dt, window_resolved=resolved,
        n_samples=n, dt=dt, confidence=conf, k_sigma=k, method=method,
    )


def iid_chi2_variance_interval(roll, confidence: float = 0.95) -> tuple[np.ndarray, np.ndarray]:
    """The textbook iid chi-square interval (N-1 dof) of each realisation's variance.

    Shown for comparison only: it assumes independent samples and badly
    under-covers for a correlated (e.g. narrow-band roll) record.
    Returns (lower, upper), input unit squared.
    """
    x = as_ensemble("roll", roll)
    conf = require_probability("confidence", confidence)
    n = x.shape[1]
    s2 = x.var(axis=1, ddof=1)
    nu = n - 1
    return s2 * nu / stats.chi2.ppf(0.5 + 0.5 * conf, nu), s2 * nu / stats.chi2.ppf(0.5 - 0.5 * conf, nu)
