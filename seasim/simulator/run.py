"""Run a prepared simulation in compiled chunks; events end it with a reason.

``run_simulation(sim)`` calls the compiled RK4 loop (``seasim.kernels.integrator``) in
chunks of about ``chunk_seconds`` of wall time (the chunk length in steps follows the
measured speed), so that a progress callback is updated and a stop request is honoured
within about that time: ``stop`` (an object with a ``requested`` flag, e.g.
``seasim.simulator.interrupt.StopOnInterrupt``) or, without one, a KeyboardInterrupt
between chunks.  What was computed is kept and the result is marked ``interrupted``.

Events: capsize (roll past the limit on a smooth path), pitch_limit, and
numerical_divergence (a non-finite state, or one step changing roll or pitch by more
than ``seasim.simulator.time_step.ANGLE_STEP_LIMIT``), each with a message.  The result
holds the recorded times, states and per-force body-axis loads, and converts to an
``xarray.Dataset`` (``seasim.results``).
"""

from __future__ import annotations

import math
import time as _time
from dataclasses import dataclass, field

import numpy as np

from seasim.kernels.integrator import (EVENT_ANGLE_JUMP, EVENT_CAPSIZE, EVENT_NAMES, EVENT_NON_FINITE,
                                      EVENT_NONE, EVENT_PITCH_LIMIT)
from seasim.simulator.compiled_loop import compiled_loop
from seasim.simulator.deck_edge import deck_edge_immersion
from seasim.simulator.model import Simulation
from seasim.simulator.time_step import ANGLE_STEP_LIMIT


@dataclass
class SimulationResult:
    """Recorded run: time (n,) [s], states (n, n_state) SI, loads (n, n_forces, 6) [N, N m]
    body axes about G; event ('completed', 'capsize', ...), event_time [s]; interrupted."""

    time: np.ndarray
    states: np.ndarray
    loads: np.ndarray
    force_names: tuple[str, ...]
    state_names: tuple[str, ...]
    event: str
    event_time: float | None
    interrupted: bool
    simulation: Simulation = field(repr=False)
    wall_time: float = 0.0
    steps_done: int = 0
    deck_edge_immersion: np.ndarray | None = None  # (n,) m, > 0: deck edge under the incident surface
    wave_elevation_at_cg: np.ndarray | None = None  # (n,) m
    message: str = ""  # what ended the run, in words

    @property
    def diverged(self) -> bool:
        """Did the run end in numerical divergence (not a physical outcome)?"""
        return self.event == "numerical_divergence"

    @property
    def deck_edge_immersed(self) -> bool:
        """Did the deck edge go under the incident surface at any recorded time (a flag)?"""
        return bool(self.deck_edge_immersion is not None and np.any(self.deck_edge_immersion > 0.0))

    @property
    def roll(self) -> np.ndarray:
        return self.states[:, 3]

    def to_dataset(self, **provenance):
        from seasim.results.dataset import result_dataset

        return result_dataset(self, **provenance)


def _system(sim: Simulation):
    return (tuple(f.params for f in sim.forces), float(sim.mass), np.ascontiguousarray(sim.inertia, dtype=np.float64),
            np.ascontiguousarray(sim.inverse_mass), np.zeros((3, 3)), np.zeros(6))


def _event_message(event: int, sim: Simulation, time: float, before: np.ndarray | None, after: np.ndarray) -> str:
    names = sim.state_names
    if event == EVENT_NON_FINITE:
        bad = [names[i] for i in np.flatnonzero(~np.isfinite(after))]
        return (f"numerical divergence at t = {time:.6g} s: non-finite state ({', '.join(bad[:6])}); a force or "
                f"the integration blew up, not a physical outcome; reduce dt (now {sim.dt:g} s)")
    if event == EVENT_ANGLE_JUMP and before is None:
        return (f"numerical divergence at t = {time:.6g} s: roll or pitch changed by more than "
                f"{math.degrees(ANGLE_STEP_LIMIT):g} deg in one step of {sim.dt:g} s; not a capsize: reduce dt or "
                "check the force models")
    if event == EVENT_ANGLE_JUMP:
        jumps = {n: abs(math.degrees(after[i] - before[i])) for n, i in (("roll", 3), ("pitch", 4))}
        which = max(jumps, key=jumps.get)
        return (f"numerical divergence at t = {time:.6g} s: {which} changed by {jumps[which]:.3g} deg in one step "
                f"of {sim.dt:g} s (limit {math.degrees(ANGLE_STEP_LIMIT):g} deg per step); not a capsize: "
                "reduce dt or check the force models")
    if event == EVENT_CAPSIZE:
        return (f"capsize at t = {time:.6g} s: roll {math.degrees(after[3]):.4g} deg passed the limit "
                f"{math.degrees(sim.roll_limit):g} deg")
    if event == EVENT_PITCH_LIMIT:
        return f"pitch {math.degrees(after[4]):.4g} deg at t = {time:.6g} s: near 90 deg the Euler angles are singular"
    return ""


