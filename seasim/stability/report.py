"""Stability of a ship in calm water and on a regular longitudinal wave, in one report.

``stability_report(ship)`` runs, for a :class:`seasim.ship.ShipCondition`:

* the calm-water GZ curve, sinkage and trim free (``seasim.statics.gz_curve``);
* the mesh method (criteria.md 1b, the paper's EUREKA): heave and trim balanced at every
  crest position and heel -> GM(x_c) and the surface GZ(phi, x_c)
  (``seasim.statics.stability_in_waves``, pressure p = rho g (zeta - z));
* the spreadsheet method (criteria.md 1a, eqs 1-8): 51 stations cut from the mesh, the
  draft fixed (``seasim.statics.sections``);
* optionally ``"mesh_fixed_draft"``: the mesh under the spreadsheet's assumption
  (:mod:`seasim.stability.fixed_draft`), to separate the effect of the assumption from
  that of the stations.

From the surface: the average GZ curve over one wave length (trapezoid over the crest
positions divided by their span: with crests spanning exactly one wave length this is
the mean over a period), the angle of vanishing stability (calm and per crest), the
dynamic stability to 30 deg, 40 deg and to the vanishing angle, GM min / max / mean.
Crest positions x_c are measured forward of the body origin (midship for the library
hulls); the wave is zeta = (h_w / 2) cos(2 pi (x - x_c) / lambda).
SI units and radians inside; degrees only in ``to_dict`` keys that say ``_deg``.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field

import numpy as np

import spectra
from seasim.kernels.hull_force import HydrostaticFroudeKrylov, PanelResolutionWarning
from seasim.stability.curve_measures import dynamic_stability, loll_angle, vanishing_angle
from seasim.stability.fixed_draft import gm_fixed_draft
from seasim.statics import gz_curve, stability_in_waves
from seasim.statics.sections import stability_in_waves_spreadsheet, stations_from_mesh

METHODS = ("mesh", "spreadsheet", "mesh_fixed_draft")
DEFAULT_HEELS = np.radians(np.arange(0.0, 90.0 + 1e-9, 2.0))
DEFAULT_CRESTS = 21
N_STATIONS = 51


class StabilityInputError(ValueError):
    """Bad input to the stability report: names the field, the value, expected and fix."""


def _finite_or_none(x):
    x = float(x)
    return x if math.isfinite(x) else None


@dataclass
class StabilityReport:
    """Everything ``stability_report`` computed (SI: m, rad, m rad).

    heels (n_h,) rad; crest_positions (n_c,) m; calm_gz (n_h,) m with sinkage and trim
    free; gz_waves (n_c, n_h) m, the mesh-method surface GZ(x_c, phi); gm[method] (n_c,)
    m for each method run; average_gz (n_h,) m; vanishing angles in rad (math.inf when
    beyond the last heel); areas in m rad.
    """

    hull_name: str
    ship_length: float
    draft: float
    kg: float
    gm_calm_mesh: float
    wave_length: float
    wave_height: float
    wave_height_source: str
    heels: np.ndarray
    crest_positions: np.ndarray
    calm_gz: np.ndarray
    calm_trim: np.ndarray
    gz_waves: np.ndarray
    gm: dict = field(default_factory=dict)
    spreadsheet_gm_calm: float | None = None
    n_faces: int = 0

    @property
    def average_gz(self) -> np.ndarray:
        x = self.crest_positions
        if x.size == 1:
            return self.gz_waves[0].copy()
        return np.trapezoid(self.gz_waves, x, axis=0) / (x[-1] - x[0])

    def gm_stats(self, method: str = "mesh") -> dict:
        """GM min / max / mean [m] and the crest positions [m] of the extremes."""
        g, x = self.gm[method], self.crest_positions
        mean = float(np.trapezoid(g, x) / (x[-1] - x[0])) if x.size > 1 else float(g[0])
        return {"min": float(g.min()), "max": float(g.max()), "mean": mean,
                "crest_at_min": float(x[int(np.argmin(g))]), "crest_at_max": float(x[int(np.argmax(g))])}

    def curve_measures(self, gz) -> dict:
        """Vanishing angle, loll angle [rad] and areas to 30, 40 deg and to vanishing [m rad]."""
        phi = self.heels
        out = {"vanishing": vanishing_angle(phi, gz), "loll": loll_angle(phi, gz)}
        for deg in (30, 40):
            a = math.radians(deg)
            out[f"area_to_{deg}"] = dynamic_stability(phi, gz, a) if a <= phi[-1] + 1e-12 else math.nan
        v = out["vanishing"]
        out["area_to_vanishing"] = dynamic_stability(phi, gz, v) if math.isfinite(v) else math.nan
        return out

    def to_dict(self) -> dict:
        """JSON-safe dictionary, units in the keys (None where a value is beyond the range)."""
        def measures(gz):
            m = self.curve_measures(gz)
            return {"vanishing_angle_deg": _finite_or_none(math.degrees(m["vanishing"])),
                    "loll_angle_deg": _finite_or_none(math.degrees(m["loll"])),
                    "area_to_30deg_m_rad": _finite_or_none(m["area_to_30"]),
                    "area_to_40deg_m_rad": _finite_or_none(m["area_to_40"]),
                    "area_to_vanishing_m_rad": _finite_or_none(m["area_to_vanishing"])}
        gm = {}
        for method, values in self.gm.items():
            s = self.gm_stats(method)
            gm[method] = {"gm_m": values.tolist(), "gm_min_m": s["min"], "gm_max_m": s["max"],
                          "gm_mean_m": s["mean"], "crest_at_gm_min_m": s["crest_at_min"],
                          "crest_at_gm_max_m": s["crest_at_max"]}
        return {
            "hull": self.hull_name, "n_faces": self.n_faces, "ship_length_m": self.ship_length,
            "draft_m": self.draft, "kg_m": self.kg, "gm_calm_m": self.gm_calm_mesh,
            "gm_calm_spreadsheet_m": self.spreadsheet_gm_calm,
            "wave_length_m": self.wave_length, "wave_height_m": self.wave_height,
            "wave_height_source": self.wave_height_source,
            "heels_deg": np.degrees(self.heels).tolist(),
            "crest_positions_m": self.crest_positions.tolist(),
            "calm": {"gz_m": self.calm_gz.tolist(), "trim_rad": self.calm_trim.tolist(),
                     **measures(self.calm_gz)},
            "average_in_waves": {"gz_m": self.average_gz.tolist(), **measures(self.average_gz)},
            "per_crest": [{"crest_position_m": float(x), **measures(g)}
                          for x, g in zip(self.crest_positions, self.gz_waves)],
            "gz_waves_m": self.gz_waves.tolist(),
            "gm_in_waves": gm,
            "method_notes": {
                "mesh": "heave and trim balanced on the wave at every crest and heel (EUREKA-like)",
                "spreadsheet": f"eqs 1-8, {N_STATIONS} stations cut from the mesh, draft fixed",
                "mesh_fixed_draft": "mesh kernel at the calm draft, no equilibrium (the spreadsheet's assumption)",
            },
        }

    def summary_table(self) -> str:
        """Plain-text summary: GM by method, vanishing angles and areas."""
        lines = [f"Stability of {self.hull_name} ({self.n_faces} faces): L = {self.ship_length:g} m, "
                 f"draft {self.draft:g} m, KG {self.kg:.3f} m, GM calm {self.gm_calm_mesh:.3f} m",
                 f"wave: lambda = {self.wave_length:.2f} m, h_w = {self.wave_height:.3f} m "
                 f"({self.wave_height_source}), {self.crest_positions.size} crest positions", "",
                 f"{'method':<18}{'GM_min m':>10}{'at x_c m':>10}{'GM_max m':>10}{'at x_c m':>10}{'GM_mean m':>11}"]
        for method in self.gm:
            s = self.gm_stats(method)
            lines.append(f"{method:<18}{s['min']:>10.3f}{s['crest_at_min']:>10.1f}{s['max']:>10.3f}"
                         f"{s['crest_at_max']:>10.1f}{s['mean']:>11.3f}")
        if self.spreadsheet_gm_calm is not None:
            lines.append(f"(spreadsheet GM in calm water from the same stations: {self.spreadsheet_gm_calm:.3f} m)")

        def fmt_angle(a):
            return f"> {math.degrees(self.heels[-1]):.0f}" if math.isinf(a) else f"{math.degrees(a):.1f}"

        def fmt_area(a):
            return "-" if not math.isfinite(a) else f"{a:.4f}"
        rows = [("calm water", self.calm_gz), ("average over the wave", self.average_gz)]
        i_min = int(np.argmin(self.gm["mesh"])) if "mesh" in self.gm else 0
        i_max = int(np.argmax(self.gm["mesh"])) if "mesh" in self.gm else 0
        rows += [(f"crest x_c = {self.crest_positions[i_min]:.1f} m (GM min)", self.gz_waves[i_min]),
                 (f"crest x_c = {self.crest_positions[i_max]:.1f} m (GM max)", self.gz_waves[i_max])]
        w = max(len("GZ curve"), *(len(name) for name, _ in rows)) + 1   # every row lines up under its header
        lines += ["", f"{'GZ curve':<{w}}{'vanish deg':>11}{'loll deg':>10}{'A30 m rad':>11}{'A40 m rad':>11}"
                  f"{'A_vanish':>10}{'GZ_max m':>10}"]
        for name, gz in rows:
            m = self.curve_measures(gz)
            lines.append(f"{name:<{w}}{fmt_angle(m['vanishing']):>11}{math.degrees(m['loll']):>10.1f}"
                         f"{fmt_area(m['area_to_30']):>11}{fmt_area(m['area_to_40']):>11}"
                         f"{fmt_area(m['area_to_vanishing']):>10}{float(np.max(gz)):>10.3f}")
        return "\n".join(lines)


def default_crest_positions(wave_length: float, n: int = DEFAULT_CRESTS) -> np.ndarray:
    """``n`` crest positions over one wave length, -lambda/2 .. lambda/2 [m] (both ends:
    the same wave, so the trapezoid mean over them is the mean over a period)."""
    if int(n) != n or n < 2:
        raise StabilityInputError(f"crests: got {n!r}; expected an integer >= 2 crest positions over one "
                                  "wave length. Use 21 (the default) or more.")
    return np.linspace(-0.5 * wave_length, 0.5 * wave_length, int(n))


def stability_report(ship, *, wave_length: float | None = None, wave_height: float | None = None,
                     crest_positions=None, heels=None, methods=("mesh", "spreadsheet"),
                     n_stations: int = N_STATIONS) -> StabilityReport:
    """Calm-water and in-wave stability of ``ship`` (a ``ShipCondition``).

    wave_length [m] (default the ship length L = Lpp); wave_height [m] (default the design
    wave height of Table 14 for that length, ``spectra.design_wave_height``);
    crest_positions [m] (default 21 over one wave length); heels [rad] (default 0..90 deg
    every 2 deg; must start at 0 and increase); methods: any of ``METHODS`` ("mesh" is
    always run: it gives the GZ surface).
    """
    bad = [m for m in methods if m not in METHODS]
    if bad:
        raise StabilityInputError(f"methods: got {tuple(methods)!r}; expected names from {METHODS}. "
                                  "Use 'mesh', 'spreadsheet' or both.")
    L = float(ship.hull.lpp)
    lam = L if wave_length is None else float(wave_length)
    if not (math.isfinite(lam) and lam > 0):
        raise StabilityInputError(f"wave_length: got {wave_length!r}; expected a positive length in m "
                                  "(default: the ship length).")
    if wave_height is None:
        hw = float(spectra.design_wave_height(lam))
        h_src = "design wave height, Table 14"
    else:
        hw = float(wave_height)
        h_src = "given"
        if not (math.isfinite(hw) and hw >= 0):
            raise StabilityInputError(f"wave_height: got {wave_height!r}; expected a height >= 0 in m "
                                      "(crest to trough).")
    xc = default_crest_positions(lam) if crest_positions is None else np.atleast_1d(
        np.asarray(crest_positions, dtype=np.float64))
    phi = DEFAULT_HEELS.copy() if heels is None else np.asarray(heels, dtype=np.float64).ravel()
    if phi.size < 2 or phi[0] != 0.0 or np.any(np.diff(phi) <= 0) or phi[-1] > math.radians(90.0) + 1e-9:
        raise StabilityInputError(f"heels: got {np.degrees(phi[:4]).tolist()}... deg; expected increasing angles "
                                  "from exactly 0 up to at most 90 deg, in rad. Give e.g. np.radians(range(0, 62, 2)).")
    hull = HydrostaticFroudeKrylov.prepare(ship.mesh)
    cg = [ship.lcg, 0.0, ship.kg]
    with warnings.catch_warnings():
        # the frozen single wave of the library's lengths is much longer than the panels
        # that matter; long flat-bottom panels trip the generic resolution warning
        warnings.simplefilter("ignore", PanelResolutionWarning)
        calm = gz_curve(hull, mass=ship.mass, centre_of_gravity_body=cg, heels=phi, rho=ship.rho,
                        pressure_model="hydrostatic_wave")
        waves = stability_in_waves(hull, mass=ship.mass, centre_of_gravity_body=cg, wave_height=hw,
                                   wavelength=lam, crest_positions=xc, heels=phi, rho=ship.rho)
        gm = {"mesh": waves.gm}
        if "mesh_fixed_draft" in methods:
            gm["mesh_fixed_draft"] = gm_fixed_draft(hull, draft=ship.draft, centre_of_gravity_body=cg,
                                                    wave_height=hw, wavelength=lam, crest_positions=xc,
                                                    rho=ship.rho)
    sheet_calm = None
    if "spreadsheet" in methods:
        st = stations_from_mesh(ship.mesh, n_stations, z_keel=0.0)
        gm["spreadsheet"] = stability_in_waves_spreadsheet(
            st, draft=ship.draft, kg=ship.kg, wave_length=lam, wave_height=hw, crest_positions=xc).gm
        sheet_calm = float(stability_in_waves_spreadsheet(
            st, draft=ship.draft, kg=ship.kg, wave_length=lam, wave_height=0.0, crest_positions=0.0).gm[0])
    return StabilityReport(
        hull_name=ship.hull.name, ship_length=L, draft=float(ship.draft), kg=float(ship.kg),
        gm_calm_mesh=float(ship.gm), wave_length=lam, wave_height=hw, wave_height_source=h_src,
        heels=phi, crest_positions=xc, calm_gz=calm.gz, calm_trim=calm.trim, gz_waves=waves.gz, gm=gm,
        spreadsheet_gm_calm=sheet_calm, n_faces=int(ship.mesh.faces.shape[0]))
