"""`seasim verify`: criteria vs simulation in regular head waves (KCS 1k, 2 frequencies, short runs)."""

import argparse
import json
import math
import warnings

import h5py
import numpy as np
import pytest

from seasim.ensemble.verify import table15_markdown, verify_scenario, wave_frequency_for_encounter

from .conftest import REPO


@pytest.mark.parametrize("speed", [0.0, 5.0, 10.0])
def test_wave_frequency_for_encounter_inverts_the_head_sea_doppler_shift(speed):
    """omega_e = omega + omega^2 U / g (head seas): the root found gives omega_e back to 1e-12."""
    for omega_e in (0.3, 0.66, 1.2):
        w = wave_frequency_for_encounter(omega_e, speed)
        assert w + w * w * speed / 9.80665 == pytest.approx(omega_e, rel=1e-12)


@pytest.fixture(scope="module")
def kcs_verification(tmp_path_factory):
    from seasim.scenario import load_scenario

    # H 8 m: at 6 m the KCS at 10 kn sits at the onset of principal parametric roll (with the
    # diffraction of the real wave at omega_0, closer to Capytaine's forward-speed heave and
    # pitch in amplitude and phase, the roll stays below 4 deg; with the zero-speed
    # coefficient at omega_e it grew), so the test of the criteria-vs-simulation mechanics
    # uses a wave clearly inside the zone
    out = tmp_path_factory.mktemp("verify")
    with warnings.catch_warnings():  # coarse panels for the short wave: expected, not the point here
        warnings.simplefilter("ignore")
        v = verify_scenario(load_scenario(REPO / "scenarios" / "kcs_head_seas.toml"), encounter_ratios=[1.0, 2.5],
                            regular_duration=100.0, n_irregular=0, wave_height=8.0,
                            output_dir=out, workers=2, progress=False)
    return v, out


def test_principal_resonance_rolls_and_far_off_does_not_as_the_criteria_say(kcs_verification):
    """At omega_e = 2 omega_m (ratio 1) the Mathieu criteria say susceptible and the simulated roll
    grows past 5 deg; at 2.5 x (p = 1/(4 * 2.5^2) = 0.04: below the first zone) neither."""
    v, _ = kcs_verification
    res, off = v.cases
    assert res.criteria_susceptible and res.growth_exponent > 0
    assert res.simulated_parametric_roll and res.agree
    assert not off.criteria_susceptible and off.simulated_parametric_roll is False and off.agree
    assert off.steady_amplitude < math.radians(2.0)  # decays from the 2 deg start
    # p, q as defined: p = (omega_m/omega_e)^2 - delta_bar^2 with ratio = omega_e/(2 omega_m)
    for c in v.cases:
        assert c.p + c.delta_bar ** 2 == pytest.approx(1.0 / (4.0 * c.encounter_ratio ** 2), rel=1e-9)


def test_steady_amplitude_is_the_last_third_of_the_stored_record(kcs_verification):
    v, out = kcs_verification
    with h5py.File(out / "verify_regular.h5") as f:
        for c, case in enumerate(v.cases):
            roll = f[f"conditions/{c}/realisations/0/roll"][()]
            if case.event == "completed":
                assert case.steady_amplitude == np.max(np.abs(roll[2 * roll.size // 3:]))
            assert case.max_roll == np.max(np.abs(roll))
    assert v.irregular_max_roll == [] and v.irregular_tp == pytest.approx(
        2 * math.pi / wave_frequency_for_encounter(2 * v.omega_m, v.speed), abs=5e-4)  # rounded to 1 ms
    table = table15_markdown([v])
    assert "| kcs | 10 |" in table and "2/2" in table  # both cases agree


def test_verify_cli_writes_json_and_markdown(tmp_path, monkeypatch):
    from seasim.cli import verify

    parser = argparse.ArgumentParser()
    verify.register(parser.add_subparsers())
    args = parser.parse_args(["verify", str(REPO / "scenarios" / "kcs_head_seas.toml"), "--ratios", "2.5",
                              "--regular-duration", "20", "-n", "1",
                              "--irregular-duration", "20", "--wave-height-m", "4", "-o", str(tmp_path),
                              "--no-progress", "--workers", "1"])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        assert args.func(args) == 0
    data = json.loads((tmp_path / "verify.json").read_text())
    assert data[0]["hull"] == "kcs" and len(data[0]["cases"]) == 1 and len(data[0]["irregular_max_roll"]) == 1
    assert "| omega_w rad/s |" in (tmp_path / "verify.md").read_text()


def test_bad_ratio_is_named(tmp_path):
    from seasim.ensemble import EnsembleInputError
    from seasim.scenario import load_scenario

    with pytest.raises(EnsembleInputError, match="encounter_ratios"):
        verify_scenario(load_scenario(REPO / "scenarios" / "kcs_head_seas.toml"), encounter_ratios=[10.0],
                        output_dir=tmp_path)
