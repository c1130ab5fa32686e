"""Assemble a ship simulation: mass properties, force models, free DOFs, initial state.

    sim = build_simulation(ship, waves=realisation, forces=("hydrostatics_froude_krylov",
                           "gravity", "roll_damping"), dofs=("heave", "roll", "pitch"),
                           speed=U, heading=mu, dt=0.05, duration=600.0)
    result = run_simulation(sim)          # seasim.simulator.run

State: see ``seasim.kernels.rigid_body`` (G in the earth frame, Euler angles, body-axis
velocities, extra states of force models).  The ship starts at the calm-water static
equilibrium (``seasim.statics.static_equilibrium``: heave and trim free) with G at
x = y = 0, yaw psi = -mu (mu = heading relative to the waves; the waves' first system
travels to +x), forward speed u = U, plus the given roll disturbance.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field, replace

import numpy as np

from seasim.forces.base import ForceContext, ForceModel, ForceSettingError, force_module
from seasim.kernels.froude_krylov import rotation_matrix_zyx
from seasim.kernels.rigid_body import N_RIGID, free_inverse_mass
from seasim.kernels.wave_components import WaveComponents

DOF_NAMES = ("surge", "sway", "heave", "roll", "pitch", "yaw")
#: the complete model, what scenarios run by default: nonlinear Froude-Krylov and
#: hydrostatics, gravity, roll damping, radiation memory and diffraction (the last two read
#: the ship's hydrodynamic database: force_settings[name]["database"])
DEFAULT_FORCES = ("hydrostatics_froude_krylov", "gravity", "roll_damping", "radiation_state_space",
                  "diffraction")
#: the forces that need no hydrodynamic database, :func:`build_simulation`'s default so that
#: any mesh runs at once; heave and pitch then have no added mass and no wave damping
MINIMAL_FORCES = ("hydrostatics_froude_krylov", "gravity", "roll_damping")
DEFAULT_CAPSIZE_ROLL = math.radians(70.0)
STATE_NAMES = ("x", "y", "z", "roll", "pitch", "yaw", "u", "v", "w", "p", "q", "r")


class SimulationSetupError(ValueError):
    """Inconsistent simulation settings."""


class TimeStepWarning(UserWarning):
    """The time step is coarse for the encounter period of the main wave components."""


#: dt above T_e / this warns.  Measured with tools/timestep_convergence.py (60 s of the shipped
#: scenario at dt 0.1, 0.05 and 0.025 s, each against the 0.025 s run): S175 at 15 kn in its
#: shipped sea (dt 0.1 s = T_e/9.9) roll within 0.19 % of its standard deviation (0.10 % at
#: 0.05 s: the error only halves, the hull-pressure integral over a triangulated waterline is
#: only piecewise smooth), pitch 0.014 %, heave 0.008 %; KCS in its shipped head sea (dt 0.1 s
#: = T_e/25) all within 0.016 %, falling ~dt^4.  Between those rates, at T_e/8 the roll error
#: is 0.25-0.45 % of its standard deviation.
STEPS_PER_ENCOUNTER_PERIOD = 8


def _warn_time_step(waves, speed: float, heading: float, dt: float) -> None:
    """Warn if dt > T_e / STEPS_PER_ENCOUNTER_PERIOD for the shortest encounter period among
    the components that carry 99 % of the wave variance."""
    from seasim.simulator.time_step import encounter_frequencies, main_components

    keep = main_components(waves)
    if not keep.size:
        return
    omega_e = encounter_frequencies(waves, speed, heading)[keep]
    if omega_e.max() > 0:
        t_e = 2 * math.pi / omega_e.max()
        n = STEPS_PER_ENCOUNTER_PERIOD
        if dt > t_e / n:
            warnings.warn(f"dt = {dt} s is larger than T_e/{n} = {t_e / n:.3g} s for the shortest encounter period "
                          f"(T_e = {t_e:.3g} s) of the components carrying 99 % of the wave variance; beyond it the "
                          f"error in the motions passes about 0.5 % of their standard deviation (measured below "
                          f"that at T_e/{n}): reduce dt for an accurate solution", TimeStepWarning, stacklevel=3)


@dataclass
class Simulation:
    """A prepared run (SI).  ``forces`` in evaluation order; ``mass_matrix`` = M_RB + sum of
    the forces' added masses (6x6, body axes about G); ``free`` the 6 free-DOF flags;
    ``initial_state`` (12 + extra); dt [s], n_steps, record_every (steps), roll_limit [rad]."""

    forces: list[ForceModel]
    mass: float
    inertia: np.ndarray
    cg_body: np.ndarray
    mass_matrix: np.ndarray
    free: np.ndarray
    initial_state: np.ndarray
    dt: float
    n_steps: int
    record_every: int
    roll_limit: float
    context: ForceContext
    settings: dict = field(default_factory=dict)

    @property
    def inverse_mass(self) -> np.ndarray:
        return free_inverse_mass(self.mass_matrix, self.free)

    @property
    def state_names(self) -> tuple[str, ...]:
        names = list(STATE_NAMES)
        for f in self.forces:
            names += [f"{f.name}:{s}" for s in f.extra_state_names] or [
                f"{f.name}:{i}" for i in range(f.n_extra_states)]
        return tuple(names)


def _check_dofs(dofs) -> np.ndarray:
    dofs = tuple(dofs)
    bad = [d for d in dofs if d not in DOF_NAMES]
    if bad:
        raise SimulationSetupError(f"dofs: got {bad}, expected names among {list(DOF_NAMES)}")
    # no free DOF is a held (captive) ship: the loads are recorded, the body does not move;
    # a scenario must free at least one ([run] dofs is checked by the scenario schema)
    repeated = sorted({d for d in dofs if dofs.count(d) > 1})
    if repeated:
        raise SimulationSetupError(f"dofs: {repeated} listed more than once in {list(dofs)}; list each DOF once")
    return np.array([d in dofs for d in DOF_NAMES])


def ship_context(ship, waves=None, *, speed: float = 0.0, rho: float | None = None,
                 pressure_model: str = "wheeler_stretching") -> ForceContext:
    """The builders' view of a ``seasim.ship.ShipCondition`` and the waves (None: calm)."""
    mass = float(ship.mass)
    inertia = np.diag([mass * ship.kxx ** 2, mass * ship.kyy ** 2, mass * ship.kzz ** 2])
    if waves is None:
        w = WaveComponents.calm()
    elif isinstance(waves, WaveComponents):
        w = waves
    elif isinstance(waves, dict):
        w = WaveComponents.from_dict(waves)
    else:
        w = WaveComponents.from_dict(waves.component_arrays())
    return ForceContext(mass=mass, inertia=inertia, cg_body=np.array([ship.lcg, 0.0, ship.kg], dtype=float),
                        vertices=np.ascontiguousarray(ship.mesh.vertices, dtype=float),
                        faces=np.ascontiguousarray(ship.mesh.faces), waves=w,
                        rho=float(rho if rho is not None else ship.rho), g=float(w.g), speed=float(speed),
                        gm=float(ship.gm), volume=float(ship.volume), ship=ship, pressure_model=pressure_model)


