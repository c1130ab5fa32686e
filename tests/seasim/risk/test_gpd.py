"""The GPD fit against scipy's, and the goodness-of-fit test's power and size."""

import numpy as np
import pytest
from scipy import stats

from seasim.risk.gpd import ad_pvalue, fit_gpd


@pytest.mark.parametrize("xi", [-0.3, -0.1, 0.0, 0.25])
def test_fit_reaches_scipys_maximum(xi):
    y = stats.genpareto.rvs(xi, scale=0.05, size=400, random_state=11)
    a, s = fit_gpd(y)
    c, _, sc = stats.genpareto.fit(y, floc=0)
    ll = lambda k, v: stats.genpareto.logpdf(y, k, scale=v).sum()  # noqa: E731
    assert ll(a, s) >= ll(c, sc) - 1e-6
    assert a == pytest.approx(c, abs=2e-3) and s == pytest.approx(sc, rel=2e-3)


def test_ad_test_accepts_gpd_and_rejects_a_two_hump_sample():
    rng = np.random.default_rng(5)
    y = stats.genpareto.rvs(-0.2, scale=1.0, size=300, random_state=rng)
    assert ad_pvalue(y, *fit_gpd(y), 99, rng) > 0.05
    bad = np.concatenate([rng.uniform(0.0, 0.1, 150), rng.uniform(1.0, 1.1, 150)])
    assert ad_pvalue(bad, *fit_gpd(bad), 99, rng) <= 0.02
