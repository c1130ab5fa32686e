"""Long-term rate of |roll| upcrossings of an angle over the IACS Rec. 34 table for the
1-DOF model of a model file, brute force in each cell (seasim.risk.sweep):

    nice python tools/risk_sweep_1dof.py MODEL.toml ANGLE_DEG HOURS_PER_CELL [MIN_PROBABILITY]
"""
import dataclasses
import json
import math
import sys
import time

import numpy as np

from seasim.risk.assess import load_model
from seasim.risk.brute import count_record, poisson_rate
from seasim.risk.roll_model import simulate_record
from seasim.risk.sweep import sea_state_sweep


def main(argv):
    base = load_model(argv[0])
    a = math.radians(float(argv[1]))
    hours = int(argv[2])
    pmin = float(argv[3]) if len(argv) > 3 else 1e-2
    t0 = time.time()

    def rate_of(hs, tz):
        m = dataclasses.replace(base, hs=hs, tz=tz)
        n = sum(int(count_record(simulate_record(m, r), np.array([a])).roll_upcrossings[0]) for r in range(hours))
        r = poisson_rate(n, hours * m.record_s)
        return r.per_hour, *r.interval_per_hour

    res = sea_state_sweep(rate_of, min_probability=pmin)
    d = res.to_dict()
    d["compute_s"] = time.time() - t0
    d["angle_deg"], d["hours_per_cell"] = float(argv[1]), hours
    print(json.dumps({k: v for k, v in d.items() if k != "cells"}, indent=1))


if __name__ == "__main__":
    main(sys.argv[1:])
