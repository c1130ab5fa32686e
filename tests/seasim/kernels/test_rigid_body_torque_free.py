"""The rigid-body kinetics with rotation: a torque-free asymmetric body in the simulator.

Every hydrostatic energy test keeps u = v = r = 0, so the Coriolis and centripetal terms
of ``rigid_body_derivative`` (m omega x v, omega x I omega) and the Euler-angle
kinematics at large angles are exercised here: the ship's mass and an asymmetric inertia
(radii of gyration 7, 24, 26 m: I_xx < I_yy < I_zz, like a ship), gravity the only force
(it acts at G: no moment), all six DOFs free, integrated by the simulator's compiled RK4
loop (``build_simulation`` / ``run_simulation``). Euler's equations then say:

* the rotational energy 0.5 omega . I omega and the angular momentum R I omega in the
  earth frame are constant; the earth-frame velocity of G is v_0 - g t e_z (free fall),
  which holds only if m omega x v is right;
* rotation about the intermediate axis (y) is unstable: a perturbation grows as
  exp(lambda t), lambda = Omega sqrt((I_y - I_x)(I_z - I_y) / (I_x I_z)), and the body
  tumbles (omega_y reverses: the tennis-racket, or Dzhanibekov, effect);
* rotation about the minor (x) and major (z) axes is stable: a perturbation nutates at
  nu = Omega sqrt((I_j - I_a)(I_k - I_a) / (I_j I_k)) (a the spin axis) without growing.

The pitch-axis spin starts heeled 90 deg (body y vertical): Z-Y-X Euler angles are
singular at 90 deg of pitch. The tumble then tilts the body by the separatrix's angle
only: at mid-tumble the momentum lies in the body x-z plane at atan(r) from z,
r = sqrt((1/I_y - 1/I_z) / (1/I_x - 1/I_y)), so the pitch peaks at atan(r) = 6.7 deg.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from seasim.kernels.rigid_body import kinetic_energy
from seasim.scenario.model import ShipSpec
from seasim.ship import ship_from_spec
from seasim.simulator import build_simulation, run_simulation

G = 9.80665
OMEGA = 0.5   # rad/s, the spin
DT = 0.02     # s: Omega dt = 0.01
DURATION = 60.0


@pytest.fixture(scope="module")
def body():
    return ship_from_spec(ShipSpec(hull="box", resolution="1k", loading="even-keel", kxx=7.0, kyy=24.0, kzz=26.0))


def rotation(phi, theta, psi):
    """R = Rz(psi) Ry(theta) Rx(phi), body to earth (written out here, independent of the kernels)."""
    cf, sf, ct, st, cp, sp = (math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta), math.cos(psi),
                              math.sin(psi))
    rx = np.array([[1.0, 0.0, 0.0], [0.0, cf, -sf], [0.0, sf, cf]])
    ry = np.array([[ct, 0.0, st], [0.0, 1.0, 0.0], [-st, 0.0, ct]])
    rz = np.array([[cp, -sp, 0.0], [sp, cp, 0.0], [0.0, 0.0, 1.0]])
    return rz @ ry @ rx


def spin(body, rates, *, heel=0.0, velocity=(0.0, 0.0, 0.0)):
    state = np.zeros(12)
    state[3] = heel
    state[6:9] = velocity
    state[9:12] = rates
    sim = build_simulation(body, None, forces=("gravity",), dt=DT, duration=DURATION, initial_state=state,
                           roll_limit=1e9)   # the roll angle of a spinning body grows without bound
    res = run_simulation(sim)
    assert res.event == "completed"
    np.testing.assert_allclose(sim.inertia, np.diag(np.diag(sim.inertia)), rtol=0, atol=0)
    return sim, res


def nutation_frequency(t, x):
    """Angular frequency of an oscillating record from its interpolated upward zero crossings."""
    i = np.flatnonzero((x[:-1] < 0.0) & (x[1:] >= 0.0))
    crossings = t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i])
    assert crossings.size >= 3
    return 2 * math.pi * (crossings.size - 1) / (crossings[-1] - crossings[0])


def test_intermediate_axis_tumbles_and_energy_and_momentum_are_conserved(body):
    eps = 1e-7
    sim, res = spin(body, (eps * OMEGA, OMEGA, 0.0), heel=math.pi / 2, velocity=(3.0, -2.0, 1.0))
    ix, iy, iz = np.diag(sim.inertia)
    assert ix < iy < iz
    s = res.states
    # invariants. Bounds 1e-7: RK4's local error ~ (Omega dt)^5 = 1e-10 over 3,000 steps
    # (measured: energy 1.4e-10, momentum 5.5e-10 of their size)
    rot_energy = 0.5 * np.einsum("ni,ij,nj->n", s[:, 9:12], sim.inertia, s[:, 9:12])
    momentum = np.array([rotation(*x[3:6]) @ (sim.inertia @ x[9:12]) for x in s])
    assert np.abs(rot_energy / rot_energy[0] - 1).max() < 1e-7
    assert np.abs(momentum - momentum[0]).max() < 1e-7 * np.linalg.norm(momentum[0])
    # the spin stays about the vertical: the momentum is (0, 0, I_y Omega) in the earth frame
    np.testing.assert_allclose(momentum[0], [0.0, 0.0, iy * OMEGA], rtol=0, atol=1e-6 * iy * OMEGA)
    # free fall of G, seen from the rotating body axes (tests m omega x v); bound 1e-7 of
    # the final speed, as above (measured 2.6e-10)
    velocity = np.array([rotation(*x[3:6]) @ x[6:9] for x in s])
    expected = velocity[0] + np.outer(res.time, [0.0, 0.0, -G])
    assert np.abs(velocity - expected).max() < 1e-7 * np.linalg.norm(expected[-1])
    # and the total energy, kinetic (6x6 mass matrix) plus m g z_G, with it (the fall's
    # energy is 2,400 x the spin's: bound 1e-6 of the spin's, measured 7e-8)
    total = np.array([kinetic_energy(x, sim.mass_matrix) for x in s]) + sim.mass * G * s[:, 2]
    assert np.abs(total - total[0]).max() < 1e-6 * rot_energy[0]
    # the tennis racket: the perturbation grows at lambda (measured within 2e-6; bound
    # 1 %), then omega_y reverses, the body tilting by the separatrix's angle (measured
    # within 0.2 %; bound 2 %)
    lam = OMEGA * math.sqrt((iy - ix) * (iz - iy) / (ix * iz))
    p = np.abs(s[:, 9])
    first_large = np.argmax(p > 1e-2 * OMEGA)
    window = (p > 1e-5 * OMEGA) & (np.arange(p.size) < first_large)
    assert window.sum() > 50
    growth = np.polyfit(res.time[window], np.log(p[window]), 1)[0]
    assert growth == pytest.approx(lam, rel=0.01)
    assert s[:, 10].min() < -0.99 * OMEGA
    r = math.sqrt((1 / iy - 1 / iz) / (1 / ix - 1 / iy))
    assert np.abs(s[:, 4]).max() == pytest.approx(math.atan(r), rel=0.02)


@pytest.mark.parametrize("axis", [0, 2], ids=["minor_axis_x", "major_axis_z"])
def test_minor_and_major_axes_are_stable_and_nutate_at_eulers_frequency(body, axis):
    eps = 1e-3
    rates = np.full(3, eps * OMEGA)
    rates[axis] = OMEGA
    sim, res = spin(body, rates)
    inertia = np.diag(sim.inertia)
    w = res.states[:, 9:12]
    others = [j for j in range(3) if j != axis]
    # bounded: the off-axis rates stay at the size they started (measured 1.09x and 1.20x
    # of the initial sqrt(2) eps Omega; bound 2x) and the spin rate changes at second
    # order only (measured 1.3 eps^2 and 0.36 eps^2; bound 10 eps^2)
    assert np.abs(w[:, others]).max() < 2 * math.sqrt(2) * eps * OMEGA
    assert np.abs(w[:, axis] / OMEGA - 1).max() < 10 * eps ** 2
    # nutation frequency of the linearised Euler equations; bound 0.1 % (4 and 7 cycles timed
    # by interpolated zero crossings, dt = 1/700 to 1/400 of a period; measured 2e-7)
    ia, (ij, ik) = inertia[axis], inertia[others]
    nu = OMEGA * math.sqrt((ij - ia) * (ik - ia) / (ij * ik))
    assert nutation_frequency(res.time, w[:, others[0]]) == pytest.approx(nu, rel=1e-3)
    # the spin axis stays where it started: pitch (and, for the x spin, the heading) small
    assert np.degrees(np.abs(res.states[:, 4]).max()) < 1.0
