"""IMO second-generation intact stability, parametric roll, level 2 second check C2
(MSC.1/Circ.1627):

    C2 = [ sum_{i=1..3} C2h(K_i V_S) + C2h(0) + sum_{i=1..3} C2f(K_i V_S) ] / 7

    C2h(V), C2f(V) = sum over the IACS Rec. 34 sea states j of W_j C_j,
    C_j = 1 if the roll in sea state j, head (h) or following (f) seas at speed V,
    exceeds the roll limit (25 deg), else 0;  W_j = occurrence_j / total.

Not vulnerable if C2 <= R_PR2 = 0.025 (:mod:`seasim.criteria.imo.constants`).

The roll in a sea state: the 1-DOF roll equation of
:mod:`seasim.criteria.imo.second_check_kernel` with GZ(phi, A, x_c) from a table in the
effective wave of length L = L_pp (:mod:`seasim.criteria.imo.gz_in_effective_wave`,
built once per loading condition), driven by a seeded realisation of the effective
wave (:mod:`seasim.criteria.imo.effective_wave_realisation`), or by a regular wave of
the significant effective height. Every setting, and what is the Circular's (as
recalled) and what is chosen here, is in :class:`SecondCheckSettings`
(:mod:`seasim.criteria.imo.second_check_settings`). Sea states of zero occurrence are
not simulated (they weigh nothing); the rest all are, and the result records the
occurrence simulated per term (the table's total).

Layering: the 1-DOF loop is compiled here in the criteria layer (like the Floquet
kernel), not taken from ``seasim.simulator``; criteria uses ``seasim.statics`` for GZ
in waves and ``seasim.damping`` for the simplified Ikeda method. SI units inside.
"""

from __future__ import annotations

import dataclasses
import math
import warnings

import numpy as np

from seasim.criteria.errors import CriteriaInputError, require_non_negative, require_positive
from seasim.criteria.imo import constants as C
from seasim.criteria.imo.effective_wave_realisation import (effective_wave_components, encounter_frequencies,
                                                            regular_effective_wave)
from seasim.criteria.imo.gz_in_effective_wave import EffectiveWaveGZTable
from seasim.criteria.imo.second_check_kernel import roll_in_effective_wave
from seasim.criteria.imo.second_check_settings import SecondCheckSettings

__all__ = ["SecondCheckTerm", "ImoLevel2SecondCheck", "RollDamping", "second_check_terms",
           "imo_level2_second_check", "build_gz_table", "ikeda_roll_damping_for_ship",
           "imo_level2_second_check_for_ship"]


@dataclasses.dataclass(frozen=True)
class RollDamping:
    """Roll damping of the 1-DOF equation at one speed: lin = 2 alpha [1/s], quad = beta
    [1/rad] (phi'' + lin phi' + quad phi'|phi'| + ...), and how it was obtained."""

    lin: float
    quad: float
    source: str
    equivalent_ratio: float = math.nan   # B_eq / B_crit at the Ikeda reference amplitude
    notes: tuple = ()


def second_check_terms(service_speed: float, speed_factors=C.SPEED_FACTORS_K) -> list[tuple]:
    """The seven (label, heading, K, speed m/s) of C2: head at K_i V_S, head at 0,
    following at K_i V_S."""
    v = require_non_negative("service_speed", service_speed, "m/s")
    out = [(f"C2h(K={k:g} V_S)", "head", float(k), k * v) for k in speed_factors]
    out.append(("C2h(0)", "head", 0.0, 0.0))
    out += [(f"C2f(K={k:g} V_S)", "following", float(k), k * v) for k in speed_factors]
    return out


