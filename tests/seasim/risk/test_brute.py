"""Brute-force rates: Garwood's interval (exact values and coverage), exposure ending at
capsize, counting conventions, the HDF5 store's resume."""

import math

import numpy as np
import pytest
from scipy import stats

from seasim.risk.brute import count_record, dispersion_index, garwood_interval, poisson_rate, upcrossings_of_abs
from seasim.risk.errors import RiskInputError
from seasim.risk.roll_model import RollRecord


def test_garwood_known_values():
    # tabulated exact Poisson limits (e.g. Gehrels 1986; chi-square identities)
    assert garwood_interval(0) == (0.0, pytest.approx(3.6889, abs=1e-4))
    lo, hi = garwood_interval(10)
    assert lo == pytest.approx(4.7954, abs=1e-4) and hi == pytest.approx(18.3904, abs=1e-4)


@pytest.mark.parametrize("mean", [0.7, 3.0, 12.0, 40.0])
def test_garwood_coverage_is_at_least_nominal(mean):
    # exact coverage by summing the Poisson pmf over the counts whose interval holds the mean
    ks = np.arange(0, int(mean + 20 * math.sqrt(mean) + 30))
    cover = sum(stats.poisson.pmf(k, mean) for k in ks if garwood_interval(int(k))[0] <= mean <= garwood_interval(int(k))[1])
    assert 0.95 <= cover < 0.995


def test_poisson_rate_units_and_errors():
    r = poisson_rate(7, 7200.0)
    assert r.per_hour == pytest.approx(3.5) and r.interval_per_hour[0] < 3.5 < r.interval_per_hour[1]
    with pytest.raises(RiskInputError, match="exposure_s"):
        poisson_rate(1, 0.0)
    with pytest.raises(RiskInputError, match="confidence"):
        garwood_interval(1, 1.5)


def test_upcrossings_of_abs_count_both_sides():
    t = np.linspace(0, 10 * 2 * np.pi, 20001)
    x = 2.0 * np.sin(t)
    assert upcrossings_of_abs(x, 1.0).size == 20       # ten cycles, each side once
    assert upcrossings_of_abs(x, 2.5).size == 0


def test_capsized_record_is_exposed_to_its_capsize_time():
    phi = np.concatenate([0.1 * np.sin(np.linspace(0, 50, 501)), [0.9]])
    rec = RollRecord(0, 0.1, phi, np.zeros_like(phi), capsize_s=50.1, t0_s=0.0)
    c = count_record(rec, np.array([0.05, 0.5]))
    assert c.capsized and c.exposure_s == pytest.approx(50.1)
    assert c.roll_upcrossings[1] == 1
    done = RollRecord(0, 0.1, phi[:-1], np.zeros(501), capsize_s=math.nan, t0_s=0.0)
    assert done.exposure_s == pytest.approx(50.0) and not count_record(done, np.array([0.05])).capsized


def test_dispersion_index_of_poisson_counts_is_one():
    rng = np.random.default_rng(3)
    n = rng.poisson(5.0, 4000)
    assert dispersion_index(n, np.ones(n.size)) == pytest.approx(1.0, abs=0.08)
    clustered = 3 * rng.poisson(5.0 / 3, 4000)
    assert dispersion_index(clustered, np.ones(n.size)) == pytest.approx(3.0, abs=0.3)


def test_capsized_realisations_in_the_rates_and_survival(tmp_path):
    # two of four records capsize: capsize rate 2 / exposure; survival within the record
    from seasim.risk.ensemble import brute_force_rates
    from seasim.risk.store import CaseStore

    store = CaseStore(tmp_path / "c.h5", {"record_s": 100.0, "dt": 1.0}, np.array([0.1]))
    store.write(0, {"exposure_s": np.array([100.0, 30.0, 100.0, 70.0]), "capsized": np.array([0, 1, 0, 1], bool),
                    "capsized_in_transient": np.zeros(4, bool), "max_roll_rad": np.ones(4),
                    "roll_upcrossings": np.ones((4, 1), int), "envelope_upcrossings": np.ones((4, 1), int)})
    b = brute_force_rates(store)
    assert b.capsize.count == 2 and b.capsize.per_s == pytest.approx(2 / 300.0)
    assert b.capsize_within_record.probability == pytest.approx(0.5)
    assert b.roll[0].per_s == pytest.approx(4 / 300.0)
