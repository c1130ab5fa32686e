"""The 1-DOF roll model on which the rate methods are validated against brute force.

    phi'' + 2 zeta omega_0 phi' + beta phi'|phi'| + (omega_0^2 / GM_0) GZ(phi, A, x_c) = e(t)

integrated by :func:`seasim.kernels.roll_excited_effective_wave.roll_excited_effective_wave`
(RK4 at a fixed dt), in the effective wave of a long-crested Bretschneider sea (H_s, T_z)
along a ship of length L at speed V in head seas
(:func:`seasim.criteria.imo.effective_wave_realisation.effective_wave_components`,
Grim's effective wave with its moving crest). The GZ surface is the table of the
level-2 kernel, filled from the analytic surface

    GZ(phi, A, x_c) = (GM_0 - dGM/dA A cos(2 pi x_c / L)) phi (1 - (phi / phi_v)^2)

(a stability loss with the crest amidships, a gain in the trough, and an angle of
vanishing stability phi_v). The direct excitation e(t) = sum omega_0^2 r k_n a_n sin(theta_n)
(a_n = sqrt(2 S(omega_n) d omega), d omega the mean spacing) is the wave slope k a of a
sea a little off head seas times ``excitation_factor`` r: without it phi = 0 would be an
equilibrium and the roll not a stationary process.

Capsize: |phi| > phi_v (GZ < 0 beyond it whatever the wave does): the record stops
there. Each realisation is ``transient_s`` of start-up from rest (not analysed) and
``record_s`` analysed. Realisation r of the model's seed draws its wave from
``SeedSequence([seed, 0, 0, r])``: any machine computes the same record.
SI units: m, s, rad, rad/s.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from seasim.criteria.imo.effective_wave_realisation import (effective_wave_components, encounter_frequencies,
                                                            sea_state_spectrum)
from seasim.kernels.roll_excited_effective_wave import roll_excited_effective_wave
from seasim.risk.errors import RiskInputError, require_positive

__all__ = ["RollModel", "RollRecord", "simulate_record", "restart_max_roll"]

_N_HEEL = 121
_N_X = 24
_N_AMP = 25


@dataclasses.dataclass(frozen=True)
class RollModel:
    """Parameters of the 1-DOF model (module docstring); angles in rad."""

    hs: float = 4.0
    tz: float = 9.0
    length: float = 150.0
    speed: float = 3.0
    gm0: float = 1.5
    natural_period: float = 16.0
    gm_per_amplitude: float = 0.15
    vanishing_angle: float = math.radians(45.0)
    damping_ratio: float = 0.04
    quadratic_damping: float = 0.02
    excitation_factor: float = 3.0
    n_components: int = 30
    dt: float = 0.4
    record_s: float = 3600.0
    transient_s: float = 300.0
    seed: int = 1

    def __post_init__(self):
        for name, unit in (("hs", "m"), ("tz", "s"), ("length", "m"), ("gm0", "m"), ("natural_period", "s"),
                           ("vanishing_angle", "rad"), ("dt", "s"), ("record_s", "s")):
            require_positive(name, getattr(self, name), unit)
        for name in ("speed", "gm_per_amplitude", "damping_ratio", "quadratic_damping", "excitation_factor",
                     "transient_s"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v >= 0.0):
                raise RiskInputError(name, v, "a finite number >= 0", f"Give {name} >= 0 (SI units).")
        if not (isinstance(self.n_components, int) and self.n_components >= 1):
            raise RiskInputError("n_components", self.n_components, "an integer >= 1", "Use 30.")
        if self.dt > self.natural_period / 20.0:
            raise RiskInputError("dt", self.dt, f"<= natural_period / 20 = {self.natural_period / 20:g} s",
                                 "Use a smaller time step: RK4 needs about 20 steps per roll period.")

    @property
    def omega0(self) -> float:
        return 2.0 * math.pi / self.natural_period

    @property
    def capsize_angle(self) -> float:
        return float(self.vanishing_angle)

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)

    def gz_table(self):
        """(table (n_amp, n_x, n_heel) m, heel step rad, amplitude step m)."""
        sigma = math.sqrt(0.5 * np.sum(self._components(0)[1] ** 2))
        amp_step = 8.0 * max(sigma, 1e-6) / (_N_AMP - 1)
        heel_step = 1.25 * self.vanishing_angle / (_N_HEEL - 1)
        phi = np.arange(_N_HEEL) * heel_step
        amp = np.arange(_N_AMP) * amp_step
        x = np.arange(_N_X) * self.length / _N_X
        gm = self.gm0 - self.gm_per_amplitude * amp[:, None] * np.cos(2.0 * math.pi * x / self.length)[None, :]
        table = gm[:, :, None] * (phi * (1.0 - (phi / self.vanishing_angle) ** 2))[None, None, :]
        return np.ascontiguousarray(table), heel_step, amp_step

    def _components(self, realisation: int):
        c = effective_wave_components(self.hs, self.tz, self.length, n_components=self.n_components,
                                      seed=self.seed, realisation=int(realisation), include_sine=True)
        omega_e, amp_s = encounter_frequencies(c, self.speed, "head")
        dw = float(np.ptp(c.omega)) / max(self.n_components - 1, 1) if self.n_components > 1 else 0.1
        a = np.sqrt(2.0 * np.asarray(sea_state_spectrum(self.hs, self.tz)(c.omega), dtype=float) * dw)
        exc = self.omega0 ** 2 * self.excitation_factor * c.k * a
        return (np.ascontiguousarray(c.phase), np.ascontiguousarray(c.amp_c), np.ascontiguousarray(amp_s),
                np.ascontiguousarray(exc), np.ascontiguousarray(omega_e))

    def kernel_arguments(self, realisation: int) -> dict:
        """Everything the kernel needs for realisation ``realisation`` (cached table)."""
        if not hasattr(self, "_table"):
            object.__setattr__(self, "_table", self.gz_table())
        table, heel_step, amp_step = self._table
        phase, amp_c, amp_s, exc, omega_e = self._components(realisation)
        return dict(phase=phase, amp_c=amp_c, amp_s=amp_s, exc=exc, omega_e=omega_e, table=table,
                    heel_step=heel_step, amp_step=amp_step, lin=2.0 * self.damping_ratio * self.omega0,
                    quad=float(self.quadratic_damping), stiffness=self.omega0 ** 2 / self.gm0)


@dataclasses.dataclass(frozen=True)
class RollRecord:
    """One realisation: the analysed record (roll and rate from t = 0 at the end of the
    transient), and the capsize time in it (NaN: none; -1: capsized in the transient)."""

    realisation: int
    dt: float
    phi: np.ndarray
    rate: np.ndarray
    capsize_s: float
    t0_s: float        # start of the analysed record in the realisation's own time

    @property
    def exposure_s(self) -> float:
        if self.capsize_s < 0.0:
            return 0.0
        return float(self.capsize_s) if math.isfinite(self.capsize_s) else (self.phi.size - 1) * self.dt


_EMPTY = np.empty(0)


def simulate_record(model: RollModel, realisation: int) -> RollRecord:
    """Realisation ``realisation`` of ``model`` from rest, stopped at capsize."""
    k = model.kernel_arguments(realisation)
    n_tr = int(round(model.transient_s / model.dt))
    n_rec = int(round(model.record_s / model.dt))
    n = n_tr + n_rec
    phi = np.empty(n + 1)
    rate = np.empty(n + 1)
    done, _, why = roll_excited_effective_wave(k["amp_c"], k["amp_s"], k["exc"], k["omega_e"], k["phase"],
                                               model.dt, n, 0.0, 0.0, k["lin"], k["quad"], k["stiffness"],
                                               k["heel_step"], k["amp_step"], model.length, k["table"],
                                               model.capsize_angle, -1.0, phi, rate)
    if why == 1:
        cap = (done - n_tr) * model.dt if done > n_tr else -1.0
        end = max(done, n_tr)
    else:
        cap, end = math.nan, n
    return RollRecord(int(realisation), float(model.dt), phi[n_tr:end + 1].copy(), rate[n_tr:end + 1].copy(),
                      float(cap), n_tr * model.dt)


def restart_max_roll(model: RollModel, args: dict, t_s: float, phi0: float, rate0: float, *,
                     stop_angle: float, return_angle: float, max_s: float) -> float:
    """Max |phi| of the excursion restarted at time ``t_s`` of the realisation (its own
    clock, from the start of the transient) from (phi0, rate0), the wave continuing as in
    the realisation; ends when |phi| drops below ``return_angle`` or after ``max_s``."""
    phase = args["phase"] + args["omega_e"] * t_s
    n = max(1, int(math.ceil(max_s / model.dt)))
    _, mx, why = roll_excited_effective_wave(args["amp_c"], args["amp_s"], args["exc"], args["omega_e"], phase,
                                             model.dt, n, phi0, rate0, args["lin"], args["quad"],
                                             args["stiffness"], args["heel_step"], args["amp_step"],
                                             model.length, args["table"], stop_angle, return_angle, _EMPTY, _EMPTY)
    return math.inf if why == 1 and not math.isfinite(mx) else float(mx)
