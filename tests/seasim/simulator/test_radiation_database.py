"""KCS 3k roll decay with the Capytaine database (state-space memory): the period is the
one of the frequency-dependent added inertia, T = 2 pi sqrt((I44 + A44(omega_n)) / C44)."""

import math
from pathlib import Path

import numpy as np
import pytest

from seasim.decay.analysis import analyze_roll_decay
from seasim.scenario.model import ShipSpec
from seasim.ship import ship_from_spec
from seasim.simulator import build_simulation, run_simulation

DATABASE = Path(__file__).resolve().parents[3] / "seasim" / "data" / "bem" / "kcs-3k.h5"
G = 9.80665


@pytest.mark.slow
def test_kcs_roll_decay_period_with_radiation_memory():
    from seasim.radiation.database import read_database

    # the database is part of the product: a missing one is a failure, not a skip
    assert DATABASE.is_file(), f"{DATABASE.name} is not shipped (build it with tools/build_bem_databases.py kcs)"
    ds = read_database(DATABASE)
    ship = ship_from_spec(ShipSpec(hull="kcs", resolution="3k", loading="design"))
    zeta = 0.02
    sim = build_simulation(ship, None, forces=("hydrostatics_froude_krylov", "gravity", "radiation_state_space",
                                               "roll_damping"),
                           force_settings={"radiation_state_space": {"database": ds},
                                           "roll_damping": {"model": "fraction_of_critical", "zeta": zeta}},
                           dofs=("heave", "roll", "pitch"), dt=0.1, duration=400.0, initial_roll=math.radians(3.0))
    res = run_simulation(sim)
    analysis = analyze_roll_decay(res.time, res.roll)
    i44 = ship.mass * ship.kxx ** 2
    c44 = ship.rho * G * ship.volume * ship.gm
    omega, a44 = ds["omega"].values, ds["added_mass"].values[:, 3, 3]
    wn = math.sqrt(c44 / i44)
    for _ in range(50):  # fixed point omega_n = sqrt(C44 / (I44 + A44(omega_n)))
        wn = math.sqrt(c44 / (i44 + np.interp(wn, omega, a44)))
    # measured: 36.163 s vs 36.164 s (dry 33.36 s, with A_inf only 35.43 s).  Bound 0.5 %:
    # the memory fit's R^2 >= 0.99 and the GZ nonlinearity at 3 deg.
    assert analysis.small_amplitude_natural_period == pytest.approx(2 * math.pi / wn, rel=0.005)
    # damping: the viscous part is zeta of the critical damping with I44 + A44(omega_n) (the
    # force model takes the natural roll frequency from the database's A44(omega), as the
    # run has it), plus the wave radiation damping B44(omega_n), negligible at omega_n
    # (0.17 rad/s).  Bound 3 %: GZ nonlinearity at 3 deg and the fit's B44 error.
    b44 = float(np.interp(wn, omega, ds["radiation_damping"].values[:, 3, 3]))
    critical = 2 * math.sqrt((i44 + np.interp(wn, omega, a44)) * c44)
    assert sim.settings["force_settings"]["roll_damping"]["roll_frequency_rad_s"] == pytest.approx(wn, rel=1e-9)
    assert analysis.zeta == pytest.approx(zeta + b44 / critical, rel=0.03)
