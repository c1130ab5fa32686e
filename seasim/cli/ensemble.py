"""``seasim ensemble SCENARIO -n 50``: a Monte-Carlo ensemble of the scenario into one HDF5 file.

Realisation i uses the scenario's ``[sea] seed`` and ``realisation = i``. Local worker
processes by default (``--workers K``), or a Dask cluster (``--scheduler tcp://HOST:PORT``).
The file is written one realisation at a time; run the same command again to resume a
killed run (``--no-resume`` starts afresh); a resume also retries realisations that
failed (an error or a numerical failure; a capsize is a result and is kept). Read the
file with ``seasim stats FILE``. Exit status: 0 when every realisation has a result, 1
when any failed (listed with their errors), 2 for bad input.
"""

from __future__ import annotations

import sys


def register(sub) -> None:
    p = sub.add_parser("ensemble", help="Monte-Carlo ensemble of a scenario (local workers or Dask)",
                       description=__doc__)
    add_arguments(p)
    p.set_defaults(func=run)


def add_arguments(p) -> None:
    p.add_argument("scenario", help="scenario TOML file")
    p.add_argument("-n", "--realisations", type=int, default=50, help="number of realisations (default 50)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--workers", type=int, default=None, help="local worker processes (default min(2, cpus))")
    g.add_argument("--scheduler", default=None, metavar="ADDR", help="Dask scheduler address, tcp://HOST:PORT")
    p.add_argument("-o", "--output", default=None, help="ensemble HDF5 file (default <outputs.directory>/ensemble.h5)")
    p.add_argument("--no-resume", action="store_true", help="overwrite OUTPUT instead of completing it")
    p.add_argument("--duration", type=float, default=None, metavar="S", help="override [run] duration_s, s")
    p.add_argument("--no-progress", action="store_true",
                   help="no progress bar: print one line per written realisation instead")


def run(args) -> int:
    from pathlib import Path

    from seasim.ensemble import run_ensemble
    from seasim.scenario import load_scenario

    scenario = load_scenario(args.scenario)
    from seasim.cli.output_paths import default_output_path

    # the same rule as seasim run: [outputs] directory relative to the working directory
    output = Path(args.output) if args.output else default_output_path(scenario, "ensemble.h5")

    def written(c, i, path):
        if args.no_progress:
            print(f"written {path}", flush=True)

    report = run_ensemble(scenario, n_realisations=args.realisations, output=output, workers=args.workers,
                          scheduler=args.scheduler, resume=not args.no_resume, progress=not args.no_progress,
                          duration=args.duration, on_written=written)
    print(f"{report.path}: {report.ran} realisations run now, {report.already_done} found complete, "
          f"{len(report.failed)} failed; {report.backend} backend, {report.workers} workers, "
          f"{report.wall_time:.1f} s")
    events: dict = {}
    for e in report.events.values():
        events[e] = events.get(e, 0) + 1
    if events:
        print("  end events of the realisations run now: " + ", ".join(f"{k} {v}" for k, v in sorted(events.items())))
    for name in report.discarded:
        print(f"  redone: {name} (damaged by an earlier kill: data missing or CRC mismatch)")
    for name in report.retried:
        print(f"  retried: {name} (failed in an earlier run)")
    if report.failed:
        by_error: dict = {}
        for (c, i), err in sorted(report.failed.items()):
            by_error.setdefault(err.splitlines()[0][:300] if err else "?", []).append(f"{c}/{i}" if report.n_conditions > 1
                                                                                     else str(i))
        head = ("every realisation failed" if report.all_failed else
                f"{len(report.failed)} of {report.ran} realisations failed")
        print(f"seasim ensemble: {head}; they are kept in the file with their error and retried when the same "
              "command is run again:", file=sys.stderr)
        for err, which in by_error.items():
            print(f"  realisations {', '.join(which)}: {err}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":  # python -m seasim.cli.ensemble (also what the kill/resume test runs)
    import argparse

    from seasim.cli import main as _main  # noqa: F401  (same error handling as the seasim command)

    parser = argparse.ArgumentParser(prog="python -m seasim.cli.ensemble", description=__doc__)
    add_arguments(parser)
    sys.exit(run(parser.parse_args()))
