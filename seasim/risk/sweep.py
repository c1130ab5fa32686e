"""Sea-state sweep: a long-term rate per hour over the IACS Rec. 34 North Atlantic
scatter table (``spectra.north_atlantic_scatter``), for one loading condition, speed
and heading.

    lambda_LT = sum_ij p_ij lambda(H_s,i, T_z,j)

p_ij the probability of the cell, lambda the short-term rate in that sea state from
any method (a callable returning (rate, low, high) per hour). Cells with
p_ij < ``min_probability`` are left out and their total probability reported (their
contribution is at most that total times the largest rate of the cells computed, a
bound that is returned too). The interval is the sum of the cells' bounds weighted by
p_ij: a conservative envelope (it covers at least the joint confidence of the cells'
intervals taken together by Bonferroni's inequality only if each is at level
1 - alpha / n_cells; at the cells' own level it is an indication, not a 95 % interval).

Assumptions: the short-term rates are per hour of exposure in each sea state and the
ship's exposure to the sea states follows the table (no avoidance of heavy weather);
the speed and heading are the same in every cell.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from seasim.risk.errors import RiskInputError

__all__ = ["SweepResult", "sea_state_sweep"]


@dataclasses.dataclass(frozen=True)
class SweepResult:
    hs: np.ndarray
    tz: np.ndarray
    probability: np.ndarray
    rate: np.ndarray          # per hour, NaN where not computed
    low: np.ndarray
    high: np.ndarray
    long_term: float
    long_term_bounds: tuple[float, float]
    left_out_probability: float
    left_out_bound: float

    def to_dict(self) -> dict:
        cells = [{"hs_m": float(self.hs[i]), "tz_s": float(self.tz[j]), "probability": float(self.probability[i, j]),
                  "rate_per_hour": float(self.rate[i, j]), "interval_per_hour": [float(self.low[i, j]),
                                                                                 float(self.high[i, j])]}
                 for i, j in zip(*np.nonzero(np.isfinite(self.rate)))]
        return {"long_term_rate_per_hour": self.long_term, "bounds_per_hour": list(self.long_term_bounds),
                "left_out_probability": self.left_out_probability, "left_out_bound_per_hour": self.left_out_bound,
                "cells": cells, "table": "IACS Rec. 34 North Atlantic"}


def sea_state_sweep(rate_of, *, min_probability: float = 1e-3, table=None) -> SweepResult:
    """``rate_of(hs, tz) -> (rate, low, high)`` per hour, called for each retained cell."""
    import spectra

    if not (isinstance(min_probability, (int, float)) and 0.0 <= min_probability < 1.0):
        raise RiskInputError("min_probability", min_probability, "a probability in [0, 1)", "Use 1e-3.")
    t = spectra.north_atlantic_scatter() if table is None else table
    p = np.asarray(t.probability, dtype=float)
    p = p / p.sum()
    rate, low, high = (np.full(p.shape, np.nan) for _ in range(3))
    keep = p >= min_probability
    for i, j in zip(*np.nonzero(keep)):
        r, lo, hi = rate_of(float(t.hs[i]), float(t.tz[j]))
        rate[i, j], low[i, j], high[i, j] = r, lo, hi
    lt = float(np.nansum(p * rate))
    bounds = (float(np.nansum(p * low)), float(np.nansum(p * high)))
    left = float(p[~keep].sum())
    return SweepResult(np.asarray(t.hs), np.asarray(t.tz), p, rate, low, high, lt, bounds, left,
                       left * float(np.nanmax(high)) if np.any(keep) else float("nan"))
