"""``seasim run SCENARIO``: a time-domain simulation, saved to HDF5, with a summary.

    seasim run scenarios/kcs_head_seas.toml -o out/kcs.h5 --plot out/ --duration 300

The compiled loop runs in chunks; a progress bar (tqdm) moves between chunks;
Ctrl-C stops cleanly and saves what was computed, marked as interrupted.
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "run", help="simulate a scenario in the time domain (6-DOF, RK4) and save the result (HDF5)",
        description="Simulate a scenario: nonlinear Froude-Krylov + hydrostatics on the hull, the force models "
                    "of [run] forces, RK4. Writes an HDF5 result and prints a roll summary.")
    p.add_argument("scenario", metavar="SCENARIO", help="scenario file (TOML)")
    p.add_argument("-o", "--output", metavar="FILE.h5", help="result file (default: <[outputs] directory>/<name>.h5)")
    p.add_argument("--plot", metavar="DIR", help="write time-history plots (PNG) into DIR")
    p.add_argument("--duration", type=float, metavar="S", help="simulated time, s (overrides [run] duration_s)")
    p.add_argument("--chunk-steps", type=int, default=500, help="time steps per compiled chunk (progress updates)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--rrd", metavar="FILE.rrd", help="also write a Rerun recording (default with [outputs] rrd = true: "
                   "<directory>/<name>.rrd)")
    p.add_argument("--mcap", metavar="FILE.mcap", help="also write an MCAP log (default with [outputs] mcap = true)")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(func=run_command)


def _plot(ds, directory: Path, name: str) -> list[Path]:
    from seasim.results.plots import plot_motions

    return [plot_motions(ds, Path(directory) / f"{name}_motions.png", title=name)]


def run_command(args: argparse.Namespace) -> int:
    from seasim.results import write_result
    from seasim.scenario import load_scenario
    from seasim.scenario.build import simulation_of
    from seasim.simulator import run_simulation
    from seasim.simulator.summary import roll_summary

    if args.duration is not None and not (math.isfinite(args.duration) and args.duration > 0):
        raise ValueError(f"--duration: got {args.duration}, expected a positive number of seconds")
    if args.chunk_steps < 1:
        raise ValueError(f"--chunk-steps: got {args.chunk_steps}, expected an integer >= 1")
    scenario = load_scenario(args.scenario)
    sim = simulation_of(scenario, duration=args.duration)
    name = Path(args.scenario).stem
    bar = None
    progress = None
    if not args.no_progress:
        from tqdm import tqdm

        bar = tqdm(total=sim.n_steps, unit="step", desc=name)

        def progress(done, total):
            bar.update(done - bar.n)
    try:
        result = run_simulation(sim, chunk_steps=args.chunk_steps, progress=progress)
    finally:
        if bar is not None:
            bar.close()
    ds = result.to_dataset(scenario_text=Path(args.scenario).read_text(), seed=scenario.sea.seed,
                           extra_attrs={"realisation": scenario.sea.realisation, "sea_kind": scenario.sea.kind},
                           extra_states=scenario.outputs.extra_states)
    output = Path(args.output) if args.output else Path(scenario.outputs.directory) / f"{name}.h5"
    write_result(ds, output)
    summary = roll_summary(result.time, result.roll, event=result.event)
    summary["interrupted"] = result.interrupted
    summary["deck_edge_immersed"] = result.deck_edge_immersed
    summary["steps_per_second"] = result.steps_done / result.wall_time if result.wall_time > 0 else float("nan")
    summary["output"] = str(output)
    if args.plot:
        summary["plots"] = [str(p) for p in _plot(ds, Path(args.plot), name)]
    rrd = args.rrd or (Path(scenario.outputs.directory) / f"{name}.rrd" if scenario.outputs.rrd else None)
    mcap = args.mcap or (Path(scenario.outputs.directory) / f"{name}.mcap" if scenario.outputs.mcap else None)
    if rrd or mcap:
        # post-processing of the saved arrays: a run without these options does no extra work
        from seasim.logging.results_replay import replay_inputs

        inputs = replay_inputs(ds, scenario_path=args.scenario)
        if rrd:
            from seasim.logging.rerun_recording import write_rerun_recording

            summary["rrd"] = str(write_rerun_recording(rrd, **inputs.rerun_kwargs()))
        if mcap:
            from seasim.logging.mcap_log import write_mcap

            summary["mcap"] = str(write_mcap(mcap, **inputs.mcap_kwargs()))
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        for key, value in summary.items():
            print(f"{key:28s} {value:.4g}" if isinstance(value, float) else f"{key:28s} {value}")
    return 130 if result.interrupted else 0
