"""The split-time method: the rate of reaching a large roll angle a as the rate of
upcrossing an intermediate angle phi_i (from the ensemble) times the probability that
an upcrossing goes on to a (from restarts).

After Belenky et al.:

1. non-rare part: the upcrossings of |phi| through phi_i in the records, each taken at
   the last sample before it (time t_j, side s_j = sign(phi), |phi_j| < phi_i, rate
   d|phi|/dt = v_j > 0): the restart state is then exactly a state of the record, not an
   interpolation, and a restart with the observed rate reproduces the record;
   lambda_i = N_i / T;
2. rare part: at each upcrossing the model is restarted from the ship's state at t_j
   with the wave continuing as in the realisation and the roll rate perturbed, s_j v;
   bisection on v gives the critical rate v_c,j, the smallest rate at which the
   excursion reaches a before |phi| falls back below |phi_j| (or within one natural
   period); v_c = inf if no rate up to ``max_rate_factor`` times the free-oscillation
   estimate reaches a;
3. P(reach a | upcrossing) = P(v > v_c), two ways (``probability``):
   "metric" (default): the metric y_j = v_j - v_c,j of each upcrossing (> 0: it reached
   a); a generalized Pareto tail is fitted to the largest ``tail_fraction`` of the y_j
   (at least 30) and P(y > 0) read from it (the count where y > 0 is inside the data);
   "rayleigh": the rates v_j follow a Rayleigh distribution F (Rice: exact for a
   Gaussian roll), fitted by maximum likelihood (sigma^2 = sum v_j^2 / 2N), and
   P = mean_j (1 - F(v_c,j)), which treats v_j as independent of v_c,j;
4. rate = lambda_i P.

Interval: bootstrap over the records (resampled with replacement: lambda_i, the
Rayleigh fit and the mean over the resampled upcrossings recomputed; percentile).

Assumptions and where it fails:

* "rayleigh" assumes the rate at upcrossing independent of the wave state that sets
  v_c, and Rayleigh at the restart sample (up to dt before the crossing); on the
  validation model (docs/risk.md) it overestimates the rate 3 times at 24 deg and 15
  times at 28 deg, and the Kolmogorov-Smirnov p-value of its fit (returned) is < 1e-3
  there: "metric", keeping each pair (v_j, v_c,j), is the default;
* "metric" assumes the upper tail of y is GPD down to y = 0 (the same extrapolation as
  EPOT, in a better-behaved variable);
* phi_i must be high enough that upcrossings are independent events and the restart
  (one excursion) sees the whole way to a, and low enough to give many upcrossings:
  :class:`~seasim.risk.errors.TooFewEventsError` below ``n_min`` upcrossings;
* the restart window is one excursion: a reaching a only after several growing
  half-cycles (parametric roll building up) is missed, so the method is for an angle
  reached within an excursion from phi_i.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from scipy import stats

from seasim.risk.errors import RiskInputError, TooFewEventsError, require_confidence
from seasim.risk.gpd import fit_gpd, gpd_sf
from seasim.risk.roll_model import RollModel, restart_max_roll

__all__ = ["Upcrossings", "upcrossing_states", "critical_rates", "SplitTime", "split_time_rate"]


@dataclasses.dataclass(frozen=True)
class Upcrossings:
    """Upcrossings of |phi| through ``level`` in records, each at the last sample before
    it (the restart state, exactly as integrated): record index, time in the
    realisation's clock [s], side (+1/-1), rate d|phi|/dt [rad/s] and |phi| < level."""

    level: float
    record: np.ndarray
    realisation: np.ndarray
    time_s: np.ndarray
    side: np.ndarray
    rate: np.ndarray
    exposure_s: np.ndarray   # per record
    start: np.ndarray        # |phi| at the restart sample, rad


def upcrossing_states(records, level: float) -> Upcrossings:
    rec_i, real, t, side, rate, start = [], [], [], [], [], []
    for i, r in enumerate(records):
        a = np.abs(r.phi)
        k = np.nonzero((a[:-1] < level) & (a[1:] >= level))[0]
        s = np.sign(r.phi[k + 1])
        v = s * r.rate[k]
        ok = (v > 0) & (np.sign(r.phi[k]) == s)
        rec_i.append(np.full(ok.sum(), i))
        real.append(np.full(ok.sum(), r.realisation))
        t.append(r.t0_s + k[ok] * r.dt)
        side.append(s[ok])
        rate.append(v[ok])
        start.append(a[k[ok]])
    cat = (lambda x: np.concatenate(x) if x else np.empty(0))
    return Upcrossings(float(level), cat(rec_i).astype(int), cat(real).astype(int), cat(t), cat(side), cat(rate),
                       np.array([r.exposure_s for r in records], dtype=float), cat(start))


def critical_rates(model: RollModel, up: Upcrossings, angle: float, *, max_rate_factor: float = 8.0,
                   tolerance: float = 1e-3) -> tuple[np.ndarray, int]:
    """(v_c per upcrossing [rad/s], number of restarts run) for reaching ``angle``."""
    a, lvl = float(angle), up.level
    if not a > lvl:
        raise RiskInputError("angle", math.degrees(a), f"> the intermediate angle {math.degrees(lvl):.2f} deg",
                             "Choose an intermediate angle below the angle of interest.")
    free = model.omega0 * math.sqrt(a * a - lvl * lvl)
    out = np.empty(up.rate.size)
    restarts = 0
    args_cache: dict[int, dict] = {}
    for j in range(up.rate.size):
        r = int(up.realisation[j])
        if r not in args_cache:
            args_cache.clear()
            args_cache[r] = model.kernel_arguments(r)
        args = args_cache[r]
        s = float(up.side[j])

        p0 = float(up.start[j])

        def reaches(v):
            return restart_max_roll(model, args, float(up.time_s[j]), s * p0, s * v, stop_angle=a,
                                    return_angle=p0 * (1.0 - 1e-12), max_s=model.natural_period) > a

        lo, hi = 0.0, max(free, float(up.rate[j]))
        restarts += 1
        while not reaches(hi):
            lo = hi
            hi *= 2.0
            restarts += 1
            if hi > max_rate_factor * free:
                hi = math.inf
                break
        if not math.isfinite(hi):
            out[j] = math.inf
            continue
        while hi - lo > tolerance * hi:
            mid = 0.5 * (lo + hi)
            restarts += 1
            if reaches(mid):
                hi = mid
            else:
                lo = mid
        out[j] = hi
    return out, restarts


