"""Roll-decay analysis of the SSPA KVLCC2 model tests (1:68, 0 kn; CC BY 4.0, tests/data/kvlcc2-roll-decay).

Full-scale particulars from the dataset's parameter file: GM = 5.73 m, kxx = 23.2 m
(dry, about the CG), g = 9.81 m/s^2. The dry estimate 2 pi kxx / sqrt(g GM) = 19.44 s
leaves out the added inertia A44, so the measured period must be longer; the ratio gives
(I44 + A44) / I44 = (T_measured / T_dry)^2 (same GM: the model floats at the same
condition). The regression values below were produced by this analysis on these files;
their tolerances are far below the test-to-test scatter, so they
catch a change of the algorithm, not of the ship.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from seasim.decay import analyze_roll_decay, froude_scale_period, read_decay_csv

DATA = Path(__file__).resolve().parents[2] / "data" / "kvlcc2-roll-decay"
SCALE = 68.0
GM, KXX, G = 5.73, 23.2, 9.81
T_DRY = 2 * math.pi * KXX / math.sqrt(G * GM)  # full scale, s

# test id: (model-scale natural period s, decrement intercept a, slope b 1/rad)
REGRESSION = {
    "21337": (2.544758, 0.0023399, 0.148844),
    "21338": (2.548315, 0.0062558, 0.118679),
}


@pytest.fixture(scope="module")
def analyses():
    out = {}
    for test_id in REGRESSION:
        t, phi = read_decay_csv(DATA / f"model_test_{test_id}.csv", time_column="time", roll_column="phi", units="rad")
        out[test_id] = analyze_roll_decay(t, phi)
    return out


def test_parameter_file_matches_the_constants_used_here():
    import csv

    with (DATA / "model_test_parameters.csv").open(encoding="utf-8") as fh:
        rows = {r["id"]: r for r in csv.DictReader(fh)}
    for test_id in REGRESSION:
        row = rows[test_id]
        assert float(row["gm"]) == GM and float(row["KXX"]) == KXX and float(row["scale_factor"]) == SCALE
        assert float(row["g"]) == G and float(row["ship_speed"]) == 0.0


@pytest.mark.parametrize("test_id", sorted(REGRESSION))
def test_regression_values(analyses, test_id):
    r = analyses[test_id]
    period, a, b = REGRESSION[test_id]
    # period: from ~50-150 zero crossings at 100 Hz its statistical error is ~1e-4 s; 1e-5 relative
    # still allows a different BLAS in the line fit.
    assert r.natural_period == pytest.approx(period, rel=1e-5)
    # fit coefficients: a tenth of their standard error (the fit itself is deterministic)
    assert r.decrement_intercept == pytest.approx(a, abs=0.1 * r.decrement_intercept_stderr)
    assert r.decrement_slope == pytest.approx(b, abs=0.1 * r.decrement_slope_stderr)


def test_both_tests_give_the_same_period_and_damping(analyses):
    r1, r2 = analyses["21337"], analyses["21338"]
    # same ship, same condition: periods within 0.3 % (observed 0.14 %: 21337 covers 9-4 deg,
    # 21338 10-1 deg, and the period grows ~0.7 % from 9 to 2 deg: the GZ curve hardens)
    assert r1.natural_period == pytest.approx(r2.natural_period, rel=3e-3)
    # equivalent damping on the common amplitude range 4-9 deg within 15 %: model-test
    # repeatability (observed 13 % at 4 deg, 3-4 % at 6-9 deg; the fits' residual errors
    # are ~1-3 % but successive cycle decrements share peaks, so they understate the scatter)
    phi = np.radians([4.0, 6.0, 9.0])
    np.testing.assert_allclose(r1.equivalent_damping_ratio(phi), r2.equivalent_damping_ratio(phi), rtol=0.15)
    # a bare-hull tanker at zero speed: damping is small and grows with amplitude
    for r in (r1, r2):
        assert 0.0 < r.decrement_slope and r.zeta < 0.01
        assert 0.002 < float(r.equivalent_damping_ratio(math.radians(5.0))) < 0.01


def test_measured_period_is_longer_than_the_dry_estimate_by_the_added_inertia(analyses):
    for r in analyses.values():
        # the linear GM describes the small-amplitude period: T(0) of the backbone fit
        t_full = froude_scale_period(r.small_amplitude_natural_period, scale=SCALE)
        added_over_dry = (t_full / T_DRY) ** 2 - 1.0
        # 21.03-21.06 s full scale vs 19.44 s dry: A44 / I44 = 0.170-0.173, in the range
        # 0.1-0.3 usual for the roll added inertia of a full hull form
        assert t_full > T_DRY
        assert 0.10 < added_over_dry < 0.30
        assert added_over_dry == pytest.approx(0.1715, abs=0.003)
        # and the mean period over 10-1 deg is shorter: A44 / I44 0.165-0.168 from it
        mean_ratio = (froude_scale_period(r.natural_period, scale=SCALE) / T_DRY) ** 2 - 1.0
        assert mean_ratio == pytest.approx(0.1665, abs=0.003)


def test_period_grows_towards_small_amplitude(analyses):
    # the GZ curve of this hull hardens over 1-10 deg (T shortens with amplitude): the
    # backbone slope is negative in both runs, and the extrapolated small-amplitude periods
    # agree within 0.2 % (observed 0.12 %; 21337 reaches down to 3.8 deg only)
    r1, r2 = analyses["21337"], analyses["21338"]
    assert r1.period_amplitude_slope < 0.0 and r2.period_amplitude_slope < 0.0
    assert r1.small_amplitude_natural_period == pytest.approx(r2.small_amplitude_natural_period, rel=2e-3)
