"""Ensemble throughput: realisations per minute with 1 and 2 local workers (and the speed-up).

Case: box barge 1k mesh, 3 DOF (heave, roll, pitch), JONSWAP Hs 2 m Tp 9 s from 150 deg,
40 components, dt 0.1 s, DURATION s per realisation (default 120 s = 1200 RK4 steps).
Each worker count runs N realisations into a fresh file after a warm-up run (numba
cache).  Two rates per worker count: "as seen" (wall time of the whole call, including
the pool start-up: spawned workers pay their imports and numba cache loads once per
pool) and "steady" (realisations completed after the first k results, over the time
between the k-th and the last completion: the throughput of a long ensemble, which is
what the worker count changes).

Worker start-up (``--probe``, on by default): a fresh spawn process, as an ensemble worker
is, times its imports, then runs one realisation of 1 step twice: the first pays the
numba cache load of the compiled loop (or, on a cache miss, its compilation: the
dispatcher's cache hits and misses are printed), the second is the per-realisation
overhead of a warm worker (scenario parse, mesh and realisation, simulation set-up,
equilibrium, the record).

``--scenario FILE``: the same measurements for a shipped scenario as shipped (e.g. the
README's ``scenarios/kcs_head_seas.toml`` with ``--duration 120``), and an estimate of
``seasim ensemble FILE -n 50 --workers 2`` at the scenario's own duration from the
steady two-worker rate.

    PYTHONPATH=. .venv/bin/python tools/bench_ensemble.py [-n 12] [--duration 600] [--workers 1 2]
        [--scenario scenarios/kcs_head_seas.toml] [--no-probe]
"""

from __future__ import annotations

import argparse
import tempfile
import textwrap
import time
import warnings
from pathlib import Path

CASE = """
title = "bench: box barge, JONSWAP Hs 2 m Tp 9 s, 150 deg"
[ship]
hull = "box"
resolution = "1k"
loading = "even-keel"
[sea]
kind = "irregular"
seed = 11
components = 40
[[sea.system]]
spectrum = "jonswap"
hs_m = 2.0
tp_s = 9.0
[run]
heading_deg = 150.0
duration_s = {duration}
dt_s = 0.1
dofs = ["heave", "roll", "pitch"]
initial_roll_deg = 2.0
"""


def _burn(n: int) -> int:
    s = 0
    for i in range(n):
        s += i * i
    return s


def machine_parallel_capacity(k: int, n: int = 10_000_000) -> float:
    """Speed-up of k pure-Python CPU burns in k spawn processes over one: the most any
    k-worker ensemble can reach on this machine (1.0 on two vCPUs that share one core)."""
    import multiprocessing

    t0 = time.perf_counter()
    _burn(n)
    one = time.perf_counter() - t0
    with multiprocessing.get_context("spawn").Pool(k) as pool:
        pool.map(_burn, [1000] * k)  # start the workers first
        t0 = time.perf_counter()
        pool.map(_burn, [n] * k)
        many = time.perf_counter() - t0
    return k * one / many


def _probe(args):
    """In a fresh spawn process: (import s, first 1-step realisation s, second s, numba stats)."""
    t0 = time.perf_counter()
    from seasim.ensemble.task import run_task
    from seasim.scenario import load_scenario
    from seasim.simulator.compiled_loop import _loaded

    t_import = time.perf_counter() - t0
    path, dt = args
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        scenario = load_scenario(path)
    task = {"raw": scenario.raw, "condition": {}, "condition_index": 0, "realisation": 0, "source": scenario.source,
            "base_dir": str(scenario.ship.base_dir), "duration": dt}
    times = []
    for i in range(2):
        task["realisation"] = i
        t0 = time.perf_counter()
        out = run_task(task)
        times.append(time.perf_counter() - t0)
        if "error" in out:
            raise RuntimeError(out["error"])
    stats = {}
    for module in _loaded.values():
        for name in ("rk4_run",):
            fn = getattr(module, name, None)
            if fn is not None and hasattr(fn, "stats"):
                stats = {"cache_hits": sum(fn.stats.cache_hits.values()),
                         "cache_misses": sum(fn.stats.cache_misses.values())}
    return t_import, times[0], times[1], stats


