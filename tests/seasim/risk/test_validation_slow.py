"""The long validation (slow): brute force on >= 1e5 simulated hours of the 1-DOF model in
two sea states, EPOT and split-time fitted on disjoint subsamples of 300-500 h (a few
tenths of a per cent of the data), their 95 % intervals checked against brute force at
every angle where its interval is narrow (half-width <= 25 %), and their coverage over
the subsamples.

Runs for hours on two cores (about 25 ms per simulated hour per core, plus the fits):
    python -m pytest tests/seasim/risk/test_validation_slow.py -m slow
The same steps with a progress log: tools/risk_brute_1dof.py, tools/risk_validate_1dof.py.
"""

import math

import numpy as np
import pytest

from seasim.risk.ensemble import brute_force_rates, run_brute_force
from seasim.risk.epot import fit_epot
from seasim.risk.roll_model import RollModel, simulate_record
from seasim.risk.split_time import critical_rates, split_time_rate, upcrossing_states

ANGLES = np.radians(np.arange(4.0, 42.0, 2.0))
N_BRUTE = 100_000          # records of one hour
N_SUB = 8                  # subsamples


@pytest.mark.slow
@pytest.mark.parametrize("hs, tz, level_deg, sub_h", [(4.0, 9.0, 14.0, 500), (4.0, 10.0, 18.0, 300)])
def test_epot_and_split_time_bracket_brute_force(tmp_path, hs, tz, level_deg, sub_h):
    model = RollModel(hs=hs, tz=tz)
    store = run_brute_force(model, ANGLES, N_BRUTE, tmp_path / "brute.h5", workers=2, chunk=500)
    brute = brute_force_rates(store)
    level = math.radians(level_deg)
    narrow = lambda rates: [(a, r) for a, r in zip(ANGLES, rates) if a >= level + math.radians(4.0) and r.count  # noqa: E731
                            and 0.5 * (r.interval_per_hour[1] - r.interval_per_hour[0]) <= 0.25 * r.per_hour]
    env_cmp, roll_cmp = narrow(brute.envelope), narrow(brute.roll)
    assert len(env_cmp) >= 2 and len(roll_cmp) >= 2
    covered = {"epot": [], "split": []}
    for k in range(N_SUB):
        recs = [simulate_record(model, 10**6 + k * sub_h + i) for i in range(sub_h)]
        fit = fit_epot(recs, seed=k)
        for a, r in env_cmp:
            if a >= fit.threshold:
                _, (lo, hi) = fit.rate(a)
                covered["epot"].append(lo <= r.per_s <= hi)
        up = upcrossing_states(recs, level)
        for a, r in roll_cmp:
            s = split_time_rate(model, recs, level, a, upcrossings=up, critical=critical_rates(model, up, a), seed=k)
            covered["split"].append(s.interval[0] <= r.per_s <= s.interval[1])
    for m, c in covered.items():
        # nominal 95 %; 80 % allows for the correlation between angles of one subsample
        assert len(c) >= N_SUB and np.mean(c) >= 0.8, (m, c)
