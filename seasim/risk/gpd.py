"""The generalized Pareto distribution of excesses: maximum-likelihood fit and the
Anderson-Darling goodness-of-fit test with a parametric-bootstrap p-value.

G(y) = 1 - (1 + xi y / sigma)^(-1/xi) for y >= 0 (xi = 0: 1 - exp(-y / sigma)); the
parametrisation of ``scipy.stats.genpareto`` (shape c = xi, loc 0, scale sigma), which
evaluates it. The fit maximises the likelihood through Grimshaw's reduction to one
parameter theta = xi / sigma: for fixed theta the likelihood is maximised by
xi(theta) = mean(log(1 + theta y)), leaving a profile log-likelihood of theta alone
(-n log(xi / theta) - n - n xi), searched on a grid and refined by Brent's method.
The same maximum as ``genpareto.fit(y, floc=0)`` (tested), about 30 times faster, which
the bootstrap needs. Shapes are restricted to xi >= -1 (below it the likelihood is
unbounded at the largest excess).
"""

from __future__ import annotations

import numpy as np
from scipy import optimize, stats

__all__ = ["fit_gpd", "gpd_sf", "anderson_darling", "ad_pvalue"]


def _profile(theta: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    s = np.log1p(np.multiply.outer(theta, y)).mean(axis=-1)
    with np.errstate(divide="ignore", invalid="ignore"):
        ll = -np.log(s / theta) - 1.0 - s
    ll = np.where(np.abs(theta) < 1e-12, -np.log(y.mean()) - 1.0, ll)
    ll = np.where(np.isfinite(ll) & (s >= -1.0), ll, -np.inf)
    return ll, s


def fit_gpd(y) -> tuple[float, float]:
    """(xi, sigma) maximising the likelihood of the excesses y > 0."""
    y = np.asarray(y, dtype=float)
    m, top = float(y.mean()), float(y.max())
    lo = -(1.0 - 1e-9) / top
    grid = np.concatenate([np.linspace(lo, -1e-8 / m, 120), np.geomspace(1e-8 / m, 60.0 / m, 120)])
    ll, _ = _profile(grid, y)
    j = int(np.argmax(ll))
    a, b = grid[max(j - 1, 0)], grid[min(j + 1, grid.size - 1)]
    if b > a:
        res = optimize.minimize_scalar(lambda t: -_profile(np.array([t]), y)[0][0], bounds=(a, b), method="bounded",
                                       options={"xatol": 1e-10 / m})
        theta = res.x if -res.fun >= ll[j] else grid[j]
    else:
        theta = grid[j]
    if abs(theta) < 1e-12 / m:
        return 0.0, m
    xi = float(np.log1p(theta * y).mean())
    return xi, float(xi / theta)


def gpd_sf(y, xi: float, sigma: float):
    """P(excess > y) = 1 - G(y)."""
    return stats.genpareto.sf(y, xi, loc=0.0, scale=sigma)


def anderson_darling(y, xi: float, sigma: float) -> float:
    z = np.sort(np.clip(stats.genpareto.cdf(y, xi, loc=0.0, scale=sigma), 1e-300, 1.0 - 1e-16))
    n = z.size
    i = np.arange(1, n + 1)
    return float(-n - np.mean((2 * i - 1) * (np.log(z) + np.log1p(-z[::-1]))))


def ad_pvalue(y, xi: float, sigma: float, n_boot: int, rng: np.random.Generator) -> float:
    """P-value of the Anderson-Darling statistic of the fitted GPD (parameters estimated):
    its null distribution by refitting ``n_boot`` samples drawn from the fitted GPD."""
    y = np.asarray(y, dtype=float)
    a_obs = anderson_darling(y, xi, sigma)
    exceed = 0
    for _ in range(int(n_boot)):
        s = stats.genpareto.rvs(xi, loc=0.0, scale=sigma, size=y.size, random_state=rng)
        s = s[s > 0]
        if s.size < 3:
            continue
        x2, s2 = fit_gpd(s)
        if anderson_darling(s, x2, s2) >= a_obs:
            exceed += 1
    return (exceed + 1) / (int(n_boot) + 1)

