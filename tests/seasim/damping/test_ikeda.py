"""Simplified Ikeda roll damping (Kawahara, Maekawa & Ikeda 2009): reference case and invariants."""

from __future__ import annotations

import itertools
import math
import warnings

import numpy as np
import pytest

from seasim.damping.ikeda import (
    IkedaRangeError,
    IkedaRangeWarning,
    ikeda_simplified_roll_damping,
)

# The case of the paper's component plots, L/B = 6, B/d = 4, Cb = 0.65, Cm = 0.98, OG/d = -0.2,
# phi_a = 10 deg, b_BK/B = 0.025, l_BK/L = 0.2, omega_hat = 0.6, with L = 300 m, g = 9.81.
L_REF = 300.0
B_REF = L_REF / 6.0
D_REF = B_REF / 4.0


def reference_case(**over):
    kw = dict(length=L_REF, beam=B_REF, draft=D_REF, block_coefficient=0.65, midship_coefficient=0.98,
              og=-0.2 * D_REF, roll_frequency=0.6 / math.sqrt(B_REF / (2 * 9.81)), roll_amplitude=math.radians(10.0),
              bilge_keel_length=0.2 * L_REF, bilge_keel_breadth=0.025 * B_REF, gravity=9.81)
    kw.update(over)
    return ikeda_simplified_roll_damping(**kw)


def test_reference_case_matches_an_independent_transcription_of_the_authors_program():
    # B44_hat = 0.010156148773301035 is the value of rolldecay-estimators
    # (M. Alexandersson, tests/test_simplified_ikeda.py), a Python transcription of the
    # authors' Roll_Damping.for, for this case. Both evaluate the same formulas in double
    # precision; the 1e-8 relative tolerance only allows for pi/180 rounding and
    # the order of operations (observed difference 3e-10).
    r = reference_case()
    assert r.total_hat == pytest.approx(0.010156148773301035, rel=1e-8)
    assert r.lift_hat == 0.0
    # the bilge keel is the largest part and friction the smallest at full scale,
    # as in the paper's figures for this ship
    assert r.bilge_keel_hat > r.wave_hat > r.eddy_hat > r.friction_hat > 0.0


def test_components_positive_over_the_validity_range():
    # every component is a damping: positive everywhere inside the stated range, except
    # the eddy fit, whose A_E(Cb) polynomial crosses zero at Cb ~ 0.84: there the eddy
    # term is set to 0 and the result says so.
    for cb, bd, ogd, cm, wh in itertools.product((0.5, 0.65, 0.85), (2.5, 3.5, 4.5), (-1.5, -0.5, 0.2),
                                                 (0.9, 0.95, 0.99), (0.3, 0.6, 1.0)):
        b = 30.0
        d = b / bd
        r = ikeda_simplified_roll_damping(
            length=180.0, beam=b, draft=d, block_coefficient=cb, midship_coefficient=cm, og=ogd * d,
            roll_frequency=wh / math.sqrt(b / (2 * 9.80665)), roll_amplitude=math.radians(10.0),
            bilge_keel_length=0.25 * 180.0, bilge_keel_breadth=0.03 * b, speed=5.0) if cb < 0.85 else None
        if r is None:
            with pytest.warns(IkedaRangeWarning, match="eddy fit negative"):
                r = ikeda_simplified_roll_damping(
                    length=180.0, beam=b, draft=d, block_coefficient=cb, midship_coefficient=cm, og=ogd * d,
                    roll_frequency=wh / math.sqrt(b / (2 * 9.80665)), roll_amplitude=math.radians(10.0),
                    bilge_keel_length=0.25 * 180.0, bilge_keel_breadth=0.03 * b, speed=5.0)
            assert r.eddy_hat == 0.0 and r.notes
        for name in ("friction", "wave", "bilge_keel", "lift") + (("eddy",) if cb < 0.85 else ()):
            assert getattr(r, f"{name}_hat") > 0.0, (name, cb, bd, ogd, cm, wh)


def test_no_lift_at_zero_speed_and_no_bilge_keel_term_without_keels():
    assert reference_case().lift_hat == 0.0
    assert reference_case(speed=5.0).lift_hat > 0.0
    bare = reference_case(bilge_keel_length=0.0, bilge_keel_breadth=0.0)
    assert bare.bilge_keel_hat == 0.0
    keels = reference_case()
    # the other components do not depend on the keels
    assert bare.eddy_hat == keels.eddy_hat and bare.wave_hat == keels.wave_hat


def test_amplitude_dependence_of_each_component():
    small, large = reference_case(roll_amplitude=math.radians(5.0)), reference_case(roll_amplitude=math.radians(10.0))
    # eddy: B_E ~ omega phi_a exactly (quadratic damping) -> ratio 2 to rounding
    assert large.eddy_hat / small.eddy_hat == pytest.approx(2.0, rel=1e-12)
    # friction (Kato): C_f ~ phi_a^-1 makes B_F independent of phi_a
    assert large.friction_hat == pytest.approx(small.friction_hat, rel=1e-12)
    # wave: linear, independent of amplitude
    assert large.wave_hat == small.wave_hat
    # bilge keel grows with amplitude (normal force ~ p|p|), by more than linear in this case's fit
    assert large.bilge_keel_hat > 1.5 * small.bilge_keel_hat


