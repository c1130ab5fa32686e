"""The tables of a scenario file and their keys.

Units are in the key names (``_m``, ``_s``, ``_kn``, ``_deg``); inside seasim
everything is SI and radians. Each key maps onto a keyword argument of the
library (see :mod:`seasim.scenario.model`).
"""

from __future__ import annotations

import math

from seasim.scenario.schema import Field

RESOLUTIONS = ("1k", "3k", "10k")
SPECTRA = ("jonswap", "pierson-moskowitz", "bretschneider", "ittc", "ochi-hubble", "table")
SPREADINGS = ("none", "cos2s", "cosn")
DOF_NAMES = ("surge", "sway", "heave", "roll", "pitch", "yaw")
SEA_KINDS = ("irregular", "regular", "calm")
# force models of seasim.forces that a scenario may select (tests check this list against the package)
FORCE_NAMES = ("hydrostatics_froude_krylov", "gravity", "roll_damping", "radiation_state_space",
               "radiation_convolution", "speed_controller", "autopilot", "anti_roll_tank",
               "diffraction")
#: the complete model, what a scenario runs unless [run] forces says otherwise: nonlinear
#: Froude-Krylov and hydrostatics, gravity, viscous roll damping, radiation (added mass
#: and wave damping, state-space memory) and diffraction from the ship's own database
DEFAULT_FORCES = ("hydrostatics_froude_krylov", "gravity", "roll_damping", "radiation_state_space",
                  "diffraction")
#: the force models that read a hydrodynamic database (seasim bem)
DATABASE_FORCES = ("radiation_state_space", "radiation_convolution", "diffraction")
RADIATION_FORCES = ("radiation_state_space", "radiation_convolution")
#: what each force model needs, for the scenario reference (docs/scenario-reference.md)
FORCE_NEEDS = {
    "hydrostatics_froude_krylov": "the hull mesh (integrated over the instantaneous wetted surface)",
    "gravity": "the ship's mass and KG",
    "roll_damping": "the [forces.roll_damping] model settings (default 5 % of critical, on I44 + A44 when a "
                    "radiation model gives A44)",
    "radiation_state_space": "a hydrodynamic database about the ship's G (database = \"library\": shipped, cached "
                             "or computed by Capytaine once)",
    "radiation_convolution": "a hydrodynamic database about the ship's G (as radiation_state_space; direct "
                             "convolution of K(t), slower)",
    "diffraction": "a hydrodynamic database about the ship's G with diffraction forces (as radiation_state_space)",
    "speed_controller": "surge free (keeps the ship at [run] speed_kn)",
    "autopilot": "yaw free (keeps the ship on [run] heading_deg)",
    "anti_roll_tank": "one of three ways of giving the tank: Lloyd's coefficients, its geometry, or mass_fraction "
                      "(a tank tuned to the ship's roll frequency)",
}
#: what database = "library" means (also in the scenario reference)
LIBRARY_DATABASE = ("the ship's own database: a file in seasim/data/bem/ or the user cache ($SEASIM_CACHE/bem, "
                    "else ~/.cache/seasim/bem) whose cache key (mesh, draft, trim, G, frequencies, headings) "
                    "matches the ship; otherwise Capytaine computes it once (minutes) and saves it in the user "
                    "cache")
PRESSURE_MODELS = ("wheeler_stretching", "vertical_extrapolation")
ROLL_DAMPING_MODELS = ("fraction_of_critical", "polynomial", "ikeda")


def _finite(value):
    return None if math.isfinite(value) else "must be finite"


INT64_MAX = 2**63 - 1  # seeds are stored in result files as 64-bit integers


def _int64(value):
    return None if value <= INT64_MAX else f"must be <= {INT64_MAX} (2**63 - 1: seeds are stored as 64-bit integers)"


def _free_dofs(value):
    if not value:
        return 'must list at least one free DOF (e.g. ["heave", "roll", "pitch"])'
    repeated = sorted({d for d in value if value.count(d) > 1})
    return f"lists {repeated} more than once: list each DOF once" if repeated else None


TOP_LEVEL = {
    "title": Field(str, "a one-line title of the scenario", default=""),
    "description": Field(str, "what the scenario is for", default=""),
}

