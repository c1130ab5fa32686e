"""``seasim decay analyze`` through seasim.cli.main (the command module registered on its own)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

import seasim.cli
from seasim.decay import analyze_roll_decay, read_decay_csv

DATA = Path(__file__).resolve().parents[2] / "data" / "kvlcc2-roll-decay" / "model_test_21337.csv"


@pytest.fixture(autouse=True)
def only_decay_command(monkeypatch):
    # register this command alone, isolated from the other commands
    monkeypatch.setattr(seasim.cli, "_COMMAND_MODULES", ["seasim.cli.decay"])


def test_analyze_json_equals_the_library_and_scales_the_period(capsys, tmp_path):
    rc = seasim.cli.main(["decay", "analyze", str(DATA), "--scale", "68", "--json", "--plot", str(tmp_path)])
    assert rc == 0
    out = json.loads(capsys.readouterr().out)
    t, phi = read_decay_csv(DATA)
    lib = analyze_roll_decay(t, phi)
    assert out["natural_period"] == lib.natural_period and out["zeta"] == lib.zeta and out["p2"] == lib.p2
    # Froude: T_full = T_model sqrt(68)
    assert out["full_scale"]["natural_period_full_scale_s"] == pytest.approx(lib.natural_period * math.sqrt(68.0),
                                                                             rel=1e-14)
    for p in out["plots"]:
        assert Path(p).stat().st_size > 10_000  # a real PNG with axes and data


def test_analyze_text_report_and_degree_input(capsys, tmp_path):
    t, phi = read_decay_csv(DATA)
    csv = tmp_path / "deg.csv"
    np.savetxt(csv, np.column_stack([t, np.degrees(phi)]), delimiter=",", header="t,roll_deg", comments="")
    rc = seasim.cli.main(["decay", "analyze", str(csv), "--time-column", "t", "--roll-column", "roll_deg",
                          "--units", "deg"])
    assert rc == 0
    text = capsys.readouterr().out
    lib = analyze_roll_decay(t, phi)
    assert f"{lib.natural_period:.5g} s" in text and "zeta" in text and "p2" in text


def test_bad_column_is_a_clear_error(capsys):
    rc = seasim.cli.main(["decay", "analyze", str(DATA), "--roll-column", "roll"])
    assert rc == 2
    err = capsys.readouterr().err
    assert "roll_column" in err and "'roll'" in err and "--roll-column" in err


def test_decay_without_mode_prints_help(capsys):
    assert seasim.cli.main(["decay"]) == 1
    assert "analyze" in capsys.readouterr().out
