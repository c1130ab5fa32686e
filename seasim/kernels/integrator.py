"""Classic fixed-step 4th-order Runge-Kutta time loop, compiled whole (numba, SI).

Force models (``seasim.forces``) share one kernel signature:

    kernel(t, state, params, out6, dstate) -> None

``params`` is the model's own tuple of arrays/scalars, ``out6`` (zeroed before the
call) receives the body-axis force [N] and moment about G [N m], and ``dstate`` the
time derivatives of the model's extra states (indices it carries in ``params``).

Composition.  numba cannot cache a function that takes compiled functions as
arguments (the type of a dispatcher argument holds its address, so every process
misses the cache and recompiles the loop: ~20 s).  So the loop is *generated once per
combination of force models*: ``six_dof_loop_source(kernels)`` is the text of a small
module in which each force kernel is a global, the right-hand side calls them in turn
and sums their loads, and the RK4 loop below (``RK4_LOOP_SOURCE``) calls that
right-hand side; all ``@njit(cache=True)``.  ``seasim.simulator.compiled_loop`` writes
it to a cache directory and imports it, so a second process loads it from numba's
cache.  The same loop text serves the reduced 1-DOF roll model (``loop_source_for``).

Every force is evaluated at every stage.  The loop records the state, and each
force's load (at the recorded state: the first stage of the next step), every
``record_every`` steps.  Events end a run with a reason instead of a crash
(``EVENT_*``): roll beyond ``roll_limit`` (capsize), pitch beyond
``rigid_body.PITCH_LIMIT`` (the Euler-angle kinematics are singular at 90 deg), and
numerical divergence: a non-finite state, or one step that changes roll or pitch by
more than ``angle_step_limit`` [rad].  Divergence is tested first, so a state thrown
past the roll limit by a runaway step is never reported as a capsize.
"""

from __future__ import annotations

EVENT_NONE = 0
EVENT_CAPSIZE = 1
EVENT_NON_FINITE = 2
EVENT_PITCH_LIMIT = 3
EVENT_ANGLE_JUMP = 4
EVENT_NAMES = {EVENT_NONE: "completed", EVENT_CAPSIZE: "capsize", EVENT_NON_FINITE: "numerical_divergence",
               EVENT_PITCH_LIMIT: "pitch_limit", EVENT_ANGLE_JUMP: "numerical_divergence"}

RK4_LOOP_SOURCE = '''
@njit(cache=True)
def check_event(state, roll_index, pitch_index, roll_limit, roll_before, pitch_before, angle_step_limit):
    for i in range(state.shape[0]):
        if not math.isfinite(state[i]):
            return 2
    if roll_index >= 0 and abs(state[roll_index] - roll_before) > angle_step_limit:
        return 4
    if pitch_index >= 0 and abs(state[pitch_index] - pitch_before) > angle_step_limit:
        return 4
    if roll_index >= 0 and abs(state[roll_index]) > roll_limit:
        return 1
    if pitch_index >= 0 and abs(state[pitch_index]) > PITCH_LIMIT:
        return 3
    return 0


@njit(cache=True)
def rk4_run(system, t0, dt, n_steps, step_offset, record_every, record_final, state,
            roll_index, pitch_index, roll_limit, angle_step_limit, loads, times_out, states_out, loads_out):
    """March state (overwritten) n_steps of dt [s]: step i of this chunk starts at
    t0 + (step_offset + i) dt (t0 the run's time origin, so that the result does not depend
    on how the run is cut into chunks); records (time, state, loads)
    at global steps (step_offset + i) that are multiples of record_every, and after the last
    step if record_final.  On an event the offending state is the last record and the loop
    stops.  Returns (steps_done, records_written, event_code)."""
    n_state = state.shape[0]
    k1 = np.empty(n_state)
    k2 = np.empty(n_state)
    k3 = np.empty(n_state)
    k4 = np.empty(n_state)
    tmp = np.empty(n_state)
    n_rec = 0
    half = 0.5 * dt
    for i in range(n_steps):
        t = t0 + (step_offset + i) * dt
        derivative(t, state, system, loads, k1)
        if (step_offset + i) % record_every == 0:
            times_out[n_rec] = t
            states_out[n_rec, :] = state
            loads_out[n_rec, :, :] = loads
            n_rec += 1
        for j in range(n_state):
            tmp[j] = state[j] + half * k1[j]
        derivative(t + half, tmp, system, loads, k2)
        for j in range(n_state):
            tmp[j] = state[j] + half * k2[j]
        derivative(t + half, tmp, system, loads, k3)
        for j in range(n_state):
            tmp[j] = state[j] + dt * k3[j]
        derivative(t + dt, tmp, system, loads, k4)
        roll_before = state[roll_index] if roll_index >= 0 else 0.0
        pitch_before = state[pitch_index] if pitch_index >= 0 else 0.0
        for j in range(n_state):
            state[j] += dt * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]) / 6.0
        event = check_event(state, roll_index, pitch_index, roll_limit, roll_before, pitch_before,
                            angle_step_limit)
        if event != 0:
            times_out[n_rec] = t + dt
            states_out[n_rec, :] = state
            if event != 2:
                derivative(t + dt, state, system, loads, k1)
            loads_out[n_rec, :, :] = loads
            return i + 1, n_rec + 1, event
    if record_final and (step_offset + n_steps) % record_every == 0:
        t = t0 + (step_offset + n_steps) * dt
        derivative(t, state, system, loads, k1)
        times_out[n_rec] = t
        states_out[n_rec, :] = state
        loads_out[n_rec, :, :] = loads
        n_rec += 1
    return n_steps, n_rec, 0
'''

