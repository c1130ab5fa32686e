"""Turn a checked scenario into library objects: the sea state and its realisation.

The mapping is one-to-one: each scenario key is a keyword argument of a
``spectra`` constructor. Directions: the first wave system travels towards +x
of the earth frame (beta = 0); other systems' ``direction_deg`` are relative to
it; the ship's heading relative to the waves is ``[run] heading_deg``
(mu = beta - psi, 180 deg = head seas), so the ship's yaw is psi = -mu.
"""

from __future__ import annotations

from pathlib import Path

import spectra
from seasim.scenario.model import Scenario, SeaSpec, WaveSystemSpec


def spectrum_of(system: WaveSystemSpec) -> spectra.Spectrum:
    """The ``spectra`` spectrum of one ``[[sea.system]]`` table."""
    name = system.spectrum
    if name == "jonswap":
        return spectra.Jonswap(hs=system.hs, tp=system.tp, gamma=system.gamma)
    if name in ("pierson-moskowitz", "bretschneider"):
        cls = spectra.PiersonMoskowitz if name == "pierson-moskowitz" else spectra.Bretschneider
        return cls(hs=system.hs, tp=system.tp, tz=system.tz, t1=system.t1)
    if name == "ittc":
        return spectra.ITTC(hs=system.hs, t1=system.t1)
    if name == "ochi-hubble":
        return spectra.OchiHubble(hs1=system.hs, tp1=system.tp, lambda1=system.lambda_shape,
                                  hs2=system.hs2, tp2=system.tp2, lambda2=system.lambda2_shape)
    if name == "table":
        return spectra.TableSpectrum(omega=list(system.omega), density=list(system.density))
    raise ValueError(f"[[sea.system]] spectrum = {name!r}: not a known spectrum")  # schema prevents this


def spreading_of(system: WaveSystemSpec) -> spectra.Spreading:
    if system.spreading == "cos2s":
        return spectra.Cos2s(system.spreading_exponent)
    if system.spreading == "cosn":
        return spectra.CosN(system.spreading_exponent)
    return spectra.LongCrested()


def sea_state_of(sea: SeaSpec) -> spectra.SeaState | spectra.RegularWave | None:
    """The sea of a scenario: a SeaState, a RegularWave, or None for calm water."""
    if sea.kind == "calm":
        return None
    if sea.kind == "regular":
        return spectra.RegularWave(sea.height, length=sea.length, period=sea.period,
                                   direction=sea.direction, depth=sea.depth)
    systems = [spectra.WaveSystem(spectrum=spectrum_of(s), direction=s.direction, spreading=spreading_of(s))
               for s in sea.systems]
    return spectra.SeaState(systems=systems, depth=sea.depth)


def realisation_of(scenario: Scenario) -> spectra.WaveRealisation | None:
    """The scenario's seeded wave realisation (None in calm water)."""
    sea = scenario.sea
    state = sea_state_of(sea)
    if state is None:
        return None
    if isinstance(state, spectra.RegularWave):
        return state.realisation(ramp_duration=sea.ramp_duration)
    n_dir = sea.directions if any(s.spreading != "none" for s in sea.systems) else None
    return spectra.realise(
        state,
        n_components=sea.components,
        seed=sea.seed,
        realisation=sea.realisation,
        n_directions=n_dir,
        rayleigh_amplitudes=sea.rayleigh_amplitudes,
        grid=sea.frequency_grid,
        ramp_duration=sea.ramp_duration,
        duration=scenario.run.duration,
    )


def simulation_of(scenario: Scenario, ship=None, *, duration: float | None = None, calm: bool = False,
                  initial_roll: float | None = None):
    """The prepared time-domain simulation of a scenario (``seasim.simulator.Simulation``).

    ship: a ``ShipCondition`` (default: built from ``[ship]``); duration [s] overrides [run];
    calm: ignore [sea] (a roll decay); initial_roll [rad] overrides [run] initial_roll_deg.
    """
    from seasim.ship import ship_from_spec
    from seasim.simulator import build_simulation

    ship = ship if ship is not None else ship_from_spec(scenario.ship, source=scenario.source)
    if not calm and scenario.sea.kind != "calm" and not scenario.sea.depth > ship.draft:
        from seasim.scenario.schema import ScenarioError

        raise ScenarioError(scenario.source, [f"[sea] depth_m = {scenario.sea.depth:g} m is not deeper than the "
                                              f"ship's draft {ship.draft:g} m: the ship would be aground; give the "
                                              "water depth in metres (inf = deep water)"])
    run = scenario.run
    settings = {k: dict(v) for k, v in scenario.force_settings.items()}
    for table in settings.values():
        if table.get("database") == "library":
            # the ship's own database: shipped with seasim for the library loading
            # conditions, else found in the user cache, else computed by Capytaine (minutes)
            from seasim.radiation.database import ship_radiation_database

            table["database"] = ship_radiation_database(ship)
        elif "database" in table:
            path = Path(table["database"])
            table["database"] = str(path if path.is_absolute() else Path(scenario.ship.base_dir) / path)
    pressure_model = settings.get("hydrostatics_froude_krylov", {}).get("pressure_model", "wheeler_stretching")
    return build_simulation(ship, None if calm else realisation_of(scenario), forces=run.forces,
                            force_settings=settings, dofs=run.dofs, speed=run.speed, heading=run.heading, dt=run.dt,
                            duration=run.duration if duration is None else duration,
                            initial_roll=run.initial_roll if initial_roll is None else initial_roll, record_every=run.record_every,
                            roll_limit=run.capsize_roll, pressure_model=pressure_model)
