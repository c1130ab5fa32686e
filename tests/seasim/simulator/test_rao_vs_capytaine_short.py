"""End-to-end physics in the default suite: one heave and pitch RAO of KCS in head seas at
zero speed, from a short time-domain run, against Capytaine's RAO.

Time domain (the simulator as users run it): KCS 3k library hull at its design loading,
heave and pitch free, nonlinear Froude-Krylov + hydrostatics on the instantaneous hull,
radiation memory by the state-space fit and linear diffraction, both from the shipped
Capytaine database; a regular wave of 1 m height at one of the database's frequencies
(lambda = 1.26 L, so no interpolation of the coefficients), ramped over 20 s; the
complex amplitudes are fitted over 60-120 s (4 wave periods, after the transient).

Frequency domain: ``capytaine.post_pro.rao`` on the same database's A(omega), B(omega),
excitation = Froude-Krylov + diffraction, with the ship's mass and pitch inertia and
Capytaine's own hydrostatic stiffness of the wetted mesh (Gauss-Legendre 2 quadrature,
exact for the polyhedral mesh). Capytaine's phase is referred to the body origin (midship),
so the time-domain amplitude is compared with RAO a exp(i k x_0 cos beta).

Bound 4 % of |RAO| on the complex amplitude, as the slow tests in
``test_rao_vs_capytaine.py``: the state-space fit reproduces A and B within 2-5 % of their
range (``tests/seasim/radiation/test_shipped_state_space.py``), the Froude-Krylov force is
nonlinear (H / lambda = 1/290). Measured: heave 0.9 %, pitch 1.5 % (phase 0.006 and
0.014 rad). The run takes seconds once the loop is compiled.
"""

from __future__ import annotations

import logging
import math

import capytaine as cpt
import numpy as np
import pytest
import xarray as xr

import spectra
from seasim.radiation.database import read_database, shipped_dir
from seasim.scenario.model import ShipSpec
from seasim.ship import ship_from_spec
from seasim.simulator import body_origin_pose, build_simulation, run_simulation

G = 9.80665
FORCES = ("hydrostatics_froude_krylov", "gravity", "radiation_state_space", "diffraction")


def capytaine_rao(ds, ship, omega):
    """Heave and pitch RAO (m/m, rad/m) in head seas from capytaine.post_pro.rao."""
    logging.getLogger("capytaine").setLevel(logging.WARNING)
    vertices = np.array(ship.mesh.vertices, dtype=float)
    vertices[:, 2] -= ship.draft
    cog = np.array([ship.lcg, 0.0, ship.kg - ship.draft])
    mesh = cpt.Mesh(vertices=vertices, faces=np.asarray(ship.mesh.faces), quadrature_method="Gauss-Legendre 2")
    body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=cog),
                            center_of_mass=cog).immersed_part()
    dofs = ["Heave", "Pitch"]
    stiffness = body.compute_hydrostatic_stiffness(rho=float(ds.attrs["rho_kg_m3"]), g=G)
    sub = (ds.sel(influenced_dof=["heave", "pitch"], radiating_dof=["heave", "pitch"], heading=[math.pi])
           .rename({"heading": "wave_direction"}).assign_coords(influenced_dof=dofs, radiating_dof=dofs))
    pair = ("influenced_dof", "radiating_dof")
    dataset = xr.Dataset({
        "added_mass": sub["added_mass"], "radiation_damping": sub["radiation_damping"],
        "excitation_force": sub["froude_krylov_check_only"] + sub["diffraction_force"],
        "inertia_matrix": (pair, np.diag([ship.mass, ship.mass * ship.kyy ** 2])),
        "hydrostatic_stiffness": (pair, stiffness.sel(influenced_dof=dofs, radiating_dof=dofs).values),
    })
    return cpt.post_pro.rao(dataset).sel(wave_direction=math.pi, omega=omega).values


def test_kcs_heave_and_pitch_rao_match_capytaine():
    path = shipped_dir() / "kcs-3k.h5"
    assert path.is_file(), f"{path} is not shipped (build it: python tools/build_bem_databases.py kcs)"
    ds = read_database(path)
    ship = ship_from_spec(ShipSpec(hull="kcs", resolution="3k", loading="design"))
    omega = float(ds.omega.values[np.argmin(np.abs(2 * math.pi * G / ds.omega.values ** 2 - 1.26 * 230.0))])
    a = 0.5
    wave = spectra.RegularWave(2 * a, period=2 * math.pi / omega).realisation(ramp_duration=20.0)
    sim = build_simulation(ship, wave, forces=FORCES, dofs=("heave", "pitch"), heading=math.pi, dt=0.1,
                           duration=120.0,
                           force_settings={"radiation_state_space": {"database": ds}, "diffraction": {"database": ds}})
    res = run_simulation(sim)
    assert res.event == "completed"
    waves = sim.context.waves
    assert float(waves.omega[0]) == pytest.approx(omega, rel=1e-12)
    steady = res.time > 60.0
    t = res.time[steady]
    basis = np.column_stack([np.cos(omega * t), np.sin(omega * t), np.ones_like(t)])
    simulated = []
    for i in (2, 4):   # heave z_G, pitch
        c, *_ = np.linalg.lstsq(basis, res.states[steady, i], rcond=None)
        simulated.append((c[0] + 1j * c[1]) / a)      # Re(X exp(-i omega t)), Capytaine's convention
    x0 = body_origin_pose(sim.initial_state, sim.cg_body)[0]
    expected = capytaine_rao(ds, ship, omega) * np.exp(1j * waves.k[0] * x0 * waves.cos_dir[0])
    for name, sim_x, ref in zip(("heave", "pitch"), simulated, expected):
        assert abs(sim_x - ref) < 0.04 * abs(ref), (name, sim_x, ref)
