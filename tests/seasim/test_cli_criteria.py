"""``seasim criteria`` through seasim.cli.main: JSON content, errors, plot."""

import json

import pytest

import seasim.cli as cli


@pytest.fixture(autouse=True)
def only_criteria_command(monkeypatch):
    # Isolate from the other commands: only this module is registered.
    monkeypatch.setattr(cli, "_COMMAND_MODULES", ["seasim.cli.criteria"])


C11 = ["criteria", "--gm-calm", "2.47", "--gm-min", "0.758", "--gm-max", "7.59", "--beam", "40",
       "--length", "262", "--speed-kn", "30", "--wave-height", "13.1"]


def test_json_quick_mode(capsys):
    assert cli.main(C11 + ["--json", "--abs"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["susceptible"] is True and d["mean_gm"] == "waves"
    c = d["checks"][0]["mathieu"]
    assert round(c["p"], 2) == 0.25 and round(c["q"], 2) == 0.20
    assert d["speed_choice"]["check_speed_kn"] == pytest.approx(25.72, abs=0.01)
    assert d["checks"][0]["threshold_exact"]["value"] > c["delta_bar"]


def test_text_report_and_calm_mean(capsys):
    assert cli.main(C11 + ["--mean-gm", "calm", "--roll-period", "20.33"]) == 0
    out = capsys.readouterr().out
    assert "mean_gm = calm" in out and "VERDICT" in out and "given roll period" in out


def test_plot(tmp_path, capsys):
    assert cli.main(C11 + ["--json", "--plot", str(tmp_path)]) == 0
    d = json.loads(capsys.readouterr().out)
    assert (tmp_path / "ince_strutt.png").stat().st_size > 10_000
    assert d["plot"].endswith("ince_strutt.png")


def test_scenario_is_not_yet_supported(capsys):
    assert cli.main(["criteria", "ship.toml"]) == 2
    err = capsys.readouterr().err
    assert "stability module" in err and "--gm-calm" in err


def test_missing_quick_mode_values(capsys):
    assert cli.main(["criteria", "--gm-calm", "2.0"]) == 2
    err = capsys.readouterr().err
    assert "--gm-min" in err and "--speed-kn" in err


def test_bad_value_is_reported(capsys):
    assert cli.main(C11[:4] + ["1.0"] + C11[5:6] + ["0.5"] + C11[7:]) == 2   # gm_max < gm_min
    assert "gm_max" in capsys.readouterr().err


def test_negative_speed_names_the_flag(capsys):
    assert cli.main(C11[:12] + ["-3"] + C11[13:]) == 2
    assert "--speed-kn" in capsys.readouterr().err
