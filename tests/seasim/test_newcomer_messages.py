"""Messages, tables and figures a new user reads: each says what it is, in the user's terms."""

import math
import tomllib
import warnings
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402
import xarray as xr  # noqa: E402

from seasim.cli import main  # noqa: E402
from seasim.scenario import load_scenario  # noqa: E402
from seasim.scenario.build import realisation_of  # noqa: E402

REPO = Path(__file__).resolve().parents[2]
S175 = REPO / "scenarios" / "s175_sea_and_swell.toml"


def _s175_with_450_components(tmp_path) -> Path:
    """The shipped S-175 scenario with a fixed [sea] components = 450 (per wave system), the
    case the repeat-period warning is about (without the key the count follows the run)."""
    text = S175.read_text().replace("[sea]\n", "[sea]\ncomponents = 450\nfrequency_grid = \"random-perturbed\"\n", 1)
    path = tmp_path / "s175_450.toml"
    path.write_text(text)
    return path


def test_repeat_period_warning_names_the_key_and_the_effective_duration(tmp_path):
    scn = load_scenario(_s175_with_450_components(tmp_path))
    with pytest.warns(UserWarning) as rec:
        realisation_of(scn, duration=1200.0)
    text = " ".join(str(w.message) for w in rec)
    assert "[sea] components" in text and "n_components" not in text
    assert "duration = 1200 s" in text and f"duration = {scn.run.duration:g} s" not in text
    # without the key, the count follows the run: the shipped scenario's record does not
    # repeat within its own duration, at any --duration
    shipped = load_scenario(S175)
    for duration in (None, 1200.0):
        with pytest.warns(UserWarning) as rec:     # it says why it took the random-perturbed grid
            realisation_of(shipped, duration=duration)
        assert all("REPEATS" not in str(w.message) and "raise" not in str(w.message) for w in rec)


def test_cli_warnings_print_the_message_only_and_waves_keys_carry_units(capsys, tmp_path):
    assert main(["waves", str(_s175_with_450_components(tmp_path)), "--duration", "1200"]) == 0
    out, err = capsys.readouterr()
    assert "seasim: warning:" in err and "[sea] components" in err
    assert ".py:" not in err and "warn(" not in err          # no Python source line
    rows = {line.split()[0]: line.split()[1:] for line in out.splitlines() if line.strip()}
    assert rows["target_tp"][1] == "s" and rows["repeat_period"][1] == "s" and rows["realised_hs"][1] == "m"
    assert rows["omega_min"][1] == "rad/s"
    # 900 in all: 450 per wave system x 2 systems, as the scenario says
    assert rows["n_components"][0] == "900" and rows["components_per_system"][0] == "450"
    assert rows["wave_systems"][0] == "2"


def test_stability_gz_table_columns_line_up(capsys):
    args = ["stability", str(REPO / "scenarios" / "dtc_head_seas.toml"), "--crests", "3", "--max-heel-deg", "10"]
    assert main(args) == 0
    lines = capsys.readouterr().out.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("GZ curve"))
    table = [line for line in lines[start:] if line.strip()][:5]
    assert len(table) == 5 and len({len(line) for line in table}) == 1, table


def test_quick_criteria_names_the_flag_and_plot_help_the_real_file(capsys):
    # GM 3 m: V_pr (23 kn) above the 5 kn service speed, so a second check at the resonant wave
    quick = ["criteria", "--gm-calm", "3.0", "--gm-min", "2.0", "--gm-max", "4.0", "--length", "230",
             "--speed-kn", "5", "--beam", "32.2"]
    assert main(quick) == 0
    out = capsys.readouterr().out
    assert "--gm-min-second/--gm-max-second" in out
    with pytest.raises(SystemExit):
        main(["criteria", "--help"])
    assert "ince_strutt_<hull>.png" in capsys.readouterr().out.replace("\n", " ").replace("  ", " ")


def test_licence_is_an_spdx_string():
    with (REPO / "pyproject.toml").open("rb") as fh:
        project = tomllib.load(fh)
    assert project["project"]["license"] == "GPL-3.0-or-later"
    assert any(r.startswith("setuptools>=77") for r in project["build-system"]["requires"])


