"""EPOT on synthetic envelopes with a known tail, its threshold rule and its errors."""

import numpy as np
import pytest
from scipy import stats

from seasim.risk.epot import _forward_stop, fit_epot_envelopes
from seasim.risk.errors import TailNotParetoError, TooFewEventsError


def _bumps(heights, width=20):
    """An envelope made of separate bumps of the given heights (one run per bump above 0)."""
    shape = np.sin(np.linspace(0, np.pi, width)) ** 2
    return np.concatenate([np.concatenate([h * shape, [0.0]]) for h in heights])


def test_rate_extrapolated_from_a_known_gpd_tail():
    # bump heights exceed 1 by a GPD(xi=-0.2, sigma=0.3) excess: P(height > a) is known
    rng = np.random.default_rng(1)
    n_rec, per = 40, 100
    xi, sg = -0.2, 0.3
    envs = [_bumps(1.0 + stats.genpareto.rvs(xi, scale=sg, size=per, random_state=rng)) for _ in range(n_rec)]
    expo = np.full(n_rec, 3600.0)
    fit = fit_epot_envelopes(envs, expo, n_gof=49, n_boot=200, seed=2)
    a = 2.2                      # beyond the largest threshold candidate, P ~ 4e-3
    true = n_rec * per * stats.genpareto.sf(a - 1.0, xi, scale=sg) / expo.sum()
    est, (lo, hi) = fit.rate(a)
    assert lo <= true <= hi
    assert fit.p_values.size == fit.candidates.size and np.all(np.diff(fit.candidates) > 0)


def test_too_few_peaks_is_an_error():
    envs = [_bumps(np.linspace(1, 2, 10))]
    with pytest.raises(TooFewEventsError, match="peaks"):
        fit_epot_envelopes(envs, [3600.0])


def test_a_tail_that_is_pareto_nowhere_is_refused():
    rng = np.random.default_rng(4)
    # a bulk and a separate cluster of fewer than n_min large peaks: above every candidate
    # threshold the excesses are bimodal, which no (monotone-density) GPD is
    h = np.concatenate([rng.uniform(1.0, 1.2, 1500), rng.uniform(1.3, 1.32, 45)])
    rng.shuffle(h)
    with pytest.raises(TailNotParetoError, match="Anderson-Darling"):
        fit_epot_envelopes([_bumps(h)], [7200.0], n_gof=49, n_boot=10)


def test_forward_stop():
    assert _forward_stop(np.array([0.5, 0.6, 0.4]), 0.05) == 0
    assert _forward_stop(np.array([0.001, 0.002, 0.5, 0.7]), 0.05) == 2
    assert _forward_stop(np.array([0.001, 0.001]), 0.05) == 2
