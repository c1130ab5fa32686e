"""`seasim run --rrd --mcap`: the recording and the log come from the saved result."""

import json

from mcap.reader import make_reader

from seasim.cli import main

SCENARIO = """
[ship]
hull = "box"
resolution = "1k"
loading = "even-keel"
[sea]
kind = "regular"
height_m = 2.0
length_m = 100.0
direction_deg = 90.0
[run]
duration_s = 10.0
dt_s = 0.1
dofs = ["heave", "roll", "pitch"]
initial_roll_deg = 2.0
forces = ["hydrostatics_froude_krylov", "gravity", "roll_damping"]  # the box has no database: no radiation
"""


def test_run_writes_rerun_and_mcap(tmp_path, capsys):
    scenario = tmp_path / "box.toml"
    scenario.write_text(SCENARIO)
    rrd, mcap = tmp_path / "box.rrd", tmp_path / "box.mcap"
    code = main(["run", str(scenario), "-o", str(tmp_path / "box.h5"), "--rrd", str(rrd), "--mcap", str(mcap),
                 "--no-progress", "--json"])
    assert code == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["rrd"] == str(rrd) and summary["mcap"] == str(mcap)
    assert rrd.stat().st_size > 1000
    with mcap.open("rb") as fh:
        reader = make_reader(fh)
        topics = {ch.topic for ch in reader.get_summary().channels.values()}
        counts = reader.get_summary().statistics.channel_message_counts
    assert {"/ship/pose", "/ship/motions", "/waves/elevation"} <= topics
    # one pose message per recorded time step: 10 s at 0.1 s plus the initial state
    pose_channel = next(i for i, ch in reader.get_summary().channels.items() if ch.topic == "/ship/pose")
    assert counts[pose_channel] == 101
