"""Per-realisation variance intervals under autocorrelation (seasim.statistics.variance_confidence)."""

import numpy as np
import pytest

from seasim.statistics import StatisticsInputError, autocovariance, iid_chi2_variance_interval, realisation_variance
from seasim.statistics.variance_confidence import confidence_of_k_sigma, k_sigma_of_confidence

# 1000 independent realisations: a coverage fraction has binomial sd sqrt(0.95*0.05/1000) = 0.0069;
# 3 sd = 0.021 is the tolerance of a nominal-95 % interval.
BINOMIAL_3SD = 3 * np.sqrt(0.95 * 0.05 / 1000)


def exact_variance_of_sample_variance(ens, n):
    """(2/N) sum_{|k|<N} (1 - |k|/N) R(k)^2 with the exact R of the synthetic spectrum."""
    k = np.arange(n)
    r = ens.autocovariance(k * ens.dt)
    return 2.0 / n * (r[0] ** 2 + 2 * np.sum((1 - k[1:] / n) * r[1:] ** 2))


def test_chi2_interval_covers_true_variance_95_percent(gaussian_1000):
    est = realisation_variance(gaussian_1000.roll, gaussian_1000.dt, confidence=0.95, method="chi2")
    covered = np.mean((est.lower <= gaussian_1000.m0) & (gaussian_1000.m0 <= est.upper))
    assert abs(covered - 0.95) < BINOMIAL_3SD, covered
    assert est.window_resolved.all()


def test_normal_interval_close_to_nominal(gaussian_1000):
    # The symmetric k-sigma interval ignores the skew of s^2 (about 88 equivalent dof here):
    # it under-covers by about 1.5 % (measured 0.933); allowed: 3 binomial sd + 2 % for the skew.
    est = realisation_variance(gaussian_1000.roll, gaussian_1000.dt, confidence=0.95, method="normal")
    covered = np.mean((est.lower <= gaussian_1000.m0) & (gaussian_1000.m0 <= est.upper))
    assert 0.95 - BINOMIAL_3SD - 0.02 < covered < 0.95 + BINOMIAL_3SD, covered


def test_iid_chi_square_badly_under_covers(gaussian_1000):
    # N = 3600 samples but only ~90 independent ones: the iid interval is ~6x too narrow.
    lo, hi = iid_chi2_variance_interval(gaussian_1000.roll, 0.95)
    covered = np.mean((lo <= gaussian_1000.m0) & (gaussian_1000.m0 <= hi))
    assert covered < 0.5, covered


def test_standard_error_matches_spread_and_closed_form(gaussian_1000, gaussian_1000_estimates):
    ens = gaussian_1000
    n = ens.roll.shape[1]
    est = gaussian_1000_estimates
    exact_sd = np.sqrt(exact_variance_of_sample_variance(ens, n))
    spread_sd = np.std(est.variance, ddof=1)
    # sd of 1000 near-Gaussian samples has relative error 1/sqrt(2*999) = 2.2 %; 3.5 sd = 8 %.
    assert spread_sd == pytest.approx(exact_sd, rel=0.08)
    # Mean estimated se vs exact: lag-window truncation and ACF noise bias are a few %; allow 8 %.
    assert np.sqrt(np.mean(est.variance_standard_error**2)) == pytest.approx(exact_sd, rel=0.08)
    # The sample variance is unbiased to well within its standard error of the mean (3.5 x exact_sd/sqrt(1000)).
    assert abs(np.mean(est.variance) - ens.m0) < 3.5 * exact_sd / np.sqrt(1000)


def test_white_noise_has_n_equivalent_samples():
    rng = np.random.default_rng(5)
    x = rng.standard_normal((200, 2000))
    est = realisation_variance(x, 0.1)
    # For iid samples Var[s^2] = 2 sigma^4 / N, so n_eff = N; the windowed ACF-noise sum adds a
    # bias of about +1.5 M / N (M ~ 6 samples here): allow 10 %.
    assert np.median(est.equivalent_independent_samples) == pytest.approx(2000, rel=0.10)
    assert np.median(est.correlation_time_s) == pytest.approx(0.1, rel=0.15)


def test_autocovariance_of_a_sine_is_half_a_squared_cos():
    dt, n, w = 0.1, 20000, 2 * np.pi / 5.0
    t = np.arange(n) * dt
    x = 2.0 * np.sin(w * t)
    r = autocovariance(x)
    k = np.arange(0, 200)
    # biased estimator: (1 - k/N) * (A^2 / 2) cos(w k dt); edge terms of a non-integer period O(1/N).
    np.testing.assert_allclose(r[k], (1 - k / n) * 2.0 * np.cos(w * k * dt), atol=5e-3)


def test_k_sigma_and_confidence_are_inverse():
    assert confidence_of_k_sigma(3.0) == pytest.approx(0.9973, abs=1e-4)  # the paper's six-sigma
    assert k_sigma_of_confidence(0.95) == pytest.approx(1.95996, abs=1e-4)
    x = np.random.default_rng(0).standard_normal((3, 500))
    a = realisation_variance(x, 1.0, k_sigma=3.0, method="normal")
    assert a.confidence == pytest.approx(0.9973, abs=1e-4)
    np.testing.assert_allclose(a.upper - a.variance, 3.0 * a.variance_standard_error)


@pytest.mark.parametrize("kwargs, field", [
    (dict(dt=0.0), "dt"),
    (dict(dt=0.5, confidence=95), "confidence"),
    (dict(dt=0.5, confidence=0.9, k_sigma=2), "confidence / k_sigma"),
    (dict(dt=0.5, method="bootstrap"), "method"),
])
def test_bad_input_names_the_field(kwargs, field):
    x = np.random.default_rng(0).standard_normal((2, 100))
    with pytest.raises(StatisticsInputError) as err:
        realisation_variance(x, **kwargs)
    assert str(err.value).startswith(field)


def test_records_of_unequal_length_keep_their_own_length():
    """A short (capsized) record is estimated on its own samples, exactly as it would be alone."""
    rng = np.random.default_rng(4)
    long, short = rng.standard_normal(400), rng.standard_normal(90)
    both = realisation_variance([long, short, long[:400]], 0.5)
    alone = realisation_variance([short], 0.5)
    assert both.n_samples.tolist() == [400, 90, 400]
    assert both.variance[1] == alone.variance[0] and both.upper[1] == alone.upper[0]
    assert both.variance[1] == pytest.approx(np.var(short, ddof=1), rel=1e-12)


def test_bad_arrays_are_refused():
    with pytest.raises(StatisticsInputError, match="roll"):
        realisation_variance(np.zeros((2, 3, 100)), 0.5)
    x = np.random.default_rng(0).standard_normal((2, 100))
    x[1, 5] = np.nan
    with pytest.raises(StatisticsInputError, match="non-finite"):
        realisation_variance(x, 0.5)
    with pytest.raises(StatisticsInputError, match="constant"):
        realisation_variance(np.ones((2, 100)), 0.5)
