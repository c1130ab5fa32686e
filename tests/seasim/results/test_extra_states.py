"""Result files hold the radiation models' internal states only when asked."""

from types import SimpleNamespace

import numpy as np

from seasim.results.dataset import recorded_extra_states, result_dataset
from seasim.simulator.model import STATE_NAMES

NAMES = tuple(STATE_NAMES) + tuple(f"radiation_state_space:x{i // 6}{i % 6}_0" for i in range(36)) + (
    "anti_roll_tank:tank_angle_rad", "anti_roll_tank:tank_rate_rad_s")


def _result(n=5):
    states = np.arange(n * len(NAMES), dtype=float).reshape(n, len(NAMES))
    return SimpleNamespace(states=states, loads=np.zeros((n, 1, 6)), force_names=("gravity",), state_names=NAMES,
                           time=np.arange(n) * 0.1, deck_edge_immersion=None, wave_elevation_at_cg=None,
                           simulation=SimpleNamespace(settings={}), event="completed", event_time=None,
                           interrupted=False, deck_edge_immersed=False, steps_done=n, wall_time=1.0)


def test_other_models_states_kept_radiation_states_only_when_asked():
    keep = recorded_extra_states(NAMES)
    assert [NAMES[i] for i in keep] == ["anti_roll_tank:tank_angle_rad", "anti_roll_tank:tank_rate_rad_s"]
    assert recorded_extra_states(NAMES, extra_states=True) == list(range(12, len(NAMES)))


def test_dataset_columns_match_their_names():
    res = _result()
    ds = result_dataset(res)
    assert list(ds["extra"].values) == ["anti_roll_tank:tank_angle_rad", "anti_roll_tank:tank_rate_rad_s"]
    np.testing.assert_array_equal(ds["extra_state"].values, res.states[:, -2:])
    full = result_dataset(res, extra_states=True)
    assert full["extra_state"].shape == (5, len(NAMES) - 12)
    np.testing.assert_array_equal(full["extra_state"].values, res.states[:, 12:])
