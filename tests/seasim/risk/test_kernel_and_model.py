"""The recording kernel variant against the level-2 roll kernel, and the model's restarts."""

import math

import numpy as np
import pytest

from seasim.criteria.imo.second_check_kernel import roll_in_effective_wave
from seasim.kernels.roll_excited_effective_wave import roll_excited_effective_wave
from seasim.risk.errors import RiskInputError
from seasim.risk.roll_model import RollModel, restart_max_roll, simulate_record


def test_variant_without_excitation_is_the_level2_kernel():
    m = RollModel(hs=4.0, tz=10.0)
    k = m.kernel_arguments(3)
    n = 3000
    mx_ref, t_ref, _, _ = roll_in_effective_wave(k["amp_c"], k["amp_s"], k["omega_e"], k["phase"], m.dt, n,
                                                 math.radians(5.0), 0.0, k["lin"], k["quad"], k["stiffness"],
                                                 k["heel_step"], k["amp_step"], m.length, k["table"], 10.0)
    phi = np.empty(n + 1)
    rate = np.empty(n + 1)
    done, mx, why = roll_excited_effective_wave(k["amp_c"], k["amp_s"], np.zeros_like(k["exc"]), k["omega_e"],
                                                k["phase"], m.dt, n, math.radians(5.0), 0.0, k["lin"], k["quad"],
                                                k["stiffness"], k["heel_step"], k["amp_step"], m.length, k["table"],
                                                10.0, -1.0, phi, rate)
    assert t_ref == -1.0 and done == n and why == 0
    assert mx == pytest.approx(mx_ref, rel=1e-12)
    assert np.max(np.abs(phi)) == pytest.approx(mx_ref, rel=1e-12)


def test_restart_continues_the_realisation():
    # restarting from the recorded state at a sample reproduces the record (same wave, same state)
    m = RollModel(hs=4.0, tz=10.0, record_s=600.0)
    rec = simulate_record(m, 2)
    args = m.kernel_arguments(2)
    k0 = 400
    t = rec.t0_s + k0 * m.dt
    mx = restart_max_roll(m, args, t, rec.phi[k0], rec.rate[k0], stop_angle=10.0, return_angle=-1.0,
                          max_s=100 * m.dt)
    assert mx == pytest.approx(np.max(np.abs(rec.phi[k0:k0 + 101])), rel=1e-7)


def test_model_input_errors():
    with pytest.raises(RiskInputError, match="dt"):
        RollModel(dt=2.0)
    with pytest.raises(RiskInputError, match="hs"):
        RollModel(hs=-1.0)
