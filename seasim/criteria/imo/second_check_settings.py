"""Settings of the IMO level-2 second check C2 for parametric roll (MSC.1/Circ.1627),
in one named place: :class:`SecondCheckSettings`.

**What is the Circular's and what is chosen here.** The structure of C2 (seven terms:
head seas at K_i V_S and at zero speed, following seas at K_i V_S, K = 1, 0.866, 0.5;
each term the sum of the IACS Rec. 34 weights of the sea states where the roll exceeds
25 deg; not vulnerable if C2 <= R_PR2 = 0.025) is the Circular's, as recalled (see
:mod:`seasim.criteria.imo.constants`). The Circular's own text for the roll equation,
the effective wave and the run settings (and its explanatory notes, MSC.1/Circ.1652 of
2023) were not available to check against, only both documents' title pages. Every
setting below is therefore
marked either "as recalled" (the author's memory of the Circular, not confirmed) or
"chosen" (a modelling choice of this project, with its reason). Check them against the
Circular before relying on a verdict.

- Sea states: the Bretschneider (two-parameter Pierson-Moskowitz) spectrum in (H_s, T_z)
  at the scatter table's bin centres, long-crested - as recalled (the second-generation
  criteria use this spectrum with the Rec. 34 table throughout).
- Effective wave: Grim's effective wave of length L (= L_pp) with its crest amidships
  (:mod:`seasim.criteria.imo.effective_wave`), transfer (omega^2 L / g) sin(omega^2 L /
  2g) / (pi^2 - (omega^2 L / 2g)^2) - as recalled (the same function as the Circular's).
  ``crest_model = "grim"`` keeps only that cosine part (the signed amplitude puts a crest
  or a trough amidships); ``"moving_crest"`` (chosen, optional) also fits
  sin(2 pi x / L), so the effective crest can sit anywhere along the ship (a wave much
  longer than the ship then appears mostly as its slope, i.e. as a wave of length L with
  its crest a quarter length off midship: a limitation of that model).
- ``wave_model = "irregular"`` (chosen, default): a seeded time realisation of the
  effective wave, the roll integrated in time (the approach of parametric-roll
  simulations in Grim's effective wave, e.g. Umeda and co-workers; Katsumura, Dostal et al.
  2024, arXiv:2407.02728). ``"regular_significant"`` (chosen, optional): a regular wave
  lambda = L whose height is the significant effective wave height 4 sigma_eff, a
  reading of the Circular's simpler route as recalled (not confirmed).
- Roll equation: phi'' + 2 alpha phi' + beta phi' |phi'| + omega_phi^2 GZ(phi, t) / GM
  = 0 (as recalled: 1-DOF roll with the GZ in the effective wave), GZ in waves by the
  mesh method with sinkage and trim balanced at each heel (chosen; the Circular balances
  them); damping from the simplified Ikeda method (as recalled), split into linear
  (friction, wave, lift) and quadratic (eddy, bilge keel) parts, evaluated at the
  natural roll frequency, at the term's speed, at ``ikeda_reference_amplitude``.
- Initial heel 5 deg, rate 0 (chosen: a symmetric 1-DOF model needs a seed to start
  parametric roll; the severity criterion of this project uses the same 5 deg).
- One realisation of 3 hours per sea state (the customary length of a stationary sea
  state), dt 0.25 s, 160 wave components (chosen; the Circular's duration and number of
  realisations were not found). The run stops at the first exceedance of the roll limit:
  only "exceeds or not" enters C2, so the cost falls as the ship gets more vulnerable.
- Encounter: head seas omega_e = omega + k V (the ship meets the components), following
  seas omega_e = omega - k V (signed: a component slower than the ship passes from bow
  to stern), deep water.

SI units inside (m, s, rad); the ``_deg`` names exist for reports.
"""

from __future__ import annotations

import dataclasses
import math

from seasim.criteria.errors import CriteriaInputError
from seasim.criteria.imo import constants as C

__all__ = ["SecondCheckSettings", "WAVE_MODELS", "CREST_MODELS", "DAMPING_MODELS",
           "FAST_SETTINGS"]

WAVE_MODELS = ("irregular", "regular_significant")
CREST_MODELS = ("grim", "moving_crest")
DAMPING_MODELS = ("ikeda", "fraction_of_critical")


