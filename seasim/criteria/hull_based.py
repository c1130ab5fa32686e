"""Hull-based parametric-roll criteria for a ship (a ``seasim.ship.ShipCondition``).

* ``hull_gm_range(ship, method)``: the ``gm_range(wave_length, wave_height) -> (GM_min,
  GM_max)`` callable of :func:`check_abs_susceptibility`, from the mesh method (heave and
  trim balanced on the wave, default) or the spreadsheet method (eqs 1-8, 51 stations cut
  from the mesh, draft fixed), over ``n_crests`` crest positions in one wave length.
* ``check_ship_abs(ship, ...)``: the ABS (2004) susceptibility criteria with GM_0 = KM -
  KG of the mesh, B and L = Lpp of the hull, the service speed given (m/s).
* ``ship_severity(ship, check, ...)``: the severity criterion at the conditions of one ABS
  check (its wave length and height, speed, heading, omega_m, delta): the numerical
  steady amplitude on the mesh-method GZ(phi, x_c) surface
  (:mod:`seasim.criteria.severity_numerical`) and the asymptotic amplitude of a cubic fit
  GZ = A1 phi - A3 phi^3 of the wave-averaged GZ curve (:mod:`seasim.criteria.severity`),
  each against the acceptance angle (default 25 deg, IMO's level-2 limit).
* ``hull_based_criteria(ship, ...)``: both, with ``to_dict()`` and ``report()``.

SI units and radians; the acceptance angle enters in rad (``_deg`` only at the CLI).
"""

from __future__ import annotations

import dataclasses
import math
import warnings

import numpy as np

from .abs_susceptibility import AbsVerdict, check_abs_susceptibility
from .errors import CriteriaInputError
from .mathieu import DEFAULT_DAMPING_RATIO
from .severity import asymptotic_roll_amplitude, fit_cubic_gz
from .severity_numerical import GZSurface, NumericalSeverity, numerical_severity_amplitude

GM_METHODS = ("mesh", "spreadsheet")
DEFAULT_ACCEPTANCE_ANGLE = math.radians(25.0)
#: heels of the GZ surface for the severity criterion: 0..90 deg every 2 deg
SEVERITY_HEELS = np.radians(np.arange(0.0, 90.0 + 1e-9, 2.0))
#: cubic fit of the averaged GZ curve over 0..this heel (the initial part, as the paper advises)
DEFAULT_FIT_HEEL_MAX = math.radians(30.0)


def _crests(wave_length: float, n: int) -> np.ndarray:
    return np.linspace(-0.5 * wave_length, 0.5 * wave_length, int(n))


def hull_gm_range(ship, *, method: str = "mesh", n_crests: int = 21, n_stations: int = 51):
    """``gm_range(wave_length [m], wave_height [m]) -> (GM_min, GM_max) [m]`` of ``ship``
    by ``method`` ("mesh" or "spreadsheet"), over ``n_crests`` crest positions spanning one
    wave length; results are cached per (wave_length, wave_height). The callable's
    ``method`` attribute says which method, ``calls`` holds every (lambda, h, GM array)."""
    if method not in GM_METHODS:
        raise CriteriaInputError("method", method, f"one of {GM_METHODS}",
                                 "Use 'mesh' (heave and trim balanced) or 'spreadsheet' (eqs 1-8, draft fixed).")
    if int(n_crests) != n_crests or n_crests < 3:
        raise CriteriaInputError("n_crests", n_crests, "an integer >= 3", "Use 21 crest positions (the default).")
    cache: dict = {}
    calls: list = []
    cg = [ship.lcg, 0.0, ship.kg]
    stations = None
    if method == "spreadsheet":
        from seasim.statics.sections import stations_from_mesh
        stations = stations_from_mesh(ship.mesh, n_stations, z_keel=0.0)

    def gm_range(wave_length, wave_height):
        key = (float(wave_length), float(wave_height))
        if key not in cache:
            xc = _crests(key[0], n_crests)
            if method == "mesh":
                from seasim.kernels.hull_force import PanelResolutionWarning
                from seasim.statics import stability_in_waves
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore", PanelResolutionWarning)
                    gm = stability_in_waves(ship.mesh, mass=ship.mass, centre_of_gravity_body=cg,
                                            wave_height=key[1], wavelength=key[0], crest_positions=xc,
                                            rho=ship.rho).gm
            else:
                from seasim.statics.sections import stability_in_waves_spreadsheet
                gm = stability_in_waves_spreadsheet(stations, draft=ship.draft, kg=ship.kg, wave_length=key[0],
                                                    wave_height=key[1], crest_positions=xc).gm
            cache[key] = (float(gm.min()), float(gm.max()))
            calls.append({"wave_length_m": key[0], "wave_height_m": key[1], "crest_positions_m": xc.tolist(),
                          "gm_m": gm.tolist()})
        return cache[key]

    gm_range.method = method
    gm_range.calls = calls
    return gm_range


