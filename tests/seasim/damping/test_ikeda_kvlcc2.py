"""Ikeda's simplified method against the SSPA KVLCC2 roll decays at 0 kn (1:68, bare hull;
CC BY 4.0, tests/data/kvlcc2-roll-decay).

There is no KVLCC2 hull in the library, so the simulated decay cannot be run; the check
is the Ikeda prediction at the model-test particulars (model scale: L = 320/68 m,
B = 58/68 m, d = 20.8/68 m, V = 312653/68^3 m^3, KG = 18.6/68 m, GM = 5.73/68 m, fresh
water rho = 1000, g = 9.81; no bilge keels; Cm = 0.9954, the file's A0; Cb = 0.810)
at the measured small-amplitude frequency, against the equivalent linear damping
ratio of the decay fit of each measured record, zeta(phi_a) = B44_eq omega / (2 C44).

Measured: the simplified method predicts about twice the measured damping at 4-8 deg
(ratio 2.0-2.3 over both runs). Its amplitude-dependent part (the eddy term; Ikeda's
zeta grows by 0.0041 from 4 to 8 deg, the records by 0.0026-0.0033) is within 25-55 %;
the excess is in the linear part: the wave term alone (zeta 0.0038) is close to the
whole measured damping at 4 deg. The hull is outside the method's range in Cm (0.995 >
0.99), and the wave term's fit is known to extrapolate badly (Alexandersson et al.
2021). The tolerances bracket the two runs' values with their repeatability (13 % at
4 deg, see test_kvlcc2_decay.py): a change of the method or of the analysis moves them out.

    pytest tests/seasim/damping/test_ikeda_kvlcc2.py -s      # prints the table
"""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import pytest

from seasim.damping.ikeda import IkedaRangeWarning, ikeda_simplified_roll_damping
from seasim.decay import analyze_roll_decay, read_decay_csv

DATA = Path(__file__).resolve().parents[2] / "data" / "kvlcc2-roll-decay"
SCALE = 68.0
L, B, D = 320.0 / SCALE, 58.0 / SCALE, 20.8 / SCALE
VOLUME, KG, GM = 312653.0 / SCALE**3, 18.6 / SCALE, 5.73 / SCALE
CM, RHO, G = 0.99538, 1000.0, 9.81
AMPLITUDES_DEG = (4.0, 6.0, 8.0)


def ikeda_zeta(omega: float, amplitude: float) -> tuple[float, float]:
    """(total, eddy) equivalent damping ratios of the simplified method."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", IkedaRangeWarning)
        r = ikeda_simplified_roll_damping(length=L, beam=B, draft=D, block_coefficient=VOLUME / (L * B * D),
                                          midship_coefficient=CM, og=D - KG, roll_frequency=omega,
                                          roll_amplitude=amplitude, density=RHO, gravity=G, out_of_range="warn")
    c44 = RHO * G * VOLUME * GM
    assert r.out_of_range == ("midship_coefficient = 0.9954 outside [0.9, 0.99]",)
    return r.total * omega / (2.0 * c44), r.component("eddy") * omega / (2.0 * c44)


@pytest.mark.parametrize("test_id", ["21337", "21338"])
def test_ikeda_prediction_against_the_measured_decay(test_id):
    t, phi = read_decay_csv(DATA / f"model_test_{test_id}.csv", time_column="time", roll_column="phi", units="rad")
    fit = analyze_roll_decay(t, phi)
    omega = 2.0 * math.pi / fit.small_amplitude_natural_period
    rows = []
    for a_deg in AMPLITUDES_DEG:
        a = math.radians(a_deg)
        measured = float(fit.equivalent_damping_ratio(a))
        total, eddy = ikeda_zeta(omega, a)
        rows.append((a_deg, measured, total, eddy))
        print(f"{test_id} phi_a {a_deg:.0f} deg: measured zeta {measured:.5f}, Ikeda {total:.5f} "
              f"(eddy {eddy:.5f}), ratio {total / measured:.2f}")
        # the simplified method over-predicts this bare full hull by about a factor 2
        assert 1.8 < total / measured < 2.5
    # the amplitude-dependent part, 4 -> 8 deg: Ikeda (eddy) vs the records
    d_measured = rows[-1][1] - rows[0][1]
    d_ikeda = rows[-1][2] - rows[0][2]
    assert 1.1 < d_ikeda / d_measured < 1.7
