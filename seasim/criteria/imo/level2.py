"""IMO second-generation intact stability, parametric roll, level 2 first check
(MSC.1/Circ.1627), over the 16 wave cases of :mod:`seasim.criteria.imo.constants`:

    C1 = sum_i W_i C_i,  not vulnerable if C1 <= R_PR1 = 0.06
    C_i = 0 if V_PRi > V_S, or if GM(H_i, lambda_i) > 0 and dGM(H_i, lambda_i) / GM < R_PR
    C_i = 1 otherwise
    V_PRi = | (2 lambda_i / T_phi) sqrt(GM(H_i, lambda_i) / GM) - sqrt(g lambda_i / (2 pi)) |

GM(H_i, lambda_i) is the mean of GM over the crest positions (LCG and every 0.1
lambda_i), dGM = (GM_max - GM_min) / 2, from a hook ``gm_in_wave(wave_length,
wave_height, crest_x) -> GM``; GM the calm-water GM; R_PR as at level 1.

The denominator of dGM / GM: Shin et al.'s reduction uses the calm-water GM; the
Circular, as recalled, uses GM(H_i, lambda_i), the mean in the wave.
``ratio_basis`` selects ("calm", the default, or "wave_mean") and the result carries C1
both ways. Where GM(H_i, lambda_i) <= 0 V_PRi is undefined and C_i = 1.

T_phi, the natural roll period: given, or from the loading condition with
``roll_period_method`` "gyradius" (default: T = 2 pi k_xx / sqrt(g GM), the dry-mass
radius of gyration, which omits the added roll inertia and so shortens T) or "0.8B"
(T = 0.8 B / sqrt(GM), the ABS guide's eq 26).

The second check C2 (1-DOF roll simulations in Grim's effective wave over the IACS
Rec. 34 scatter table, speeds K_i V_S) is :mod:`seasim.criteria.imo.second_check`; the
level-2 verdict needs both (a ship passes level 2 if either check is met).
SI units: m, s, m/s.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

import numpy as np

from seasim.criteria.errors import CriteriaInputError, require_positive
from seasim.criteria.imo import constants as C
from seasim.criteria.imo.level1 import crest_positions, default_gm_in_wave, imo_level1_for_hull
from seasim.criteria.mathieu import natural_roll_frequency

__all__ = ["ImoLevel2FirstCheck", "parametric_resonance_speed_imo", "imo_level2_first_check",
           "imo_level2_first_check_for_hull", "roll_period_from_loading"]

_BASES = ("calm", "wave_mean")


def parametric_resonance_speed_imo(*, wave_length: float, roll_period: float,
                                   gm_wave_mean: float, gm_calm: float,
                                   g: float = C.G_IMO) -> float:
    """V_PR = |(2 lambda / T_phi) sqrt(GM(H, lambda) / GM) - sqrt(g lambda / 2 pi)|, m/s
    (nan when GM(H, lambda) <= 0)."""
    lam = require_positive("wave_length", wave_length, "m")
    T = require_positive("roll_period", roll_period, "s")
    gm0 = require_positive("gm_calm", gm_calm, "m")
    if gm_wave_mean <= 0:
        return float("nan")
    return abs(2.0 * lam / T * math.sqrt(gm_wave_mean / gm0) - math.sqrt(g * lam / (2 * math.pi)))


def roll_period_from_loading(*, gm_calm: float, kxx: float | None = None,
                             beam: float | None = None, method: str = "gyradius") -> tuple[float, str]:
    """(T_phi in s, a line saying how): "gyradius" 2 pi kxx / sqrt(g GM) (no added
    inertia) or "0.8B" 0.8 B / sqrt(GM)."""
    if method == "gyradius":
        if kxx is None:
            raise CriteriaInputError("kxx", kxx, "the roll radius of gyration in m",
                                     "Give kxx, a roll_period, or roll_period_method='0.8B'.")
        w0, _ = natural_roll_frequency(gm_calm=gm_calm, roll_gyradius=kxx, gravity=C.G_IMO)
        return 2 * math.pi / w0, (f"T = 2 pi kxx / sqrt(g GM), kxx = {kxx:.4g} m (dry mass: "
                                  "added roll inertia omitted, T too short)")
    if method == "0.8B":
        if beam is None:
            raise CriteriaInputError("beam", beam, "the beam in m", "Give the beam.")
        w0, _ = natural_roll_frequency(gm_calm=gm_calm, beam=beam)
        return 2 * math.pi / w0, "T = 0.8 B / sqrt(GM) (ABS 2004 eq 26)"
    raise CriteriaInputError("roll_period_method", method, "'gyradius' or '0.8B'",
                             "Or give roll_period in s.")


@dataclass
class ImoLevel2FirstCheck:
    """Every number of the level-2 first check, per wave case i (lists of 16)."""

    gm_calm: float
    r_pr: float
    service_speed: float
    roll_period: float
    roll_period_source: str
    gm_method: str
    ratio_basis: str
    wave_length: list
    wave_height: list
    weight: list
    gm_wave_mean: list
    gm_wave_min: list
    gm_wave_max: list
    dgm: list
    ratio: list                 # dGM / (GM or GM(H, lambda)) per ratio_basis
    v_pr: list
    c: list
    c1: float
    c1_calm_basis: float
    c1_wave_mean_basis: float
    vulnerable: bool
    notes: list = field(default_factory=list)

    def to_dict(self) -> dict:
        return asdict(self)

    def report(self) -> str:
        lines = ["IMO MSC.1/Circ.1627 parametric roll, level 2 first check",
                 f"  GM (calm) {self.gm_calm:.4g} m, R_PR {self.r_pr:.4g}, V_S "
                 f"{self.service_speed:.4g} m/s, T_phi {self.roll_period:.4g} s "
                 f"({self.roll_period_source})",
                 f"  GM in waves: {self.gm_method}; dGM/GM basis: {self.ratio_basis}",
                 "   i   W_i       lambda_i  H_i     GM_mean  dGM      ratio    V_PR     C_i"]
        for i in range(len(self.weight)):
            lines.append(f"  {i + 1:2d}  {self.weight[i]:.6f}  {self.wave_length[i]:8.3f}  "
                         f"{self.wave_height[i]:6.3f}  {self.gm_wave_mean[i]:7.3f}  "
                         f"{self.dgm[i]:7.3f}  {self.ratio[i]:7.3f}  {self.v_pr[i]:7.3f}  "
                         f"{self.c[i]}")
        lines.append(f"  C1 = {self.c1:.6g} (standard R_PR1 = {C.R_PR1}); calm basis "
                     f"{self.c1_calm_basis:.6g}, wave-mean basis {self.c1_wave_mean_basis:.6g}")
        lines += [f"  note: {n}" for n in self.notes]
        lines.append("VERDICT: " + ("VULNERABLE at the level-2 first check (C1 > R_PR1)"
                                    if self.vulnerable else
                                    "not vulnerable at the level-2 first check"))
        return "\n".join(lines)


def _c_i(v_pr, v_s, gm_mean, ratio, r_pr):
    if gm_mean <= 0 or not math.isfinite(v_pr):
        return 1
    if v_pr > v_s:
        return 0
    return 0 if ratio < r_pr else 1


def imo_level2_first_check(*, gm_calm: float, r_pr: float, service_speed: float,
                           roll_period: float, gm_in_wave, lcg: float = 0.0,
                           ratio_basis: str = "calm",
                           roll_period_source: str = "given") -> ImoLevel2FirstCheck:
    """C1 over the 16 wave cases. gm_calm m, r_pr (level 1's), service_speed V_S m/s,
    roll_period T_phi s, gm_in_wave the hook, lcg m forward of midship."""
    gm0 = require_positive("gm_calm", gm_calm, "m")
    r_pr = require_positive("r_pr", r_pr, "(dimensionless)")
    v_s = require_positive("service_speed", service_speed, "m/s",
                           "Give V_S in m/s (knots x 0.514444).")
    T = require_positive("roll_period", roll_period, "s")
    if ratio_basis not in _BASES:
        raise CriteriaInputError("ratio_basis", ratio_basis, f"one of {_BASES}",
                                 "'calm' divides dGM by the calm GM, 'wave_mean' by GM(H, lambda).")
    if not callable(gm_in_wave):
        raise CriteriaInputError("gm_in_wave", gm_in_wave, "a callable (wave_length, "
                                 "wave_height, crest_x) -> GM", "Use spreadsheet_gm_in_wave.")
    rows = {k: [] for k in ("mean", "min", "max", "dgm", "vpr", "r_calm", "r_wave")}
    for lam, h in zip(C.WAVE_CASE_LENGTH, C.WAVE_CASE_HEIGHT):
        gm = np.atleast_1d(np.asarray(gm_in_wave(float(lam), float(h),
                                                 crest_positions(lcg, lam)), dtype=float))
        mean, dgm = float(gm.mean()), 0.5 * float(gm.max() - gm.min())
        rows["mean"].append(mean)
        rows["min"].append(float(gm.min()))
        rows["max"].append(float(gm.max()))
        rows["dgm"].append(dgm)
        rows["vpr"].append(parametric_resonance_speed_imo(
            wave_length=float(lam), roll_period=T, gm_wave_mean=mean, gm_calm=gm0))
        rows["r_calm"].append(dgm / gm0)
        rows["r_wave"].append(dgm / mean if mean > 0 else float("inf"))
    W = C.WAVE_CASE_WEIGHT
    c_calm = [_c_i(v, v_s, m, r, r_pr) for v, m, r in zip(rows["vpr"], rows["mean"], rows["r_calm"])]
    c_wave = [_c_i(v, v_s, m, r, r_pr) for v, m, r in zip(rows["vpr"], rows["mean"], rows["r_wave"])]
    c1_calm, c1_wave = float(np.dot(W, c_calm)), float(np.dot(W, c_wave))
    use_calm = ratio_basis == "calm"
    c1 = c1_calm if use_calm else c1_wave
    notes = []
    if any(m <= 0 for m in rows["mean"]):
        notes.append("GM(H_i, lambda_i) <= 0 in some case: V_PR undefined there, C_i = 1")
    method = getattr(gm_in_wave, "method", "user gm_in_wave hook")
    if method == "spreadsheet, draft fixed":
        notes.append("GM in the wave by the spreadsheet method with the draft fixed, an "
                     "approximation of the Circular's sinkage and trim balanced")
    notes.append("second check C2: seasim.criteria.imo.second_check (seasim criteria SCENARIO --imo)")
    return ImoLevel2FirstCheck(
        gm_calm=gm0, r_pr=r_pr, service_speed=v_s, roll_period=T,
        roll_period_source=roll_period_source, gm_method=method, ratio_basis=ratio_basis,
        wave_length=C.WAVE_CASE_LENGTH.tolist(), wave_height=C.WAVE_CASE_HEIGHT.tolist(),
        weight=W.tolist(), gm_wave_mean=rows["mean"], gm_wave_min=rows["min"],
        gm_wave_max=rows["max"], dgm=rows["dgm"],
        ratio=rows["r_calm"] if use_calm else rows["r_wave"], v_pr=rows["vpr"],
        c=c_calm if use_calm else c_wave, c1=c1, c1_calm_basis=c1_calm,
        c1_wave_mean_basis=c1_wave, vulnerable=bool(c1 > C.R_PR1), notes=notes)


def imo_level2_first_check_for_hull(hull, loading: str | None = None, *,
                                    bilge_keel_area: float, service_speed: float,
                                    roll_period: float | None = None,
                                    roll_period_method: str = "gyradius",
                                    gm_in_wave=None, n_stations: int = 51,
                                    ratio_basis: str = "calm", sharp_bilge: bool = False):
    """Level 2 first check for a library hull: GM and R_PR from level 1
    (:func:`imo_level1_for_hull`), T_phi given or from the condition, the hook default
    the spreadsheet method on stations of the mesh (at least ``n_stations``,
    spaced at most lambda_min / 20). Returns (level1, level2)."""
    lv1 = imo_level1_for_hull(hull, loading, bilge_keel_area=bilge_keel_area,
                              sharp_bilge=sharp_bilge)
    lc = hull.loading[loading] if loading is not None else hull.default_loading
    if roll_period is None:
        T, src = roll_period_from_loading(gm_calm=lv1.gm, kxx=lc.kxx, beam=hull.beam,
                                          method=roll_period_method)
    else:
        T, src = require_positive("roll_period", roll_period, "s"), "given"
    hook = gm_in_wave if gm_in_wave is not None else default_gm_in_wave(
        hull.mesh, draft=lc.draft, kg=lc.kg, n_stations=n_stations,
        min_wave_length=float(C.WAVE_CASE_LENGTH.min()))
    lv2 = imo_level2_first_check(gm_calm=lv1.gm, r_pr=lv1.r_pr, service_speed=service_speed,
                                 roll_period=T, gm_in_wave=hook,
                                 lcg=lc.lcg if lc.lcg is not None else 0.0,
                                 ratio_basis=ratio_basis, roll_period_source=src)
    return lv1, lv2
