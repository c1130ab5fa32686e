"""The roll-damping force inside the simulator's compiled RK4 loop, analysed back by seasim.decay.

Closes the loop settings -> force model (``seasim.forces.roll_damping``) -> the simulator's
compiled time loop (``build_simulation`` / ``run_simulation``: hydrostatics on the hull
mesh, gravity, 6-DOF rigid body with heave and pitch free) -> decay analysis: a roll decay
of the box barge with M(p) = b1 p + b2 p|p| must give back zeta = b1 / (2 sqrt(I44 C44))
and p2 = b2 / I44.

The box is loaded with KG = 1 m (GM = 7.56 m, T_0 = 5.1 s) so that its wall-sided GZ =
sin(phi) (GM + BM tan^2(phi) / 2) is nearly linear: the stiffening is 1.1 % at 10 deg.
"""

from __future__ import annotations

import math

import pytest

from seasim.damping import PolynomialRollDamping, quadratic_for_damping_ratio
from seasim.decay import analyze_roll_decay
from seasim.scenario.model import ShipSpec
from seasim.ship import ship_from_spec
from seasim.simulator import build_simulation, run_simulation

G = 9.80665


@pytest.fixture(scope="module")
def stiff_box():
    ship = ship_from_spec(ShipSpec(hull="box", resolution="1k", loading="even-keel", kg=1.0))
    i44 = ship.mass * ship.kxx ** 2
    c44 = ship.rho * G * ship.volume * ship.gm
    return ship, i44, c44


def decay(ship, model, initial_roll_deg, periods, natural_period):
    b1, b2, b3 = model.coefficients()
    sim = build_simulation(ship, None, dofs=("heave", "roll", "pitch"), dt=natural_period / 200.0,
                           duration=periods * natural_period, initial_roll=math.radians(initial_roll_deg),
                           force_settings={"roll_damping": {"model": "polynomial", "b1_Nms": b1, "b2_Nms2": b2,
                                                            "b3_Nms3": b3}})
    res = run_simulation(sim)
    assert res.event == "completed"
    assert sim.settings["force_settings"]["roll_damping"]["b2_Nms2"] == pytest.approx(b2, rel=1e-15)
    return res


def test_simulator_decay_with_the_damping_force_gives_back_zeta_and_p2(stiff_box):
    ship, i44, c44 = stiff_box
    w0 = math.sqrt(c44 / i44)
    zeta, p2 = 0.03, 0.2
    model = PolynomialRollDamping(b1=2 * zeta * w0 * i44, b2=p2 * i44)
    res = decay(ship, model, 10.0, 14, 2 * math.pi / w0)
    r = analyze_roll_decay(res.time, res.roll, virtual_inertia=i44)
    # Bounds 0.1 % on omega_0, 1 % on zeta, 3 % on p2 and B2: the first-order decrement
    # model of the analysis (+0.7 % on p2 on an exactly linear oscillator) and the box's
    # GZ stiffening at the larger amplitudes, which the analysis reads as a little less
    # quadratic damping (measured: omega_0 +0.04 %, zeta +0.2 %, p2 -1.5 %).
    assert r.natural_frequency == pytest.approx(w0, rel=1e-3)
    assert r.zeta == pytest.approx(zeta, rel=1e-2)
    assert r.p2 == pytest.approx(p2, rel=3e-2)
    assert r.b2 == pytest.approx(model.b2, rel=3e-2)


def test_equivalent_quadratic_decays_like_its_zeta_at_the_design_amplitude(stiff_box):
    # quadratic_for_damping_ratio gives the b2 whose energy-equivalent zeta at phi_a is
    # 0.05: the measured zeta_eq of the swing around phi_a must be 0.05 (within 3 %;
    # measured -0.2 %), with no linear part (|zeta| < 2e-3; measured 1e-4).
    ship, i44, c44 = stiff_box
    w0 = math.sqrt(c44 / i44)
    amp = math.radians(10.0)
    model = quadratic_for_damping_ratio(zeta=0.05, roll_amplitude=amp, virtual_inertia=i44, restoring=c44)
    res = decay(ship, model, 20.0, 10, 2 * math.pi / w0)
    r = analyze_roll_decay(res.time, res.roll)
    assert abs(r.zeta) < 2e-3
    assert float(r.equivalent_damping_ratio(amp)) == pytest.approx(0.05, rel=3e-2)