def run_simulation(sim: Simulation, *, chunk_steps: int | None = None, chunk_seconds: float = 0.25,
                   progress=None, stop=None) -> SimulationResult:
    """March ``sim`` to its duration (or an event).  Chunks last about ``chunk_seconds`` of
    wall time (or exactly ``chunk_steps`` steps if given); progress(steps_done, n_steps) is
    called after each; ``stop.requested`` true ends the run as interrupted.  Returns a
    ``SimulationResult``."""
    system = _system(sim)
    loop = compiled_loop([f.kernel for f in sim.forces],
                         {i: f.post_kernel for i, f in enumerate(sim.forces) if f.post_kernel is not None})
    n_forces = len(sim.forces)
    state = sim.initial_state.copy()
    n_rec_max = sim.n_steps // sim.record_every + 2
    times = np.empty(n_rec_max)
    states = np.empty((n_rec_max, state.shape[0]))
    loads_out = np.empty((n_rec_max, n_forces, 6))
    loads = np.zeros((n_forces, 6))
    n_rec = 0
    done = 0
    event = EVENT_NONE
    interrupted = False
    before = state.copy()
    fixed = int(chunk_steps) if chunk_steps else 0
    n_next = fixed or 8  # a short first chunk measures the speed (and compiles the loop)
    started = _time.perf_counter()
    try:
        while done < sim.n_steps:
            if stop is not None and stop.requested:
                interrupted = True
                break
            n = min(n_next, sim.n_steps - done)
            last = done + n == sim.n_steps
            tic = _time.perf_counter()
            before[:] = state
            steps, recs, event = loop.rk4_run(system, 0.0, sim.dt, n, done, sim.record_every, last,
                                              state, 3, 4, sim.roll_limit, ANGLE_STEP_LIMIT, loads,
                                              times[n_rec:], states[n_rec:], loads_out[n_rec:])
            done += steps
            n_rec += recs
            if not fixed:
                per_step = (_time.perf_counter() - tic) / max(steps, 1)
                n_next = max(1, min(int(chunk_seconds / per_step) if per_step > 0 else 2 * n + 8, 2 * n + 8))
            if progress is not None:
                progress(done, sim.n_steps)
            if event != EVENT_NONE:
                break
    except KeyboardInterrupt:
        interrupted = True
    event_name = EVENT_NAMES[event] if not interrupted else "interrupted"
    message = ""
    if event != EVENT_NONE and n_rec:
        # the state before the event step is the previous record when every step is recorded
        prev = states[n_rec - 2] if n_rec >= 2 and sim.record_every == 1 else (before if steps == 1 else None)
        message = _event_message(event, sim, float(times[n_rec - 1]), prev, states[n_rec - 1])
    elif interrupted:
        message = f"interrupted at t = {done * sim.dt:.6g} s of {sim.n_steps * sim.dt:.6g} s"
    wall = _time.perf_counter() - started
    ctx = sim.context
    ok = np.all(np.isfinite(states[:n_rec]), axis=1)
    immersion = np.full(n_rec, np.nan)
    zeta_g = np.full(n_rec, np.nan)
    if np.any(ok):
        immersion[ok], zeta_g[ok] = deck_edge_immersion(times[:n_rec][ok], states[:n_rec][ok], sim.cg_body,
                                                        ctx.vertices, ctx.waves)
    return SimulationResult(time=times[:n_rec].copy(), states=states[:n_rec].copy(),
                            loads=loads_out[:n_rec].copy(), force_names=tuple(f.name for f in sim.forces),
                            state_names=sim.state_names, event=event_name,
                            event_time=float(times[n_rec - 1]) if event != EVENT_NONE and n_rec else None,
                            interrupted=interrupted, simulation=sim,
                            wall_time=wall, steps_done=done, deck_edge_immersion=immersion,
                            wave_elevation_at_cg=zeta_g, message=message)
