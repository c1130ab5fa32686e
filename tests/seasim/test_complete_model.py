"""The complete model by default: radiation and diffraction from the ship's own database.

A scenario that does not list ``[run] forces`` runs nonlinear Froude-Krylov and
hydrostatics, gravity, roll damping, state-space radiation and diffraction; the two
database forces read ``database = "library"`` (shipped, cached or computed once). A
scenario that leaves radiation out while heave or pitch is free is warned, and every
shipped scenario with heave or pitch free includes radiation.
"""

import math
import textwrap
import warnings
from pathlib import Path

import numpy as np
import pytest

from seasim.scenario import ScenarioWarning, load_scenario, tables

REPO = Path(__file__).resolve().parents[2]
SHIPPED = sorted((REPO / "scenarios").glob("*.toml"))

#: shipped scenarios that leave radiation out on purpose, with the reason (none at present;
#: an entry here must also be warned about when loaded, which the test checks)
DELIBERATE_EXCEPTIONS: dict[str, str] = {}

KCS = """
[ship]
hull = "kcs"
loading = "design"
[sea]
seed = 3
components = 40
[[sea.system]]
spectrum = "jonswap"
hs_m = 4.0
tp_s = 11.0
[run]
speed_kn = 5.0
duration_s = 3.0
dt_s = 0.1
dofs = ["heave", "roll", "pitch"]
initial_roll_deg = 1.0
"""


def write(tmp_path, text):
    path = tmp_path / "s.toml"
    path.write_text(textwrap.dedent(text))
    return path


def test_default_forces_are_the_complete_model_in_both_layers():
    from seasim.simulator import model

    assert tables.DEFAULT_FORCES == model.DEFAULT_FORCES
    assert {"radiation_state_space", "diffraction"} <= set(tables.DEFAULT_FORCES)
    assert set(tables.DATABASE_FORCES) <= set(tables.FORCE_NAMES)
    assert set(tables.FORCE_NEEDS) == set(tables.FORCE_NAMES)


@pytest.mark.parametrize("path", SHIPPED, ids=[p.stem for p in SHIPPED])
def test_shipped_scenarios_with_heave_or_pitch_free_include_radiation(path):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        scn = load_scenario(path)
    radiation = [f for f in scn.run.forces if f in tables.RADIATION_FORCES]
    missing_warned = any("has no radiation model" in str(w.message) for w in caught)
    if not ({"heave", "pitch"} & set(scn.run.dofs)):
        return
    if path.stem in DELIBERATE_EXCEPTIONS:
        assert not radiation and missing_warned, path.stem
    else:
        assert radiation, f"{path.name}: heave/pitch free without radiation: {scn.run.forces}"
        assert not missing_warned
        for name in radiation:
            assert scn.force_settings[name]["database"], name


def test_default_scenario_selects_radiation_and_diffraction_from_the_library(tmp_path):
    with warnings.catch_warnings():
        warnings.simplefilter("error")          # the complete model gives no model warning
        scn = load_scenario(write(tmp_path, KCS))
    assert scn.run.forces == tables.DEFAULT_FORCES
    assert scn.force_settings["radiation_state_space"]["database"] == "library"
    assert scn.force_settings["diffraction"]["database"] == "library"


def test_leaving_radiation_out_with_heave_free_warns_what_is_missing(tmp_path):
    text = KCS.replace('initial_roll_deg = 1.0', 'initial_roll_deg = 1.0\n'
                       'forces = ["hydrostatics_froude_krylov", "gravity", "roll_damping"]')
    with pytest.warns(ScenarioWarning, match="no radiation model while heave and pitch are free") as rec:
        load_scenario(write(tmp_path, text))
    message = str(rec[0].message)
    assert "added mass" in message and "damping" in message and "A44" in message
    assert "Diffraction is left out too" in message and '"radiation_state_space"' in message
    # roll alone: heave and pitch are fixed, nothing is missing for them
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        load_scenario(write(tmp_path, text.replace('dofs = ["heave", "roll", "pitch"]', 'dofs = ["roll"]')))