SHIP = {
    "hull": Field(
        str,
        "a library hull name (seasim hull list) or a mesh file path relative to the scenario",
        required=True,
        example='"kcs"',
    ),
    "resolution": Field(str, "mesh resolution of a library hull", default="3k", choices=RESOLUTIONS),
    "loading": Field(
        str,
        "name of a loading condition of the library hull; keys below override it",
        default="",
        example='"design"',
    ),
    "draft_m": Field(float, "mean draft at the keel, m", minimum=0.0, exclusive_minimum=True, example="10.8"),
    "trim_m": Field(float, "trim by the stern, m (draft aft - draft fwd)", check=_finite, example="0.0"),
    "kg_m": Field(float, "height of the centre of gravity above the keel, m", minimum=0.0,
                  exclusive_minimum=True, example="14.0"),
    "lcg_m": Field(float, "longitudinal centre of gravity from midship, forward positive, m", check=_finite,
                   example="-3.4"),
    "kxx_m": Field(float, "roll radius of gyration about the CG, m", minimum=0.0, exclusive_minimum=True,
                   example="12.9"),
    "kyy_m": Field(float, "pitch radius of gyration about the CG, m", minimum=0.0, exclusive_minimum=True,
                   example="57.5"),
    "kzz_m": Field(float, "yaw radius of gyration about the CG, m", minimum=0.0, exclusive_minimum=True,
                   example="57.5"),
    "gm_m": Field(
        float,
        "expected metacentric height, m: checked against KM - KG of the hull at the draft",
        minimum=0.0,
        exclusive_minimum=True,
        example="1.0",
    ),
}

SEA = {
    "kind": Field(str, "irregular (spectra), regular (one wave) or calm", default="irregular", choices=SEA_KINDS),
    "seed": Field(int, "seed of the random phases (numpy SeedSequence), 0 to 2**63 - 1", default=0, minimum=0,
                  check=_int64),
    "realisation": Field(int, "realisation index within the seed", default=0, minimum=0),
    "components": Field(int, "number of frequency components per wave system (default: from the run length, "
                        "so that the record the ship encounters does not repeat within the run; "
                        "seasim validate prints it)", minimum=1, maximum=20000, example="900"),
    "directions": Field(int, "directions per short-crested system (ignored for long-crested ones)", default=18, minimum=1, maximum=360),
    "rayleigh_amplitudes": Field(bool, "draw Rayleigh-distributed amplitudes instead of deterministic ones",
                                 default=False),
    "frequency_grid": Field(str, "how component frequencies are placed; auto: equal-wavenumber (fast phase-"
                            "recurrence sums) where its encountered record does not repeat within the run, "
                            "else random-perturbed (with a warning saying why)", default="auto",
                            choices=("auto", "random-perturbed", "equal-energy", "equal-wavenumber")),
    "ramp_s": Field(float, "duration of the cosine start ramp, s", default=0.0, minimum=0.0),
    "depth_m": Field(float, "water depth, m (inf = deep water)", default=math.inf, minimum=0.0,
                     exclusive_minimum=True),
    # regular waves
    "height_m": Field(float, "regular wave height (crest to trough), m", minimum=0.0, exclusive_minimum=True,
                      example="8.4", check=_finite),
    "length_m": Field(float, "regular wave length, m", minimum=0.0, exclusive_minimum=True, example="230.0",
                      check=_finite),
    "period_s": Field(float, "regular wave period, s", minimum=0.0, exclusive_minimum=True, example="12.0",
                      check=_finite),
    "direction_deg": Field(float, "direction the regular wave travels TO, deg (earth frame)", default=0.0,
                           check=_finite),
}

