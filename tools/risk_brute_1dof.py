"""Brute-force ensemble of the 1-DOF roll model (seasim.risk.roll_model) into an HDF5 file,
resumable: rerun the same command to add the missing realisations.

    nice python tools/risk_brute_1dof.py OUT.h5 HS TZ N_HOURS [WORKERS]
"""
import math
import sys
import time

import numpy as np

from seasim.risk.ensemble import brute_force_rates, run_brute_force
from seasim.risk.roll_model import RollModel

ANGLES = np.radians(np.arange(4.0, 42.0, 2.0))


def main(argv):
    out, hs, tz, n = argv[0], float(argv[1]), float(argv[2]), int(argv[3])
    workers = int(argv[4]) if len(argv) > 4 else 1
    model = RollModel(hs=hs, tz=tz)
    t0 = time.time()
    store = run_brute_force(model, ANGLES, n, out, workers=workers, chunk=250,
                            progress=lambda k: print(f"{time.time() - t0:.0f} s +{k}", flush=True))
    b = brute_force_rates(store)
    print(f"{b.n_realisations} records, {b.exposure_s / 3600:.0f} h, {time.time() - t0:.0f} s wall")
    for a, r in zip(np.degrees(b.angles), b.roll):
        print(f"{a:5.1f} deg  {r.count:8d}  {r.per_hour:.3e} /h  [{r.interval_per_hour[0]:.3e}, "
              f"{r.interval_per_hour[1]:.3e}]")
    print("capsize", b.capsize.count, b.capsize.per_hour)


if __name__ == "__main__":
    main(sys.argv[1:])
