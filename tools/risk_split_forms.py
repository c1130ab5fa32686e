"""Split-time on one sample of the 1-DOF model, both probability forms, per angle:
    nice python tools/risk_split_forms.py HS TZ FIRST N_HOURS LEVEL_DEG {metric|rayleigh}
(realisations 10^6 + FIRST ...)."""
import time, math, sys
import numpy as np
from seasim.risk.roll_model import RollModel, simulate_record
from seasim.risk.split_time import split_time_rate, upcrossing_states, critical_rates
hs, tz, n0, n, lvl = float(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), float(sys.argv[5])
m = RollModel(hs=hs, tz=tz)
t=time.time(); recs=[simulate_record(m, 10**6 + i) for i in range(n0, n0+n)]; print("sim", time.time()-t)
up = upcrossing_states(recs, math.radians(lvl)); print("upcrossings", up.rate.size)
for a in (24, 26, 28, 30, 32):
    cr = critical_rates(m, up, math.radians(a)); t=time.time(); s = split_time_rate(m, recs, math.radians(lvl), math.radians(a), upcrossings=up, critical=cr, n_boot=200, probability=sys.argv[6])
    d = s.to_dict(); print(a, "%.3e" % d["rate_per_hour"], ["%.3e" % v for v in d["interval_per_hour"]], d["restarts"], d["upcrossings_reaching_in_sample"], "ks %.3f" % d["rayleigh_ks_pvalue"], "%.1f s" % (time.time()-t))
