"""A ship in a loading condition: hull mesh + mass properties, checked.

    ship = ship_from_spec(scenario.ship)

The loading condition comes from the hull library (``loading = "design"``) and
any keys of the scenario's ``[ship]`` table override it. The hydrostatics at the
draft (volume, LCB, KM) come from the mesh (:func:`hulls.particulars`), so that
a KG that leaves the ship unstable, or a stated GM that does not match the hull,
is caught here with the numbers that show why.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import hulls
from hulls.library import LibraryHull, resolve_hull
from hulls.particulars import Particulars, particulars
from seasim.scenario.model import ShipSpec
from seasim.scenario.schema import ScenarioError

RHO_SEA = 1025.0  # kg/m^3
G = 9.80665  # m/s^2

# A stated GM may differ from KM(mesh) - KG by this much before it is an error:
# the library meshes reproduce the published volume to < 0.5 %, and KM of a
# decimated mesh to a few centimetres.
GM_TOLERANCE_ABS = 0.05  # m
GM_TOLERANCE_REL = 0.05


@dataclass(frozen=True)
class ShipCondition:
    """A hull in a loading condition (SI: m, kg).

    ``draft`` is the mean draft at midship, ``trim`` = T_aft - T_fwd, ``kg`` the
    centre of gravity above the keel, ``lcg`` forward of midship, ``kxx, kyy, kzz``
    radii of gyration about the CG. ``mass`` is the displacement rho V at the
    draft; ``gm`` = KM - KG from the mesh. ``sources`` says where each number
    came from.
    """

    hull: LibraryHull
    loading_name: str
    draft: float
    trim: float
    kg: float
    lcg: float
    kxx: float
    kyy: float
    kzz: float
    rho: float
    hydrostatics: Particulars
    sources: dict[str, str] = field(default_factory=dict)

    @property
    def mesh(self) -> hulls.HullMesh:
        return self.hull.mesh

    @property
    def volume(self) -> float:
        return self.hydrostatics.volume

    @property
    def mass(self) -> float:
        return self.rho * self.hydrostatics.volume

    @property
    def gm(self) -> float:
        return self.hydrostatics.km_t - self.kg

    @property
    def roll_period_estimate(self) -> float:
        """2 pi kxx / sqrt(g GM), s: the dry-inertia natural roll period (no added mass)."""
        return 2.0 * math.pi * self.kxx / math.sqrt(G * self.gm) if self.gm > 0 else math.inf

    def summary(self) -> dict[str, float | str]:
        h = self.hydrostatics
        return {
            "hull": self.hull.name,
            "resolution": self.hull.resolution,
            "n_faces": int(self.mesh.faces.shape[0]),
            "loading": self.loading_name or "(from the scenario)",
            "draft_m": self.draft,
            "trim_m": self.trim,
            "volume_m3": h.volume,
            "displacement_t": self.mass / 1000.0,
            "lcb_m": h.lcb,
            "lcg_m": self.lcg,
            "kb_m": h.kb,
            "bm_t_m": h.bm_t,
            "km_t_m": h.km_t,
            "kg_m": self.kg,
            "gm_m": self.gm,
            "kxx_m": self.kxx,
            "kyy_m": self.kyy,
            "kzz_m": self.kzz,
            "roll_period_dry_s": self.roll_period_estimate,
        }


def ship_from_spec(spec: ShipSpec, *, source: str = "<scenario>", rho: float = RHO_SEA) -> ShipCondition:
    """Build and check the ship of a scenario's ``[ship]`` table."""
    hull_ref = spec.hull
    path = (Path(spec.base_dir) / hull_ref) if not Path(hull_ref).is_absolute() else Path(hull_ref)
    if hull_ref not in hulls.library.available() and path.is_file():
        hull_ref = str(path)
    try:
        hull = resolve_hull(hull_ref, spec.resolution)
    except (hulls.MeshError, hulls.HullFileError) as exc:
        raise ScenarioError(source, [f"[ship] hull = {spec.hull!r}: {exc}"]) from None
    if hull.resolution == "file":
        # a library hull is checked when the library is built; a user's file is checked here,
        # by the same checks for every command (units, closed, consistent outward winding)
        report = hulls.check_mesh(hull.mesh)
        if not report.ok:
            raise ScenarioError(source, [f"[ship] hull = {spec.hull!r}: {m}" for m in report.messages])

    base = None
    sources: dict[str, str] = {}
    if spec.loading:
        if spec.loading not in hull.loading:
            names = ", ".join(hull.loading) or "(none: give draft_m, kg_m, kxx_m, kyy_m, kzz_m)"
            raise ScenarioError(source, [f"[ship] loading = {spec.loading!r}: hull '{hull.name}' has no such "
                                         f"loading condition; it has: {names}"])
        base = hull.loading[spec.loading]
        src = f"library '{hull.name}' loading '{base.name}'" + (" (estimate)" if base.estimated else "")
        sources = dict.fromkeys(("draft", "trim", "kg", "kxx", "kyy", "kzz"), src)

    def pick(name: str, value: float | None):
        if value is not None:
            sources[name] = "scenario"
            return float(value)
        return None if base is None else float(getattr(base, name))

    draft = pick("draft", spec.draft)
    trim = pick("trim", spec.trim) or 0.0
    kg = pick("kg", spec.kg)
    kxx, kyy, kzz = pick("kxx", spec.kxx), pick("kyy", spec.kyy), pick("kzz", spec.kzz)

    problems = []
    z_lo, z_hi = float(hull.mesh.vertices[:, 2].min()), float(hull.mesh.vertices[:, 2].max())
    if not (z_lo < draft < z_hi):
        problems.append(f"[ship] draft_m = {draft:g}: the hull mesh spans z = {z_lo:.3g} .. {z_hi:.3g} m "
                        "above the keel, so the ship would be dry or sunk; give a draft inside that range")
    if problems:
        raise ScenarioError(source, problems)

    hydro = particulars(hull.mesh, draft=draft, lpp=hull.lpp, kg=kg)
    gm = hydro.km_t - kg
    if gm <= 0.0:
        problems.append(
            f"[ship] kg_m = {kg:g} m: KM = KB + BM = {hydro.kb:.3f} + {hydro.bm_t:.3f} = {hydro.km_t:.3f} m at "
            f"draft {draft:g} m, so GM = {gm:.3f} m <= 0 and the ship is unstable upright; lower kg_m below "
            f"{hydro.km_t:.2f} m (KG is measured from the keel)"
        )
    if spec.gm is not None:
        tol = max(GM_TOLERANCE_ABS, GM_TOLERANCE_REL * spec.gm)
        if abs(gm - spec.gm) > tol:
            problems.append(
                f"[ship] gm_m = {spec.gm:g} m does not match the hull: KM - KG = {hydro.km_t:.3f} - {kg:g} = "
                f"{gm:.3f} m (tolerance {tol:.3f} m); fix kg_m (KG = KM - GM = {hydro.km_t - spec.gm:.3f} m) "
                "or remove gm_m"
            )
    if problems:
        raise ScenarioError(source, problems)

    lcg = spec.lcg
    if lcg is None:
        lcg = base.lcg if base is not None and base.lcg is not None else hydro.lcb
        sources["lcg"] = "LCB of the hull at the draft (even keel)" if lcg == hydro.lcb else sources.get("kg", "")
    else:
        sources["lcg"] = "scenario"
    return ShipCondition(
        hull=hull, loading_name=spec.loading, draft=draft, trim=trim, kg=kg, lcg=float(lcg),
        kxx=kxx, kyy=kyy, kzz=kzz, rho=rho, hydrostatics=hydro, sources=sources,
    )
