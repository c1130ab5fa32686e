"""Turn a checked scenario into library objects: the sea state and its realisation.

The mapping is one-to-one: each scenario key is a keyword argument of a
``spectra`` constructor. Directions: the first wave system travels towards +x
of the earth frame (beta = 0); other systems' ``direction_deg`` are relative to
it; the ship's heading relative to the waves is ``[run] heading_deg``
(mu = beta - psi, 180 deg = head seas), so the ship's yaw is psi = -mu.
"""

from __future__ import annotations

import warnings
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


def realisation_of(scenario: Scenario, *, duration: float | None = None) -> spectra.WaveRealisation | None:
    """The scenario's seeded wave realisation (None in calm water).

    duration [s]: the record the realisation is for (default ``[run] duration_s``); a
    frequency grid that repeats within it is warned about in the scenario's own terms
    (the ``[sea] components`` key, the effective duration).
    """
    sea = scenario.sea
    state = sea_state_of(sea)
    if state is None:
        return None
    if isinstance(state, spectra.RegularWave):
        return state.realisation(ramp_duration=sea.ramp_duration)
    duration = scenario.run.duration if duration is None else float(duration)
    choice = grid_choice_of(scenario, duration=duration)
    if choice.fell_back or choice.repeat.encounter_s < choice.duration:
        warnings.warn(f"{scenario.source}: [sea] {choice.line()}", spectra.SpectrumWarning, stacklevel=2)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", spectra.SpectrumWarning)
        wave = spectra.realise(
            state,
            n_components=choice.n_components,
            seed=sea.seed,
            realisation=sea.realisation,
            n_directions=_directions_of(sea),
            rayleigh_amplitudes=sea.rayleigh_amplitudes,
            grid=choice.grid,
            omega_max=choice.omega_max,
            ramp_duration=sea.ramp_duration,
            duration=duration,
        )
    for w in caught:
        text = str(w.message)
        if issubclass(w.category, spectra.SpectrumWarning):
            text = text.replace("raise n_components to at least", "raise [sea] components (per wave system) to "
                                "at least")
            text = f"{scenario.source}: [sea] components = {choice.n_components}: {text}"
        warnings.warn(text, w.category, stacklevel=2)
    return wave


def _directions_of(sea: SeaSpec):
    return sea.directions if any(s.spreading != "none" for s in sea.systems) else None


def grid_choice_of(scenario: Scenario, *, duration: float | None = None) -> spectra.GridChoice | None:
    """The frequency grid and component count of an irregular sea (None otherwise): the
    scenario's, or the ones ``spectra.choose_grid`` takes from the run length (``duration``,
    default ``[run] duration_s``), speed and heading; ``.line()`` is the one-line account
    ``seasim validate`` prints."""
    sea = scenario.sea
    state = sea_state_of(sea)
    if not isinstance(state, spectra.SeaState):
        return None
    run = scenario.run
    duration = run.duration if duration is None else float(duration)
    return spectra.choose_grid(state, duration, run.speed, run.heading, grid=sea.frequency_grid,
                               n_components=sea.components, n_directions=_directions_of(sea))


def simulation_of(scenario: Scenario, ship=None, *, duration: float | None = None, calm: bool = False,
                  initial_roll: float | None = None, progress: bool = True, say=None):
    """The prepared time-domain simulation of a scenario (``seasim.simulator.Simulation``).

    ship: a ``ShipCondition`` (default: built from ``[ship]``); duration [s] overrides [run];
    calm: ignore [sea] (a roll decay); initial_roll [rad] overrides [run] initial_roll_deg.
    A ``database = "library"`` not shipped or cached is computed by Capytaine first: ``say``
    (default: print to stderr) tells where, how long and where it is saved; ``progress``
    shows the solve's bar.
    """
    if say is None:
        import sys

        def say(text):
            print(text, file=sys.stderr, flush=True)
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
    own = None
    for table in settings.values():
        if table.get("database") == "library":
            # the ship's own database: shipped with seasim for the library loading
            # conditions, else found in the user cache, else computed by Capytaine (minutes)
            if own is None:
                from seasim.scenario.hydro_database import library_database

                own = library_database(ship, progress=progress, say=say)
            table["database"] = own
        elif "database" in table:
            path = Path(table["database"])
            table["database"] = str(path if path.is_absolute() else Path(scenario.ship.base_dir) / path)
    pressure_model = settings.get("hydrostatics_froude_krylov", {}).get("pressure_model", "wheeler_stretching")
    effective = run.duration if duration is None else duration
    return build_simulation(ship, None if calm else realisation_of(scenario, duration=effective), forces=run.forces,
                            force_settings=settings, dofs=run.dofs, speed=run.speed, heading=run.heading, dt=run.dt,
                            duration=run.duration if duration is None else duration,
                            initial_roll=run.initial_roll if initial_roll is None else initial_roll, record_every=run.record_every,
                            roll_limit=run.capsize_roll, pressure_model=pressure_model)
