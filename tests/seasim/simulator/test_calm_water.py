"""Calm water: equilibrium is kept, energy is conserved without damping (RK4 4th order),
roll decay recovers the natural period from GM and the damping given."""

import math

import numpy as np
import pytest

from seasim.decay.analysis import analyze_roll_decay
from seasim.kernels.froude_krylov import clip_wetted_triangles, place_vertices
from seasim.kernels.hull_force import HydrostaticFroudeKrylov
from seasim.kernels.rigid_body import kinetic_energy
from seasim.simulator import build_simulation, run_simulation

NO_DAMPING = {"roll_damping": {"model": "polynomial"}}
G = 9.80665


def test_box_released_at_equilibrium_stays_there(box_ship):
    # All six DOFs free, 120 s.  The equilibrium solver's residual is ~1e-11 of m g; the
    # forces at rest are then round-off, so the drift must stay at round-off level:
    # bound 1e-9 m and 1e-9 rad (measured: 6e-12 m in sway, 3e-15 rad).
    sim = build_simulation(box_ship, None, dt=0.1, duration=120.0, force_settings=NO_DAMPING)
    res = run_simulation(sim)
    assert res.event == "completed"
    drift = np.abs(res.states[:, :6] - res.states[0, :6]).max(axis=0)
    assert drift[:3].max() < 1e-9, drift
    assert drift[3:].max() < 1e-9, drift


def test_kcs_released_at_equilibrium_stays_there(kcs_ship):
    # KCS 1k: the library mesh is exactly port-starboard symmetric, so the heel-free
    # equilibrium is upright (below 1e-9 rad).  Heave/pitch/roll free; drift bound
    # 1e-9 m, 1e-9 rad over 60 s.
    sim = build_simulation(kcs_ship, None, dofs=("heave", "roll", "pitch"), dt=0.1, duration=60.0,
                           force_settings=NO_DAMPING)
    res = run_simulation(sim)
    drift = np.abs(res.states[:, :6] - res.states[0, :6]).max(axis=0)
    assert drift[2] < 1e-9 and drift[3:5].max() < 1e-9, drift
    assert abs(res.states[0, 3]) < 1e-9, f"list {math.degrees(res.states[0, 3]):.3g} deg"


def hydrostatic_energy(hull, state, cg_body, mass, rho=1025.0, g=G):
    """m g z_G - rho g int_V z dV; int_V z dV = int_wet (z^2 / 2) n_z dS (divergence theorem,
    the waterplane z = 0 contributes nothing), exact with the edge-midpoint rule."""
    from seasim.simulator import body_origin_pose

    pose = body_origin_pose(state, cg_body)
    ve = np.empty((3, hull.vertices.shape[0]))
    place_vertices(hull.vertices, pose, ve)
    h = -ve[2].copy()
    (_, _, _, edge_point, points, _, _, tri, tri_points, _) = hull.work_arrays()
    n_tri, _ = clip_wetted_triangles(ve, h, hull.faces, hull.edges, hull.face_edges, edge_point, points, tri,
                                     tri_points)
    total = 0.0
    for n in range(n_tri):
        a, b, c = tri[n, 0:3], tri[n, 3:6], tri[n, 6:9]
        sz = 0.5 * tri[n, 9] * np.cross(b - a, c - a)[2]
        zq = points[2, tri_points[n]]
        total += sz * np.mean(0.5 * zq ** 2)
    return mass * g * state[2] - rho * g * total


def run_free_roll(ship, dt, duration=40.0):
    sim = build_simulation(ship, None, dofs=("heave", "roll", "pitch"), dt=dt, duration=duration,
                           initial_roll=math.radians(10.0), force_settings=NO_DAMPING)
    return sim, run_simulation(sim)


def test_energy_conserved_without_damping_and_rk4_is_fourth_order(box_ship):
    hull = HydrostaticFroudeKrylov(box_ship.mesh.vertices, box_ship.mesh.faces)
    sim, res = run_free_roll(box_ship, 0.05, duration=200.0)  # ~23 roll periods of 8.8 s
    energy = np.array([kinetic_energy(s, sim.mass_matrix) + hydrostatic_energy(hull, s, sim.cg_body, sim.mass)
                       for s in res.states[::40]])
    swing = hydrostatic_energy(hull, res.states[0], sim.cg_body, sim.mass) - hydrostatic_energy(
        hull, sim.initial_state * np.r_[1, 1, 1, 0, 1, 1, np.ones(6)], sim.cg_body, sim.mass)
    # The energy of the 10 deg swing is ~ 0.5 C44 phi^2; RK4 at dt = T/175 keeps it to 1e-6 of
    # that over ~23 periods (measured 1.2e-7).
    drift = np.abs(energy - energy[0]).max() / swing
    assert swing > 0 and drift < 1e-6, drift
    # Order: final roll error against a dt/8 reference falls by ~16 per halving of dt
    # (measured orders 3.75 for 0.4 -> 0.2 s and 3.98 for 0.2 -> 0.1 s).
    ref = run_free_roll(box_ship, 0.4 / 8)[1].states[-1]
    errors = [abs(run_free_roll(box_ship, dt)[1].states[-1][3] - ref[3]) for dt in (0.4, 0.2)]
    order = math.log2(errors[0] / errors[1])
    assert 3.6 < order < 4.4, (errors, order)


def test_roll_decay_recovers_natural_period_and_damping(box_ship):
    # Fraction of critical zeta = 0.03 on I44 (no radiation: A44 = 0).  Heave and pitch free.
    zeta = 0.03
    sim = build_simulation(box_ship, None, dofs=("heave", "roll", "pitch"), dt=0.05, duration=200.0,
                           initial_roll=math.radians(3.0),
                           force_settings={"roll_damping": {"model": "fraction_of_critical", "zeta": zeta}})
    res = run_simulation(sim)
    analysis = analyze_roll_decay(res.time, res.roll)
    i44 = box_ship.mass * box_ship.kxx ** 2
    c44 = box_ship.rho * G * box_ship.volume * box_ship.gm
    t_natural = 2 * math.pi * math.sqrt(i44 / c44)
    # 1 %: the wall-sided box's GZ = GM sin(phi) + (BM/2) tan^2(phi) sin(phi) stiffens the
    # roll by < 0.2 % at 3 deg, and the backbone fit removes the amplitude dependence.
    assert analysis.small_amplitude_natural_period == pytest.approx(t_natural, rel=0.01)
    assert analysis.zeta == pytest.approx(zeta, rel=0.01)