def check_ship_abs(ship, *, service_speed: float, method: str = "mesh", damping_ratio: float = DEFAULT_DAMPING_RATIO,
                   mean_gm: str = "waves", threshold_method: str = "exact", roll_period: float | None = None,
                   wave_height: float | None = None, freeboard: float | None = None,
                   n_crests: int = 21) -> tuple[AbsVerdict, object]:
    """ABS susceptibility of ``ship`` at ``service_speed`` [m/s]; returns (verdict, gm_range).

    GM_0 = KM(mesh) - KG, L = Lpp, B = the hull's beam (eq 26 T_0 = 0.8 B / sqrt(GM_0)
    unless ``roll_period`` [s] is given); wave_height [m] overrides the design height of
    the first check; freeboard [m] caps the design heights.
    """
    gm_range = hull_gm_range(ship, method=method, n_crests=n_crests)
    verdict = check_abs_susceptibility(
        gm_calm=ship.gm, ship_length=ship.hull.lpp, service_speed=service_speed, beam=ship.hull.beam,
        gm_range=gm_range, wave_height=wave_height, freeboard=freeboard, damping_ratio=damping_ratio,
        mean_gm=mean_gm, roll_period=roll_period, threshold_method=threshold_method)
    return verdict, gm_range


@dataclasses.dataclass(frozen=True)
class ShipSeverity:
    """Severity criterion at one check's conditions (SI; angles in rad)."""

    label: str
    wave_length: float
    wave_height: float
    speed: float
    heading: float
    omega_m: float
    omega_e: float
    delta: float
    gm_mean: float
    gm_amplitude: float
    numerical: NumericalSeverity
    cubic_a1: float                 # m
    cubic_a3: float                 # m/rad^3
    fit_heel_max: float             # rad
    asymptotic_amplitude: float | None   # rad; None where the closed form does not apply
    asymptotic_regime: str
    acceptance_angle: float         # rad
    verdict: str

    def to_dict(self) -> dict:
        def deg(a):
            return None if a is None or not math.isfinite(a) else math.degrees(a)
        return {"label": self.label, "wave_length_m": self.wave_length, "wave_height_m": self.wave_height,
                "speed_m_s": self.speed, "heading_rad": self.heading, "omega_m_rad_s": self.omega_m,
                "omega_e_rad_s": self.omega_e, "delta_1_s": self.delta, "gm_mean_m": self.gm_mean,
                "gm_amplitude_m": self.gm_amplitude, "numerical": self.numerical.to_dict(),
                "cubic_fit": {"a1_m": self.cubic_a1, "a3_m_rad3": self.cubic_a3,
                              "fit_heel_max_deg": math.degrees(self.fit_heel_max)},
                "asymptotic_amplitude_deg": deg(self.asymptotic_amplitude),
                "asymptotic_regime": self.asymptotic_regime,
                "acceptance_angle_deg": math.degrees(self.acceptance_angle), "verdict": self.verdict}