def test_speed_corrections():
    u = 7.0
    still, moving = reference_case(), reference_case(speed=u)
    omega = still.roll_frequency
    # friction: Ikeda's factor 1 + 4.1 U / (omega L) (closed form)
    assert moving.friction_hat / still.friction_hat == pytest.approx(1 + 4.1 * u / (omega * L_REF), rel=1e-12)
    # eddy: reduced by (0.04 K)^2 / (1 + (0.04 K)^2), K = omega L / U
    k2 = (0.04 * omega * L_REF / u) ** 2
    assert moving.eddy_hat / still.eddy_hat == pytest.approx(k2 / (1 + k2), rel=1e-12)
    assert moving.bilge_keel_hat == still.bilge_keel_hat
    # wave factor -> 1 as U -> 0 (continuity with the zero-speed value, 1e-3: the
    # exp(-150 (Omega - 0.25)^2) term leaves e^-9.4 ~ 1e-4 at Omega = 0)
    assert reference_case(speed=1e-6).wave_hat == pytest.approx(still.wave_hat, rel=1e-3)
    assert moving.froude_number == pytest.approx(u / math.sqrt(9.81 * L_REF))


def test_dimensional_and_nondimensional_agree_and_density_cancels():
    r = reference_case()
    volume = 0.65 * L_REF * B_REF * D_REF
    assert r.total == pytest.approx(r.total_hat * 1025.0 * volume * B_REF**2 / math.sqrt(B_REF / (2 * 9.81)),
                                    rel=1e-14)
    fresh = reference_case(density=1000.0)
    assert fresh.total_hat == pytest.approx(r.total_hat, rel=1e-14)
    # the polynomial split reproduces the total as equivalent linear damping at (omega, phi_a)
    poly = r.to_polynomial()
    assert poly.equivalent_linear(frequency=r.roll_frequency, roll_amplitude=r.roll_amplitude) == pytest.approx(
        r.total, rel=1e-12)


@pytest.mark.parametrize("over,key", [
    (dict(block_coefficient=0.45), "block_coefficient"),
    (dict(draft=B_REF / 5.0, og=-0.2 * B_REF / 5.0), "beam/draft"),
    (dict(og=0.5 * D_REF), "og/draft"),
    (dict(midship_coefficient=0.995), "midship_coefficient"),
    (dict(roll_frequency=1.2 / math.sqrt(B_REF / (2 * 9.81))), "omega_hat"),
    (dict(bilge_keel_length=0.5 * L_REF), "bilge_keel_length/length"),
    (dict(bilge_keel_breadth=0.08 * B_REF), "bilge_keel_breadth/beam"),
])
def test_outside_the_validity_range_raises_or_warns(over, key):
    with pytest.raises(IkedaRangeError, match=key.replace("/", ".")) as err:
        reference_case(**over)
    assert "out_of_range='warn'" in str(err.value)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        r = reference_case(out_of_range="warn", **over)
    assert any(issubclass(w.category, IkedaRangeWarning) for w in caught)
    assert any(v.startswith(key) for v in r.out_of_range)
    assert np.isfinite(r.total_hat)


def test_bad_inputs_name_the_field():
    with pytest.raises(ValueError, match="roll_amplitude"):
        reference_case(roll_amplitude=10.0)  # degrees by mistake
    with pytest.raises(ValueError, match="bilge_keel"):
        reference_case(bilge_keel_breadth=0.0)
    with pytest.raises(ValueError, match="block_coefficient"):
        reference_case(block_coefficient=65.0)


def test_lift_damping_grows_with_speed_and_with_the_lever_of_g_above_the_lift_centre():
    # Ikeda's hull lift B_L = (rho/2) L d U k_N l_0 l_R [1 - 1.4 OG/l_R + 0.7 OG^2/(l_0 l_R)],
    # OG positive downwards: linear in U, and the lever of the lift (acting about l_R = 0.5 d
    # below the waterline) grows as G rises above it, so a ship with G above the waterline
    # (OG < 0) has more lift damping than one with G as far below (OG > 0).
    a, b = reference_case(speed=4.0), reference_case(speed=8.0)
    assert b.lift_hat == pytest.approx(2.0 * a.lift_hat, rel=1e-12)
    high, low = reference_case(speed=8.0, og=-0.2 * D_REF), reference_case(speed=8.0, og=0.2 * D_REF)
    assert high.lift_hat > 2.0 * low.lift_hat > 0.0
    # the bracket's minimum is at OG = l_0 = 0.3 d (0.58 of its OG = 0 value)
    ogs = np.linspace(-0.5, 0.8, 131) * D_REF
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", IkedaRangeWarning)
        lifts = [reference_case(speed=8.0, og=og, out_of_range="warn").lift_hat for og in ogs]
    assert ogs[int(np.argmin(lifts))] == pytest.approx(0.3 * D_REF, abs=0.011 * D_REF)


def test_speed_terms_use_the_roll_frequency_and_the_forward_speed():
    # the eddy reduction depends on K = omega L / U only: doubling omega and U together
    # leaves the factor (so the U = 0 eddy ratio to the moving one) unchanged; the
    # friction factor 1 + 4.1 U / (omega L) likewise
    w = reference_case().roll_frequency
    pairs = [(reference_case(roll_frequency=f * w, out_of_range="warn"),
              reference_case(roll_frequency=f * w, speed=f * 5.0, out_of_range="warn")) for f in (1.0, 1.5)]
    (s1, m1), (s2, m2) = pairs
    assert m1.eddy_hat / s1.eddy_hat == pytest.approx(m2.eddy_hat / s2.eddy_hat, rel=1e-12)
    assert m1.friction_hat / s1.friction_hat == pytest.approx(m2.friction_hat / s2.friction_hat, rel=1e-12)
    # at service speed the eddy term has all but gone (K = 0.04 omega L / U ~ 1 here)
    assert m1.eddy_hat < 0.5 * s1.eddy_hat