@dataclasses.dataclass(frozen=True)
class SplitTime:
    """Split-time estimate at one angle (rates per second)."""

    angle: float
    level: float
    n_upcrossings: int
    exposure_s: float
    rate_level: float
    sigma_rate: float
    probability: float
    rate: float
    interval: tuple[float, float]
    restarts: int
    observed_reaching: int
    rayleigh_ks_pvalue: float
    confidence: float
    probability_model: str

    def to_dict(self) -> dict:
        return {"angle_deg": math.degrees(self.angle), "intermediate_deg": math.degrees(self.level),
                "upcrossings": self.n_upcrossings, "exposure_h": self.exposure_s / 3600.0,
                "rate_intermediate_per_hour": 3600 * self.rate_level, "rayleigh_sigma_deg_s":
                math.degrees(self.sigma_rate), "probability_after_upcrossing": self.probability,
                "rate_per_s": self.rate, "interval_per_s": list(self.interval), "rate_per_hour": 3600 * self.rate,
                "interval_per_hour": [3600 * self.interval[0], 3600 * self.interval[1]],
                "restarts": self.restarts, "upcrossings_reaching_in_sample": self.observed_reaching,
                "rayleigh_ks_pvalue": self.rayleigh_ks_pvalue, "confidence": self.confidence,
                "probability_model": self.probability_model,
                "interval_method": "bootstrap over records, percentile"}


def _probability(v: np.ndarray, vc: np.ndarray) -> tuple[float, float]:
    s2 = float(np.sum(v * v) / (2.0 * v.size))
    with np.errstate(over="ignore"):
        p = np.where(np.isfinite(vc), np.exp(-vc * vc / (2.0 * s2)), 0.0)
    return float(p.mean()), math.sqrt(s2)


def _probability_metric(v: np.ndarray, vc: np.ndarray, tail_fraction: float) -> tuple[float, float]:
    y = np.where(np.isfinite(vc), v - vc, -np.inf)
    n = y.size
    k = max(int(round(tail_fraction * n)), 30)
    if k >= n:
        return float(np.mean(y > 0)), math.nan
    ys = np.sort(y)[::-1]
    u = 0.5 * (ys[k - 1] + ys[k])
    if u >= 0.0:                      # the tail reaches zero inside the data: count
        return float(np.mean(y > 0)), u
    xi, sg = fit_gpd(ys[:k] - u)
    return k / n * float(gpd_sf(-u, xi, sg)), u


def split_time_rate(model: RollModel, records, level: float, angle: float, *, n_min: int = 100,
                    n_boot: int = 500, confidence: float = 0.95, seed: int = 0, upcrossings: Upcrossings | None = None,
                    critical: tuple[np.ndarray, int] | None = None, probability: str = "metric",
                    tail_fraction: float = 0.1) -> SplitTime:
    """Split-time rate of reaching ``angle`` from upcrossings of ``level`` in ``records``;
    ``probability``: "metric" (GPD tail of v - v_c) or "rayleigh" (module docstring)."""
    if probability not in ("metric", "rayleigh"):
        raise RiskInputError("probability", probability, "'metric' or 'rayleigh'", "Use 'metric'.")
    prob = ((lambda v, vc: _probability_metric(v, vc, tail_fraction)) if probability == "metric"
            else _probability)
    conf = require_confidence(confidence)
    records = list(records)
    up = upcrossings if upcrossings is not None else upcrossing_states(records, level)
    if up.rate.size < n_min:
        raise TooFewEventsError("records", f"{up.rate.size} upcrossings of {math.degrees(level):.2f} deg",
                                f"at least {n_min}", "Lower the intermediate angle or simulate more hours.")
    vc, restarts = critical if critical is not None else critical_rates(model, up, angle)
    total = float(up.exposure_s.sum())
    p, _ = prob(up.rate, vc)
    sigma = math.sqrt(float(np.sum(up.rate ** 2) / (2.0 * up.rate.size)))
    ks = float(stats.kstest(up.rate, stats.rayleigh(scale=sigma).cdf).pvalue)
    rng = np.random.default_rng(seed)
    n_rec = up.exposure_s.size
    by_rec = [np.nonzero(up.record == i)[0] for i in range(n_rec)]
    boot = np.empty(int(n_boot))
    for b in range(int(n_boot)):
        pick = rng.integers(0, n_rec, n_rec)
        idx = np.concatenate([by_rec[i] for i in pick])
        t = float(up.exposure_s[pick].sum())
        if idx.size == 0 or t <= 0:
            boot[b] = 0.0
            continue
        pb, _ = prob(up.rate[idx], vc[idx])
        boot[b] = idx.size / t * pb
    q = 0.5 * (1.0 - conf)
    return SplitTime(float(angle), float(level), int(up.rate.size), total, up.rate.size / total, sigma, p,
                     up.rate.size / total * p, (float(np.quantile(boot, q)), float(np.quantile(boot, 1 - q))),
                     int(restarts), int(np.sum(up.rate > vc)), ks, conf, probability)
