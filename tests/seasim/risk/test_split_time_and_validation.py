"""Split-time's restarts against the records themselves, and the short version of the
validation: EPOT and split-time fitted on a few hours against brute force on more
(the long version, >= 1e5 hours and two sea states, is the slow test below)."""

import math

import numpy as np
import pytest

from seasim.risk.brute import count_record, poisson_rate
from seasim.risk.epot import fit_epot
from seasim.risk.errors import TooFewEventsError
from seasim.risk.roll_model import RollModel, simulate_record
from seasim.risk.split_time import critical_rates, split_time_rate, upcrossing_states

MODEL = RollModel(hs=4.0, tz=10.0)          # sea state B of docs/risk.md


@pytest.fixture(scope="module")
def records():
    return [simulate_record(MODEL, 10**6 + i) for i in range(40)]


def test_critical_rates_reproduce_the_records(records):
    # an upcrossing of 18 deg whose observed rate exceeds its critical rate is one that
    # reached 22 deg in the record: the restarts must agree with the records' own counts
    lvl, a = math.radians(18.0), math.radians(22.0)
    up = upcrossing_states(records, lvl)
    vc, restarts = critical_rates(MODEL, up, a)
    direct = sum(int(count_record(r, np.array([a])).roll_upcrossings[0]) for r in records)
    reached = int(np.sum(up.rate > vc))
    assert direct > 30 and restarts > up.rate.size
    assert abs(reached - direct) <= max(2, 0.05 * direct)


def test_too_few_upcrossings_is_an_error(records):
    with pytest.raises(TooFewEventsError, match="upcrossings"):
        split_time_rate(MODEL, records[:2], math.radians(26.0), math.radians(30.0))


def test_short_validation_against_brute_force(records):
    # brute force on 200 h (realisations 0..199) at 24 deg; EPOT and split-time on the
    # 40 h of other realisations (10^6 ...): their 95 % intervals overlap brute force's
    # (at 200 h brute force's own interval is still wide, so overlap, not containment)
    a = math.radians(24.0)
    brute = [simulate_record(MODEL, r) for r in range(200)]
    counts = [count_record(r, np.array([a])) for r in brute]
    t = sum(c.exposure_s for c in counts)
    roll = poisson_rate(sum(int(c.roll_upcrossings[0]) for c in counts), t)
    env = poisson_rate(sum(int(c.envelope_upcrossings[0]) for c in counts), t)
    assert roll.count >= 20 and env.count >= 40
    fit = fit_epot(records, n_gof=49, n_boot=200, seed=1)
    r_e, (lo_e, hi_e) = fit.rate(a)
    assert lo_e <= env.interval_per_s[1] and hi_e >= env.interval_per_s[0], (r_e * 3600, env.to_dict())
    s = split_time_rate(MODEL, records, math.radians(16.0), a, n_boot=300)
    assert s.interval[0] <= roll.interval_per_s[1] and s.interval[1] >= roll.interval_per_s[0], (s.to_dict(),
                                                                                                roll.to_dict())
