"""IMO level-2 second check C2 (MSC.1/Circ.1627): the effective-wave realisation, the
compiled 1-DOF roll kernel against Floquet theory, the invariants of C2 and the library
hulls (containership more vulnerable than the tanker)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

from seasim.criteria.errors import CriteriaInputError
from seasim.criteria.floquet import damped_growth_exponent
from seasim.criteria.imo import constants as C
from seasim.criteria.imo.effective_wave import grim_sine_transfer, grim_transfer
from seasim.criteria.imo.effective_wave_realisation import (effective_wave_components, encounter_frequencies,
                                                            regular_effective_wave)
from seasim.criteria.imo.gz_in_effective_wave import EffectiveWaveGZTable
from seasim.criteria.imo.second_check import (RollDamping, imo_level2_second_check,
                                              imo_level2_second_check_for_ship, second_check_terms)
from seasim.criteria.imo.second_check_kernel import roll_in_effective_wave
from seasim.criteria.imo.second_check_settings import FAST_SETTINGS, SecondCheckSettings
from seasim.scenario.model import ShipSpec
from seasim.ship import ship_from_spec
from spectra import north_atlantic_scatter

L = 230.0
G = C.G_IMO
# a quick mode for the invariants: the whole scatter table, short runs
QUICK = FAST_SETTINGS.replace(duration=300.0, n_components=48)


def _synthetic_table(eps: float, gm0: float = 1.0, *, linear: bool = False, n_x: int = 2, max_amp: float = 10.0,
                     n_amp: int = 5, max_heel_deg: float = 40.0) -> EffectiveWaveGZTable:
    """GZ = (gm0 - eps A cos(2 pi x_c / L)) f(phi): a crest amidships lowers GM by eps A."""
    heels, amps, crests = EffectiveWaveGZTable.grids(L, max_heel=math.radians(max_heel_deg),
                                                     heel_step=math.radians(1.0), max_amplitude=max_amp,
                                                     n_amplitudes=n_amp, n_crest_positions=n_x)

    def gz(phi, a, x):
        return (gm0 - eps * a * np.cos(2 * np.pi * x / L)) * (phi if linear else np.sin(phi))
    return EffectiveWaveGZTable.from_function(gz, wavelength=L, heels=heels, amplitudes=amps, crest_positions=crests)


def _fraction_damping(zeta: float, omega: float):
    return lambda speed: RollDamping(lin=2 * zeta * omega, quad=0.0, source=f"{zeta} of critical",
                                     equivalent_ratio=zeta)


# --- effective wave ------------------------------------------------------------------

@pytest.mark.parametrize("omega", [0.25, 0.45, 0.52, 0.7, 1.1])
def test_sine_transfer_is_the_projection_on_sin(omega):
    k = omega**2 / G
    direct = 2 / L * quad(lambda x: np.sin(k * x) * np.sin(2 * np.pi * x / L), -L / 2, L / 2, limit=200)[0]
    assert grim_sine_transfer(omega, L) == pytest.approx(direct, abs=1e-12)


def test_both_transfers_are_one_for_the_wave_as_long_as_the_ship():
    w = math.sqrt(2 * math.pi * G / L)
    assert grim_transfer(w, L) == pytest.approx(1.0, abs=1e-9)
    assert grim_sine_transfer(w, L) == pytest.approx(1.0, abs=1e-9)


def test_realisation_variance_matches_the_spectral_integral_and_is_reproducible():
    # 160 components over the band of S T^2: the realised variance of zeta_c within 2 %
    # of int S T^2 (measured 0.1-0.9 % over these cells)
    for hs, tz in ((3.5, 7.5), (5.5, 9.5), (9.5, 12.5)):
        c = effective_wave_components(hs, tz, L, n_components=160, seed=1, cell=(3, 4))
        assert c.realised_sigma_eff == pytest.approx(c.sigma_eff, rel=0.02)
    a = effective_wave_components(5.5, 9.5, L, n_components=64, seed=7, cell=(5, 8))
    b = effective_wave_components(5.5, 9.5, L, n_components=64, seed=7, cell=(5, 8))
    other = effective_wave_components(5.5, 9.5, L, n_components=64, seed=7, cell=(5, 9))
    np.testing.assert_array_equal(a.phase, b.phase)
    np.testing.assert_array_equal(a.amp_c, b.amp_c)
    assert not np.array_equal(a.phase, other.phase)


def test_encounter_frequency_head_and_following():
    c = regular_effective_wave(5.5, 9.5, L)
    w, k = c.omega[0], c.k[0]
    assert w == pytest.approx(math.sqrt(2 * math.pi * G / L))
    we, s = encounter_frequencies(c, 5.0, "head")
    assert we[0] == pytest.approx(w + 5.0 * k) and s[0] == -c.amp_s[0]
    we, s = encounter_frequencies(c, 5.0, "following")
    assert we[0] == pytest.approx(w - 5.0 * k) and s[0] == c.amp_s[0]
    with pytest.raises(CriteriaInputError, match="heading"):
        encounter_frequencies(c, 5.0, "beam")


# --- the compiled roll kernel ------------------------------------------------------------

def _run(table, amp_c, amp_s, omega_e, phase, *, dt, n_steps, phi0, lin, omega_phi, gm0=1.0, stop=math.pi / 2):
    return roll_in_effective_wave(np.atleast_1d(np.asarray(amp_c, float)), np.atleast_1d(np.asarray(amp_s, float)),
                                  np.atleast_1d(np.asarray(omega_e, float)), np.atleast_1d(np.asarray(phase, float)),
                                  dt, n_steps, phi0, 0.0, lin, 0.0, omega_phi**2 / gm0, table.heel_step,
                                  table.amplitude_step, L, np.ascontiguousarray(table.gz), stop)


def test_roll_growth_in_a_regular_effective_wave_matches_floquet():
    # linear GZ = GM(t) phi, GM(t) = GM0 (1 - r cos omega_e t): the damped Mathieu
    # equation x'' + 2 d x' + (P + q cos tau) x = 0, P = (w/we)^2, q = -r P, d = zeta w / we.
    # The simulated growth per encounter period equals the Floquet multiplier's modulus.
    w, we, zeta, r, a = 0.35, 0.70, 0.01, 0.3, 3.0
    table = _synthetic_table(eps=r / a, linear=True)
    period = 2 * math.pi / we
    dt = period / 400
    P = (w / we) ** 2
    mu = damped_growth_exponent(P, -r * P, zeta * w / we)      # per unit tau
    assert mu > 0.0
    n1, n2 = 25, 45                     # encounter periods; the roll stays below 0.1 rad
    m1 = _run(table, a, 0.0, we, 0.0, dt=dt, n_steps=400 * n1, phi0=1e-6, lin=2 * zeta * w, omega_phi=w)[0]
    m2 = _run(table, a, 0.0, we, 0.0, dt=dt, n_steps=400 * n2, phi0=1e-6, lin=2 * zeta * w, omega_phi=w)[0]
    assert m2 < 0.1
    simulated = math.log(m2 / m1) / (2 * math.pi * (n2 - n1))
    assert simulated == pytest.approx(mu, rel=0.01)


def test_zero_effective_wave_gives_no_roll_growth():
    table = _synthetic_table(eps=0.08)
    phi0 = math.radians(5.0)
    m, t_exc, a_max, clamped = _run(table, [0.0, 0.0], [0.0, 0.0], [0.6, 0.7], [0.1, 2.0], dt=0.25, n_steps=4000,
                                    phi0=phi0, lin=2 * 0.02 * 0.35, omega_phi=0.35)
    assert m == pytest.approx(phi0, abs=1e-12) and t_exc == -1.0 and a_max == 0.0 and clamped == 0


def test_head_seas_at_the_mathieu_resonance_speed_exceed_and_detuned_do_not():
    # omega_phi = 0.35 rad/s: the principal resonance omega_e = 2 omega_phi is met in head
    # seas at V = (2 omega_phi - omega_L) / k_L on the wave lambda = L; at zero speed
    # (omega_e / omega_phi = 1.48, between the zones) the same wave does not build roll
    w = 0.35
    table = _synthetic_table(eps=0.1)          # GM 1 m varies by 0.1 m per metre of amplitude
    wave = regular_effective_wave(6.5, 10.5, L)
    a = wave.amp_c[0]
    assert 2.0 < a < 6.0                                       # 2 sigma_eff, m
    v_res = (2 * w - wave.omega[0]) / wave.k[0]
    for v, expect in ((v_res, True), (0.0, False)):
        we, s = encounter_frequencies(wave, v, "head")
        m, t_exc, *_ = _run(table, wave.amp_c, np.zeros(1), we, wave.phase, dt=0.25, n_steps=14400,
                            phi0=math.radians(5.0), lin=2 * 0.02 * w, omega_phi=w, stop=C.ROLL_LIMIT)
        assert (t_exc >= 0.0) is expect, (v, math.degrees(m))


def test_grim_and_moving_crest_agree_for_one_wave_of_the_ships_length():
    # GZ linear in the crest's cosine: the moving crest sees A cos(2 pi x_c / L) =
    # zeta_c exactly, as Grim's model does; the two kernels' maxima agree
    g2 = _synthetic_table(eps=0.04, n_x=2)
    g8 = _synthetic_table(eps=0.04, n_x=256)
    kw = dict(dt=0.25, n_steps=2000, phi0=math.radians(3.0), lin=0.01, omega_phi=0.35)
    m2 = _run(g2, 3.0, 0.0, 0.7, 0.3, **kw)[0]
    m8 = _run(g8, 3.0, 3.0, 0.7, 0.3, **kw)[0]
    assert m8 == pytest.approx(m2, rel=2e-3)       # the crest grid's linear interpolation of cos


# --- C2 invariants ---------------------------------------------------------------------------

def _c2(table, settings=QUICK, *, speed=8.0, zeta=0.02, w=0.35):
    return imo_level2_second_check(table, gm_calm=1.0, roll_period=2 * math.pi / w, service_speed=speed,
                                   damping=_fraction_damping(zeta, w), settings=settings)


def test_seven_terms_weights_and_range():
    terms = second_check_terms(10.0)
    assert [t[1] for t in terms] == ["head"] * 4 + ["following"] * 3
    assert [t[3] for t in terms] == pytest.approx([10.0, 8.66, 5.0, 0.0, 10.0, 8.66, 5.0])
    r = _c2(_synthetic_table(eps=0.1))
    total = north_atlantic_scatter().total
    assert len(r.terms) == 7
    for t in r.terms:
        assert t.occurrence_simulated == pytest.approx(total)   # every non-empty cell simulated
        assert t.value == pytest.approx(t.occurrence_exceeding / total)
        assert 0.0 <= t.value <= 1.0
    assert r.c2 == pytest.approx(sum(t.value for t in r.terms) / 7)
    assert 0.0 < r.c2 < 1.0          # this strongly varying GM exceeds in some sea states only


def test_c2_is_monotone_in_the_roll_limit():
    table = _synthetic_table(eps=0.1)
    values = [_c2(table, QUICK.replace(roll_limit=math.radians(d))).c2 for d in (15.0, 25.0, 35.0)]
    assert values[0] >= values[1] >= values[2]
    assert values[0] > values[2]


def test_constant_gm_in_waves_gives_zero():
    r = _c2(_synthetic_table(eps=0.0))
    assert r.c2 == 0.0 and all(t.n_exceeding == 0 for t in r.terms)
    assert all(np.nanmax(t.max_roll) <= QUICK.initial_roll + 1e-12 for t in r.terms)


def test_box_barge_is_not_vulnerable():
    # wall-sided box: the waterplane (and so BM) does not change in the wave; GM changes
    # only through KB, which rises in a crest and in a trough alike (sectional drafts
    # T0 + a cos kx: KB grows by a^2 / (4 T0)). So GM in the effective wave is even in
    # the signed amplitude and never below calm: no GM drop at the encounter frequency,
    # and C2 stays far below the standard, even at K = 0.866 of 12 m/s, where
    # omega_e = 2 omega_phi.
    ship = ship_from_spec(ShipSpec(hull="box", resolution="1k", loading="even-keel"))
    r = imo_level2_second_check_for_ship(ship, service_speed=12.0, settings=QUICK)
    gm = r.gz_table.gm
    np.testing.assert_allclose(gm[:, 0], gm[:, 1], rtol=1e-6)     # crest == trough amidships
    assert np.all(gm >= ship.gm - 1e-6)
    kb_rise = r.gz_table.amplitudes**2 / (4 * ship.draft)
    np.testing.assert_allclose(gm[:, 0] - ship.gm, kb_rise, rtol=0.01, atol=2e-3)
    assert r.c2 <= 0.01 * C.R_PR2 and not r.vulnerable


def test_bad_inputs_name_the_field():
    with pytest.raises(CriteriaInputError, match="wave_model"):
        SecondCheckSettings(wave_model="spectral")
    with pytest.raises(CriteriaInputError, match="roll_limit"):
        SecondCheckSettings(roll_limit=25.0)
    with pytest.raises(CriteriaInputError, match="crest_positions"):
        _c2(_synthetic_table(eps=0.01, n_x=8))          # 8 crests with the 'grim' model
    with pytest.raises(CriteriaInputError, match="heels"):
        _c2(_synthetic_table(eps=0.01, max_heel_deg=20.0))
    with pytest.raises(CriteriaInputError, match="gm_calm"):
        imo_level2_second_check(_synthetic_table(eps=0.01), gm_calm=-1.0, roll_period=18.0, service_speed=5.0,
                                damping=_fraction_damping(0.02, 0.35), settings=QUICK)


def test_regular_significant_c2_is_the_floquet_prediction_cell_by_cell():
    # A known answer: with GZ = (1 - eps A cos(2 pi x_c / L)) phi (linear in heel and in the
    # wave) and one regular wave per sea state, each run is the damped Mathieu equation
    # x'' + 2 d x' + (P + q cos tau) x = 0 in tau = omega_e t, P = (omega_phi / omega_e)^2,
    # q = -eps a P, d = zeta omega_phi / omega_e, a = 2 sigma_eff of the cell. Released at
    # 5 deg, it passes 25 deg within the duration when the Floquet growth over the run,
    # g = mu omega_e duration, exceeds ln 5. C2 must be the Floquet sum of the weights of
    # those cells. The ratio of the peak roll to 5 deg e^(mu t) depends on the release
    # (rest, not the growing mode) and the phase in the period: cells with |g - ln 5| < 1
    # are left open (measured: misses only for |g - ln 5| < 0.85); every other cell's
    # verdict must be Floquet's, and C2 must lie between the sums without and with the
    # open cells (3600 s runs make that band 0.05 % of C2).
    eps, w, zeta = 0.1, 0.35, 0.02
    settings = QUICK.replace(wave_model="regular_significant", duration=3600.0)
    r = _c2(_synthetic_table(eps=eps, linear=True), settings, zeta=zeta, w=w)
    assert any("regular wave" in n for n in r.notes)
    sc = north_atlantic_scatter()
    sure = open_ = 0.0
    for t in r.terms:
        assert t.clamped_fraction == 0.0                  # the wave stays inside the GZ table
        exceeded = {(h, tz) for h, tz, _, _ in t.exceeding}
        for i, j in zip(*np.nonzero(sc.occurrence)):
            wave = regular_effective_wave(sc.hs[i], sc.tz[j], L)
            we = abs(encounter_frequencies(wave, t.speed, t.heading)[0][0])
            P = (w / we) ** 2
            g = damped_growth_exponent(P, -eps * wave.amp_c[0] * P, zeta * w / we) * we * settings.duration
            margin = g - math.log(C.ROLL_LIMIT / settings.initial_roll)
            if abs(margin) < 1.0:
                open_ += sc.occurrence[i, j]
                continue
            assert ((sc.hs[i], sc.tz[j]) in exceeded) == (margin > 0), (t.label, sc.hs[i], sc.tz[j], g)
            sure += sc.occurrence[i, j] if margin > 0 else 0.0
    lo, hi = sure / sc.total / 7, (sure + open_) / sc.total / 7
    assert lo > C.R_PR2 and hi - lo < 1e-3 * lo          # the prediction is sharp
    assert lo <= r.c2 <= hi


# --- library hulls ----------------------------------------------------------------------------

def _library_c2(name, loading, speed_kn, settings):
    ship = ship_from_spec(ShipSpec(hull=name, resolution="3k", loading=loading))
    return imo_level2_second_check_for_ship(ship, service_speed=speed_kn * 0.514444, settings=settings)


def test_containership_more_vulnerable_than_tanker_fast_mode():
    kcs = _library_c2("kcs", "design", 24.0, FAST_SETTINGS)
    tanker = _library_c2("tanker246", "estimate", 15.0, FAST_SETTINGS)
    assert kcs.c2 > C.R_PR2 and kcs.c2 > tanker.c2


@pytest.mark.slow
def test_containership_more_vulnerable_than_tanker_default_settings():
    kcs = _library_c2("kcs", "design", 24.0, SecondCheckSettings())
    tanker = _library_c2("tanker246", "estimate", 15.0, SecondCheckSettings())
    assert kcs.vulnerable and kcs.c2 > 3 * tanker.c2
