"""Bad force settings raise a ValueError subclass naming the key, the value and the fix."""

import math

import numpy as np
import pytest

from seasim.forces import ForceSettingError
from seasim.simulator import build_simulation, run_simulation
from seasim.simulator.model import SimulationSetupError

FK = ("hydrostatics_froude_krylov", "gravity")


@pytest.mark.parametrize("force, settings, match", [
    ("roll_damping", {"model": "magic"}, "model: got 'magic'"),
    ("roll_damping", {"model": "polynomial", "zeta": 0.1}, r"unknown key\(s\) \['zeta'\]"),
    ("roll_damping", {"model": "polynomial", "b1_Nms": -1.0}, "b1_Nms: got -1.0"),
    ("autopilot", {"max_rate_Nm_s": 0.0}, "max_rate_Nm_s: got 0.0"),
    ("speed_controller", {"time_constant_s": "fast"}, "time_constant_s: got 'fast'"),
    ("anti_roll_tank", {"a_tt_kgm2": 1.0, "c_tt_Nm": 1.0, "a_tp_kgm2": 1e12, "c_tp_Nm": 0.0}, "positive definite"),
    ("radiation_convolution", {"kernel": np.zeros((5, 3, 3)), "kernel_dt": 0.1}, r"kernel: got shape \(5, 3, 3\)"),
    ("diffraction", {"omega": [1.0], "heading": [0.0]}, r"missing \['coefficients'\]"),
])
def test_bad_settings_are_named(box_ship, force, settings, match):
    with pytest.raises(ForceSettingError, match=match):
        build_simulation(box_ship, None, forces=FK + (force,), force_settings={force: settings}, duration=1.0)


def test_unstable_state_space_is_rejected(box_ship):
    A = np.zeros((6, 6, 1, 1)); B = np.zeros((6, 6, 1, 1)); C = np.zeros((6, 6, 1, 1))
    A[2, 2, 0, 0], B[2, 2, 0, 0], C[2, 2, 0, 0] = 0.1, 1.0, 1.0
    with pytest.raises(ForceSettingError, match=r"A\[2,2\]: eigenvalues"):
        build_simulation(box_ship, None, forces=FK + ("radiation_state_space",),
                         force_settings={"radiation_state_space": {"A": A, "B": B, "C": C}}, duration=1.0)


def test_setup_errors_name_the_field(box_ship):
    with pytest.raises(SimulationSetupError, match="dofs: got \\['rol'\\]"):
        build_simulation(box_ship, None, dofs=("rol",), duration=1.0)
    with pytest.raises(SimulationSetupError, match="dt: got -0.1"):
        build_simulation(box_ship, None, dt=-0.1, duration=1.0)
    with pytest.raises(SimulationSetupError, match="settings for \\['autopilot'\\]"):
        build_simulation(box_ship, None, force_settings={"autopilot": {}}, duration=1.0)


def test_capsize_ends_the_run_with_a_reason_and_keeps_the_record(box_ship):
    sim = build_simulation(box_ship, None, dofs=("heave", "roll", "pitch"), dt=0.05, duration=30.0,
                           initial_roll=math.radians(10.0), roll_limit=math.radians(9.0),
                           force_settings={"roll_damping": {"model": "polynomial"}})
    res = run_simulation(sim)
    # released beyond the limit: the first step ends the run, and that state is the last record
    assert res.event == "capsize" and res.steps_done == 1
    assert abs(res.roll[-1]) > math.radians(9.0)
    assert res.event_time == pytest.approx(res.time[-1])
    ds = res.to_dataset()
    assert ds.attrs["event"] == "capsize"
    # released inside the limit, undamped, it swings back to 8 deg and never passes 9 deg
    sim.roll_limit = math.radians(9.0)
    sim.initial_state[3] = math.radians(8.0)
    assert run_simulation(sim).event == "completed"


def test_ikeda_og_is_draft_minus_kg(kcs_ship):
    """OG = d - KG, positive downwards (Kawahara et al.): the KCS design condition has G
    above the waterline (KG 14.3 m > d 10.8 m), OG/d = -0.33, inside (-1.5, 0.2)."""
    from seasim.damping.ikeda import ikeda_simplified_roll_damping

    sim = build_simulation(kcs_ship, None, force_settings={"roll_damping": {"model": "ikeda",
                                                                            "roll_amplitude_deg": 5.0}},
                           duration=1.0)
    rd = sim.settings["force_settings"]["roll_damping"]
    h = kcs_ship.hydrostatics
    og = h.draft - kcs_ship.kg
    assert og / h.draft == pytest.approx(-0.33, abs=0.02)
    direct = ikeda_simplified_roll_damping(length=h.lpp, beam=h.beam, draft=h.draft, block_coefficient=h.cb,
                                           midship_coefficient=h.cm, og=og, roll_frequency=rd["roll_frequency_rad_s"],
                                           roll_amplitude=math.radians(5.0), density=1025.0, gravity=9.80665)
    assert rd["b1_Nms"] == pytest.approx(direct.coefficients()[0], rel=1e-12)
    assert rd["b2_Nms2"] == pytest.approx(direct.coefficients()[1], rel=1e-12)


def test_ikeda_outside_its_range_raises_unless_told_to_warn(kcs_ship):
    from seasim.damping.ikeda import IkedaRangeWarning

    # bilge keels of 0.6 L are outside the method's l_BK/L range 0.05-0.4
    settings = {"model": "ikeda", "roll_amplitude_deg": 5.0, "bilge_keel_length_m": 0.6 * 230.0,
                "bilge_keel_breadth_m": 0.4}
    with pytest.raises(ValueError, match="bilge_keel_length/length"):
        build_simulation(kcs_ship, None, force_settings={"roll_damping": settings}, duration=1.0)
    with pytest.warns(IkedaRangeWarning):
        sim = build_simulation(kcs_ship, None, force_settings={"roll_damping": {**settings, "out_of_range": "warn"}},
                               duration=1.0)
    rd = sim.settings["force_settings"]["roll_damping"]
    assert rd["b1_Nms"] > 0 and rd["b2_Nms2"] > 0


def test_unknown_quadrature_is_named(box_ship):
    with pytest.raises(ForceSettingError, match="quadrature: got 'nodes'.*edge_midpoints"):
        build_simulation(box_ship, None, forces=FK, duration=1.0,
                         force_settings={"hydrostatics_froude_krylov": {"quadrature": "nodes"}})


def test_vertex_quadrature_run_follows_the_edge_midpoint_run(kcs_ship):
    """KCS (1k) in a regular head wave lambda = L, H = 4 m, 3-DOF for 40 s: the vertex
    quadrature's heave and pitch stay within 3 % of the motion range of the edge-midpoint
    run (measured 1.6 % and 1.1 % on this coarse mesh: the O(h^2) pressure interpolation)."""
    import spectra
    wave = spectra.RegularWave(4.0, length=230.0, direction=math.pi).realisation(ramp_duration=10.0)
    runs = {}
    for quad in ("edge_midpoints", "vertices"):
        sim = build_simulation(kcs_ship, wave, forces=FK + ("roll_damping",), dofs=("heave", "roll", "pitch"),
                               dt=0.05, duration=40.0, initial_roll=math.radians(2.0),
                               force_settings={"hydrostatics_froude_krylov": {"quadrature": quad}})
        runs[quad] = run_simulation(sim)
    a, b = runs["edge_midpoints"], runs["vertices"]
    for name in ("z", "pitch"):
        i = a.state_names.index(name)
        xa, xb = a.states[:, i], b.states[:, i]
        assert np.max(np.abs(xb - xa)) < 0.03 * np.ptp(xa)
