"""Viscous roll damping moment -(b1 p + b2 p|p| + b3 p^3) about the body x axis.

Settings (scenario ``[forces.roll_damping]``, SI in the key names):

* ``model = "polynomial"``: ``b1_Nms``, ``b2_Nms2``, ``b3_Nms3`` (>= 0; default 0);
* ``model = "fraction_of_critical"``: ``zeta`` (default 0.05, the ABS default):
  b1 = 2 zeta sqrt((I44 + A44) C44) = 2 zeta C44 / omega_n, C44 = rho g V GM;
* ``model = "ikeda"``: Ikeda's simplified method (Kawahara, Maekawa, Ikeda 2009) from the
  hull particulars at the natural roll frequency omega_n, with ``roll_amplitude_deg`` (default
  10), ``bilge_keel_length_m`` and ``bilge_keel_breadth_m`` (default 0: none),
  ``out_of_range`` ("raise" default, or "warn" to extrapolate knowingly); its
  result gives (b1, b2, b3) through ``IkedaRollDamping.coefficients()``.

The natural roll frequency and the virtual inertia I44 + A44 are those of the model
being run (:mod:`seasim.damping.natural_roll`): with a radiation database, A44(omega_n)
by fixed-point iteration on its A44(omega) (what A_inf plus the radiation memory give
at omega_n); with radiation arrays but no database, the A_inf they carry; without a
radiation force, ``a44_kgm2`` (default 0: the dry ship that is simulated).

Coefficients in N m s, N m s^2, N m s^3 (per rad powers), roll rate p in rad/s.
"""

from __future__ import annotations

import math

from numba import njit

from seasim.damping.roll_damping import FractionOfCriticalDamping, PolynomialRollDamping
from seasim.forces.base import ForceContext, ForceModel, ForceSettingError, take_float
from seasim.kernels.roll_damping import roll_damping_moment

MODELS = ("polynomial", "fraction_of_critical", "ikeda")
WHERE = "[forces.roll_damping] "


@njit(cache=True)
def kernel(t, state, params, out6, dstate):
    out6[3] -= roll_damping_moment(state[9], params[0], params[1], params[2])


def _known(settings: dict, keys: set) -> None:
    unknown = sorted(set(settings) - keys)
    if unknown:
        raise ForceSettingError(f"{WHERE}unknown key(s) {unknown} for model {settings.get('model')!r}; "
                                f"expected some of {sorted(keys)}")


def _natural_roll(i44: float, c44: float, a44: float | None, database, settings: dict):
    from seasim.damping.natural_roll import natural_roll, roll_added_inertia_curve

    if c44 <= 0:
        raise ForceSettingError(f"{WHERE}model {settings.get('model')!r} needs GM > 0 (a roll frequency)")
    if database is not None:
        w, a, a_inf = roll_added_inertia_curve(database)
        return natural_roll(dry_inertia=i44, restoring=c44, omega=w, added_inertia=a, added_inertia_inf=a_inf,
                            source="A44(omega) of the run's radiation database")
    if a44 is not None:
        return natural_roll(dry_inertia=i44, restoring=c44, added_inertia=a44,
                            source="A_inf of the run's radiation model (no database)")
    a44_set = take_float(settings, "a44_kgm2", 0.0, unit="kg m^2", minimum=0.0, where=WHERE)
    return natural_roll(dry_inertia=i44, restoring=c44, added_inertia=a44_set,
                        source="[forces.roll_damping] a44_kgm2 (no radiation force)")


