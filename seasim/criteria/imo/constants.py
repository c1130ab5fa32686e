"""Constants of the IMO second-generation intact stability criteria for parametric roll
(Interim Guidelines, MSC.1/Circ.1627, 2020), in one named place.

**Source and status.** The numbers are those of the Circular as recalled (not copied
from its text): the parametric-roll paragraphs of MSC.1/Circ.1627 and of its explanatory
notes (MSC.1/Circ.1652, 2023) were not available to check them against, only the
documents' title pages. Two independent recollections agree on every value below:
S_w = 0.0167; d_L with 0.25 d_full; the applicability ratio 1.0; R_PR = 1.87 (sharp
bilge), else 0.17 + {0.425, 10.625 C_m - 9.775, 0.2} (100 A_k / (L B)) for C_m > 0.96,
0.94-0.96, < 0.94, with 100 A_k / (L B) <= 4 (the 0.0125 jump at C_m = 0.94 is, as
recalled, in the Circular's pieces themselves, not a transcription slip here; a
continuous middle piece would be 11.25 C_m - 10.375); R_PR1 = 0.06, R_PR2 = 0.025;
K = 1, 0.866, 0.5; the 25 deg limit; the 16 wave cases (W_i, lambda_i, H_i as tabulated).

What is checked against an independent source: the W_i sum to 1 and equal the T_z
marginals of the IACS Rec. 34 North Atlantic scatter table
(``spectra.north_atlantic_scatter``), and the lambda_i follow from
lambda = g (1.0864 T_z)^2 / (2 pi) with T_z the table's bin centres
(tests/seasim/criteria/test_imo_constants.py). The H_i are 1.4 times the mean Hs of each
T_z column of that table (cases 1-15, to their 3 decimals; case 16's column is too
sparse), also tested. Treat the Circular as the authority.

SI units: metres, seconds, m/s^2; angles in radians (the 25 deg limit is kept in both).
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["G_IMO", "S_W", "R_PR1", "R_PR2", "SPEED_FACTORS_K", "ROLL_LIMIT_DEG",
           "ROLL_LIMIT", "APPLICABILITY_LIMIT", "SHARP_BILGE_R_PR", "R_PR_BASE",
           "R_PR_SLOPE_FULL", "R_PR_SLOPE_FINE", "R_PR_CM_SLOPE", "R_PR_CM_INTERCEPT",
           "CM_FULL", "CM_FINE", "BILGE_KEEL_RATIO_CAP", "D_LOW_FRACTION",
           "TZ_TO_WAVE_PERIOD", "CREST_STEP_FRACTION", "N_CREST_POSITIONS",
           "WAVE_CASE_TZ", "WAVE_CASE_WEIGHT", "WAVE_CASE_LENGTH", "WAVE_CASE_HEIGHT",
           "wave_case_length_from_tz"]

#: gravitational acceleration the Circular uses in its wave formulas, m/s^2
G_IMO = 9.81

#: wave steepness of the level-1 (and level-1 alternative) wave, h / lambda
S_W = 0.0167

#: level-2 standards: first check C1 <= R_PR1, second check C2 <= R_PR2
R_PR1 = 0.06
R_PR2 = 0.025

#: level-2 second check speed factors: V_i = K_i V_S
SPEED_FACTORS_K = (1.0, 0.866, 0.5)

#: level-2 second check roll-angle limit (the C2 settings live in second_check_settings.py)
ROLL_LIMIT_DEG = 25.0
ROLL_LIMIT = math.radians(ROLL_LIMIT_DEG)

#: level-1 applicability: the waterplane-inertia formula is used when
#: (V_D - V) / (A_W (D - d)) >= APPLICABILITY_LIMIT
APPLICABILITY_LIMIT = 1.0

#: level-1 d_L = d - min(d - D_LOW_FRACTION d_full, L S_w / 2)
D_LOW_FRACTION = 0.25

# --- the standard R_PR (level 1, and the level-2 first check) -------------------------
#: R_PR of a ship with a sharp bilge
SHARP_BILGE_R_PR = 1.87
#: R_PR = R_PR_BASE + slope(C_m) * (100 A_k / (L B)), with 100 A_k / (L B) capped
R_PR_BASE = 0.17
#: slope for C_m > CM_FULL
R_PR_SLOPE_FULL = 0.425
#: slope for C_m < CM_FINE
R_PR_SLOPE_FINE = 0.2
#: slope for CM_FINE <= C_m <= CM_FULL: R_PR_CM_SLOPE C_m - R_PR_CM_INTERCEPT
#: (meets 0.425 at C_m = 0.96, but gives 0.2125, not 0.2, at C_m = 0.94: the pieces
#: as recalled jump by 0.0125 there; kept as recalled, to be checked against the Circular)
R_PR_CM_SLOPE = 10.625
R_PR_CM_INTERCEPT = 9.775
CM_FULL = 0.96
CM_FINE = 0.94
#: 100 A_k / (L B) is not taken greater than this
BILGE_KEEL_RATIO_CAP = 4.0

# --- GM in waves -----------------------------------------------------------------------
#: crest positions: at the LCG and every CREST_STEP_FRACTION of the wave length,
#: N_CREST_POSITIONS distinct positions over one wave length
CREST_STEP_FRACTION = 0.1
N_CREST_POSITIONS = 10

# --- level-2 first check: the 16 wave cases --------------------------------------------
#: lambda_i = g (TZ_TO_WAVE_PERIOD T_z)^2 / (2 pi)
TZ_TO_WAVE_PERIOD = 1.0864

#: T_z of each wave case, s (bin centres of the IACS Rec. 34 table, 3.5-18.5 s)
WAVE_CASE_TZ = np.arange(3.5, 19.0, 1.0)

#: W_i, weight of each wave case (as recalled; tested against the scatter table)
WAVE_CASE_WEIGHT = np.array([
    0.000013, 0.001654, 0.020912, 0.092799, 0.199218, 0.248788, 0.208699, 0.128984,
    0.062446, 0.024790, 0.008367, 0.002473, 0.000658, 0.000158, 0.000034, 0.000007])

#: lambda_i, m (as tabulated; tested against wave_case_length_from_tz)
WAVE_CASE_LENGTH = np.array([
    22.574, 37.316, 55.743, 77.857, 103.655, 133.139, 166.309, 203.164,
    243.705, 287.931, 335.843, 387.440, 442.723, 501.691, 564.345, 630.684])

#: H_i, m (as tabulated; tested against 1.4 x the table's mean Hs at each T_z)
WAVE_CASE_HEIGHT = np.array([
    0.700, 0.990, 1.715, 2.589, 3.464, 4.410, 5.393, 6.351,
    7.250, 8.080, 8.841, 9.539, 10.194, 10.739, 11.241, 11.720])


def wave_case_length_from_tz(tz, g: float = G_IMO):
    """lambda = g (1.0864 T_z)^2 / (2 pi), m, for the zero-crossing period T_z (s)."""
    t = TZ_TO_WAVE_PERIOD * np.asarray(tz, dtype=float)
    return g * t * t / (2.0 * np.pi)
