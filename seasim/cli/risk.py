"""``seasim risk MODEL.toml --angle 30``: the rate per hour of exceeding a roll angle.

Methods: ``brute`` (counts over an ensemble, Garwood exact interval, capsized records
exposed to their capsize time), ``epot`` (envelope peaks over threshold, generalized
Pareto tail), ``split-time`` (upcrossings of an intermediate angle times the
probability, from restarts, of going on to the angle), or ``all``. Prints the rate per
hour and per second with its 95 % interval and the data it rests on; ``--json`` prints
everything; ``--plot DIR`` draws rate against angle for the methods run; ``-o FILE.h5``
keeps brute force's counts (rerun with more ``--hours`` to extend) and the results.
The model file holds a 1-DOF roll model under ``[roll_1dof]`` (docs/risk.md).
"""

from __future__ import annotations

import json
import math


def register(sub) -> None:
    p = sub.add_parser("risk", help="rate per hour of exceeding a roll angle: brute force, EPOT, split-time",
                       description=__doc__)
    p.add_argument("scenario", help="model file (TOML with a [roll_1dof] table)")
    p.add_argument("--angle", type=float, required=True, help="roll angle, deg")
    p.add_argument("--method", choices=["brute", "epot", "split-time", "all"], default="brute")
    p.add_argument("--hours", type=float, default=100.0, help="hours of simulation (default 100)")
    p.add_argument("--level", type=float, default=None,
                   help="split-time intermediate angle, deg (default half of --angle)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--workers", type=int, default=None, help="local worker processes for brute force")
    g.add_argument("--scheduler", default=None, metavar="ADDR", help="Dask scheduler address for brute force")
    p.add_argument("--json", action="store_true", help="print the full result as JSON")
    p.add_argument("--plot", metavar="DIR", default=None, help="write rate_vs_angle.png into DIR")
    p.add_argument("-o", "--output", default="risk.h5", help="HDF5 results file (default risk.h5)")
    p.set_defaults(func=run)


def run(args) -> int:
    from seasim.risk.assess import assess, load_model
    from seasim.risk.errors import RiskInputError

    if not (math.isfinite(args.angle) and 0 < args.angle < 90):
        raise RiskInputError("--angle", args.angle, "an angle in (0, 90) deg", "Give e.g. --angle 30.")
    model = load_model(args.scenario)
    methods = ["brute", "epot", "split-time"] if args.method == "all" else [args.method]
    level = None if args.level is None else math.radians(args.level)
    results = []
    for m in methods:
        try:
            results.append(assess(model, math.radians(args.angle), m, args.hours, args.output, level=level,
                                  workers=args.workers, scheduler=args.scheduler, curve=args.plot is not None))
        except RiskInputError as exc:
            if len(methods) == 1:
                raise
            results.append({"method": m, "error": str(exc)})
    if args.plot:
        from seasim.risk.plots import plot_rate_curves

        path = plot_rate_curves({r["method"]: r["curve"] for r in results if "curve" in r}, args.plot,
                                f"Hs {model.hs} m, Tz {model.tz} s, V {model.speed} m/s head seas")
        for r in results:
            r["plot"] = str(path)
    if args.json:
        print(json.dumps(results if len(results) > 1 else results[0], indent=1, default=float))
        return 0
    for r in results:
        if "error" in r:
            print(f"{r['method']:10s}  no estimate: {r['error']}")
            continue
        lo, hi = r["interval_per_hour"]
        los, his = r["interval_per_s"]
        data = ", ".join(f"{k.replace('_', ' ')} {v:.6g}" if isinstance(v, float) else f"{k.replace('_', ' ')} {v}"
                         for k, v in r["data"].items() if v is not None)
        print(f"{r['method']:10s}  {r['angle_deg']:.1f} deg: {r['rate_per_hour']:.3e} /h [{lo:.3e}, {hi:.3e}]  "
              f"= {r['rate_per_s']:.3e} /s [{los:.3e}, {his:.3e}] (95 %)")
        print(f"{'':10s}  {r['quantity']}; {data}; {r['compute_s']:.1f} s")
    return 0
