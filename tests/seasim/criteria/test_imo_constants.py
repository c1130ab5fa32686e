"""MSC.1/Circ.1627 parametric-roll constants: the wave-case table against the IACS Rec. 34
scatter table and the Circular's wave-length formula (W_i, lambda_i, H_i); R_PR pieces; the named
values against their closed forms and criteria.md section 8."""

from __future__ import annotations

import math

import numpy as np

from seasim.criteria.imo import constants as C
from spectra import north_atlantic_scatter


def test_weights_sum_to_one_and_are_the_tz_marginals():
    s = north_atlantic_scatter()
    marginal = s.tz_marginal()
    # the scatter table's Tz bins 1.5 and 2.5 s are empty; the 16 cases are 3.5-18.5 s
    assert np.all(marginal[s.tz < 3.0] == 0.0)
    keep = s.tz > 3.0
    np.testing.assert_array_equal(s.tz[keep], C.WAVE_CASE_TZ)
    # W_i are given to 6 decimals: equal after rounding the marginals to 6 decimals
    np.testing.assert_array_equal(np.round(marginal[keep], 6), C.WAVE_CASE_WEIGHT)
    assert abs(C.WAVE_CASE_WEIGHT.sum() - 1.0) < 1e-12     # exactly 1 as tabulated
    assert len(C.WAVE_CASE_WEIGHT) == len(C.WAVE_CASE_LENGTH) == len(C.WAVE_CASE_HEIGHT) == 16


def test_wave_lengths_follow_from_tz_with_g_981():
    lam = C.wave_case_length_from_tz(C.WAVE_CASE_TZ)
    # tabulated to 3 decimals: rounding error <= 5e-4 m (measured max 4.7e-4 m)
    np.testing.assert_allclose(lam, C.WAVE_CASE_LENGTH, rtol=0, atol=5e-4)
    # the standard g = 9.80665 does not reproduce the table (0.034 % off: 0.2 m at 630 m)
    lam_std = C.wave_case_length_from_tz(C.WAVE_CASE_TZ, g=9.80665)
    assert np.abs(lam_std - C.WAVE_CASE_LENGTH).max() > 0.1


def test_r_pr_slopes_at_the_cm_limits():
    # the middle range's slope 10.625 C_m - 9.775 meets 0.425 at C_m = 0.96, but gives
    # 0.2125 (not 0.2) at C_m = 0.94: the pieces as recalled jump by 0.0125 there. Kept
    # as recalled (the Circular is the authority); this test records the jump.
    assert math.isclose(C.R_PR_CM_SLOPE * C.CM_FULL - C.R_PR_CM_INTERCEPT, C.R_PR_SLOPE_FULL,
                        abs_tol=1e-12)
    jump = (C.R_PR_CM_SLOPE * C.CM_FINE - C.R_PR_CM_INTERCEPT) - C.R_PR_SLOPE_FINE
    assert math.isclose(jump, 0.0125, abs_tol=1e-12)


def test_wave_heights_are_1_4_times_the_mean_hs_of_each_tz_column():
    # An independent check of the H_i transcription: H_i / E[Hs | Tz_i] over the IACS
    # Rec. 34 table is 1.400 for the 15 first cases (measured 1.3995-1.4001; the bound
    # 1e-3 covers H_i's 3 decimals, 5e-4 of H_2 = 0.99 m, and the table's 0.1 resolution).
    # Case 16 (Tz 18.5 s) is left out: its column is seven cells of 0.1 occurrences each,
    # so its mean Hs is set by the rounding of those cells (ratio 1.379).
    s = north_atlantic_scatter()
    column = s.occurrence[:, np.searchsorted(s.tz, C.WAVE_CASE_TZ)]
    mean_hs = (s.hs[:, None] * column).sum(axis=0) / column.sum(axis=0)
    np.testing.assert_allclose(C.WAVE_CASE_HEIGHT[:15] / mean_hs[:15], 1.4, rtol=1e-3)


def test_named_values_against_criteria_md_and_their_closed_forms():
    # Closed forms the Circular's rounded numbers come from (a typo in a digit fails):
    assert C.S_W == round(1.0 / 60.0, 4)                     # wave steepness 1/60
    assert C.SPEED_FACTORS_K == tuple(round(math.cos(math.radians(a)), 3) for a in (0.0, 30.0, 60.0))
    assert C.ROLL_LIMIT == math.radians(C.ROLL_LIMIT_DEG)
    assert C.G_IMO == 9.81                                    # the g that reproduces the lambda_i (above)
    # crest at the LCG and every 0.1 lambda: 10 distinct positions tiling one wave length
    from seasim.criteria.imo.level1 import crest_positions
    lam, lcg = 230.0, -3.4
    x = crest_positions(lcg, lam)
    assert x.size == 10 and x[0] == lcg
    np.testing.assert_allclose(np.sort((x - lcg) % lam), np.arange(10) * lam / 10, rtol=0, atol=1e-9)
    # Standards and limits with no closed form: criteria.md section 8, transcribed here
    # from that text (not from the constants module).
    criteria_md = {"R_PR1": 0.06, "R_PR2": 0.025, "ROLL_LIMIT_DEG": 25.0, "APPLICABILITY_LIMIT": 1.0,
                   "D_LOW_FRACTION": 0.25, "SHARP_BILGE_R_PR": 1.87, "R_PR_BASE": 0.17, "R_PR_SLOPE_FULL": 0.425,
                   "R_PR_SLOPE_FINE": 0.2, "R_PR_CM_SLOPE": 10.625, "R_PR_CM_INTERCEPT": 9.775, "CM_FULL": 0.96,
                   "CM_FINE": 0.94, "BILGE_KEEL_RATIO_CAP": 4.0, "TZ_TO_WAVE_PERIOD": 1.0864}
    for name, value in criteria_md.items():
        assert getattr(C, name) == value, name