def equilibrium_state(context: ForceContext, *, heading: float, speed: float, initial_roll: float = 0.0,
                      heel_free: bool = True) -> np.ndarray:
    """Rigid-body state (12,) at the calm-water equilibrium (heave, trim and, if heel_free,
    heel free: a mesh that is not exactly port-starboard symmetric floats with a small
    heel), G at x = y = 0, plus initial_roll [rad]."""
    from seasim.statics.equilibrium import static_equilibrium

    eq = static_equilibrium(context.vertices, context.faces, mass=context.mass,
                            centre_of_gravity_body=context.cg_body, rho=context.rho, heel_free=heel_free)
    s = np.zeros(N_RIGID)
    s[2] = eq.centre_of_gravity_earth[2]
    s[3] = eq.heel + initial_roll
    s[4] = eq.trim
    s[5] = -heading
    s[6] = speed
    return s


def body_origin_pose(state: np.ndarray, cg_body: np.ndarray) -> np.ndarray:
    """Pose (x, y, z, phi, theta, psi) of the body-frame origin (keel, midship) from a state."""
    R = np.empty((3, 3))
    rotation_matrix_zyx(state[3], state[4], state[5], R)
    pose = np.array(state[:6], dtype=float)
    pose[:3] = state[:3] - R @ cg_body
    return pose


