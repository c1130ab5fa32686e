"""S175 (ITTC loading, KG 9.55 m, 1k mesh) heave and pitch at forward speed: the simulator
against the frequency-domain linearisation of the same model
(:func:`seasim.radiation.rao.time_domain_model_rao`: STF speed terms of the radiation,
Capytaine's forward-speed diffraction from the database's speed axis at the wave frequency).

The database ``seasim/data/bem/s175-1k-kg955.h5`` is shipped (``seasim bem`` on the library
1k mesh, KG 9.55 m; speed axis by ``tools/forward_speed_database.py``): a missing one fails.
Bound 5 %: the nonlinear Froude-Krylov force on the instantaneous hull (1 m wave), the
state-space fit (whose B(omega -> 0) step the speed terms leave out), RK4 at dt 0.1 s and
the 140 s fit window. Measured (-s prints them): ``python tools/rao_forward_speed.py --hull
s175 --database seasim/data/bem/s175-1k-kg955.h5 --kg 9.55 --loading ittc --time-domain``.
Capytaine's own forward-speed RAO is printed beside, not asserted (its radiation is the 3-D
forward-speed solution, not STF's; see the README table).
"""

import math
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[3]
DATABASE = ROOT / "seasim" / "data" / "bem" / "s175-1k-kg955.h5"
sys.path.insert(0, str(ROOT / "tools"))

LPP = 175.0
KNOT = 0.514444


def shipped():
    assert DATABASE.is_file(), (f"{DATABASE} is not shipped: seasim bem <scenario with hull s175, 1k, kg_m 9.55> "
                                "-o it, then python tools/forward_speed_database.py it --hull s175")
    return str(DATABASE)


def run_case(speed, lam_ratio, heading=math.pi, a=0.5, duration=300.0):
    from rao_forward_speed import build_ship, heave_pitch_simulation, restoring_matrix

    from seasim.radiation.database import read_database
    from seasim.radiation.forward_speed_database import read_forward_speed
    from seasim.radiation.rao import time_domain_model_rao

    db = shipped()
    ds, fs = read_database(db), read_forward_speed(db)
    assert fs is not None, f"{db} has no forward-speed axis (python tools/forward_speed_database.py)"
    ship = build_ship("s175", "1k", "ittc", 9.55)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        amp, sim, w0, we = heave_pitch_simulation(ship, db, lam_ratio, speed, amplitude=a, duration=duration,
                                                  heading=heading)
    M, C = np.diag([sim.mass, sim.inertia[1, 1]]), restoring_matrix(sim)
    fd = np.abs(time_domain_model_rao(ds, M, C, w0, speed=speed, heading=heading, forward_speed=fs)) * a
    return amp, fd, sim, w0, we


def test_s175_at_20_knots_simulation_matches_its_linearisation():
    """One case in the default suite: 20 kn, lambda/L = 1.15 (near the heave-pitch resonance)."""
    amp, fd, sim, w0, we = run_case(20 * KNOT, 1.15, duration=240.0)
    print(f"\n20 kn lambda/L 1.15: TD/FD heave {amp[0] / fd[0]:.4f}, pitch {amp[1] / fd[1]:.4f}")
    assert sim.settings["force_settings"]["diffraction"]["speed_model"] == "forward_speed"
    np.testing.assert_allclose(amp, fd, rtol=0.05)


@pytest.mark.slow
@pytest.mark.parametrize("speed_kn", [10.0, 20.0])
@pytest.mark.parametrize("lam_ratio", [1.0, 1.3])
def test_s175_head_seas_simulation_matches_its_linearisation(speed_kn, lam_ratio):
    amp, fd, _, w0, we = run_case(speed_kn * KNOT, lam_ratio)
    print(f"\n{speed_kn} kn lambda/L {lam_ratio}: omega_0 {w0:.4f}, omega_e {we:.4f}; TD heave {amp[0] / 0.5:.4f} m/m, "
          f"pitch {math.degrees(amp[1]) / 0.5:.4f} deg/m; TD/FD {amp[0] / fd[0]:.4f}, {amp[1] / fd[1]:.4f}")
    np.testing.assert_allclose(amp, fd, rtol=0.05)


@pytest.mark.slow
def test_s175_following_seas_overtaken_wave():
    """20 kn in following waves of lambda = 48 m: the ship overtakes them (omega_e < 0); the
    simulated response at |omega_e| matches the linearisation, which takes the apparent wave
    (heading b + pi, conjugate phase). Bound 10 %: small responses in a short wave."""
    speed, lam_ratio = 20 * KNOT, 48.0 / LPP
    amp, fd, sim, w0, we = run_case(speed, lam_ratio, heading=0.0, a=0.25, duration=300.0)
    assert w0 - w0 * w0 / 9.80665 * speed < -0.2
    assert sim.settings["force_settings"]["diffraction"]["n_overtaken_components"] == 1
    print(f"\nfollowing 20 kn lambda 48 m: omega_e {we:.4f}; TD/FD heave {amp[0] / fd[0]:.4f}, pitch {amp[1] / fd[1]:.4f}")
    np.testing.assert_allclose(amp, fd, rtol=0.10)


@pytest.mark.slow
def test_s175_stern_quartering_seas_forward_speed_diffraction():
    """20 kn, waves from 60 deg off the stern (b = 60 deg), lambda/L = 1.0: the forward-speed
    diffraction at that stored heading, heave and pitch free; simulated against linearised."""
    amp, fd, sim, w0, we = run_case(20 * KNOT, 1.0, heading=math.radians(60.0), duration=300.0)
    d = sim.settings["force_settings"]["diffraction"]
    assert d["speed_model"] == "forward_speed" and d["n_components_from_forward_speed_database"] == 1
    print(f"\nstern quartering 20 kn lambda/L 1.0: omega_e {we:.4f}; TD heave {amp[0] / 0.5:.4f}, pitch "
          f"{math.degrees(amp[1]) / 0.5:.4f} deg/m; TD/FD {amp[0] / fd[0]:.4f}, {amp[1] / fd[1]:.4f}")
    np.testing.assert_allclose(amp, fd, rtol=0.05)
