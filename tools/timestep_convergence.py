"""Time-step convergence of a scenario: run it at several dt, compare roll, heave, pitch.

    python tools/timestep_convergence.py scenarios/kcs_head_seas.toml --dt 0.1 0.05 0.025 --duration 200
    python tools/timestep_convergence.py scenarios/kcs_head_seas.toml --radiation --dt 0.1 0.05 --duration 200

Every run uses the same wave realisation; each is compared with the finest dt at the
common recorded times (every coarsest step): max |difference| of roll and pitch [deg]
and heave [m], and that maximum over the finest run's standard deviation of the same
motion (a relative error).  RK4's global error falls as dt^4, so halving dt should cut
the difference by about 16 once dt is in the asymptotic range.  --radiation adds the
ship's state-space radiation model (database = "library").
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import time

import numpy as np


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenario")
    ap.add_argument("--dt", type=float, nargs="+", default=[0.1, 0.05, 0.025])
    ap.add_argument("--duration", type=float, default=200.0)
    ap.add_argument("--radiation", action="store_true")
    args = ap.parse_args()

    from seasim.scenario import load_scenario
    from seasim.scenario.build import simulation_of
    from seasim.simulator import run_simulation

    scenario = load_scenario(args.scenario)
    if args.radiation and "radiation_state_space" not in scenario.run.forces:
        run = dataclasses.replace(scenario.run, forces=scenario.run.forces + ("radiation_state_space",))
        fs = dict(scenario.force_settings)
        fs["radiation_state_space"] = {"database": "library"}
        scenario = dataclasses.replace(scenario, run=run, force_settings=fs)
    records = {}
    for dt in sorted(args.dt, reverse=True):
        sc = dataclasses.replace(scenario, run=dataclasses.replace(scenario.run, dt=dt))
        sim = simulation_of(sc, duration=args.duration)
        t0 = time.perf_counter()
        res = run_simulation(sim)
        wall = time.perf_counter() - t0
        records[dt] = (res.time, res.states[:, :6])
        print(f"dt {dt:g} s: {res.steps_done} steps, event {res.event}, wall {wall:.1f} s", flush=True)
        if len(records) > 1:
            _compare(records)


def _compare(records) -> None:
    """Each run against the finest so far, at the coarsest run's recorded times."""
    dts = sorted(records)
    t_fine, s_fine = records[dts[0]]
    t_common = records[dts[-1]][0]
    print(f"  reference dt {dts[0]:g} s; compared at the {t_common.size} times of dt {dts[-1]:g} s")
    cols = (("roll", 3, math.degrees(1), "deg"), ("pitch", 4, math.degrees(1), "deg"), ("heave", 2, 1.0, "m"))
    for dt in dts[1:]:
        t, s = records[dt]
        parts = []
        for name, i, scale, unit in cols:
            f = np.interp(t_common, t_fine, s_fine[:, i])
            c = np.interp(t_common, t, s[:, i])
            err = float(np.max(np.abs(c - f))) * scale
            std = float(np.std(s_fine[:, i] - s_fine[:, i].mean())) * scale
            parts.append(f"{name} max|d| {err:.3g} {unit} ({err / std:.3%} of std {std:.3g})")
        print(f"  dt {dt:g} s: " + "; ".join(parts), flush=True)

if __name__ == "__main__":
    main()