def ship_severity(ship, check, *, acceptance_angle: float = DEFAULT_ACCEPTANCE_ANGLE, n_crests: int = 21,
                  heels=None, fit_heel_max: float = DEFAULT_FIT_HEEL_MAX, duration: float | None = None,
                  initial_roll: float = math.radians(5.0)) -> ShipSeverity:
    """Severity criterion for ``ship`` at the conditions of ``check`` (a
    ``SusceptibilityCheck`` of an ABS verdict): GZ surface by the mesh method at the
    check's wave, then the numerical and asymptotic amplitudes (module docstring)."""
    from seasim.kernels.hull_force import PanelResolutionWarning
    from seasim.statics import stability_in_waves

    acc = float(acceptance_angle)
    if not (math.isfinite(acc) and 0.0 < acc < math.pi / 2):
        raise CriteriaInputError("acceptance_angle", acceptance_angle, "an angle between 0 and pi/2 rad",
                                 "Give the roll angle assumed in the lashing design (default 25 deg).")
    m = check.mathieu
    if check.wave_height is None:
        raise CriteriaInputError("check.wave_height", None, "a wave height in m",
                                 "The severity criterion needs the check's wave; Table 14 gave none for it.")
    phi = SEVERITY_HEELS if heels is None else np.asarray(heels, dtype=np.float64)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", PanelResolutionWarning)
        s = stability_in_waves(ship.mesh, mass=ship.mass, centre_of_gravity_body=[ship.lcg, 0.0, ship.kg],
                               wave_height=check.wave_height, wavelength=m.wave_length,
                               crest_positions=_crests(m.wave_length, n_crests), heels=phi, rho=ship.rho)
    surface = GZSurface.from_stability(s)
    num = numerical_severity_amplitude(surface, gm_mean=m.gm_mean, omega_m=m.omega_m, delta=m.delta,
                                       speed=m.speed, heading=m.heading, duration=duration,
                                       initial_roll=initial_roll, gravity=m.gravity)
    average = np.trapezoid(s.gz, s.crest_positions, axis=0) / (s.crest_positions[-1] - s.crest_positions[0])
    a1, a3 = fit_cubic_gz(phi, average, fit_heel_max)
    asym, regime = None, ""
    if a1 > 0 and a3 > 0:
        r = asymptotic_roll_amplitude(omega_m=m.omega_m, omega_e=m.omega_e,
                                      excitation_ratio=m.gm_amplitude / m.gm_mean, delta=m.delta,
                                      cubic_ratio=a3 / a1)
        asym, regime = r.amplitude, r.regime
        if asym > fit_heel_max:
            regime += f"; beyond the fit range ({math.degrees(fit_heel_max):.0f} deg): the cubic is not the real GZ there"
    else:
        regime = f"not applicable: cubic fit A1 = {a1:.4g} m, A3 = {a3:.4g} m/rad^3 (needs both > 0, softening)"
    if num.capsized:
        verdict = (f"CAPSIZE: the roll passed {math.degrees(num.capsize_angle):.1f} deg"
                   + ("" if num.capsize_angle_in_table else " (the GZ table's last heel: extend the heels)"))
    elif num.amplitude > acc:
        verdict = f"EXCEEDS the acceptance angle: {math.degrees(num.amplitude):.2f} > {math.degrees(acc):.1f} deg"
    else:
        verdict = f"acceptable: {math.degrees(num.amplitude):.2f} <= {math.degrees(acc):.1f} deg"
    return ShipSeverity(label=check.label, wave_length=m.wave_length, wave_height=float(check.wave_height),
                        speed=m.speed, heading=m.heading, omega_m=m.omega_m, omega_e=m.omega_e, delta=m.delta,
                        gm_mean=m.gm_mean, gm_amplitude=m.gm_amplitude, numerical=num, cubic_a1=a1, cubic_a3=a3,
                        fit_heel_max=float(fit_heel_max), asymptotic_amplitude=asym, asymptotic_regime=regime,
                        acceptance_angle=acc, verdict=verdict)


