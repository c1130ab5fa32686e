"""Parametric roll with the simulator, beside the criteria.

Every case is simulated (``tools/parametric_roll_demo.py: run_case``: scenario ->
``simulation_of`` -> ``run_simulation``) and measured from the recorded roll and the
incident-wave elevation at the CG (``roll_cycle_analysis``); the criteria's verdict,
Mathieu p, q and Floquet growth exponent are computed for the ship as simulated (its
own I_44 + A_44, GM_0, damping ratio; GM_min/max on the scenario's wave by the mesh
method). Nothing is typed in but the bounds, each with its reason.

Default suite: the first 250 s of the KCS case (~10 s). The rest is ``slow``:
    PYTHONPATH=. .venv/bin/pytest -m slow tests/seasim/simulator/test_parametric_roll.py
"""

import math

import pytest



def test_kcs_roll_grows_from_one_degree_at_the_floquet_rate(demo):
    """First 250 s of scenarios/kcs_parametric_roll.toml: the 1 deg heel grows."""
    r = demo.run_case("kcs", with_severity=False, duration=250.0)
    c, y = r.check, r.cycles
    assert c.susceptible and c.frequency_condition and c.damping_condition
    # the criteria get the simulator's damping: zeta = 0.05 of the scenario is of the
    # critical damping on I + A44(omega_n) (the natural roll frequency of the run's
    # database); the criteria see it against I + A_inf, so it is 0.05 sqrt((I + A44(omega_n))
    # / (I + A_inf)) there (roll damping is built after the radiation force, whatever the
    # order of [run] forces)
    from seasim.damping.natural_roll import natural_roll_of_ship
    from seasim.radiation.database import cached_ship_database
    from seasim.scenario.model import ShipSpec
    from seasim.ship import ship_from_spec

    ship = ship_from_spec(ShipSpec(hull="kcs", resolution="3k", loading="design"))
    nat = natural_roll_of_ship(ship)
    a_inf = float(cached_ship_database(ship)["added_mass_inf"].values[3, 3])
    expected = 0.05 * math.sqrt(nat.virtual_inertia / (nat.dry_inertia + a_inf))
    assert c.mathieu.damping_ratio == pytest.approx(expected, rel=1e-9)
    # growth: from 1 deg to > 10 deg in 250 s (the full run passes 10 deg near 170 s)
    assert y.initial_amplitude == pytest.approx(math.radians(1.0), rel=1e-9)
    assert y.max_amplitude > 10.0 * y.initial_amplitude
    # The measured exponential rate against the linear Mathieu/Floquet rate of the
    # criteria (growth exponent per rad of tau x omega_e). The Mathieu reduction
    # takes GM(t) as a pure sinusoid between GM_min and GM_max of the quasi-static mesh
    # method, the simulator has heave/pitch dynamics, radiation memory and the Smith
    # effect (Wheeler-stretched pressure): agreement within a factor 2 (0.5-1.5 x) is
    # what such a reduction can claim; a growth at the wrong rate sign or order fails.
    floquet = c.growth_exponent * c.mathieu.omega_e
    assert floquet > 0
    assert 0.5 * floquet < y.growth_rate < 1.5 * floquet


@pytest.fixture(scope="module")
def kcs(demo):
    return demo.run_case("kcs", with_severity=True)


@pytest.mark.slow
def test_kcs_settles_at_a_steady_amplitude_at_half_the_encounter_frequency(kcs):
    y = kcs.cycles
    # "tens of degrees": steady amplitude above 20 deg, from 1 deg
    assert y.steady_amplitude > math.radians(20.0)
    assert y.steady_amplitude > 15.0 * y.initial_amplitude
    # steady: the |roll| peaks of the last 10 roll cycles (20 half cycles) differ by less
    # than 2 % of their mean (measured 0.4 %: alternate port/starboard peaks differ,
    # the 3k KCS mesh is not exactly symmetric), i.e. no growth and no beating left
    assert y.n_peaks >= 19
    assert y.peak_spread < 0.02
    # 2:1 subharmonic lock: the roll period is twice the encounter period measured from
    # the wave elevation at the CG. Both from ~10 linearly interpolated zero crossings at
    # dt = 0.05 s (error ~1e-5 relative); a locked response is exact, 1e-3 allows for the
    # slow residual modulation of the peaks.
    assert y.period_ratio == pytest.approx(2.0, rel=1e-3)
    # and the encounter period seen is the wave's, 2 pi / omega_e, within 1 %: the ship's
    # earth-frame speed drops a little while it rolls 30 deg (measured 0.6 % here)
    assert y.encounter_period == pytest.approx(2 * math.pi / kcs.check.mathieu.omega_e, rel=0.01)


