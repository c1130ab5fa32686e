"""``seasim criteria SCENARIO --imo``: level 1, C1 and C2 with its seven terms, text and JSON."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
SCENARIO = ROOT / "scenarios" / "kcs_parametric_roll.toml"


def _criteria(*args):
    return subprocess.run([sys.executable, "-m", "seasim", "criteria", str(SCENARIO), "--imo", "--c2-fast",
                           "--speed-kn", "24", *args], capture_output=True, text=True, cwd=ROOT, timeout=600)


def test_imo_json_has_c2_with_seven_terms():
    r = _criteria("--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)["imo"]
    c2 = d["level2_second_check"]
    assert [t["label"] for t in c2["terms"]] == ["C2h(K=1 V_S)", "C2h(K=0.866 V_S)", "C2h(K=0.5 V_S)", "C2h(0)",
                                                "C2f(K=1 V_S)", "C2f(K=0.866 V_S)", "C2f(K=0.5 V_S)"]
    assert c2["c2"] == pytest.approx(sum(t["value"] for t in c2["terms"]) / 7)
    for t in c2["terms"]:
        assert t["n_exceeding"] == len(t["exceeding"]) and t["occurrence_simulated"] == pytest.approx(100000)
    assert c2["vulnerable"] == (c2["c2"] > 0.025)
    assert d["level1"]["vulnerable"] is True and "level2_first_check" in d
    assert "C2:" in r.stderr          # progress


def test_imo_text_report_and_bad_bilge_keel():
    r = _criteria()
    assert r.returncode == 0, r.stderr
    assert "level 2 second check C2" in r.stdout and "C2h(0)" in r.stdout and "IMO VERDICT" in r.stdout
    # T_phi is the natural roll period (I44 + A44(omega_n)), the IS Code T_r printed beside it
    assert "the natural roll period" in r.stdout and "IS Code formula T_r" in r.stdout
    bad = _criteria("--bilge-keel-length", "-3")
    assert bad.returncode != 0 and "--bilge-keel-length" in bad.stderr
