"""One ensemble task, run in a worker: (condition, realisation) -> compact arrays + summary.

The worker builds and runs the simulation itself and returns only what the ensemble
file keeps (time, heave, roll, pitch as float64 arrays in s, m, rad, rad, and a few
summary numbers), never the SimulationResult: the parent process stays small. A
failure becomes ``{"error": traceback text}`` so that one realisation cannot stop the
others.
"""

from __future__ import annotations

import math
import time
import traceback
import warnings

import numpy as np

RECORDED_STATES = {"heave": "z", "roll": "roll", "pitch": "pitch"}  # dataset name -> state name


def realisation_summary(time_s: np.ndarray, roll: np.ndarray) -> dict:
    """Max |roll| and roll standard deviation of a record (rad)."""
    return {"max_abs_roll": float(np.max(np.abs(roll))) if roll.size else math.nan,
            "roll_std": float(np.std(roll)) if roll.size else math.nan,
            "duration": float(time_s[-1] - time_s[0]) if time_s.size > 1 else 0.0}


def run_task(task: dict) -> dict:
    """Run one realisation. ``task``: raw, condition, condition_index, realisation, source,
    base_dir, duration (s or None), progress_dir (None, or where to report steps done). Returns the payload the ensemble store writes."""
    from seasim.ensemble.conditions import realisation_scenario

    start = time.perf_counter()
    out = {"condition_index": int(task["condition_index"]), "realisation": int(task["realisation"])}
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            scenario = realisation_scenario(task["raw"], task["condition"], task["realisation"],
                                            source=task["source"], base_dir=task["base_dir"],
                                            duration=task.get("duration"))
            from seasim.scenario.build import simulation_of
            from seasim.simulator import run_simulation

            from seasim.ensemble.progress import report_steps

            sim = simulation_of(scenario)
            directory = task.get("progress_dir")
            result = run_simulation(sim, progress=None if not directory else (
                lambda done, total: report_steps(directory, out["condition_index"], out["realisation"], done)))
        names = list(result.state_names)
        arrays = {"time": np.ascontiguousarray(result.time, dtype=np.float64)}
        for key, state in RECORDED_STATES.items():
            arrays[key] = np.ascontiguousarray(result.states[:, names.index(state)], dtype=np.float64)
        out.update(arrays=arrays, seed=int(scenario.sea.seed), dt=float(sim.dt) * int(scenario.run.record_every),
                   event=str(result.event),
                   event_time=math.nan if result.event_time is None else float(result.event_time),
                   deck_edge_immersed=bool(result.deck_edge_immersed),
                   warnings=sorted({str(w.message) for w in caught}),
                   **realisation_summary(arrays["time"], arrays["roll"]))
        del result, sim
    except Exception as exc:  # noqa: BLE001 -- recorded in the file, the ensemble goes on
        out["error"] = f"{type(exc).__name__}: {exc}\n{traceback.format_exc()}"
    out["wall_time"] = time.perf_counter() - start
    return out