def probe_worker(path, dt) -> None:
    """Print a fresh worker's start-up costs and its numba cache hit."""
    import multiprocessing

    with multiprocessing.get_context("spawn").Pool(1) as pool:
        t_import, first, second, stats = pool.apply(_probe, ((str(path), dt),))
    print(f"worker start-up: imports {t_import:.1f} s, first 1-step realisation {first:.1f} s (loads the compiled "
          f"loop: numba {stats or 'stats unavailable'}), per-realisation overhead of a warm worker {second:.2f} s",
          flush=True)


def main() -> int:
    from seasim.ensemble import run_ensemble
    from seasim.scenario import load_scenario

    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-n", type=int, default=8, help="realisations per measurement (default 8)")
    ap.add_argument("--duration", type=float, default=120.0, help="simulated seconds per realisation (default 120)")
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2], help="worker counts (default 1 2)")
    ap.add_argument("--scenario", default=None, help="a scenario file to measure instead of the box case")
    ap.add_argument("--no-probe", action="store_true", help="skip the worker start-up probe")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "bench.toml"
        path.write_text(textwrap.dedent(CASE.format(duration=args.duration)))
        if args.scenario is not None:
            path = Path(args.scenario)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            scenario = load_scenario(path)
        if args.scenario is not None and scenario.sea.kind == "irregular":
            # keep the grid and component count of the full-length run (the rule takes them
            # from the run length) while timing shorter realisations
            import copy

            from seasim.scenario.build import grid_choice_of
            from seasim.scenario.model import parse_scenario

            choice = grid_choice_of(scenario)
            raw = copy.deepcopy(scenario.raw)
            raw.setdefault("sea", {}).update(components=choice.n_components, frequency_grid=choice.grid)
            scenario = parse_scenario(raw, source=str(path), base_dir=path.parent)
            print(f"full-length grid: {choice.line()}")
        print(f"case: {path} ({scenario.title}), {args.duration:g} s per realisation", flush=True)
        if not args.no_probe:
            probe_worker(path, scenario.run.dt)
        # numba cache, and the grid the duration implies
        run_ensemble(scenario, n_realisations=1, output=Path(tmp) / "warm.h5", workers=1, progress=False,
                     duration=args.duration)
        rates = {}
        steady = {}
        for k in args.workers:
            stamps = []
            t0 = time.perf_counter()
            rep = run_ensemble(scenario, n_realisations=args.n, output=Path(tmp) / f"w{k}.h5", workers=k,
                               progress=False, duration=args.duration,
                               on_written=lambda c, i, p: stamps.append(time.perf_counter()))
            wall = time.perf_counter() - t0
            rates[k] = 60.0 * args.n / wall
            if len(stamps) > k:
                steady[k] = 60.0 * (len(stamps) - k) / (stamps[-1] - stamps[k - 1])
            print(f"workers {k}: {args.n} realisations of {args.duration:g} s in {wall:.1f} s "
                  f"-> as seen {rates[k]:.1f} realisations/min (first result after {stamps[0] - t0:.1f} s), "
                  f"steady {steady.get(k, float('nan')):.1f} realisations/min (failed {len(rep.failed)})",
                  flush=True)
        if 1 in rates:
            for k, r in rates.items():
                if k != 1:
                    print(f"speed-up {k} vs 1 worker: as seen {r / rates[1]:.2f}x, steady "
                          f"{steady.get(k, float('nan')) / steady.get(1, float('nan')):.2f}x (this machine's "
                          f"ceiling for {k} CPU-bound processes: {machine_parallel_capacity(k):.2f}x)")
        if args.scenario is not None and 2 in steady:
            full = scenario.run.duration
            per = 60.0 / steady[2] * full / args.duration  # s per realisation pair-slot at full length
            print(f"estimate: seasim ensemble {args.scenario} -n 50 --workers 2 ({full:g} s each) ~ "
                  f"{50 * per / 60:.0f} min (the steady 2-worker rate of the {args.duration:g} s runs, on the full-length "
                  f"grid, scaled by the run length)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