def build_simulation(ship=None, waves=None, *, context: ForceContext | None = None,
                     forces=MINIMAL_FORCES, force_settings: dict | None = None, dofs=DOF_NAMES,
                     speed: float = 0.0, heading: float = math.pi, dt: float = 0.05, duration: float = 600.0,
                     initial_roll: float = 0.0, initial_state=None, record_every: int = 1,
                     roll_limit: float = DEFAULT_CAPSIZE_ROLL,
                     pressure_model: str = "wheeler_stretching", check_dt: bool = True) -> Simulation:
    """Prepare a run of ``ship`` (a ShipCondition; or give ``context``) in ``waves``
    (a spectra realisation, a component dict, WaveComponents or None for calm water).

    forces: names of ``seasim.forces`` modules (default :data:`MINIMAL_FORCES`: no radiation, no
    diffraction; :data:`DEFAULT_FORCES` with each database given is the complete model);
    force_settings: {name: {key: value}};
    dofs: free DOF names (others fixed at their initial body velocity); speed U [m/s];
    heading mu [rad] (pi: head seas); dt, duration [s]; initial_roll [rad] added to the
    equilibrium; initial_state (12,) replaces the equilibrium; record_every [steps];
    roll_limit [rad] stops the run as a capsize; check_dt: refuse a dt beyond RK4's reach
    for the fastest mode (``seasim.simulator.time_step``; False only to study divergence).
    """
    if context is None:
        if ship is None:
            raise SimulationSetupError("ship: got None, expected a ShipCondition (or pass context=)")
        context = ship_context(ship, waves, speed=speed, pressure_model=pressure_model)
    for name, value, lo in (("dt", dt, 0.0), ("duration", duration, 0.0), ("roll_limit", roll_limit, 0.0)):
        if not (np.isfinite(value) and value > lo):
            raise SimulationSetupError(f"{name}: got {value!r}, expected a positive finite number (SI: s or rad)")
    if int(record_every) < 1:
        raise SimulationSetupError(f"record_every: got {record_every!r}, expected an integer >= 1 (steps)")
    n_steps = int(round(duration / dt))
    if n_steps < 1:
        raise SimulationSetupError(f"duration: got {duration!r} s, shorter than one time step dt = {dt!r} s; "
                                   "give a duration of at least dt")
    if int(record_every) > n_steps:
        raise SimulationSetupError(f"record_every: got {record_every!r} steps, more than the run's {n_steps} steps "
                                   f"(duration {duration!r} s / dt {dt!r} s): only the first state would be "
                                   f"recorded; set record_every <= {n_steps}")
    force_settings = dict(force_settings or {})
    unknown = sorted(set(force_settings) - set(forces))
    if unknown:
        raise SimulationSetupError(f"force_settings: settings for {unknown} but those forces are not selected "
                                   f"(forces = {list(forces)}); add them to forces or remove the settings")
    if len(set(forces)) != len(tuple(forces)) or not forces:
        raise SimulationSetupError(f"forces: got {list(forces)}, expected a non-empty list without repeats")
    free = _check_dofs(dofs)
    _warn_time_step(context.waves, float(speed), float(heading), float(dt))
    context = replace(context, time_step=float(dt))
    models: list[ForceModel] = []
    offset = N_RIGID
    added = np.zeros((6, 6))
    # roll damping given as a fraction of critical, and a tank tuned to the roll frequency,
    # need the added roll inertia of the radiation model, whatever the order the forces are
    # listed in: build them after the others (the tank, then the damping), with the
    # hydrodynamic a44 only (not the tank's own coupling term)
    hydro_a44 = 0.0
    hydro_database = None   # the radiation database, whose A44(omega) fixes the roll frequency
    order = {"anti_roll_tank": 1, "roll_damping": 2}
    for name in sorted(forces, key=lambda n: order.get(n, 0)):
        module = force_module(name)
        settings = dict(force_settings.get(name, {}))
        kwargs = {}
        if name in order and hydro_a44 != 0.0:
            kwargs["a44"] = hydro_a44
        if name == "roll_damping" and hydro_database is not None:
            kwargs["database"] = hydro_database
        if name == "diffraction":
            kwargs["mean_yaw"] = -float(heading)
        if name == "autopilot":
            kwargs["psi_ref"] = -float(heading)  # yaw of the mean heading (waves travel to +x)
        model = module.build(context, settings, offset, **kwargs)
        offset += model.n_extra_states
        if model.added_mass is not None:
            added = added + model.added_mass
            if name not in order:
                hydro_a44 = float(added[3, 3])
                if "database" in settings:
                    hydro_database = settings["database"]
        models.append(model)
    m_rb = np.zeros((6, 6))
    m_rb[:3, :3] = context.mass * np.eye(3)
    m_rb[3:, 3:] = context.inertia
    if initial_state is None:
        rigid = equilibrium_state(context, heading=heading, speed=speed, initial_roll=initial_roll,
                                  heel_free=bool(free[3]))
    else:
        rigid = np.asarray(initial_state, dtype=float)
        if rigid.shape != (N_RIGID,) or not np.all(np.isfinite(rigid)):
            raise SimulationSetupError(f"initial_state: got shape {rigid.shape}, expected 12 finite values "
                                       f"{list(STATE_NAMES)} (SI)")
    extra = [m.initial_extra_state if m.initial_extra_state is not None else np.zeros(m.n_extra_states)
             for m in models]
    state0 = np.concatenate([rigid] + extra) if extra else rigid.copy()
    sim = Simulation(forces=models, mass=context.mass, inertia=np.ascontiguousarray(context.inertia),
                      cg_body=context.cg_body, mass_matrix=m_rb + added, free=free,
                      initial_state=np.ascontiguousarray(state0), dt=float(dt), n_steps=n_steps,
                      record_every=int(record_every), roll_limit=float(roll_limit), context=context,
                      settings={"forces": list(forces), "force_settings": {m.name: m.settings for m in models},
                                "dofs": [d for d, f in zip(DOF_NAMES, free) if f], "speed_m_s": float(speed),
                                "heading_rad": float(heading), "dt_s": float(dt), "duration_s": float(duration),
                                "initial_roll_rad": float(initial_roll), "record_every": int(record_every),
                                "roll_limit_rad": float(roll_limit), "pressure_model": pressure_model})
    if check_dt:
        from seasim.simulator.time_step import check_time_step

        check_time_step(sim)
    return sim


__all__ = ["DEFAULT_FORCES", "DOF_NAMES", "MINIMAL_FORCES", "Simulation", "SimulationSetupError", "body_origin_pose",
           "build_simulation", "equilibrium_state", "ship_context", "ForceSettingError"]