@dataclasses.dataclass
class HullBasedCriteria:
    """ABS verdict and/or severity results of one ship, with the GM's used."""

    hull_name: str
    method: str
    service_speed: float
    gm_calm: float
    abs_verdict: AbsVerdict
    gm_calls: list
    severity: list = dataclasses.field(default_factory=list)
    roll_periods: dict = dataclasses.field(default_factory=dict)

    def to_dict(self) -> dict:
        return {"hull": self.hull_name, "gm_method": self.method, "service_speed_m_s": self.service_speed,
                "gm_calm_m": self.gm_calm, "abs": self.abs_verdict.to_dict(),
                "gm_in_waves_used": self.gm_calls, "severity": [s.to_dict() for s in self.severity],
                "roll_periods": self.roll_periods}

    def report(self, *, include_abs: bool = True) -> str:
        lines = [f"Hull-based criteria for {self.hull_name}: GM_0 = KM(mesh) - KG = {self.gm_calm:.4g} m, "
                 f"GM in waves by the {self.method} method, service speed {self.service_speed:.4g} m/s"]
        if self.roll_periods:
            r = self.roll_periods
            lines.append(f"Roll period used by the criteria: {r['used_s']:.4g} s ({r['used_source']}); the ship's "
                         f"natural roll period {r['natural_s']:.4g} s ({r['natural_source']})")
        lines.append("")
        for c in self.gm_calls:
            g = np.array(c["gm_m"])
            lines.append(f"  GM on lambda = {c['wave_length_m']:.2f} m, h_w = {c['wave_height_m']:.3f} m: "
                         f"min {g.min():.4g} m, max {g.max():.4g} m over {g.size} crest positions")
        if include_abs:
            lines += ["", self.abs_verdict.report()]
        for s in self.severity:
            n = s.numerical
            lines += ["", f"Severity criterion at the {s.label}",
                      f"  wave lambda = {s.wave_length:.2f} m, h_w = {s.wave_height:.3f} m; speed {s.speed:.4g} m/s, "
                      f"heading {math.degrees(s.heading):.0f} deg",
                      f"  omega_m = {s.omega_m:.5g} rad/s, omega_e = {s.omega_e:.5g} rad/s, delta = {s.delta:.5g} 1/s, "
                      f"GM_m = {s.gm_mean:.4g} m, GM_a = {s.gm_amplitude:.4g} m",
                      f"  numerical (GZ surface, eqs 50-54): "
                      + ("capsize" if n.capsized else f"{math.degrees(n.amplitude):.3f} deg "
                                                      f"(peak spread {math.degrees(n.spread):.3f} deg)")
                      + f" after {n.duration:.0f} s from {math.degrees(n.initial_roll):.1f} deg; "
                        f"crest speed relative to the ship {n.relative_crest_speed:.4g} m/s",
                      f"  cubic fit of the averaged GZ over 0-{math.degrees(s.fit_heel_max):.0f} deg: "
                      f"A1 = {s.cubic_a1:.4g} m, A3 = {s.cubic_a3:.4g} m/rad^3",
                      "  asymptotic (eqs 43-48): " + ("-" if s.asymptotic_amplitude is None else
                                                      f"{math.degrees(s.asymptotic_amplitude):.3f} deg")
                      + f" ({s.asymptotic_regime})",
                      f"  acceptance angle {math.degrees(s.acceptance_angle):.1f} deg: {s.verdict}"]
        return "\n".join(lines)


def hull_based_criteria(ship, *, service_speed: float, method: str = "mesh", run_severity: bool = True,
                        acceptance_angle: float = DEFAULT_ACCEPTANCE_ANGLE,
                        damping_ratio: float = DEFAULT_DAMPING_RATIO, mean_gm: str = "waves",
                        threshold_method: str = "exact", roll_period: float | None = None,
                        wave_height: float | None = None, freeboard: float | None = None,
                        n_crests: int = 21, severity_duration: float | None = None) -> HullBasedCriteria:
    """ABS susceptibility of ``ship`` (always: it fixes the conditions) and, if
    ``run_severity``, the severity criterion at the conditions of every ABS check."""
    verdict, gm_range = check_ship_abs(ship, service_speed=service_speed, method=method,
                                       damping_ratio=damping_ratio, mean_gm=mean_gm,
                                       threshold_method=threshold_method, roll_period=roll_period,
                                       wave_height=wave_height, freeboard=freeboard, n_crests=n_crests)
    severity = []
    if run_severity:
        severity = [ship_severity(ship, c, acceptance_angle=acceptance_angle, n_crests=n_crests,
                                  duration=severity_duration) for c in verdict.checks if c.wave_height is not None]
    from seasim.damping.natural_roll import natural_roll_of_ship

    nat = natural_roll_of_ship(ship)
    if roll_period is None:
        used, used_src = 0.8 * ship.hull.beam / math.sqrt(ship.gm), "eq 26, T_0 = 0.8 B / sqrt(GM_0), the criterion's"
    else:
        used, used_src = float(roll_period), "given"
    periods = {"used_s": used, "used_source": used_src, "natural_s": nat.period, "natural_source": nat.describe()}
    return HullBasedCriteria(hull_name=ship.hull.name, method=method, service_speed=float(service_speed),
                             gm_calm=float(ship.gm), abs_verdict=verdict, gm_calls=list(gm_range.calls),
                             severity=severity, roll_periods=periods)