@dataclasses.dataclass(frozen=True)
class SecondCheckSettings:
    """Every setting of the C2 computation (SI; angles in rad). See the module docstring
    for which are the Circular's (as recalled) and which are chosen here."""

    #: roll-angle limit of the check (Circular, as recalled: 25 deg)
    roll_limit: float = C.ROLL_LIMIT
    #: speed factors K_i (Circular, as recalled)
    speed_factors: tuple = C.SPEED_FACTORS_K
    #: "irregular" (seeded realisation, default) or "regular_significant"
    wave_model: str = "irregular"
    #: "grim" (cosine part only, crest or trough amidships) or "moving_crest"
    crest_model: str = "grim"
    #: "ikeda" (simplified Ikeda method) or "fraction_of_critical" (``damping_ratio``)
    damping_model: str = "ikeda"
    #: fraction of critical damping when damping_model == "fraction_of_critical"
    damping_ratio: float = 0.05
    #: roll amplitude at which the Ikeda components are evaluated, rad
    ikeda_reference_amplitude: float = math.radians(10.0)
    #: initial roll angle and rate, rad and rad/s
    initial_roll: float = math.radians(5.0)
    initial_rate: float = 0.0
    #: simulated time per realisation and time step, s
    duration: float = 10800.0
    dt: float = 0.25
    #: realisations per sea state (a sea state exceeds if any realisation does)
    n_realisations: int = 1
    #: wave components of the effective-wave realisation
    n_components: int = 160
    #: seed of the realisations (realisation r of sea state (i, j) is the same everywhere)
    seed: int = 1
    #: fraction of the peak of S(omega) T(omega)^2 that bounds the component band
    band_threshold: float = 1e-3
    #: GZ table: heels 0 .. roll_limit + heel_margin every heel_step (odd extension), rad
    heel_step: float = math.radians(2.5)
    heel_margin: float = math.radians(15.0)
    #: GZ table: effective wave amplitudes 0 .. max_amplitude_ratio L in n_amplitudes steps
    max_amplitude_ratio: float = 0.05
    n_amplitudes: int = 8
    #: crest positions of the table in "moving_crest" mode (over one wave length)
    n_crest_positions: int = 8

    def __post_init__(self):
        def bad(field, value, expected, fix):
            raise CriteriaInputError(f"SecondCheckSettings.{field}", value, expected, fix)

        if self.wave_model not in WAVE_MODELS:
            bad("wave_model", self.wave_model, f"one of {WAVE_MODELS}", "Use 'irregular' (default).")
        if self.crest_model not in CREST_MODELS:
            bad("crest_model", self.crest_model, f"one of {CREST_MODELS}", "Use 'grim' (default).")
        if self.damping_model not in DAMPING_MODELS:
            bad("damping_model", self.damping_model, f"one of {DAMPING_MODELS}", "Use 'ikeda' (default).")
        for name, lo, hi, unit in (("roll_limit", 0.0, math.pi / 2, "rad"),
                                   ("initial_roll", -math.pi / 2, math.pi / 2, "rad"),
                                   ("ikeda_reference_amplitude", 0.0, math.radians(60), "rad"),
                                   ("heel_step", 0.0, math.radians(10), "rad"),
                                   ("heel_margin", 0.0, math.pi / 2, "rad"),
                                   ("max_amplitude_ratio", 0.0, 0.1, "(amplitude / L)"),
                                   ("band_threshold", 0.0, 0.1, "(fraction of the peak)")):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and lo <= v <= hi) or (
                    lo == 0.0 and v == 0.0 and name != "band_threshold"):
                bad(name, v, f"a number in ({lo:g}, {hi:g}] {unit}",
                    "Angles are in radians (math.radians(25) for 25 deg).")
        if not (math.isfinite(self.damping_ratio) and 0.0 <= self.damping_ratio < 1.0):
            bad("damping_ratio", self.damping_ratio, "a fraction of critical in [0, 1)", "Use 0.05.")
        if not (math.isfinite(self.duration) and self.duration > 0):
            bad("duration", self.duration, "a positive time in s", "Use 10800 s (3 hours).")
        if not (math.isfinite(self.dt) and 0 < self.dt <= 2.0 and self.dt < self.duration):
            bad("dt", self.dt, "a time step in (0, 2] s, below the duration", "Use 0.25 s.")
        for name, lo in (("n_realisations", 1), ("n_components", 1), ("n_amplitudes", 1),
                         ("n_crest_positions", 2), ("seed", 0)):
            v = getattr(self, name)
            if not (isinstance(v, int) and v >= lo):
                bad(name, v, f"an integer >= {lo}", "Give a whole number.")
        k = tuple(self.speed_factors)
        if not k or any(not (math.isfinite(x) and 0 < x <= 1) for x in k):
            bad("speed_factors", self.speed_factors, "factors in (0, 1]", "Use (1.0, 0.866, 0.5).")

    @property
    def roll_limit_deg(self) -> float:
        return math.degrees(self.roll_limit)

    @property
    def max_heel(self) -> float:
        """Largest heel of the GZ table, rad."""
        return self.roll_limit + self.heel_margin

    def replace(self, **changes) -> "SecondCheckSettings":
        return dataclasses.replace(self, **changes)

    def to_dict(self) -> dict:
        d = dataclasses.asdict(self)
        d["speed_factors"] = list(self.speed_factors)
        for name in ("roll_limit", "initial_roll", "ikeda_reference_amplitude", "heel_step", "heel_margin"):
            d[name + "_deg"] = math.degrees(d.pop(name))
        return d


#: a coarse, fast mode for tests and quick looks (not for verdicts)
FAST_SETTINGS = SecondCheckSettings(duration=900.0, dt=0.5, n_components=64, n_amplitudes=5,
                                    heel_step=math.radians(5.0), heel_margin=math.radians(10.0))