SYSTEM = {
    "spectrum": Field(str, "spectrum shape", required=True, choices=SPECTRA),
    "hs_m": Field(float, "significant wave height 4 sqrt(m0), m (Ochi-Hubble: of the swell part)", minimum=0.0, exclusive_minimum=True,
                  maximum=30.0, example="7.0"),
    "tp_s": Field(float, "peak period, s", minimum=0.0, exclusive_minimum=True, maximum=40.0, example="12.0"),
    "tz_s": Field(float, "zero-upcrossing period, s", minimum=0.0, exclusive_minimum=True, maximum=40.0,
                  example="9.0"),
    "t1_s": Field(float, "mean period m0/m1, s", minimum=0.0, exclusive_minimum=True, maximum=40.0,
                  example="10.0"),
    "gamma": Field(float, "JONSWAP peak enhancement", default=3.3, minimum=1.0, maximum=10.0),
    "lambda_shape": Field(float, "Ochi-Hubble shape of the swell part (1 = Pierson-Moskowitz)", default=1.0,
                          minimum=0.0, exclusive_minimum=True, maximum=20.0),
    "hs2_m": Field(float, "Ochi-Hubble: Hs of the wind-sea part, m", minimum=0.0, exclusive_minimum=True,
                   maximum=30.0, example="3.0"),
    "tp2_s": Field(float, "Ochi-Hubble: peak period of the wind-sea part, s", minimum=0.0,
                   exclusive_minimum=True, maximum=40.0, example="7.0"),
    "lambda2_shape": Field(float, "Ochi-Hubble shape of the wind-sea part", default=1.0, minimum=0.0,
                           exclusive_minimum=True, maximum=20.0),
    "omega_rad_s": Field(list, "table spectrum: frequencies, rad/s", item=float, example="[0.2, 0.5, 1.0]"),
    "density_m2s": Field(list, "table spectrum: S(omega), m^2 s/rad", item=float, example="[0.0, 3.0, 0.1]"),
    "direction_deg": Field(float, "mean direction the waves travel TO, deg, relative to the first system",
                           default=0.0, check=_finite),
    "spreading": Field(str, "directional spreading function", default="none", choices=SPREADINGS),
    "spreading_exponent": Field(float, "s of cos^2s or n of cos^n", default=10.0, minimum=0.0,
                                exclusive_minimum=True, maximum=200.0),
}

RUN = {
    "speed_kn": Field(float, "ship speed through the water, knots", default=0.0, minimum=0.0, maximum=40.0),
    "heading_deg": Field(
        float,
        "heading relative to the waves mu: 0 following, 90 beam (waves from starboard), 180 head seas",
        default=180.0,
        minimum=-360.0,
        maximum=360.0,
    ),
    "duration_s": Field(float, "simulated time, s", default=600.0, minimum=0.0, exclusive_minimum=True,
                        maximum=1.0e6),
    "dt_s": Field(float, "fixed RK4 time step, s", default=0.1, minimum=0.0, exclusive_minimum=True,
                  maximum=10.0),
    "dofs": Field(list, "free degrees of freedom", default=list(DOF_NAMES), item=str, choices=DOF_NAMES,
                  check=_free_dofs),
    "initial_roll_deg": Field(float, "initial roll disturbance, deg", default=0.0, minimum=-90.0, maximum=90.0),
    "forces": Field(list, "force models summed in the equations of motion (seasim.forces), each optionally set "
                    "in a [forces.<name>] table", default=list(DEFAULT_FORCES), item=str, choices=FORCE_NAMES),
    "capsize_roll_deg": Field(float, "roll angle that ends the run as a capsize, deg", default=70.0, minimum=0.0,
                              exclusive_minimum=True, maximum=180.0),
    "record_every": Field(int, "record the state every this many time steps", default=1, minimum=1),
}

