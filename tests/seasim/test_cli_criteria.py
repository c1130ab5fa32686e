"""``seasim criteria`` through seasim.cli.main: JSON content, errors, plot."""

import json
from pathlib import Path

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


def test_scenario_mode_is_the_quick_mode_fed_by_the_hull(capsys):
    # Scenario mode computes GM_0 and GM_min/GM_max on each check's wave from the hull, then
    # runs the same ABS criteria as the quick mode. Fed the hull's own numbers (GM triple of
    # both checks, B, L, the scenario's speed, the first check's wave height), the quick mode
    # must give the same Mathieu (p, q), damping, thresholds and verdict for both checks.
    from hulls.library import load_hull

    scenario = Path(__file__).resolve().parents[2] / "scenarios" / "kcs_head_seas.toml"
    assert cli.main(["criteria", str(scenario), "--abs", "--json"]) == 0
    hull_mode = json.loads(capsys.readouterr().out)
    assert hull_mode["service_speed_kn"] == pytest.approx(10.0)       # [run] speed_kn of the scenario
    first, second = (c for c in hull_mode["abs"]["checks"])
    m1, m2 = first["mathieu"], second["mathieu"]
    assert m1["gm_calm"] == pytest.approx(hull_mode["ship"]["km_t_m"] - hull_mode["ship"]["kg_m"], abs=1e-9)
    hull = load_hull("kcs", "3k")
    assert first["wave_length"] == pytest.approx(hull.lpp)             # first check: lambda = L
    quick = ["criteria", "--json", "--abs", "--gm-calm", repr(m1["gm_calm"]),
             "--gm-min", repr(m1["gm_min"]), "--gm-max", repr(m1["gm_max"]),
             "--gm-min-second", repr(m2["gm_min"]), "--gm-max-second", repr(m2["gm_max"]),
             "--beam", repr(hull.beam), "--length", repr(hull.lpp), "--speed-kn", "10",
             "--wave-height", repr(first["wave_height"])]
    assert cli.main(quick) == 0
    quick_mode = json.loads(capsys.readouterr().out)
    assert quick_mode["susceptible"] == hull_mode["abs"]["susceptible"]
    assert len(quick_mode["checks"]) == 2
    for h, q in zip(hull_mode["abs"]["checks"], quick_mode["checks"]):
        assert q["wave_length"] == pytest.approx(h["wave_length"], rel=1e-12)
        for key in ("p", "q", "delta_bar", "omega_e"):
            assert q["mathieu"][key] == pytest.approx(h["mathieu"][key], rel=1e-12), key
        assert q["threshold"] == pytest.approx(h["threshold"], rel=1e-9)
        assert q["susceptible"] == h["susceptible"]


def test_missing_scenario_file_is_a_clear_error(tmp_path, capsys):
    assert cli.main(["criteria", str(tmp_path / "ship.toml")]) == 2
    err = capsys.readouterr().err
    assert "scenario file not found" in err and "ship.toml" in err and "--gm-calm" in err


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
