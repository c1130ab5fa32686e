"""The ensemble's progress bar counts the time steps of every running realisation."""

import io

from seasim.ensemble import run_ensemble
from seasim.ensemble.progress import StepProgress, report_steps


def test_bar_sums_the_steps_reported_by_running_workers(monkeypatch):
    bar = StepProgress(3, 100)
    try:
        report_steps(bar.directory, 0, 0, 40)
        report_steps(bar.directory, 0, 1, 25)
        bar.poll()
        assert bar._bar.n == 65 and bar._bar.total == 300
        bar.finished(0, 0)  # a finished realisation counts whole (a capsize ends early)
        report_steps(bar.directory, 0, 1, 70)
        bar.poll()
        assert bar._bar.n == 170
    finally:
        directory = bar.directory
        bar.close()
    import os
    assert not os.path.exists(directory)


def test_a_run_shows_steps_and_time_left(box_scenario, tmp_path, monkeypatch):
    err = io.StringIO()
    import tqdm

    real = tqdm.tqdm
    monkeypatch.setattr(tqdm, "tqdm", lambda *a, **k: real(*a, **(k | {"file": err, "mininterval": 0})))
    run_ensemble(box_scenario, n_realisations=2, output=tmp_path / "e.h5", workers=1, progress=True)
    text = err.getvalue()
    assert "step" in text and "ensemble 2/2 realisations" in text and "<" in text  # tqdm's elapsed<left
    assert "200/200" in text  # 2 x 100 steps of 0.2 s in 20 s
    assert not list(tmp_path.glob("*.lock"))