@dataclasses.dataclass
class SecondCheckTerm:
    """One term of C2: its value, the sea states that exceed the limit, the maxima."""

    label: str
    heading: str
    speed_factor: float
    speed: float                # m/s
    value: float                # sum of W_j C_j
    n_sea_states: int           # simulated (occurrence > 0)
    n_exceeding: int
    occurrence_simulated: float
    occurrence_exceeding: float
    exceeding: list             # [(hs, tz, occurrence, time of first exceedance s)]
    max_roll: np.ndarray        # rad, (n_hs, n_tz), nan where not simulated
    damping: RollDamping
    clamped_fraction: float     # of the wave evaluations beyond the GZ table's amplitudes

    def to_dict(self) -> dict:
        mr = np.where(np.isfinite(self.max_roll), np.degrees(self.max_roll), np.nan)
        return {"label": self.label, "heading": self.heading, "speed_factor": self.speed_factor,
                "speed_m_s": self.speed, "value": self.value, "n_sea_states": self.n_sea_states,
                "n_exceeding": self.n_exceeding, "occurrence_simulated": self.occurrence_simulated,
                "occurrence_exceeding": self.occurrence_exceeding,
                "exceeding": [{"hs_m": h, "tz_s": t, "occurrence": o, "first_exceedance_s": s}
                              for h, t, o, s in self.exceeding],
                "max_roll_deg": [[None if not math.isfinite(x) else float(x) for x in row] for row in mr],
                "damping": {"lin_1_s": self.damping.lin, "quad_1_rad": self.damping.quad,
                            "source": self.damping.source, "equivalent_ratio": self.damping.equivalent_ratio,
                            "notes": list(self.damping.notes)},
                "clamped_fraction": self.clamped_fraction}


@dataclasses.dataclass
class ImoLevel2SecondCheck:
    """C2 with its seven terms and every input that shaped it."""

    c2: float
    terms: list
    vulnerable: bool
    service_speed: float
    roll_period: float
    gm_calm: float
    length: float
    scatter_total: float
    hs: np.ndarray
    tz: np.ndarray
    settings: SecondCheckSettings
    gz_table: EffectiveWaveGZTable
    notes: list = dataclasses.field(default_factory=list)

    def to_dict(self) -> dict:
        lo, hi = self.gz_table.gm_range()
        return {"c2": self.c2, "r_pr2": C.R_PR2, "vulnerable": self.vulnerable,
                "service_speed_m_s": self.service_speed, "roll_period_s": self.roll_period,
                "gm_calm_m": self.gm_calm, "length_m": self.length, "scatter_total": self.scatter_total,
                "hs_m": self.hs.tolist(), "tz_s": self.tz.tolist(), "settings": self.settings.to_dict(),
                "gz_table": self.gz_table.to_dict(), "gm_in_effective_wave_range_m": [lo, hi],
                "terms": [t.to_dict() for t in self.terms], "notes": list(self.notes)}

    def report(self) -> str:
        s = self.settings
        lo, hi = self.gz_table.gm_range()
        lines = ["IMO MSC.1/Circ.1627 parametric roll, level 2 second check C2",
                 f"  L = {self.length:.4g} m, GM (calm) {self.gm_calm:.4g} m, T_phi {self.roll_period:.4g} s, "
                 f"V_S {self.service_speed:.4g} m/s",
                 f"  GZ in the effective wave: {self.gz_table.method}; amplitudes 0-{self.gz_table.max_amplitude:.3g} m, "
                 f"{self.gz_table.crest_positions.size} crest positions, heels 0-"
                 f"{math.degrees(self.gz_table.heels[-1]):.0f} deg; upright GM {lo:.3g} to {hi:.3g} m",
                 f"  wave model {s.wave_model}, crest model {s.crest_model}, damping {s.damping_model}; "
                 f"{s.n_realisations} x {s.duration:.0f} s per sea state, dt {s.dt:g} s, "
                 f"{s.n_components} components, seed {s.seed}, initial roll {math.degrees(s.initial_roll):.1f} deg",
                 f"  roll limit {s.roll_limit_deg:.1f} deg; IACS Rec. 34 table, total {self.scatter_total:.0f}",
                 "  term              heading    V m/s   value      exceeding / simulated   damping lin 1/s, quad 1/rad"]
        for t in self.terms:
            lines.append(f"  {t.label:17s} {t.heading:9s} {t.speed:6.3f}  {t.value:9.6f}  {t.n_exceeding:4d} / "
                         f"{t.n_sea_states:<4d}             {t.damping.lin:.4g}, {t.damping.quad:.4g}")
        lines.append(f"  C2 = (sum of the 7 terms) / 7 = {self.c2:.6g} (standard R_PR2 = {C.R_PR2})")
        lines += [f"  note: {n}" for n in self.notes]
        lines.append("VERDICT: " + ("VULNERABLE at the level-2 second check (C2 > R_PR2)" if self.vulnerable
                                    else "not vulnerable at the level-2 second check (C2 <= R_PR2)"))
        return "\n".join(lines)


def _kernel_table(table: EffectiveWaveGZTable, crest_model: str) -> np.ndarray:
    if crest_model == "grim" and table.crest_positions.size != 2:
        raise CriteriaInputError("gz_table.crest_positions", table.crest_positions.size,
                                 "2 positions (crest and trough amidships) for crest_model 'grim'",
                                 "Build the table with n_crest_positions = 2, or use crest_model 'moving_crest'.")
    return np.ascontiguousarray(table.gz, dtype=np.float64)