def test_ince_strutt_shading_is_the_damping_to_suppress_and_draws_the_ships_damping(tmp_path):
    from seasim.criteria.ince_strutt import (_damping_clusters, damping_to_suppress, ince_strutt_grid,
                                             plot_ince_strutt)

    grid = ince_strutt_grid(n_p=60, n_q=30, n_steps=100)
    need = damping_to_suppress(grid)
    for d in (0.0, 0.02, 0.05):
        np.testing.assert_array_equal(need > d, grid.growth_region(d))
    assert _damping_clusters([0.0143, 0.0144, 0.043]) == [[0.0143, 0.0144], [0.043]]
    points = [(0.25, 0.34, "first check", 0.0143, True), (0.25, 0.34, "second check", 0.0144, True),
              (0.75, 0.08, "far off", 0.043, False)]
    fig = plot_ince_strutt(points, grid=grid, path=tmp_path / "is.png", verdict="ABS: SUSCEPTIBLE")
    ax, bar = fig.axes[0], fig.axes[1]
    assert "suppress" in bar.get_ylabel()
    texts = [t.get_text() for t in ax.texts]
    assert not any(t.startswith("δ̄=") for t in texts)                  # no contour labels to overlap
    assert any("first check & second check: roll grows" in t for t in texts)
    assert any("far off: roll decays" in t for t in texts)
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert any("ship's damping δ̄ = 0.0143-0.0144" in t for t in labels)
    fig.canvas.draw()
    assert ax.get_legend().get_window_extent().y1 < ax.get_window_extent().y0   # below the axes
    assert "SUSCEPTIBLE" in ax.get_title() and (tmp_path / "is.png").stat().st_size > 10_000


def test_run_motions_heave_is_about_the_equilibrium(tmp_path):
    from seasim.results.plots import motion_series, plot_motions

    t = np.linspace(0.0, 10.0, 101)
    pos = np.zeros((t.size, 3))
    pos[:, 2] = 3.5 + 0.4 * np.sin(t)
    att = np.zeros((t.size, 3))
    att[:, 0] = math.radians(25.0) * np.sin(0.5 * t)
    ds = xr.Dataset({"position": (("time", "axis"), pos), "attitude": (("time", "rotation"), att),
                     "wave_elevation_at_cg": (("time",), np.cos(t))},
                    coords={"time": t, "axis": ["x", "y", "z"], "rotation": ["roll", "pitch", "yaw"]})
    m = motion_series(ds)
    assert m["z_equilibrium"] == 3.5 and m["heave"][0] == 0.0
    np.testing.assert_allclose(m["heave"], 0.4 * np.sin(t), atol=1e-12)
    assert m["roll_deg"].max() == pytest.approx(25.0, rel=1e-3)
    assert plot_motions(ds, tmp_path / "m.png").stat().st_size > 10_000


def test_s175_source_note_states_the_mesh_km_and_gm_it_gives():
    """The S-175 'ittc' note says why GM is 1.017 m and not the quoted 0.98 m: the numbers it
    states are the mesh's own (KM at T = 9.5 m per resolution, GM on the 3k mesh)."""
    import re

    from hulls.library import load_hull
    from hulls.particulars import particulars

    source = load_hull("s175", "3k").loading["ittc"].source
    stated = {r: float(v) for r, v in re.findall(r"(\d+k) (\d+\.\d+)", source)}
    assert set(stated) == {"1k", "3k", "10k"}
    for res, km in stated.items():
        mesh_km = particulars(load_hull("s175", res).mesh, draft=9.5, lpp=175.0, z_keel=0.0).km_t
        assert mesh_km == pytest.approx(km, abs=5e-4), res
    lc = load_hull("s175", "3k").loading["ittc"]
    assert lc.kg == 9.52 and lc.gm_published == 0.98
    gm = stated["3k"] - lc.kg
    assert f"GM = {gm:.3f} m on the 3k mesh" in source
    assert f"set kg_m = {stated['3k'] - 0.98:.3f}" in source