# [forces.<name>] tables: settings of each force model (keys only given are passed on)
FORCE_TABLES = {
    "hydrostatics_froude_krylov": {
        "pressure_model": Field(str, "incident pressure above the calm water line", default="wheeler_stretching",
                                choices=PRESSURE_MODELS),
        "quadrature": Field(str, "where the pressure is evaluated: edge midpoints of the wet sub-triangles, or "
                            "vertices and waterline points (linear in between, ~2.3x fewer wave sums); auto: "
                            "vertices on meshes of >= 8000 triangles (within 1 % of edge midpoints there), "
                            "edge midpoints on coarser ones", default="auto",
                            choices=("auto", "edge_midpoints", "vertices")),
    },
    "gravity": {},
    "radiation_state_space": {
        "database": Field(str, "radiation database: \"library\" (the ship's own, see below) or an HDF5 file "
                          "of seasim bem computed about the ship's G, relative to the scenario", default="library",
                          example='"kcs-3k.h5"'),
        "speed_terms": Field(str, "forward-speed radiation terms of the pitch and yaw rows (Salvesen-Tuck-Faltinsen "
                             "from the zero-speed memory), or none", default="salvesen_tuck_faltinsen",
                             choices=("salvesen_tuck_faltinsen", "none")),
    },
    "radiation_convolution": {
        "database": Field(str, "radiation database: \"library\" (the ship's own, see below) or an HDF5 file "
                          "of seasim bem computed about the ship's G, relative to the scenario", default="library",
                          example='"kcs-3k.h5"'),
        "speed_terms": Field(str, "forward-speed radiation terms of the pitch and yaw rows (Salvesen-Tuck-Faltinsen "
                             "from the zero-speed memory), or none", default="salvesen_tuck_faltinsen",
                             choices=("salvesen_tuck_faltinsen", "none")),
    },
    "diffraction": {
        "database": Field(str, "hydrodynamic database: \"library\" (the ship's own, see below) or an HDF5 file "
                          "of seasim bem computed about the ship's G, relative to the scenario", default="library",
                          example='"kcs-3k.h5"'),
        "speed_model": Field(str, "diffraction at speed: Capytaine's forward-speed coefficients from the database's "
                             "speed axis (forward_speed), the zero-speed coefficient of the real wave at its own "
                             "frequency (wave_frequency) or at the encounter frequency (encounter_mapping), or auto "
                             "(forward_speed when the database has it, else wave_frequency)", default="auto",
                             choices=("auto", "wave_frequency", "encounter_mapping", "forward_speed")),
    },
    "speed_controller": {
        "time_constant_s": Field(float, "time constant of the speed loop, s", default=20.0, minimum=0.0,
                                 exclusive_minimum=True, check=_finite),
        "integral_time_s": Field(float, "integral time of the speed loop, s (0: no integral action)", default=0.0,
                                 minimum=0.0, check=_finite),
    },
    "autopilot": {
        "period_s": Field(float, "closed-loop period of the heading loop, s", default=60.0, minimum=0.0,
                          exclusive_minimum=True, check=_finite),
        "damping_ratio": Field(float, "closed-loop damping ratio of the heading loop", default=0.8, minimum=0.0,
                               maximum=5.0),
        "lag_s": Field(float, "lag of the rudder moment, s", default=1.0, minimum=0.0, exclusive_minimum=True,
                       check=_finite),
        "max_moment_Nm": Field(float, "largest rudder yaw moment, N m", minimum=0.0, exclusive_minimum=True,
                               example="5.0e7"),
        "max_rate_Nm_s": Field(float, "largest rate of the rudder yaw moment, N m/s", minimum=0.0,
                               exclusive_minimum=True, example="2.0e6"),
    },
    # three mutually exclusive ways (seasim.forces.anti_roll_tank.settings_mode checks which, and that only one):
    # Lloyd's coefficients, the tank's geometry, or a tank tuned to the ship's roll frequency
    "anti_roll_tank": {
        "a_tt_kgm2": Field(float, "Lloyd U-tube tank: fluid inertia a_tt, kg m^2 (with c_tt_Nm, a_tp_kgm2, c_tp_Nm)",
                           minimum=0.0, exclusive_minimum=True, example="1.0e7", check=_finite),
        "b_tt_kgm2_s": Field(float, "tank fluid damping b_tt, kg m^2/s (coefficients way)", minimum=0.0,
                             example="0.0", check=_finite),
        "c_tt_Nm": Field(float, "tank fluid stiffness c_tt, N m (coefficients way)", minimum=0.0,
                         exclusive_minimum=True, example="5.0e6", check=_finite),
        "a_tp_kgm2": Field(float, "tank-roll inertia coupling a_tp, kg m^2 (coefficients way)", example="2.0e7",
                           check=_finite),
        "c_tp_Nm": Field(float, "tank-roll stiffness coupling c_tp, N m (coefficients way)", example="5.0e6",
                         check=_finite),
        "reservoir_width_m": Field(float, "geometry/tuned: width w_r of each reservoir athwartships, m (tuned "
                                   "default 0.1 B)", minimum=0.0, exclusive_minimum=True, example="3.2",
                                   check=_finite),
        "tank_length_m": Field(float, "geometry: tank length x_t along the ship, m", minimum=0.0,
                               exclusive_minimum=True, example="20.0", check=_finite),
        "reservoir_spacing_m": Field(float, "geometry: distance W between the reservoir centres, m", minimum=0.0,
                                     exclusive_minimum=True, example="29.0", check=_finite),
        "fluid_height_m": Field(float, "geometry/tuned: fluid height h_r at rest above the duct centreline, m",
                                minimum=0.0, exclusive_minimum=True, example="10.0", check=_finite),
        "duct_height_m": Field(float, "geometry: duct height h_d, m", minimum=0.0, exclusive_minimum=True,
                               example="0.5", check=_finite),
        "duct_centre_above_keel_m": Field(float, "geometry/tuned: height of the duct centreline above the keel, m",
                                          example="1.5", check=_finite),
        "damping_ratio": Field(float, "geometry/tuned: tank damping ratio zeta_t, b_tt = 2 zeta_t sqrt(a_tt c_tt)",
                               minimum=0.0, maximum=5.0, example="0.2"),
        "fluid_density_kg_m3": Field(float, "geometry/tuned: density of the tank fluid, kg/m^3 (default 1025)",
                                     minimum=0.0, exclusive_minimum=True, check=_finite),
        "mass_fraction": Field(float, "tuned: tank fluid mass as a fraction of the displacement; the tank spans the "
                               "beam and is tuned to the ship's roll natural frequency", minimum=0.0,
                               exclusive_minimum=True, maximum=0.2, example="0.01"),
        "a44_kgm2": Field(float, "tuned: roll added inertia A44 in the tuning (if no radiation model gives it), "
                          "kg m^2", minimum=0.0, example="0.0", check=_finite),
        "max_angle_deg": Field(float, "tank angle at which the fluid reaches the tank top, deg (default 30; "
                               "geometry/tuned: where a reservoir runs dry)", minimum=0.0, exclusive_minimum=True,
                               maximum=90.0, example="30.0"),
    },
    "roll_damping": {
        "model": Field(str, "roll damping model", default="fraction_of_critical", choices=ROLL_DAMPING_MODELS),
        "zeta": Field(float, "fraction_of_critical: fraction of critical roll damping (ABS default 0.05)",
                      minimum=0.0, maximum=1.0, example="0.05"),
        "a44_kgm2": Field(float, "fraction_of_critical, ikeda: roll added inertia A44 if no radiation model gives it, kg m^2",
                          minimum=0.0, example="0.0", check=_finite),
        "b1_Nms": Field(float, "polynomial: linear coefficient, N m s", minimum=0.0, example="1.0e7", check=_finite),
        "b2_Nms2": Field(float, "polynomial: quadratic coefficient (p|p|), N m s^2", minimum=0.0, example="0.0",
                         check=_finite),
        "b3_Nms3": Field(float, "polynomial: cubic coefficient (p^3), N m s^3", minimum=0.0, example="0.0",
                         check=_finite),
        "roll_amplitude_deg": Field(float, "ikeda: roll amplitude the estimate is made at, deg", minimum=0.0,
                                    exclusive_minimum=True, maximum=60.0, example="10.0"),
        "bilge_keel_length_m": Field(float, "ikeda: bilge keel length (one side), m", minimum=0.0, example="0.0",
                                     check=_finite),
        "bilge_keel_breadth_m": Field(float, "ikeda: bilge keel breadth, m", minimum=0.0, example="0.0",
                                      check=_finite),
        "out_of_range": Field(str, "ikeda: outside the method's validity range, raise or warn (extrapolate)",
                              choices=("raise", "warn"), example='"raise"'),
    },
}

OUTPUTS = {
    "directory": Field(str, "where results are written, relative to the working directory", default="out"),
    "hdf5": Field(bool, "write results to HDF5", default=True),
    "plots": Field(bool, "write plots (PNG)", default=True),
    "rrd": Field(bool, "write a Rerun recording", default=False),
    "mcap": Field(bool, "write an MCAP log", default=False),
    "extra_states": Field(bool, "also record the force models' internal states (radiation memory, tank) in the "
                          "result file", default=False),
}