def imo_level2_second_check(gz_table: EffectiveWaveGZTable, *, gm_calm: float, roll_period: float,
                            service_speed: float, damping, settings: SecondCheckSettings | None = None,
                            scatter=None, progress=None, length: float | None = None) -> ImoLevel2SecondCheck:
    """C2 for a loading condition given its GZ table in the effective wave.

    gm_calm [m] (the GM the roll equation divides GZ by), roll_period T_phi [s],
    service_speed V_S [m/s]; ``damping(speed [m/s]) -> RollDamping``; ``scatter`` a
    :class:`spectra.ScatterTable` (default the IACS Rec. 34 table); ``progress(done,
    total)`` is called after each sea state; ``length`` L [m] (default the table's
    wave length)."""
    from spectra import north_atlantic_scatter

    s = settings if settings is not None else SecondCheckSettings()
    gm = require_positive("gm_calm", gm_calm, "m")
    T = require_positive("roll_period", roll_period, "s")
    L = float(gz_table.wavelength if length is None else require_positive("length", length, "m"))
    if not math.isclose(L, gz_table.wavelength, rel_tol=1e-9):
        raise CriteriaInputError("length", L, f"the GZ table's wave length {gz_table.wavelength} m",
                                 "The effective wave is as long as the ship: build the table at lambda = L.")
    if not callable(damping):
        raise CriteriaInputError("damping", damping, "a callable speed -> RollDamping",
                                 "Use ikeda_roll_damping_for_ship(...) or a lambda returning RollDamping.")
    if gz_table.heels[-1] < s.roll_limit:
        raise CriteriaInputError("gz_table.heels", math.degrees(gz_table.heels[-1]),
                                 f"heels up to at least the roll limit {s.roll_limit_deg:g} deg",
                                 "Extend the table's heels (settings.heel_margin).")
    table = _kernel_table(gz_table, s.crest_model)
    sc = scatter if scatter is not None else north_atlantic_scatter()
    occ = np.asarray(sc.occurrence, dtype=float)
    cells = [(i, j) for i in range(occ.shape[0]) for j in range(occ.shape[1]) if occ[i, j] > 0.0]
    terms = second_check_terms(service_speed, s.speed_factors)
    omega_phi = 2.0 * math.pi / T
    stiffness = omega_phi**2 / gm
    n_steps = int(round(s.duration / s.dt))
    waves: dict = {}

    def wave(i, j, r):
        key = (i, j, r)
        if key not in waves:
            if s.wave_model == "regular_significant":
                waves[key] = regular_effective_wave(sc.hs[i], sc.tz[j], L)
            else:
                waves[key] = effective_wave_components(sc.hs[i], sc.tz[j], L, n_components=s.n_components,
                                                       seed=s.seed, cell=(i, j), realisation=r,
                                                       band_threshold=s.band_threshold,
                                                       include_sine=s.crest_model == "moving_crest")
        return waves[key]

    n_real = 1 if s.wave_model == "regular_significant" else s.n_realisations
    total_work = len(terms) * len(cells)
    done = 0
    out_terms = []
    notes = []
    max_amp_seen = 0.0
    for label, heading, k, v in terms:
        d = damping(v)
        max_roll = np.full(occ.shape, np.nan)
        exceeding = []
        clamped = 0
        evaluations = 0
        for i, j in cells:
            worst, first = 0.0, -1.0
            for r in range(n_real):
                comp = wave(i, j, r)
                we, amp_s = encounter_frequencies(comp, v, heading)
                if s.crest_model == "grim":
                    amp_s = np.zeros_like(amp_s)
                m, t_exc, a_max, n_cl = roll_in_effective_wave(
                    comp.amp_c, np.ascontiguousarray(amp_s), np.ascontiguousarray(we), comp.phase, s.dt, n_steps,
                    s.initial_roll, s.initial_rate, d.lin, d.quad, stiffness, gz_table.heel_step,
                    gz_table.amplitude_step, L, table, s.roll_limit)
                clamped += n_cl
                evaluations += 3 * (n_steps if t_exc < 0 else int(round(t_exc / s.dt)))
                max_amp_seen = max(max_amp_seen, a_max)
                worst = max(worst, m)
                if t_exc >= 0.0:
                    first = t_exc
                    break
            max_roll[i, j] = worst
            if first >= 0.0:
                exceeding.append((float(sc.hs[i]), float(sc.tz[j]), float(occ[i, j]), float(first)))
            done += 1
            if progress is not None:
                progress(done, total_work)
        occ_exc = float(sum(e[2] for e in exceeding))
        out_terms.append(SecondCheckTerm(
            label=label, heading=heading, speed_factor=k, speed=float(v), value=occ_exc / sc.total,
            n_sea_states=len(cells), n_exceeding=len(exceeding),
            occurrence_simulated=float(sum(occ[c] for c in cells)), occurrence_exceeding=occ_exc,
            exceeding=exceeding, max_roll=max_roll, damping=d,
            clamped_fraction=clamped / evaluations if evaluations else 0.0))
    c2 = sum(t.value for t in out_terms) / len(out_terms)
    worst_clamp = max(t.clamped_fraction for t in out_terms)
    if worst_clamp > 0.0:
        notes.append(f"effective wave amplitude beyond the GZ table ({gz_table.max_amplitude:.3g} m, largest met "
                     f"{max_amp_seen:.3g} m) in up to {100 * worst_clamp:.3g} % of the evaluations of a term: "
                     "GZ taken at the table's largest amplitude there (raise settings.max_amplitude_ratio)")
    if s.wave_model == "regular_significant":
        notes.append("regular wave lambda = L of the significant effective height 4 sigma_eff per sea state "
                     "(one run each; n_realisations not used)")
    return ImoLevel2SecondCheck(c2=float(c2), terms=out_terms, vulnerable=bool(c2 > C.R_PR2),
                                service_speed=float(service_speed), roll_period=T, gm_calm=gm, length=L,
                                scatter_total=float(sc.total), hs=np.asarray(sc.hs, dtype=float),
                                tz=np.asarray(sc.tz, dtype=float), settings=s, gz_table=gz_table, notes=notes)