def build(context: ForceContext, settings: dict, state_offset: int, *, a44: float | None = None,
          database=None) -> ForceModel:
    """a44 [kg m^2]: A_inf of the radiation model built before; database: its radiation
    database (Dataset or path), whose A44(omega) gives the natural roll frequency."""
    model = settings.get("model", "fraction_of_critical")
    if model not in MODELS:
        raise ForceSettingError(f"{WHERE}model: got {model!r}, expected one of {list(MODELS)}")
    c44 = context.rho * context.g * context.volume * context.gm
    i44 = float(context.inertia[0, 0])
    if model == "polynomial":
        _known(settings, {"model", "b1_Nms", "b2_Nms2", "b3_Nms3"})
        damping = PolynomialRollDamping(b1=take_float(settings, "b1_Nms", 0.0, unit="N m s", minimum=0.0, where=WHERE),
                                        b2=take_float(settings, "b2_Nms2", 0.0, unit="N m s^2", minimum=0.0, where=WHERE),
                                        b3=take_float(settings, "b3_Nms3", 0.0, unit="N m s^3", minimum=0.0, where=WHERE))
        b = damping.coefficients()
        info = {}
    elif model == "fraction_of_critical":
        _known(settings, {"model", "zeta", "a44_kgm2"})
        zeta = take_float(settings, "zeta", 0.05, unit="(fraction of critical)", minimum=0.0, where=WHERE)
        if c44 <= 0:
            raise ForceSettingError(f"{WHERE}model 'fraction_of_critical' needs GM > 0; got GM = {context.gm} m")
        nat = _natural_roll(i44, c44, a44, database, settings)
        damping = FractionOfCriticalDamping(zeta=zeta, virtual_inertia=nat.virtual_inertia, restoring=c44)
        b = damping.coefficients()
        info = {"zeta": zeta, "a44_kgm2": nat.added_inertia, "virtual_inertia_kgm2": nat.virtual_inertia,
                "c44_Nm": c44, "roll_frequency_rad_s": nat.omega, "natural_roll": nat.describe()}
    else:
        _known(settings, {"model", "roll_amplitude_deg", "bilge_keel_length_m", "bilge_keel_breadth_m",
                          "out_of_range", "a44_kgm2"})
        out_of_range = settings.get("out_of_range", "raise")
        if out_of_range not in ("raise", "warn"):
            raise ForceSettingError(f"{WHERE}out_of_range: got {out_of_range!r}, expected 'raise' or 'warn'")
        from seasim.damping.ikeda import ikeda_simplified_roll_damping

        ship = context.ship
        if ship is None:
            raise ForceSettingError(f"{WHERE}model 'ikeda' needs the ship's particulars (build from a ShipCondition)")
        h = ship.hydrostatics
        nat = _natural_roll(i44, c44, a44, database, settings)
        omega = nat.omega
        ikeda = ikeda_simplified_roll_damping(
            length=h.lpp, beam=h.beam, draft=h.draft, block_coefficient=h.cb, midship_coefficient=h.cm,
            og=h.draft - ship.kg, roll_frequency=omega,
            roll_amplitude=math.radians(take_float(settings, "roll_amplitude_deg", 10.0, unit="deg", minimum=0.0,
                                                   where=WHERE)),
            speed=context.speed,
            bilge_keel_length=take_float(settings, "bilge_keel_length_m", 0.0, unit="m", minimum=0.0, where=WHERE),
            bilge_keel_breadth=take_float(settings, "bilge_keel_breadth_m", 0.0, unit="m", minimum=0.0, where=WHERE),
            density=context.rho, gravity=context.g, out_of_range=out_of_range)
        b = ikeda.coefficients()
        info = {"roll_frequency_rad_s": omega, "roll_amplitude_rad": ikeda.roll_amplitude,
                "a44_kgm2": nat.added_inertia, "virtual_inertia_kgm2": nat.virtual_inertia,
                "natural_roll": nat.describe(),
                "damping_ratio": ikeda.damping_ratio(virtual_inertia=nat.virtual_inertia, restoring=c44)}
    b1, b2, b3 = (float(x) for x in b)
    return ForceModel(name="roll_damping", kernel=kernel, params=(b1, b2, b3),
                      settings={"model": model, "b1_Nms": b1, "b2_Nms2": b2, "b3_Nms3": b3, **info})
