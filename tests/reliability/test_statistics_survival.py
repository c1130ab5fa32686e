"""Capsized (short) realisations: statistics use every record whole, exceedance is a survival estimate.

The synthetic ensemble reproduces the reported case: four realisations of 120 s at dt 0.1 s,
three capsize (at 41, 60 and 80 s). Cutting every record to the shortest (41 s) sees only
two exceedances of 20 deg (at 30 and 38 s) and says P(ever exceeded) = 0.5, although every
realisation exceeded 20 deg (three capsized, realisation 1 passed 20 deg at 49 s).
"""

import json
import math

import numpy as np
import pytest
from scipy import stats as sps

import seasim.cli as cli
from seasim.statistics import ensemble_statistics, exceedance_statistics
from seasim.statistics.ensemble_file import read_roll_ensemble, write_roll_ensemble
from seasim.statistics.survival import RecordEnd, first_exceedance, kaplan_meier

DT = 0.1
T_ROLL = 25.0  # s, roll period of the synthetic records


def roll_record(duration, first_over_s, capsize_at=None, seed=0):
    """A roll record of ``duration`` s: 8 deg roll until the first peak after ``first_over_s``,
    22 deg after it (|roll| first exceeds 20 deg at that peak), then up to 25 deg at a capsize."""
    rng = np.random.default_rng(seed)
    t = np.arange(int(round(duration / DT)) + 1) * DT
    amp = np.where(t < first_over_s, 8.0, 22.0) + 0.3 * rng.standard_normal(t.size)
    x = np.radians(amp * np.sin(2 * np.pi * t / T_ROLL + 0.3 * seed))
    if capsize_at is not None:
        x[-1] = np.radians(25.0)
    return t, x


@pytest.fixture
def capsizing_file(tmp_path):
    cases = [  # (duration, first time of |roll| > 20 deg wanted after, end event)
        (41.0, 38.0, "capsize"),
        (120.0, 49.0, "completed"),
        (60.0, 30.0, "capsize"),
        (80.0, 200.0, "capsize"),  # its record never shows |roll| > 20 deg (as with record_every > 1)
    ]
    times, rolls, events = [], [], []
    for k, (dur, over, event) in enumerate(cases):
        t, x = roll_record(dur, over, capsize_at=dur if event == "capsize" and k != 3 else None, seed=k)
        times.append(t)
        rolls.append(x)
        events.append((event, float(t[-1])))
    path = tmp_path / "capsizing.h5"
    write_roll_ensemble(path, times, rolls, events=events, base_seed=1,
                        scenario={"sea": {"ramp_s": 0.0}, "run": {"initial_roll_deg": 0.0}})
    return path, rolls, events


def first_over(x, a=math.radians(20.0)):
    over = np.abs(x) > a
    return np.argmax(over) * DT if over.any() else math.nan


def test_records_are_read_whole_with_their_end_events(capsizing_file):
    path, rolls, events = capsizing_file
    ens = read_roll_ensemble(path)
    assert [r.size for r in ens.records] == [r.size for r in rolls]
    assert [(e.event, e.time_s) for e in ens.ends] == events
    assert ens.ended_early() == [("0", "capsize", 41.0), ("2", "capsize", 60.0), ("3", "capsize", 80.0)]


def test_cut_to_shortest_underestimates_and_survival_does_not(capsizing_file):
    path, rolls, _ = capsizing_file
    ens = read_roll_ensemble(path)
    shortest = min(r.size for r in rolls)
    cut = np.mean([np.any(np.abs(r[:shortest]) > math.radians(20.0)) for r in rolls])
    assert cut == 0.5  # what the old reader's cut gave
    s = ensemble_statistics(ens.records, ens.dt, ends=ens.ends, threshold=math.radians(20.0))
    x = s.exceedance
    assert x.probability_ever_exceeded == 1.0 and x.ever_exceeded.all()
    # no realisation is censored before D = 120 s: the exact binomial interval of 4/4
    ci = sps.binomtest(4, 4).proportion_ci(0.95, method="exact")
    assert x.probability_ever_exceeded_interval == pytest.approx((ci.low, ci.high))
    assert "Clopper-Pearson" in x.probability_ever_exceeded_method
    # first exceedance: in-record where it happens, else the capsize time (realisation 3)
    expected = [first_over(r) for r in rolls]
    expected[3] = 80.0
    np.testing.assert_allclose(x.first_exceedance_time_s, expected)
    assert x.exceeded_by_end_event.tolist() == [False, False, False, True]
    assert 49.0 <= x.first_exceedance_time_s[1] <= 49.0 + T_ROLL / 2


