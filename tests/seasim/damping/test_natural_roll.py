"""The one natural roll frequency: omega_n = sqrt(C44 / (I44 + A44(omega_n))).

Checked against an independent root finder on a synthetic A44(omega), closed forms for a
constant A44, and, on the shipped KCS database, the same value wherever a roll period is
used: the simulator's damping models, IMO C2 and Ikeda.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from seasim.damping.natural_roll import ADDED_INERTIA_ESTIMATE, natural_roll, natural_roll_of_ship
from seasim.damping.errors import DampingInputError

I44, C44 = 4.0e10, 6.0e8       # kg m^2, N m/rad: omega_dry = 0.1225 rad/s


def a44_curve(w):
    # a smooth added inertia falling from 0.35 I44 at low frequency towards 0.15 I44
    return I44 * (0.15 + 0.2 / (1.0 + (w / 0.3) ** 2))


def test_fixed_point_is_the_root_of_the_frequency_equation():
    w = np.linspace(0.05, 2.0, 60)
    nat = natural_roll(dry_inertia=I44, restoring=C44, omega=w, added_inertia=a44_curve(w),
                       added_inertia_inf=0.15 * I44)
    interp = lambda x: np.interp(x, w, a44_curve(w))  # noqa: E731 - the same linear interpolation
    root = brentq(lambda x: x**2 * (I44 + interp(x)) - C44, 0.05, 2.0, xtol=1e-15)
    assert nat.omega == pytest.approx(root, rel=1e-10)
    assert nat.virtual_inertia == pytest.approx(C44 / root**2, rel=1e-9)
    assert 1 < nat.iterations < 50 and not nat.extrapolated
    assert nat.period == pytest.approx(2 * math.pi / root, rel=1e-10)
    assert nat.dry_period == pytest.approx(2 * math.pi * math.sqrt(I44 / C44), rel=1e-12)


def test_constant_and_estimated_added_inertia_are_closed_forms():
    assert natural_roll(dry_inertia=I44, restoring=C44, added_inertia=0.2 * I44).omega == \
        pytest.approx(math.sqrt(C44 / (1.2 * I44)), rel=1e-14)
    est = natural_roll(dry_inertia=I44, restoring=C44)
    assert est.added_inertia == pytest.approx(ADDED_INERTIA_ESTIMATE * I44)
    assert "estimate" in est.source


def test_outside_the_database_band_is_flagged():
    w = np.linspace(0.5, 2.0, 20)        # starts above the roll frequency
    nat = natural_roll(dry_inertia=I44, restoring=C44, omega=w, added_inertia=a44_curve(w))
    assert nat.extrapolated and nat.omega < w[0]


def test_bad_input_names_the_field():
    with pytest.raises(DampingInputError, match="restoring"):
        natural_roll(dry_inertia=I44, restoring=-1.0)
    with pytest.raises(DampingInputError, match="omega/added_inertia"):
        natural_roll(dry_inertia=I44, restoring=C44, omega=[0.2, 0.1], added_inertia=[1.0, 2.0])


def test_kcs_has_one_roll_period_everywhere():
    """KCS design (3k) with the shipped database: the simulator's damping models (fraction
    of critical and Ikeda), IMO C2 and the database band all use the same omega_n."""
    from seasim.criteria.imo.second_check import natural_roll_period_of_ship
    from seasim.radiation.database import cached_ship_database
    from seasim.scenario.model import ShipSpec
    from seasim.ship import ship_from_spec
    from seasim.simulator import build_simulation

    ship = ship_from_spec(ShipSpec(hull="kcs", resolution="3k", loading="design"))
    ds = cached_ship_database(ship)
    assert ds is not None, "the shipped KCS 3k database is missing: python tools/build_bem_databases.py kcs"
    nat = natural_roll_of_ship(ship)
    assert "database" in nat.source and not nat.extrapolated
    # the band covers the resonance with room below (half the roll frequency estimate)
    assert ds.omega.values[0] < 0.6 * nat.omega
    a_inf = float(ds["added_mass_inf"].values[3, 3])
    # the A44(omega_n) period lies above the A_inf one and the dry one
    assert nat.period > 2 * math.pi * math.sqrt((nat.dry_inertia + a_inf) / nat.restoring) > nat.dry_period
    for model in ({"model": "fraction_of_critical", "zeta": 0.05}, {"model": "ikeda", "roll_amplitude_deg": 5.0}):
        sim = build_simulation(ship, None, forces=("hydrostatics_froude_krylov", "gravity", "radiation_state_space",
                                                   "roll_damping"),
                               force_settings={"radiation_state_space": {"database": ds}, "roll_damping": model},
                               duration=1.0)
        rd = sim.settings["force_settings"]["roll_damping"]
        assert rd["roll_frequency_rad_s"] == pytest.approx(nat.omega, rel=1e-12), model
    t_phi, line = natural_roll_period_of_ship(ship)
    assert t_phi == pytest.approx(nat.period, rel=1e-12) and "IS Code" in line
    print(line)
