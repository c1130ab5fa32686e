"""Hull-based ABS criteria and severity on the KCS (3k mesh, design loading, 10 kn).

No verdict is forced: the tests check that the criteria receive the hull's own numbers
(GM_0 = KM - KG of the mesh, GM_min/GM_max from the stability-in-waves methods at each
check's wave), and record what was found (measured: susceptible in both checks, the
numerical severity run capsizes on the mesh-method GZ surface).
"""

import json
import math

import numpy as np
import pytest

from seasim.criteria import CriteriaInputError
from seasim.criteria.hull_based import check_ship_abs, hull_based_criteria, hull_gm_range
from seasim.scenario import KNOT, ShipSpec
from seasim.ship import ship_from_spec
from seasim.statics import stability_in_waves
from seasim.statics.sections import stability_in_waves_spreadsheet, stations_from_mesh


@pytest.fixture(scope="module")
def kcs():
    return ship_from_spec(ShipSpec(hull="kcs", resolution="3k", loading="design"))


def test_gm_range_is_the_stability_in_waves_result(kcs):
    L, hw = kcs.hull.lpp, 12.0
    xc = np.linspace(-L / 2, L / 2, 11)
    mesh = hull_gm_range(kcs, method="mesh", n_crests=11)(L, hw)
    direct = stability_in_waves(kcs.mesh, mass=kcs.mass, centre_of_gravity_body=[kcs.lcg, 0, kcs.kg],
                                wave_height=hw, wavelength=L, crest_positions=xc).gm
    assert mesh == (pytest.approx(direct.min(), abs=1e-12), pytest.approx(direct.max(), abs=1e-12))
    sheet = hull_gm_range(kcs, method="spreadsheet", n_crests=11)(L, hw)
    direct = stability_in_waves_spreadsheet(stations_from_mesh(kcs.mesh, 51, z_keel=0.0), draft=kcs.draft,
                                            kg=kcs.kg, wave_length=L, wave_height=hw, crest_positions=xc).gm
    assert sheet == (pytest.approx(direct.min(), abs=1e-12), pytest.approx(direct.max(), abs=1e-12))
    with pytest.raises(CriteriaInputError, match="method"):
        hull_gm_range(kcs, method="strip theory")


@pytest.mark.parametrize("method", ["mesh", "spreadsheet"])
def test_abs_on_kcs_uses_the_hull_numbers(kcs, method):
    verdict, gm_range = check_ship_abs(kcs, service_speed=10 * KNOT, method=method)
    first = verdict.checks[0]
    assert first.mathieu.gm_calm == pytest.approx(kcs.gm, abs=1e-12)
    assert first.wave_length == pytest.approx(kcs.hull.lpp)
    lo, hi = gm_range(first.wave_length, first.wave_height)       # cached: the same numbers
    assert (first.mathieu.gm_min, first.mathieu.gm_max) == (lo, hi)
    assert len(gm_range.calls) == len(verdict.checks)             # one GM computation per check's wave
    # recorded, not forced (measured with both methods: susceptible; KCS loses its GM on the crest)
    assert lo < 0.5 * kcs.gm < kcs.gm < hi
    print(method, verdict.reasons[0])


def test_hull_based_criteria_report_and_json(kcs):
    r = hull_based_criteria(kcs, service_speed=10 * KNOT, n_crests=11, acceptance_angle=math.radians(25.0))
    assert len(r.severity) == len(r.abs_verdict.checks)
    s = r.severity[0]
    m = r.abs_verdict.checks[0].mathieu
    assert (s.omega_m, s.omega_e, s.delta) == (m.omega_m, m.omega_e, m.delta)
    assert s.numerical.encounter_frequency == pytest.approx(m.omega_e, rel=1e-9)
    d = json.loads(json.dumps(r.to_dict()))
    assert d["severity"][0]["acceptance_angle_deg"] == pytest.approx(25.0)
    text = r.report()
    assert "Severity criterion" in text and "acceptance angle 25.0 deg" in text
    # the criterion's own period (eq 26) is used and printed with the ship's natural one
    assert r.roll_periods["used_s"] == pytest.approx(0.8 * kcs.hull.beam / math.sqrt(kcs.gm), rel=1e-12)
    assert "natural roll period" in text and r.roll_periods["natural_s"] > r.roll_periods["used_s"]
    # measured: the mesh-method surface of the KCS (GM < 0 on the crest) makes the roll
    # pass the vanishing angle; the verdict must follow the numbers, whatever they are
    assert s.verdict.startswith("CAPSIZE") == s.numerical.capsized
    if not s.numerical.capsized:
        assert s.verdict.startswith("EXCEEDS") == (s.numerical.amplitude > math.radians(25.0))
    print(s.verdict)