@pytest.mark.slow
def test_kcs_steady_amplitude_beside_the_severity_criterion(kcs):
    """The criteria's 1-DOF steady amplitude on the GZ(phi, x_c) surface of the same wave
    (H = 8 m, 5 kn, same omega_m, delta, initial heel) against the 3-DOF simulator."""
    sev, y = kcs.severity, kcs.cycles
    assert not sev.capsized
    # both predict parametric roll of tens of degrees from a 1 deg heel ...
    assert sev.amplitude > math.radians(20.0) and y.steady_amplitude > math.radians(20.0)
    # ... and the 1-DOF model, with the quasi-static GZ of the mesh method (hydrostatic
    # pressure on the wave profile, no Smith effect, no heave/pitch dynamics), is the
    # more severe one: the criterion is conservative for this case. (Measured: 1-DOF
    # 51.5 deg, simulator 30.7 deg; see the report of tools/parametric_roll_demo.py.)
    assert sev.amplitude > y.steady_amplitude


@pytest.mark.slow
def test_kcs_out_of_the_zone_decays(demo):
    r = demo.run_case("kcs_out", with_severity=False)
    c, y = r.check, r.cycles
    # the criteria call this case not susceptible: p far from the first zone ~1/4
    assert not c.susceptible and not c.frequency_condition
    assert abs(c.mathieu.p - 0.25) > 0.1
    assert c.growth_exponent < 0
    # and the simulated 1 deg heel decays: below half of it over the last 10 encounter
    # cycles x 2 (measured ~0.14 deg: 5 % damping on a 35 s roll period leaves a small
    # forced/offset roll)
    assert y.final_amplitude < 0.5 * y.initial_amplitude
    assert y.max_amplitude == pytest.approx(y.initial_amplitude, rel=0.05)   # never grew past the start


@pytest.mark.slow
@pytest.mark.parametrize("key", ["tanker", "tanker_1st"])
def test_tanker_under_the_paper_conditions_does_not_roll(demo, key):
    r = demo.run_case(key, with_severity=True)
    c, y = r.check, r.cycles
    assert not c.susceptible and c.growth_exponent < 0
    assert c.mathieu.damping_ratio == pytest.approx(0.05, rel=1e-12)   # no radiation: I + 0
    if key == "tanker":
        # the 2nd check's wave puts omega_e at 2 omega_m (frequency condition met) and the
        # damping condition fails, as in the paper's Table 12
        assert c.frequency_condition and not c.damping_condition
        assert c.mathieu.omega_e == pytest.approx(2 * c.mathieu.omega_m, rel=0.01)
    # the 1 deg heel never grows and dies out (below half of it at the end)
    assert y.max_amplitude <= y.initial_amplitude * (1 + 1e-6)
    assert y.final_amplitude < 0.5 * y.initial_amplitude
    # the severity criterion agrees: no steady roll (below 0.1 deg)
    assert not r.severity.capsized and r.severity.amplitude < math.radians(0.1)


def test_tanker_scenario_wave_is_the_criteria_second_check(demo):
    """scenarios/tanker246_regular_head.toml's wave (typed there for users) is the one the
    criteria compute for the 2nd check at 12 kn; 0.1 % covers the 4-digit rounding."""
    from seasim.criteria.hull_based import check_ship_abs
    from seasim.scenario import load_scenario
    from seasim.ship import ship_from_spec

    scn = load_scenario(demo.REPO / demo.CASES["tanker"][0])
    verdict, _ = check_ship_abs(ship_from_spec(scn.ship, source=scn.source), service_speed=scn.run.speed)
    second = verdict.checks[1]
    assert scn.sea.length == pytest.approx(second.wave_length, rel=1e-3)
    assert scn.sea.height == pytest.approx(second.wave_height, rel=1e-3)
    assert scn.run.speed == pytest.approx(12.0 * 1852 / 3600, rel=1e-12)
