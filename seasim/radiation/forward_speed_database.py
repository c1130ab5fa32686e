"""Speed-dependent hydrodynamic coefficients from Capytaine's forward-speed solver, stored
with a speed axis in the radiation database's HDF5 file.

Capytaine (``forward_speed`` on the problems) solves with the zero-speed Green function at
the encounter frequency omega_e = |omega - k U cos b|, the uniform-stream body condition
("m-terms" -U d(dof)/dx . n) and the pressure rho (i omega_e phi + U d phi / dx), for the
true incident wave (wavenumber k = omega^2/g).  Stored, per forward speed U:

* ``diffraction_force_speed`` (forward_speed, omega, heading, influenced_dof) [N/m, N m/m]:
  the diffraction (scattering) force at speed, indexed by the **wave** frequency omega of
  the database grid and the heading b (0 following, pi head seas), in Capytaine's
  convention: for omega - k U cos b < 0 (the ship overtakes the wave) it is the force of
  the apparent wave (heading b + pi, frequency |omega_e|, the conjugate phase), so a
  component of complex amplitude A gets conj(X) A (``seasim.forces.diffraction``);
* ``added_mass_speed``, ``radiation_damping_speed`` (forward_speed, omega, dof, dof), heave
  and pitch only, indexed by the **encounter** frequency omega (the database grid), for the
  frequency-domain comparisons (``seasim.radiation.rao``): A_U, B_U are not symmetric and
  their time-domain memory (a kernel and state space per speed) is not built.

HDF5 (additive to the BEMIO layout): ``/simulation_parameters/forward_speed`` [m/s],
``/body1/hydro_coeffs/excitation/diffraction_forward_speed/{re,im}``,
``/body1/hydro_coeffs/forward_speed/{added_mass,radiation_damping}``.
Cost: one BEM solve per (U, omega, heading) for the diffraction (the encounter frequency
differs per heading) and per (U, omega) for the radiation: compute on a 1k mesh and a few
speeds (``tools/forward_speed_database.py``).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import xarray as xr

__all__ = ["compute_forward_speed", "write_forward_speed", "read_forward_speed", "diffraction_at_speed",
           "HEAVE_PITCH_DOFS"]

HEAVE_PITCH_DOFS = ("Heave", "Pitch")
DOFS = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")
_DIFF = "body1/hydro_coeffs/excitation/diffraction_forward_speed"
_RAD = "body1/hydro_coeffs/forward_speed"
_SPEED = "simulation_parameters/forward_speed"


class ForwardSpeedDatabaseError(ValueError):
    """A forward-speed database is missing, malformed or does not cover the request."""


def compute_forward_speed(ds: xr.Dataset, mesh, speeds, *, headings=None, omegas=None, radiation: bool = True,
                          progress=None) -> xr.Dataset:
    """Capytaine forward-speed diffraction (and heave-pitch radiation) for the database ``ds``
    (its pose, G, rho, g) on ``mesh`` (the hull mesh the database was computed on), at
    ``speeds`` [m/s] (> 0), the database's frequencies (or ``omegas``) and headings (or a
    subset ``headings`` [rad] of them)."""
    import capytaine as cpt

    from seasim.radiation.bem import MeanPose, capytaine_body

    speeds = np.atleast_1d(np.asarray(speeds, float))
    if speeds.size == 0 or np.any(~np.isfinite(speeds)) or np.any(speeds <= 0) or np.any(np.diff(speeds) <= 0):
        raise ForwardSpeedDatabaseError(f"speeds: got {speeds.tolist()}; expected increasing speeds > 0 m/s")
    om = np.asarray(ds.omega.values if omegas is None else omegas, float)
    hd = np.asarray(ds.heading.values if headings is None else headings, float)
    pose = MeanPose(heave=float(ds.attrs["pose_heave_m"]), pitch=float(ds.attrs["pose_pitch_rad"]))
    body, _, _ = capytaine_body(mesh, pose, np.asarray(ds.attrs["cog_body_m"], float))
    rho, g = float(ds.attrs["rho_kg_m3"]), float(ds.attrs["g_m_s2"])
    solver = cpt.BEMSolver()
    X = np.zeros((speeds.size, om.size, hd.size, 6), complex)
    A = np.zeros((speeds.size, om.size, 2, 2))
    B = np.zeros((speeds.size, om.size, 2, 2))
    common = dict(body=body, rho=rho, g=g, water_depth=np.inf)
    for s, U in enumerate(speeds):
        for w, omega in enumerate(om):
            for h, b in enumerate(hd):
                res = solver.solve(cpt.DiffractionProblem(omega=float(omega), wave_direction=float(b),
                                                          forward_speed=float(U), **common), keep_details=False)
                X[s, w, h] = [res.forces[d] for d in DOFS]
            if radiation:
                # wave_direction pi/2: no Doppler shift, so omega is the encounter frequency
                for j, d in enumerate(HEAVE_PITCH_DOFS):
                    res = solver.solve(cpt.RadiationProblem(omega=float(omega), radiating_dof=d, wave_direction=math.pi / 2,
                                                            forward_speed=float(U), **common), keep_details=False)
                    A[s, w, :, j] = [res.added_mass[k] for k in HEAVE_PITCH_DOFS]
                    B[s, w, :, j] = [res.radiation_damping[k] for k in HEAVE_PITCH_DOFS]
            if progress is not None:
                progress(s, w)
    out = xr.Dataset(
        {"diffraction_force_speed": (("forward_speed", "omega", "heading", "influenced_dof"), X)},
        coords={"forward_speed": speeds, "omega": om, "heading": hd, "influenced_dof": list(DOFS)})
    if radiation:
        out["added_mass_speed"] = (("forward_speed", "omega", "influenced_hp", "radiating_hp"), A)
        out["radiation_damping_speed"] = (("forward_speed", "omega", "influenced_hp", "radiating_hp"), B)
        out = out.assign_coords(influenced_hp=list(HEAVE_PITCH_DOFS), radiating_hp=list(HEAVE_PITCH_DOFS))
    import capytaine

    out.attrs.update({"capytaine_version": capytaine.__version__, "cog_body_m": list(ds.attrs["cog_body_m"]),
                      "forward_speed_mesh": str(getattr(mesh, "name", "")) or "hull"})
    return out


def write_forward_speed(fs: xr.Dataset, path) -> Path:
    """Add (or replace) the forward-speed groups in the database file ``path``."""
    import h5py

    path = Path(path)
    with h5py.File(path, "a") as f:
        for name in (_DIFF, _RAD, _SPEED):
            if name in f:
                del f[name]
        sp = f.create_dataset(_SPEED, data=fs.forward_speed.values)
        sp.attrs["units"] = "m/s"
        g = f.create_group(_DIFF)
        X = fs.diffraction_force_speed.values
        g.create_dataset("re", data=X.real)
        g.create_dataset("im", data=X.imag)
        g.create_dataset("w", data=fs.omega.values)
        g.create_dataset("wave_dir_rad", data=fs.heading.values)
        g.attrs.update(dims="forward_speed, omega (wave frequency), heading, dof", units="N/m, N m/m",
                       convention="Capytaine forward_speed: apparent wave (b + pi, conjugate phase) where omega_e < 0",
                       capytaine_version=str(fs.attrs.get("capytaine_version", "")))
        if "added_mass_speed" in fs:
            r = f.create_group(_RAD)
            r.create_dataset("added_mass", data=fs.added_mass_speed.values)
            r.create_dataset("radiation_damping", data=fs.radiation_damping_speed.values)
            r.attrs.update(dims="forward_speed, omega (encounter frequency), dof (heave, pitch), dof",
                           units="kg, kg m, kg m^2; kg/s, kg m/s, kg m^2/s")
    return path


def read_forward_speed(source) -> xr.Dataset | None:
    """The forward-speed data of a database file (or a Dataset holding
    ``diffraction_force_speed``), None when it has none."""
    if hasattr(source, "data_vars"):
        return source if "diffraction_force_speed" in source else None
    import h5py

    with h5py.File(Path(source), "r") as f:
        if _DIFF not in f or _SPEED not in f:
            return None
        g = f[_DIFF]
        X = g["re"][()] + 1j * g["im"][()]
        out = xr.Dataset({"diffraction_force_speed": (("forward_speed", "omega", "heading", "influenced_dof"), X)},
                         coords={"forward_speed": f[_SPEED][()], "omega": g["w"][()], "heading": g["wave_dir_rad"][()],
                                 "influenced_dof": list(DOFS)})
        if _RAD in f:
            r = f[_RAD]
            out["added_mass_speed"] = (("forward_speed", "omega", "influenced_hp", "radiating_hp"), r["added_mass"][()])
            out["radiation_damping_speed"] = (("forward_speed", "omega", "influenced_hp", "radiating_hp"),
                                              r["radiation_damping"][()])
    return out


def diffraction_at_speed(fs: xr.Dataset, zero_speed: xr.Dataset, speed: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(omega, heading, X (n_w, n_b, 6)) at ``speed``: linear in U between the stored speeds,
    with U = 0 the zero-speed diffraction of ``zero_speed`` (on the same grid).  X is in the
    kernel's convention, Re[X A exp(i (phase - omega t + k x_0 ...))] for every component: the
    overtaken ones (omega_e < 0) are conjugated out of Capytaine's apparent-wave convention
    before interpolating, so the force is continuous in U through omega_e = 0."""
    U = float(speed)
    speeds = fs.forward_speed.values
    if not (0.0 <= U <= speeds[-1] * (1 + 1e-9)):
        raise ForwardSpeedDatabaseError(
            f"speed: {U:.4g} m/s is outside the forward-speed database's 0..{speeds[-1]:.4g} m/s; add speeds "
            "(python tools/forward_speed_database.py ... --froude ...) or use speed_model = 'encounter_mapping'")
    om, hd = fs.omega.values, fs.heading.values
    X = fs.diffraction_force_speed.transpose("forward_speed", "omega", "heading", "influenced_dof").values
    X0 = zero_speed["diffraction_force"].sel(omega=om, heading=hd, method="nearest")
    X0 = X0.transpose("omega", "heading", "influenced_dof").values
    g = float(zero_speed.attrs.get("g_m_s2", 9.80665))
    omega_e = om[None, :, None] - om[None, :, None] ** 2 / g * speeds[:, None, None] * np.cos(hd)[None, None, :]
    X = np.where((omega_e < 0)[..., None], np.conj(X), X)
    grid = np.concatenate([[0.0], speeds])
    table = np.concatenate([X0[None], X], axis=0)
    k = int(np.clip(np.searchsorted(grid, U) - 1, 0, grid.size - 2))
    f = (U - grid[k]) / (grid[k + 1] - grid[k])
    return om, hd, (1 - f) * table[k] + f * table[k + 1]
