"""EPOT and split-time fitted on small subsamples of the 1-DOF roll model against the
brute-force rates of a large ensemble (tools/risk_brute_1dof.py), with the coverage of
their 95 % intervals over repeated, disjoint subsamples (realisations 10^6 + ..., not
those of the brute-force file).

    nice python tools/risk_validate_1dof.py fit HS TZ LEVEL_DEG SUB_HOURS N_SUB FITS.json
    nice python tools/risk_validate_1dof.py compare FITS.json BRUTE.h5

``fit`` estimates at LEVEL + 4 ... LEVEL + 14 deg on each subsample; ``compare`` checks
them at the angles where the brute-force interval is narrow (half-width <= 25 % of the
rate): EPOT against the rate of envelope upcrossings, split-time against the rate of
roll upcrossings.
"""
import json
import math
import sys
import time

import numpy as np

from seasim.risk.ensemble import brute_force_rates
from seasim.risk.epot import fit_epot
from seasim.risk.errors import RiskInputError
from seasim.risk.roll_model import RollModel, simulate_record
from seasim.risk.split_time import critical_rates, split_time_rate, upcrossing_states
from seasim.risk.store import CaseStore

ANGLES = np.radians(np.arange(4.0, 42.0, 2.0))


def narrow(rates, a_min):
    out = []
    for a, r in zip(ANGLES, rates):
        lo, hi = r.interval_per_hour
        if a >= a_min - 1e-9 and r.count > 0 and 0.5 * (hi - lo) <= 0.25 * r.per_hour:
            out.append((a, r))
    return out


def fit(argv):
    hs, tz, level_deg, sub_h, n_sub, out = float(argv[0]), float(argv[1]), float(argv[2]), int(argv[3]), int(argv[4]), argv[5]
    model = RollModel(hs=hs, tz=tz)
    level = math.radians(level_deg)
    angles = [a for a in ANGLES if level + math.radians(3.9) < a < level + math.radians(14.1)]
    n_rec = int(round(sub_h * 3600.0 / model.record_s))
    result = {"sea_state": {"hs": hs, "tz": tz}, "subsample_hours": sub_h, "level_deg": level_deg, "subsamples": []}
    for k in range(n_sub):
        t0 = time.time()
        recs = [simulate_record(model, 10**6 + k * n_rec + i) for i in range(n_rec)]
        row = {"k": k, "epot": {}, "split": {}, "sim_s": time.time() - t0}
        t0 = time.time()
        try:
            f = fit_epot(recs, seed=k)
            row["epot_threshold_deg"] = math.degrees(f.threshold)
            row["epot_peaks"] = f.n_peaks
            for a in ANGLES:
                if a >= f.threshold:
                    est, (lo, hi) = f.rate(a)
                    row["epot"][f"{math.degrees(a):.0f}"] = [est, lo, hi]
        except RiskInputError as exc:
            row["epot_error"] = str(exc)
        row["epot_s"] = time.time() - t0
        t0 = time.time()
        up = upcrossing_states(recs, level)
        row["upcrossings"], row["restarts"] = int(up.rate.size), 0
        for a in angles:
            try:
                cr = critical_rates(model, up, a)
                row["restarts"] += cr[1]
                st = split_time_rate(model, recs, level, a, upcrossings=up, critical=cr, seed=k)
                row["split"][f"{math.degrees(a):.0f}"] = [st.rate, *st.interval, st.observed_reaching]
            except RiskInputError as exc:
                row.setdefault("split_errors", []).append(str(exc))
        row["split_s"] = time.time() - t0
        result["subsamples"].append(row)
        print(json.dumps(row), flush=True)
        with open(out, "w") as fh:
            json.dump(result, fh, indent=1)


def compare(argv):
    with open(argv[0]) as fh:
        res = json.load(fh)
    model = RollModel(hs=res["sea_state"]["hs"], tz=res["sea_state"]["tz"])
    brute = brute_force_rates(CaseStore(argv[1], model.to_dict(), ANGLES))
    print(f"sea state Hs {model.hs} m Tz {model.tz} s: brute force {brute.exposure_s / 3600:.0f} h, "
          f"{len(res['subsamples'])} subsamples of {res['subsample_hours']} h, intermediate {res['level_deg']} deg")
    for method, rates in (("epot", brute.envelope), ("split", brute.roll)):
        for a, r in narrow(rates, 0.0):
            key = f"{math.degrees(a):.0f}"
            ests = [row[method][key] for row in res["subsamples"] if key in row.get(method, {})]
            if not ests:
                continue
            cov = sum(1 for e in ests if e[1] <= r.per_s <= e[2])
            med = np.median([e[0] for e in ests]) * 3600
            print(f"{method:5s} {key:>3s} deg  brute {r.per_hour:.3e} [{r.interval_per_hour[0]:.2e}, "
                  f"{r.interval_per_hour[1]:.2e}] /h ({r.count} events)  median estimate {med:.3e} /h  "
                  f"covered {cov}/{len(ests)}")


if __name__ == "__main__":
    {"fit": fit, "compare": compare}[sys.argv[1]](sys.argv[2:])
