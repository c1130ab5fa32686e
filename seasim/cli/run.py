"""``seasim run SCENARIO``: a time-domain simulation, saved to HDF5, with a summary.

    seasim run scenarios/kcs_head_seas.toml -o out/kcs.h5 --plot out/ --duration 300

Before the simulation: the scenario, the ship, the forces and the time step are checked
(the same checks as ``seasim validate``), and every output path (-o, --plot, --rrd,
--mcap) must be writable; an existing result at the default path is kept unless
--overwrite.  Default paths are relative to the working directory, under the
scenario's ``[outputs] directory``.  The compiled loop runs in chunks of about a quarter
second; a progress bar moves between them.  Ctrl-C asks for a stop at the next chunk
and saves what was computed, marked as interrupted (exit 130); further presses do not
break the save.  A run that diverges numerically is saved with the event
``numerical_divergence`` and exits 3.
"""

from __future__ import annotations

import argparse
import json
import math
import signal
import sys
import threading
from pathlib import Path

#: the first compile of the time loop: 147 s for the default forces, 3 DOF, on a loaded 2-core
#: machine (tools/first_run_compile_time.py with fresh cache folders); less on a quiet one
COMPILE_ESTIMATE = "1-3 min on a 2-core machine"


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "run", help="simulate a scenario in the time domain (6-DOF, RK4) and save the result (HDF5)",
        description="Simulate a scenario: nonlinear Froude-Krylov + hydrostatics on the hull, the force models "
                    "of [run] forces, RK4. Writes an HDF5 result and prints a roll summary.")
    p.add_argument("scenario", metavar="SCENARIO", help="scenario file (TOML)")
    p.add_argument("-o", "--output", metavar="FILE.h5", help="result file (default: <[outputs] directory>/<name>.h5)")
    p.add_argument("--plot", metavar="DIR", help="write time-history plots (PNG) into DIR")
    p.add_argument("--duration", type=float, metavar="S", help="simulated time, s (overrides [run] duration_s)")
    p.add_argument("--chunk-steps", type=int, default=None,
                   help="time steps per compiled chunk (default: chunks of about 0.25 s of wall time)")
    p.add_argument("--overwrite", action="store_true", help="replace an existing result file at the default path")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--rrd", metavar="FILE.rrd", help="also write a Rerun recording (default with [outputs] rrd = true: "
                   "<directory>/<name>.rrd)")
    p.add_argument("--mcap", metavar="FILE.mcap", help="also write an MCAP log (default with [outputs] mcap = true)")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(func=run_command)


def _plot(ds, directory: Path, name: str) -> list[Path]:
    from seasim.results.plots import plot_motions

    return [plot_motions(ds, Path(directory) / f"{name}_motions.png", title=name)]


def _default_outputs(scenario, name: str) -> dict:
    from seasim.cli.output_paths import default_output_path

    return {suffix: default_output_path(scenario, f"{name}.{suffix}") for suffix in ("h5", "rrd", "mcap")}


def run_command(args: argparse.Namespace) -> int:
    from seasim.cli.output_paths import check_output_directory, check_output_file
    from seasim.results import write_result
    from seasim.scenario import load_scenario
    from seasim.scenario.build import simulation_of
    from seasim.simulator import run_simulation
    from seasim.simulator.compiled_loop import loop_is_compiled
    from seasim.simulator.interrupt import StopOnInterrupt
    from seasim.simulator.summary import roll_summary

    if args.duration is not None and not (math.isfinite(args.duration) and args.duration > 0):
        raise ValueError(f"--duration: got {args.duration}, expected a positive number of seconds")
    if args.chunk_steps is not None and args.chunk_steps < 1:
        raise ValueError(f"--chunk-steps: got {args.chunk_steps}, expected an integer >= 1")
    scenario = load_scenario(args.scenario)
    name = Path(args.scenario).stem
    defaults = _default_outputs(scenario, name)
    output = Path(args.output) if args.output else defaults["h5"]
    check_output_file(output, "-o", overwrite=bool(args.output) or args.overwrite)
    rrd = Path(args.rrd) if args.rrd else (defaults["rrd"] if scenario.outputs.rrd else None)
    mcap = Path(args.mcap) if args.mcap else (defaults["mcap"] if scenario.outputs.mcap else None)
    for path, option in ((rrd, "--rrd"), (mcap, "--mcap")):
        if path is not None:
            check_output_file(path, option, overwrite=True)
    if args.plot:
        check_output_directory(Path(args.plot), "--plot")
    sim = simulation_of(scenario, duration=args.duration)
    scenario_text = Path(args.scenario).read_bytes().decode("utf-8")
    if not loop_is_compiled(sim):
        print(f"seasim run: compiling the time loop (first run only, about {COMPILE_ESTIMATE}); later runs "
              "load it from the cache", file=sys.stderr, flush=True)
    bar = None
    progress = None
    with StopOnInterrupt() as stop:
        if not args.no_progress:
            from tqdm import tqdm

            bar = tqdm(total=sim.n_steps, unit="step", desc=name)

            def progress(done, total):
                bar.update(done - bar.n)
        try:
            result = run_simulation(sim, chunk_steps=args.chunk_steps, progress=progress, stop=stop)
        finally:
            if bar is not None:
                bar.close()
        ds = result.to_dataset(scenario_text=scenario_text, seed=scenario.sea.seed,
                               extra_attrs={"realisation": scenario.sea.realisation, "sea_kind": scenario.sea.kind,
                                            "event_message": result.message},
                               extra_states=scenario.outputs.extra_states)
        write_result(ds, output)
    if stop.presses and threading.current_thread() is threading.main_thread():
        # the user asked to stop: the rest is reporting and exit, which a further press
        # must not turn into a traceback (or a kill by signal) after the save
        signal.signal(signal.SIGINT, signal.SIG_IGN)
    summary = roll_summary(result.time, result.roll, event=result.event)
    if result.message:
        summary["event_message"] = result.message
    summary["interrupted"] = result.interrupted
    summary["deck_edge_immersed"] = result.deck_edge_immersed
    summary["steps_per_second"] = result.steps_done / result.wall_time if result.wall_time > 0 else float("nan")
    summary["output"] = str(output)
    if args.plot:
        summary["plots"] = [str(p) for p in _plot(ds, Path(args.plot), name)]
    if (rrd or mcap) and not result.diverged:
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
    if result.diverged:
        print(f"seasim run: error: {result.message} (the record up to it is in {output})", file=sys.stderr)
        return 3
    return 130 if result.interrupted else 0