def test_library_database_of_a_shipped_loading_is_found_and_others_are_planned(tmp_path, monkeypatch):
    from seasim.radiation.database import shipped_dir
    from seasim.scenario.hydro_database import database_plan
    from seasim.ship import ship_from_spec

    monkeypatch.setenv("SEASIM_CACHE", str(tmp_path / "cache"))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        kcs = ship_from_spec(load_scenario(write(tmp_path, KCS)).ship)
        kcs_1k = ship_from_spec(load_scenario(write(tmp_path, KCS.replace(
            'loading = "design"', 'loading = "design"\nresolution = "1k"'))).ship)
        kcs_1k_kg = ship_from_spec(load_scenario(write(tmp_path, KCS.replace(
            'loading = "design"', 'loading = "design"\nresolution = "1k"\nkg_m = 14.0'))).ship)
    for ship, name in ((kcs, "kcs-3k.h5"), (kcs_1k, "kcs-1k.h5")):
        plan = database_plan(ship)
        assert plan.found == shipped_dir() / name and not plan.must_compute
        assert "shipped with seasim" in plan.message()
    # another G: a solve of its own
    plan = database_plan(kcs_1k_kg)
    assert plan.must_compute and plan.cache_path.parent == tmp_path / "cache" / "bem"
    assert 300 < plan.n_panels < 1500 and plan.estimate_s is not None and plan.estimate_s > 0
    text = plan.message()
    assert "Capytaine will solve" in text and str(plan.cache_path) in text and "once" in text


def test_validate_says_where_the_database_is(capsys):
    from seasim.cli import main

    assert main(["validate", str(REPO / "scenarios" / "kcs_head_seas.toml")]) == 0
    out = capsys.readouterr().out
    assert "[database]" in out and "kcs-3k.h5" in out and "shipped with seasim" in out


def test_default_model_runs_with_the_shipped_added_mass(tmp_path):
    """3 s of the KCS with the default forces: the mass matrix holds the database's A(inf)
    for heave, roll and pitch, and the run completes."""
    from seasim.radiation.database import read_database, shipped_dir
    from seasim.scenario.build import simulation_of
    from seasim.simulator import run_simulation

    scn = load_scenario(write(tmp_path, KCS))
    said = []
    sim = simulation_of(scn, say=said.append)
    assert said == []                        # found, nothing to compute or announce
    assert sim.settings["forces"] == list(tables.DEFAULT_FORCES)
    a_inf = read_database(shipped_dir() / "kcs-3k.h5")["added_mass_inf"].values
    rigid = np.diag([sim.mass] * 3 + list(np.diag(sim.inertia)))
    for i in (2, 3, 4):
        assert sim.mass_matrix[i, i] == pytest.approx(rigid[i, i] + a_inf[i, i], rel=1e-12)
    assert a_inf[2, 2] > 0.5 * sim.mass      # a ship's heave added mass is of the order of its mass
    res = run_simulation(sim)
    assert res.event == "completed" and res.time[-1] == pytest.approx(3.0)
    assert math.isfinite(float(np.abs(res.states).max()))


def test_ensemble_prepares_each_library_database_once(tmp_path, monkeypatch):
    """Before the workers start: one plan per distinct database, computed only if missing
    (here: found shipped, so nothing is computed or said)."""
    from seasim.scenario import hydro_database

    computed, said = [], []
    monkeypatch.setattr(hydro_database, "library_database", lambda ship, **kw: computed.append(ship))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        a = load_scenario(write(tmp_path, KCS))
        b = load_scenario(write(tmp_path, KCS.replace("speed_kn = 5.0", "speed_kn = 12.0")))
        none = load_scenario(write(tmp_path, KCS.replace(
            'initial_roll_deg = 1.0', 'initial_roll_deg = 1.0\nforces = ["hydrostatics_froude_krylov", "gravity"]')))
    plans = hydro_database.ensure_library_databases([a, b, none], say=said.append)
    assert len(plans) == 1 and not plans[0].must_compute and computed == [] and said == []
