"""A result written to HDF5 reads back identical, with units from the one table."""

import json
import math

import numpy as np
import pytest

from seasim.results import VARIABLES, read_result, write_result
from seasim.scenario.model import ShipSpec
from seasim.ship import ship_from_spec
from seasim.simulator import build_simulation, run_simulation


@pytest.fixture(scope="module")
def result():
    ship = ship_from_spec(ShipSpec(hull="box", resolution="1k", loading="even-keel"))
    sim = build_simulation(ship, None, dofs=("heave", "roll", "pitch"), dt=0.1, duration=5.0,
                           initial_roll=math.radians(2.0), record_every=5)
    return run_simulation(sim)


def test_round_trip_is_exact_and_atomic(result, tmp_path):
    ds = result.to_dataset(scenario_text="title = 'x'", seed=3)
    path = write_result(ds, tmp_path / "r.h5")
    back = read_result(path)
    assert list(tmp_path.iterdir()) == [path]  # no temporary file left behind
    for name in ds.data_vars:
        np.testing.assert_array_equal(back[name].values, ds[name].values)
        assert back[name].attrs["units"] == VARIABLES[name][0]
    assert list(back["force_model"].values) == ["hydrostatics_froude_krylov", "gravity", "roll_damping"]
    assert back.attrs["seed"] == 3 and back.attrs["event"] == "completed"
    assert json.loads(back.attrs["settings"])["dofs"] == ["heave", "roll", "pitch"]
    # record_every = 5 steps of 0.1 s over 5 s: t = 0, 0.5, ..., 5.0
    np.testing.assert_allclose(back["time"].values, np.arange(11) * 0.5, atol=1e-12)


def recorded_first_loads(ship, roll_deg, path):
    """Run 1 s from the equilibrium heeled by roll_deg, write to HDF5, read back: the
    loads (force, moment) of each model at t = 0, body axes about G."""
    sim = build_simulation(ship, None, dofs=("heave", "roll", "pitch"), dt=0.1, duration=1.0,
                           initial_roll=math.radians(roll_deg))
    back = read_result(write_result(run_simulation(sim).to_dataset(), path))
    assert back["force"].dims == ("time", "force_model", "axis")
    assert back["force"].attrs["units"] == "N" and back["moment"].attrs["units"] == "N m"
    f, m = back["force"].isel(time=0), back["moment"].isel(time=0)
    return ({k: f.sel(force_model=k).values for k in ("hydrostatics_froude_krylov", "gravity")},
            {k: m.sel(force_model=k).values for k in ("hydrostatics_froude_krylov", "gravity")})


def test_recorded_loads_balance_at_rest_and_match_the_box_closed_forms(tmp_path):
    # Box barge L x B = 100 x 20 m at T = 6 m, KG = 6 m (G on the waterline), read back
    # from the file. Closed forms: buoyancy rho g L B T, weight m g with m = rho L B T;
    # at rest both moments about G vanish; heeled by phi about G (on the waterplane, so
    # the wall-sided box keeps its volume) the hydrostatic roll moment is
    # -rho g V sin(phi) (GM + BM tan^2(phi) / 2), GM = T/2 + B^2/(12 T) - KG.
    # Tolerance 1e-9 of m g (forces) and of m g B (moments): the mesh integrals are exact
    # for a box, so what is left is the equilibrium solver's residual (~1e-11 of m g).
    ship = ship_from_spec(ShipSpec(hull="box", resolution="1k", loading="even-keel"))
    rho, g = 1025.0, 9.80665
    L, B, T, KG = 100.0, 20.0, 6.0, 6.0
    assert ship.rho == rho and ship.kg == KG and ship.draft == T
    buoyancy = rho * g * L * B * T
    weight = ship.mass * g
    assert weight == pytest.approx(buoyancy, rel=1e-12)
    tol_f, tol_m = 1e-9 * weight, 1e-9 * weight * B

    force, moment = recorded_first_loads(ship, 0.0, tmp_path / "rest.h5")
    np.testing.assert_allclose(force["hydrostatics_froude_krylov"], [0.0, 0.0, buoyancy], rtol=0, atol=tol_f)
    np.testing.assert_allclose(force["gravity"], [0.0, 0.0, -weight], rtol=0, atol=tol_f)
    for k in moment:
        np.testing.assert_allclose(moment[k], 0.0, rtol=0, atol=tol_m, err_msg=k)

    phi = math.radians(2.0)
    force, moment = recorded_first_loads(ship, 2.0, tmp_path / "heeled.h5")
    # body axes of a ship heeled by phi: earth vertical = (0, sin phi, cos phi)
    up = np.array([0.0, math.sin(phi), math.cos(phi)])
    np.testing.assert_allclose(force["hydrostatics_froude_krylov"], buoyancy * up, rtol=0, atol=tol_f)
    np.testing.assert_allclose(force["gravity"], -weight * up, rtol=0, atol=tol_f)
    gm, bm = T / 2 + B ** 2 / (12 * T) - KG, B ** 2 / (12 * T)
    roll_moment = -buoyancy * math.sin(phi) * (gm + 0.5 * bm * math.tan(phi) ** 2)
    np.testing.assert_allclose(moment["hydrostatics_froude_krylov"], [roll_moment, 0.0, 0.0], rtol=0, atol=tol_m)
    np.testing.assert_allclose(moment["gravity"], 0.0, rtol=0, atol=tol_m)  # weight acts at G


def test_reading_a_foreign_file_names_the_format(tmp_path):
    import h5py

    path = tmp_path / "other.h5"
    with h5py.File(path, "w") as f:
        f.attrs["format"] = "something-else"
    with pytest.raises(ValueError, match="seasim-result-1"):
        read_result(path)
