"""Benchmark the compiled simulator: RK4 steps per second (4 force evaluations per step).

    PYTHONPATH=. .venv/bin/python tools/bench_simulator.py [--hull kcs] [--resolution 1k 3k 10k]
        [--components 50 100 200] [--grid equal-wavenumber] [--quadrature vertices] [--dofs 6]

Target: 6-DOF, ~3k triangles, 100 long-crested components, dt = 0.05 s at >= 50 x real time.

KCS 3k-triangle mesh in a JONSWAP head sea (Hs 7 m, Tp 13 s) with N components at 10 kn;
3-DOF (heave, roll, pitch) and 6-DOF; both pressure quadratures of the Froude-Krylov
force (``edge_midpoints``, the default, and ``vertices``); the sea realised on the random-perturbed frequency
grid (direct wave sums) and on the equal-wavenumber grid (phase recurrence, see
seasim/kernels/wave_runs.py); ``--grid`` picks one.  The first run of each combination compiles
(or loads numba's cache); the timing is the best of --repeats further runs.
"""

from __future__ import annotations

import argparse
import math
import time

import spectra
from seasim.scenario.model import ShipSpec
from seasim.ship import ship_from_spec
from seasim.simulator import DOF_NAMES, build_simulation, run_simulation


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hull", default="kcs")
    ap.add_argument("--resolution", nargs="+", default=["3k"], help="mesh resolution(s): 1k 3k 10k")
    ap.add_argument("--components", type=int, nargs="+", default=[100], help="wave component count(s)")
    ap.add_argument("--steps", type=int, default=400)
    ap.add_argument("--repeats", type=int, default=3, help="timed runs; the best is reported")
    ap.add_argument("--grid", choices=spectra.GRIDS, action="append",
                    help="frequency grid(s) (default: random-perturbed and equal-wavenumber)")
    ap.add_argument("--quadrature", choices=("edge_midpoints", "vertices"), action="append",
                    help="pressure quadrature(s) of the Froude-Krylov force (default: both)")
    ap.add_argument("--dofs", choices=("3", "6"), action="append", help="3-DOF and/or 6-DOF (default both)")
    args = ap.parse_args()
    state = spectra.SeaState(systems=[spectra.WaveSystem(spectrum=spectra.Jonswap(hs=7.0, tp=13.0))])
    dof_sets = {"3": ("3-DOF", ("heave", "roll", "pitch")), "6": ("6-DOF", DOF_NAMES)}
    dt = 0.05
    print(f"hull {args.hull}, JONSWAP Hs 7 m Tp 13 s long-crested, 10 kn head seas, dt = {dt} s; "
          f"best of {args.repeats} runs of {args.steps} steps after a first (compiling) run")
    print(f"{'mesh':>5s} {'faces':>6s} {'comps':>5s} {'grid':16s} {'quadrature':14s} {'dofs':5s} "
          f"{'steps/s':>9s} {'x real time':>11s} {'ms/force eval':>13s} {'first run s':>11s}")
    for resolution in args.resolution:
        ship = ship_from_spec(ShipSpec(hull=args.hull, resolution=resolution, loading="design"))
        for n_components in args.components:
            for grid in args.grid or ["random-perturbed", "equal-wavenumber"]:
                waves = spectra.realise(state, n_components=n_components, seed=1, ramp_duration=10.0,
                                        grid=grid)
                for quad in args.quadrature or ["edge_midpoints", "vertices"]:
                    for label, dofs in (dof_sets[d] for d in (args.dofs or ["3", "6"])):
                        sim = build_simulation(
                            ship, waves, dofs=dofs,
                            force_settings={"hydrostatics_froude_krylov": {"quadrature": quad}},
                            speed=10 * 1852 / 3600, heading=math.pi, dt=dt, duration=args.steps * dt,
                            initial_roll=math.radians(2.0))
                        t0 = time.perf_counter()
                        run_simulation(sim, chunk_steps=args.steps)
                        first = time.perf_counter() - t0
                        rate = 0.0
                        for _ in range(args.repeats):  # best of the repeats: the machine may be shared
                            res = run_simulation(sim, chunk_steps=args.steps)
                            rate = max(rate, res.steps_done / res.wall_time)
                        print(f"{resolution:>5s} {ship.mesh.faces.shape[0]:6d} {n_components:5d} {grid:16s} "
                              f"{quad:14s} {label:5s} {rate:9.1f} {rate * dt:11.1f} {1e3 / (4 * rate):13.3f} "
                              f"{first:11.1f}", flush=True)


if __name__ == "__main__":
    import warnings

    from seasim.kernels.hull_force import PanelResolutionWarning

    warnings.simplefilter("ignore", PanelResolutionWarning)  # coarse meshes are part of the sweep
    main()