def test_variance_uses_each_record_at_its_own_length(capsizing_file):
    path, rolls, _ = capsizing_file
    ens = read_roll_ensemble(path)
    s = ensemble_statistics(ens.records, ens.dt, ends=ens.ends, discard=10.0)
    n0 = int(round(10.0 / DT))
    for k, r in enumerate(rolls):
        assert s.variance.n_samples[k] == r.size - n0
        assert s.variance.variance[k] == pytest.approx(np.var(r[n0:], ddof=1), rel=1e-12)
    d = s.to_dict()
    assert d["record_length_s"] == pytest.approx([(r.size - n0) * DT for r in rolls])
    assert [row["event"] for row in d["ended_early"]] == ["capsize"] * 3
    json.dumps(d, allow_nan=False)


def test_censoring_before_the_end_uses_kaplan_meier_with_greenwood():
    """A record stopped early by a non-capsize event (pitch_limit) is censored, not a failure."""
    t_first = np.array([10.0, np.nan, np.nan, 30.0, np.nan])
    length = np.array([100.0, 100.0, 20.0, 100.0, 100.0])  # record 2 stopped at 20 s without exceeding
    fe = first_exceedance(t_first, length, np.zeros(5, bool), horizon_s=100.0, confidence=0.95, tolerance_s=0.15)
    # by hand: S = (1 - 1/5) at 10 s, * (1 - 1/3) at 30 s (record 2 left the risk set at 20 s) -> 8/15
    assert 1.0 - fe.probability == pytest.approx(0.8 * 2 / 3)
    assert "Greenwood" in fe.interval_method
    lo, hi = fe.interval
    assert 0.0 < lo < fe.probability < hi < 1.0
    ev, surv = kaplan_meier(fe.time_s, fe.observed)
    np.testing.assert_allclose(ev, [10.0, 30.0])
    np.testing.assert_allclose(surv, [0.8, 0.8 * 2 / 3])


def test_a_capsize_within_the_discarded_transient_still_counts():
    rng = np.random.default_rng(2)
    long = [np.radians(3.0) * rng.standard_normal(1000) for _ in range(3)]
    short = np.radians(3.0) * rng.standard_normal(50)  # capsized at 4.9 s
    ends = [RecordEnd("completed", 99.9)] * 3 + [RecordEnd("capsize", 4.9)]
    s = ensemble_statistics(long + [short], DT, ends=ends, discard=10.0)
    assert s.analysed == (0, 1, 2)
    assert s.exceedance.ever_exceeded.tolist() == [False, False, False, True]
    assert s.exceedance.probability_ever_exceeded == 0.25


def test_exceedance_statistics_of_a_full_length_ensemble_is_unchanged():
    """With every record complete and of one length the survival estimate is the plain fraction."""
    rng = np.random.default_rng(5)
    x = np.radians(10.0) * rng.standard_normal((40, 400))
    s = exceedance_statistics(x, DT, math.radians(25.0))
    assert s.probability_ever_exceeded == np.mean(np.any(np.abs(x) > math.radians(25.0), axis=1))


def test_seasim_stats_prints_the_early_ends_and_the_survival_estimate(capsizing_file, capsys, tmp_path):
    path, _, _ = capsizing_file
    assert cli.main(["stats", str(path), "--plot", str(tmp_path / "plots")]) == 0
    out = capsys.readouterr().out
    assert "3 of 4 ended early: capsize: 0 at 41 s, 2 at 60 s, 3 at 80 s" in out
    assert "P(exceeded in the 120 s analysed) 1 [0.398, 1]" in out
    assert "first 0 s discarded (ramp_s 0 s)" in out
    assert (tmp_path / "plots" / "roll_variance_intervals.png").stat().st_size > 0


@pytest.mark.parametrize("duration, kept", [(1000.0, False), (250.0, True)])
def test_default_discard_is_the_ramp_and_the_initial_heel_transient(tmp_path, capsys, duration, kept):
    t = np.arange(int(duration / 0.5)) * 0.5
    rng = np.random.default_rng(1)
    rolls = [np.radians(5.0) * np.sin(2 * np.pi * t / T_ROLL + p) for p in rng.uniform(0, 6, 3)]
    path = write_roll_ensemble(tmp_path / "e.h5", t, np.array(rolls) + 1e-4 * rng.standard_normal((3, t.size)),
                               scenario={"sea": {"ramp_s": 30.0}, "run": {"initial_roll_deg": 5.0}})
    discard, why = read_roll_ensemble(path).default_discard_s()
    if kept:  # 5 roll periods (125 s) + the ramp would leave less than half of 250 s: the heel is kept
        assert discard == 30.0 and "transient kept" in why
    else:
        assert discard == pytest.approx(30.0 + 5 * T_ROLL, abs=5 * 0.5) and "5 x roll period" in why
    assert cli.main(["stats", str(path)]) == 0
    first = capsys.readouterr().out.splitlines()[0]
    assert f"first {round(discard / 0.5) * 0.5:g} s discarded (ramp_s 30 s + initial-heel (5 deg)" in first
