"""docs/scenario-reference.md is the schema's own text: the committed file equals a fresh generation."""

from pathlib import Path

from seasim.scenario import tables
from seasim.scenario.reference import scenario_reference, unit_of

REPO = Path(__file__).resolve().parents[2]
DOC = REPO / "docs" / "scenario-reference.md"


def test_committed_reference_matches_the_schema():
    fresh = scenario_reference()
    assert DOC.read_text(encoding="utf-8") == fresh, (
        "docs/scenario-reference.md is out of date: regenerate it with "
        "`python -m seasim.scenario.reference > docs/scenario-reference.md`")


def test_reference_names_every_key_force_and_shipped_database():
    text = scenario_reference()
    for fields in (tables.SHIP, tables.SEA, tables.SYSTEM, tables.RUN, tables.OUTPUTS, *tables.FORCE_TABLES.values()):
        for key in fields:
            assert f"| `{key}` |" in text, key
    for name in tables.FORCE_NAMES:
        assert f"| `{name}` |" in text and f"### [forces.{name}]" in text
    for h5 in sorted((REPO / "seasim" / "data" / "bem").glob("*.h5")):
        assert f"| `{h5.name}` |" in text
    assert 'ds.attitude.sel(rotation="roll")' in text and "in rad" in text


def test_units_come_from_the_key_names():
    assert [unit_of(k) for k in ("hs_m", "tp_s", "speed_kn", "heading_deg", "omega_rad_s", "a_tt_kgm2",
                                 "b_tt_kgm2_s", "max_rate_Nm_s", "c_tt_Nm", "seed")] == \
        ["m", "s", "knots", "deg", "rad/s", "kg m^2", "kg m^2/s", "N m/s", "N m", "-"]