def build_gz_table(ship, settings: SecondCheckSettings | None = None, *, length: float | None = None,
                   progress=None) -> EffectiveWaveGZTable:
    """The mesh-method GZ table of ``ship`` in the effective wave of length L (default
    L_pp), on the grids of ``settings``."""
    s = settings if settings is not None else SecondCheckSettings()
    L = float(ship.hull.lpp if length is None else length)
    n_x = 2 if s.crest_model == "grim" else s.n_crest_positions
    heels, amps, crests = EffectiveWaveGZTable.grids(L, max_heel=s.max_heel, heel_step=s.heel_step,
                                                     max_amplitude=s.max_amplitude_ratio * L,
                                                     n_amplitudes=s.n_amplitudes, n_crest_positions=n_x)
    return EffectiveWaveGZTable.from_ship(ship, wavelength=L, heels=heels, amplitudes=amps, crest_positions=crests,
                                          progress=progress)


def is_code_roll_period(*, beam: float, draft: float, waterline_length: float, gm: float) -> float:
    """The 2008 IS Code's roll period formula (part A, 2.3.4, the weather criterion's T_r), s:
    T = 2 C B / sqrt(GM), C = 0.373 + 0.023 B/d - 0.043 L_wl/100 (lengths in m)."""
    b = require_positive("beam", beam, "m")
    d = require_positive("draft", draft, "m")
    lwl = require_positive("waterline_length", waterline_length, "m")
    gm = require_positive("gm", gm, "m", "The roll period needs GM > 0.")
    return 2.0 * (0.373 + 0.023 * b / d - 0.043 * lwl / 100.0) * b / math.sqrt(gm)


def natural_roll_period_of_ship(ship) -> tuple[float, str]:
    """(T_phi s, a line saying where it came from) for the second check of ``ship``: the
    natural roll period with I44 + A44(omega_n) (:func:`seasim.damping.natural_roll.
    natural_roll_of_ship`: the ship's shipped or cached radiation database, else the
    stated estimate), with the IS Code T_r formula and the dry-gyradius period printed
    for comparison."""
    from seasim.damping.natural_roll import natural_roll_of_ship

    nat = natural_roll_of_ship(ship)
    tr = is_code_roll_period(beam=ship.hull.beam, draft=ship.draft, waterline_length=ship.hydrostatics.lwl,
                             gm=ship.gm)
    dry = 2.0 * math.pi * ship.kxx / math.sqrt(C.G_IMO * ship.gm)
    return nat.period, (f"T_phi = {nat.period:.4g} s, the natural roll period: {nat.describe()}; for comparison "
                        f"the IS Code formula T_r = 2 C B / sqrt(GM) gives {tr:.4g} s and the dry inertia "
                        f"2 pi kxx / sqrt(g GM) {dry:.4g} s")


