"""Envelope peaks over threshold (EPOT): the rate at which the roll envelope exceeds an
angle beyond the data, from a generalized Pareto tail of its peaks.

Method (after Campbell, Belenky and Pipiras):

1. the envelope of each record is |phi + i H[phi]| (Hilbert transform,
   ``scipy.signal.hilbert``); for a threshold u, each run of the envelope above u
   gives one peak, its maximum (runs declustering: the peaks of one wave group count
   once);
2. the peaks above u form a Poisson flow of rate lambda_u = N_u / T (T the exposure);
3. their excesses y = peak - u follow a generalized Pareto distribution G (xi, sigma),
   fitted by maximum likelihood (:mod:`seasim.risk.gpd`);
4. the rate of envelope peaks above a > u is lambda_u (1 - G(a - u)): the rate of wave
   groups in which the roll envelope reaches a (at rare angles the rate of envelope
   upcrossings of a, :mod:`seasim.risk.brute`).

Threshold rule (stated, automatic): candidate thresholds are the angles at which
``n_max`` ... ``n_min`` peaks of the lowest candidate remain (``n_candidates`` of them,
equally spaced in the number of peaks); at each, the Anderson-Darling test of the
fitted GPD (p-value by parametric bootstrap, ``n_gof`` refits) tests "the excesses are
GPD"; the threshold is chosen by ForwardStop (Bader, Yan and Zhang 2018): with the
p-values p_1..p_K ordered from the lowest threshold, k = max{k : -(1/k) sum_{i<=k}
log(1 - p_i) <= alpha}; thresholds 1..k are rejected and u_{k+1} is used.
Diagnostics returned with the estimate: the mean excess above each candidate (linear
in u for a GPD tail; its slope xi / (1 - xi)) and the parameter stability (xi and the
modified scale sigma - xi u, constant above a valid threshold) with their asymptotic
standard errors.

Interval: a bootstrap over the records (whole records resampled with replacement,
lambda_u and the GPD refitted, ``n_boot`` times; percentile interval) at the chosen
threshold. Resampling records carries both the fit's uncertainty and the spread of
the peak count between realisations (non-ergodic seas); the threshold choice is not
repeated inside the bootstrap.

Assumptions and where it fails:

* peaks above u are independent and their number Poisson: declustering by runs helps;
  wrong if the process is not stationary within records;
* the tail above u is GPD and stays so up to a: the extrapolation cannot see a change of
  mechanism beyond the data (e.g. a capsize region where the envelope no longer has a
  tail of the same shape); the GPD shape is usually < 0 for roll (a bounded tail), and
  a rate beyond the fitted endpoint u - sigma / xi is 0;
* the envelope is a good amplitude measure for a narrow-band roll only; the Hilbert
  envelope of a roll with wave-frequency content runs above the roll's own peaks, so
  the rate of envelope peaks above a is not the rate of roll upcrossings of a (on the
  validation model of docs/risk.md the latter is 0.6 of it at 22 deg, 0.4 at 28 deg):
  compare EPOT with brute force's envelope upcrossings, and use split-time for the rate
  of roll upcrossings;
* errors instead of a number: :class:`~seasim.risk.errors.TooFewEventsError` with fewer
  than ``n_min`` peaks above the lowest candidate, :class:`~seasim.risk.errors.TailNotParetoError`
  when ForwardStop rejects every candidate (no threshold with a GPD tail).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from seasim.risk.brute import roll_envelope
from seasim.risk.errors import RiskInputError, TailNotParetoError, TooFewEventsError, require_confidence
from seasim.risk.gpd import ad_pvalue, fit_gpd, gpd_sf

__all__ = ["EpotFit", "envelope_peaks", "fit_epot", "fit_epot_envelopes", "epot_rates"]


def _run_maxima(env: np.ndarray, u: float) -> np.ndarray:
    above = env > u
    if not above.any():
        return np.empty(0)
    d = np.diff(above.astype(np.int8))
    starts = list(np.nonzero(d == 1)[0] + 1)
    ends = list(np.nonzero(d == -1)[0] + 1)
    if above[0]:
        starts.insert(0, 0)
    if above[-1]:
        ends.append(env.size)
    idx = np.column_stack([starts, ends]).ravel()
    return np.maximum.reduceat(np.append(env, 0.0), idx)[::2]


def envelope_peaks(envelopes, u: float) -> list[np.ndarray]:
    """Per record, the maxima of the runs of its envelope above u."""
    return [_run_maxima(e, u) for e in envelopes]


@dataclasses.dataclass(frozen=True)
class EpotFit:
    """The fitted tail and its diagnostics (angles in rad, rates per second)."""

    threshold: float
    n_peaks: int
    exposure_s: float
    xi: float
    sigma: float
    candidates: np.ndarray
    p_values: np.ndarray
    xi_candidates: np.ndarray
    xi_se: np.ndarray
    modified_scale: np.ndarray
    modified_scale_se: np.ndarray
    mean_excess: np.ndarray
    boot: np.ndarray          # (n_boot, 3): lambda_u [1/s], xi, sigma
    confidence: float

    @property
    def rate_threshold(self) -> float:
        return self.n_peaks / self.exposure_s

    def rate(self, angle: float) -> tuple[float, tuple[float, float]]:
        """(rate per s of envelope peaks above angle, its interval)."""
        a = float(angle)
        if a < self.threshold:
            raise RiskInputError("angle", math.degrees(a), f"an angle >= the threshold "
                                 f"{math.degrees(self.threshold):.2f} deg", "Use brute force below the threshold.")
        y = a - self.threshold
        r = self.rate_threshold * float(gpd_sf(y, self.xi, self.sigma))
        b = np.array([lam * float(gpd_sf(y, x, s)) for lam, x, s in self.boot])
        q = 0.5 * (1.0 - self.confidence)
        return r, (float(np.quantile(b, q)), float(np.quantile(b, 1.0 - q)))

    def to_dict(self) -> dict:
        return {"threshold_deg": math.degrees(self.threshold), "n_peaks": self.n_peaks,
                "exposure_h": self.exposure_s / 3600.0, "xi": self.xi, "sigma_deg": math.degrees(self.sigma),
                "rule": "ForwardStop over Anderson-Darling p-values (parametric bootstrap)",
                "interval": "bootstrap over records, percentile",
                "diagnostics": {"candidates_deg": np.degrees(self.candidates).tolist(),
                                "p_values": self.p_values.tolist(), "xi": self.xi_candidates.tolist(),
                                "xi_se": self.xi_se.tolist(),
                                "modified_scale_deg": np.degrees(self.modified_scale).tolist(),
                                "modified_scale_se_deg": np.degrees(self.modified_scale_se).tolist(),
                                "mean_excess_deg": np.degrees(self.mean_excess).tolist()}}


def _forward_stop(p: np.ndarray, alpha: float) -> int:
    """Number k of the lowest thresholds rejected (0 .. K)."""
    stat = np.cumsum(-np.log1p(-np.minimum(p, 1.0 - 1e-12))) / np.arange(1, p.size + 1)
    ok = np.nonzero(stat <= alpha)[0]
    return 0 if ok.size == 0 else int(ok[-1] + 1)


def fit_epot(records, *, n_min: int = 50, n_max: int = 1000, n_candidates: int = 8, alpha: float = 0.05,
             n_gof: int = 99, n_boot: int = 200, confidence: float = 0.95, seed: int = 0) -> EpotFit:
    """Fit EPOT to roll records (objects with ``phi`` and ``exposure_s``)."""
    records = list(records)
    if not records:
        raise RiskInputError("records", 0, "at least one roll record", "Simulate an ensemble first.")
    envs = [roll_envelope(r.phi) if r.phi.size > 8 else np.abs(r.phi) for r in records]
    exposure = np.array([r.exposure_s for r in records], dtype=float)
    return fit_epot_envelopes(envs, exposure, n_min=n_min, n_max=n_max, n_candidates=n_candidates, alpha=alpha,
                              n_gof=n_gof, n_boot=n_boot, confidence=confidence, seed=seed)


def fit_epot_envelopes(envs, exposure, *, n_min: int = 50, n_max: int = 1000, n_candidates: int = 8,
                       alpha: float = 0.05, n_gof: int = 99, n_boot: int = 200, confidence: float = 0.95,
                       seed: int = 0) -> EpotFit:
    """Fit EPOT to envelopes (one array per record, rad) with their exposures (s)."""
    conf = require_confidence(confidence)
    envs = [np.asarray(e, dtype=float) for e in envs]
    exposure = np.asarray(exposure, dtype=float)
    if len(envs) == 0 or exposure.shape != (len(envs),):
        raise RiskInputError("exposure", exposure.shape, f"one exposure per envelope ({len(envs)})",
                             "Give the exposure of each record.")
    total = float(exposure.sum())
    # candidate thresholds: where n_max .. n_min peaks remain among the run maxima above a low level
    base = float(np.median(np.concatenate(envs)))
    peaks_base = np.sort(np.concatenate(envelope_peaks(envs, base)))[::-1]
    if peaks_base.size < n_min + 1:
        raise TooFewEventsError("records", f"{peaks_base.size} envelope peaks", f"at least {n_min + 1} peaks",
                                "Simulate more hours: the tail fit needs enough peaks above its threshold.")
    counts = np.unique(np.linspace(min(n_max, peaks_base.size - 1), n_min, n_candidates).astype(int))[::-1]
    cand = np.array([0.5 * (peaks_base[k] + peaks_base[k - 1]) for k in counts])
    rng = np.random.default_rng(seed)
    p, xis, xse, ms, mse, me, fits = [], [], [], [], [], [], []
    for u in cand:
        y = np.concatenate(envelope_peaks(envs, u)) - u
        y = y[y > 0]
        if y.size < n_min:
            raise TooFewEventsError("records", f"{y.size} peaks above {math.degrees(u):.2f} deg",
                                    f"at least {n_min}", "Simulate more hours.")
        xi, sg = fit_gpd(y)
        fits.append((y.size, xi, sg))
        p.append(ad_pvalue(y, xi, sg, n_gof, rng))
        n = y.size
        xis.append(xi)
        xse.append((1.0 + xi) / math.sqrt(n) if xi > -0.5 else math.nan)
        ms.append(sg - xi * u)
        v_s, c_sx, v_x = 2.0 * sg * sg * (1.0 + xi) / n, sg * (1.0 + xi) / n, (1.0 + xi) ** 2 / n
        mse.append(math.sqrt(max(v_s - 2.0 * u * c_sx + u * u * v_x, 0.0)) if xi > -0.5 else math.nan)
        me.append(float(y.mean()))
    p = np.array(p)
    k = _forward_stop(p, alpha)
    if k >= cand.size:
        raise TailNotParetoError("threshold", [round(math.degrees(c), 3) for c in cand],
                                 "a candidate threshold whose excesses pass the Anderson-Darling GPD test "
                                 f"(ForwardStop, alpha = {alpha})",
                                 "The tail is not Pareto at any candidate: simulate more hours so that higher "
                                 "thresholds keep enough peaks, or use split-time.")
    u = float(cand[k])
    n_u, xi, sg = fits[k]
    boot = np.empty((int(n_boot), 3))
    idx = np.arange(len(envs))
    for b in range(int(n_boot)):
        pick = rng.choice(idx, size=idx.size, replace=True)
        y = np.concatenate([_run_maxima(envs[i], u) for i in pick]) - u
        y = y[y > 0]
        t = float(exposure[pick].sum())
        if y.size < 3 or t <= 0:
            boot[b] = (0.0, xi, sg)
            continue
        bx, bs = fit_gpd(y)
        boot[b] = (y.size / t, bx, bs)
    return EpotFit(u, int(n_u), total, float(xi), float(sg), cand, p, np.array(xis), np.array(xse), np.array(ms),
                   np.array(mse), np.array(me), boot, conf)


def epot_rates(fit: EpotFit, angles) -> list[dict]:
    """Rate per s and per hour with interval at each angle >= the threshold."""
    out = []
    for a in np.atleast_1d(np.asarray(angles, dtype=float)):
        r, (lo, hi) = fit.rate(a)
        out.append({"angle_deg": math.degrees(a), "rate_per_s": r, "interval_per_s": [lo, hi],
                    "rate_per_hour": 3600 * r, "interval_per_hour": [3600 * lo, 3600 * hi]})
    return out
