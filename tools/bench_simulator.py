"""Benchmark the compiled simulator: RK4 steps per second (4 force evaluations per step).

    PYTHONPATH=. .venv/bin/python tools/bench_simulator.py --scenarios [scenarios/*.toml] [--steps 300]
    PYTHONPATH=. .venv/bin/python tools/bench_simulator.py [--hull kcs] [--resolution 1k 3k 10k]
        [--components 50 100 200] [--grid equal-wavenumber] [--quadrature vertices] [--dofs 6]

``--scenarios``: one row per scenario file AS SHIPPED (its forces, grid, component count,
quadrature, dofs and dt; only the duration is cut to --steps steps), on one core
(numba runs the time loop single-threaded).  The columns are steps/s, times real time
and the wave-kernel work per force evaluation: wet points x components and the bound
an AVX2 core puts on it (see ``BOUND``).

Physical limit of one force evaluation: the pressure needs, per wet quadrature point and
wave component, one complex multiply-add on the phase-recurrence path (4 FMAs), and
Wheeler stretching needs two such sweeps (the elevation first, then the pressure at the
stretched height); an AVX2 core does 2 FMA units x 4 doubles = 8 FMA per cycle, about
24 G FMA/s at 3 GHz, so 2,000 points x 900 components = 1.8 M point-components cost at
least 0.3 ms per sweep, 0.6 ms for both (and more with the loads, stores and per-point
set-up).  The table prints that two-sweep bound per scenario next to the measured time
per evaluation (which also holds the clipping, the integration and the other forces).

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
from pathlib import Path

import spectra
from seasim.scenario.model import ShipSpec
from seasim.ship import ship_from_spec
from seasim.simulator import DOF_NAMES, build_simulation, run_simulation


# AVX2 core: 2 FMA units x 4 doubles per cycle at ~3 GHz
FMA_PER_SECOND = 2 * 4 * 3.0e9
FMA_PER_POINT_COMPONENT = 8  # two sweeps (elevation, then pressure under the stretched surface) of 4 FMA


def wet_points(sim) -> int:
    """Pressure points of one force evaluation at the initial pose in calm water: the wet
    vertices and waterline cuts (vertex rule), or the midpoints of the wet edges and
    waterline segments (edge-midpoint rule, ~2.3 times as many)."""
    import numpy as np

    from seasim.kernels.hull_force import mesh_edges
    from seasim.kernels.froude_krylov import rotation_matrix_zyx
    from seasim.simulator.model import body_origin_pose

    ctx = sim.context
    pose = body_origin_pose(sim.initial_state, sim.cg_body)
    rot = np.empty((3, 3))
    rotation_matrix_zyx(pose[3], pose[4], pose[5], rot)
    z = (ctx.vertices @ rot.T)[:, 2] + pose[2]
    edges, _ = mesh_edges(ctx.faces)
    wet = z < 0.0
    cut = int(np.sum(wet[edges[:, 0]] != wet[edges[:, 1]]))
    quad = next((f.settings.get("quadrature") for f in sim.forces if f.name == "hydrostatics_froude_krylov"),
                "edge_midpoints")
    if quad == "vertices":
        return int(wet.sum()) + cut
    return int(np.sum(wet[edges[:, 0]] | wet[edges[:, 1]])) + cut


def bench_scenarios(paths, steps: int, repeats: int) -> None:
    """One row per scenario file as shipped (duration cut to ``steps`` steps)."""
    import warnings

    from seasim.scenario import load_scenario
    from seasim.scenario.build import simulation_of

    print(f"scenarios as shipped, {steps} steps, best of {repeats} runs after a first (compiling) run; "
          f"bound: {FMA_PER_POINT_COMPONENT} FMA per wet point and component (two sweeps of one complex "
          f"multiply-add) at {FMA_PER_SECOND / 1e9:.0f} G FMA/s")
    print(f"{'scenario':28s} {'forces':>6s} {'grid':16s} {'comps':>5s} {'quad':8s} {'dt':>5s} {'steps/s':>8s} "
          f"{'x real':>7s} {'ms/eval':>8s} {'points':>6s} {'bound ms':>8s} {'first s':>7s}")
    for path in paths:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            scenario = load_scenario(path)
            sim = simulation_of(scenario, duration=steps * scenario.run.dt)
        waves = sim.context.waves
        nc = 0 if waves is None else int(waves.amplitude.size)
        fk = next((f for f in sim.forces if f.name == "hydrostatics_froude_krylov"), None)
        quad = fk.settings.get("quadrature", "edge_midpoints") if fk is not None else "-"
        t0 = time.perf_counter()
        run_simulation(sim, chunk_steps=steps)
        first = time.perf_counter() - t0
        rate = 0.0
        for _ in range(repeats):
            res = run_simulation(sim, chunk_steps=steps)
            rate = max(rate, res.steps_done / res.wall_time)
        points = wet_points(sim)
        bound = 1e3 * points * nc * FMA_PER_POINT_COMPONENT / FMA_PER_SECOND
        from seasim.scenario.build import grid_choice_of

        choice = grid_choice_of(scenario)
        grid = choice.grid if choice is not None else scenario.sea.kind
        print(f"{Path(path).stem:28s} {len(sim.forces):6d} {grid:16s} {nc:5d} {quad[:8]:8s} {sim.dt:5.3g} "
              f"{rate:8.1f} {rate * sim.dt:7.1f} {1e3 / (4 * rate):8.3f} {points:6d} {bound:8.3f} {first:7.1f}",
              flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenarios", nargs="*", default=None,
                    help="benchmark scenario files as shipped (no file given: scenarios/*.toml)")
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
    if args.scenarios is not None:
        root = Path(__file__).resolve().parent.parent
        bench_scenarios(args.scenarios or sorted(str(p) for p in (root / "scenarios").glob("*.toml")),
                        args.steps, args.repeats)
        return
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