_HEADER = '''"""Generated by seasim.kernels.integrator for {what}; do not edit (re-generated on demand)."""
import math
import numpy as np
from numba import njit
from seasim.kernels.rigid_body import N_RIGID, PITCH_LIMIT, rigid_body_derivative
'''

_SIX_DOF_RHS = '''

@njit(cache=True)
def derivative(t, state, system, loads, dstate):
    """Sum of the force models' body loads about G, then the rigid-body dynamics.
    system = (params tuple, mass, inertia (3, 3), inverse_mass (6, 6), R work, tau work)."""
    params = system[0]
    tau = system[5]
    for i in range(N_RIGID, state.shape[0]):
        dstate[i] = 0.0
    for j in range(6):
        tau[j] = 0.0
    for n in range(loads.shape[0]):
        for j in range(6):
            loads[n, j] = 0.0
{calls}
    for n in range(loads.shape[0]):
        for j in range(6):
            tau[j] += loads[n, j]
    rigid_body_derivative(state, tau, system[1], system[2], system[3], system[4], dstate)
{posts}
'''

def _import_line(alias: str, function) -> str:
    return f"from {function.__module__} import {function.__name__} as {alias}\n"


def six_dof_loop_source(kernels, post_kernels=None) -> str:
    """Source of the module (``derivative``, ``rk4_run``) for the 6-DOF ship with these
    force kernels (compiled functions of the common signature), evaluated in this order;
    ``system[0]`` must hold their params in the same order.  post_kernels: {index: kernel}
    of models whose extra states need the body accelerations: ``post(t, state, params,
    dstate)`` is called after the rigid-body solve, with dstate[6:12] known."""
    post_kernels = post_kernels or {}
    imports = "".join(_import_line(f"force_{i}", k.py_func if hasattr(k, "py_func") else k)
                      for i, k in enumerate(kernels))
    imports += "".join(_import_line(f"post_{i}", k.py_func if hasattr(k, "py_func") else k)
                       for i, k in sorted(post_kernels.items()))
    calls = "\n".join(f"    force_{i}(t, state, params[{i}], loads[{i}], dstate)" for i in range(len(kernels)))
    posts = "\n".join(f"    post_{i}(t, state, params[{i}], dstate)" for i in sorted(post_kernels))
    names = ", ".join(f"{k.__module__}.{k.__name__}" for k in kernels)
    return (_HEADER.format(what=f"the 6-DOF ship with forces {names}") + imports
            + _SIX_DOF_RHS.format(calls=calls or "    pass", posts=posts) + RK4_LOOP_SOURCE)


def loop_source_for(derivative) -> str:
    """Source of the module whose ``rk4_run`` integrates the compiled right-hand side
    ``derivative(t, state, system, loads, dstate)`` (e.g. the 1-DOF roll model)."""
    f = derivative.py_func if hasattr(derivative, "py_func") else derivative
    return _HEADER.format(what=f"{f.__module__}.{f.__name__}") + _import_line("derivative", f) + RK4_LOOP_SOURCE