def ikeda_roll_damping_for_ship(ship, *, roll_period: float, settings: SecondCheckSettings | None = None,
                                bilge_keel_length: float = 0.0, bilge_keel_breadth: float = 0.0):
    """``damping(speed) -> RollDamping`` for ``ship``: the simplified Ikeda method
    (:func:`seasim.damping.ikeda.ikeda_simplified_roll_damping`, out-of-range inputs
    computed with a note) at the natural roll frequency 2 pi / T_phi, or a fraction of
    critical (settings.damping_model). B1 and B2 are divided by the virtual inertia
    I' = rho g V GM / omega_phi^2 that T_phi implies."""
    from seasim.damping.ikeda import IkedaRangeWarning, ikeda_simplified_roll_damping

    s = settings if settings is not None else SecondCheckSettings()
    T = require_positive("roll_period", roll_period, "s")
    w = 2.0 * math.pi / T
    if s.damping_model == "fraction_of_critical":
        def fraction(speed):
            return RollDamping(lin=2.0 * s.damping_ratio * w, quad=0.0, equivalent_ratio=s.damping_ratio,
                               source=f"{s.damping_ratio:g} of critical")
        return fraction
    h = ship.hydrostatics
    inertia = ship.rho * 9.80665 * h.volume * ship.gm / w**2
    cache: dict = {}

    def ikeda(speed):
        key = float(speed)
        if key not in cache:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", IkedaRangeWarning)   # recorded in the result instead
                r = ikeda_simplified_roll_damping(
                    length=ship.hull.lpp, beam=ship.hull.beam, draft=ship.draft, block_coefficient=min(h.cb, 1.0),
                    midship_coefficient=min(h.cm, 1.0), og=ship.draft - ship.kg, roll_frequency=w,
                    roll_amplitude=s.ikeda_reference_amplitude, speed=key, bilge_keel_length=bilge_keel_length,
                    bilge_keel_breadth=bilge_keel_breadth, density=ship.rho, out_of_range="warn")
            b1, b2, _ = r.coefficients()
            crit = 2.0 * inertia * w
            notes = ((f"outside the simplified method's range: {', '.join(r.out_of_range)}",)
                     if r.out_of_range else ())
            cache[key] = RollDamping(lin=b1 / inertia, quad=b2 / inertia, equivalent_ratio=r.total / crit,
                                     source=f"simplified Ikeda at {math.degrees(s.ikeda_reference_amplitude):g} deg, "
                                            f"omega {w:.4g} rad/s, U {key:.3g} m/s",
                                     notes=notes + tuple(r.notes))
        return cache[key]
    return ikeda


def imo_level2_second_check_for_ship(ship, *, service_speed: float, roll_period: float | None = None,
                                     settings: SecondCheckSettings | None = None, bilge_keel_length: float = 0.0,
                                     bilge_keel_breadth: float = 0.0, progress=None,
                                     table_progress=None, roll_period_source: str | None = None
                                     ) -> ImoLevel2SecondCheck:
    """C2 for a :class:`seasim.ship.ShipCondition`: L = L_pp, GM = KM(mesh) - KG, T_phi
    given or the natural roll period with I44 + A44(omega_n)
    (:func:`natural_roll_period_of_ship`, which also prints the IS Code T_r formula's),
    the mesh-method GZ table and the damping of ``settings`` (Ikeda at 2 pi / T_phi)."""
    s = settings if settings is not None else SecondCheckSettings()
    if roll_period is None:
        T, src = natural_roll_period_of_ship(ship)
    else:
        T = require_positive("roll_period", roll_period, "s")
        src = f"T_phi {T:.4g} s from {roll_period_source or 'the caller'}"
    table = build_gz_table(ship, s, progress=table_progress)
    damping = ikeda_roll_damping_for_ship(ship, roll_period=T, settings=s, bilge_keel_length=bilge_keel_length,
                                          bilge_keel_breadth=bilge_keel_breadth)
    result = imo_level2_second_check(table, gm_calm=ship.gm, roll_period=T, service_speed=service_speed,
                                     damping=damping, settings=s, progress=progress)
    result.notes.insert(0, src)
    dn = sorted({n for t in result.terms for n in t.damping.notes})
    result.notes += [f"damping: {n}" for n in dn]
    return result
