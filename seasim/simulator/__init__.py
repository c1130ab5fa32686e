"""The 6-DOF time-domain simulator (the LAMP-2 role): assemble, run, record.

    from seasim.simulator import build_simulation, run_simulation
    sim = build_simulation(ship, realisation, dofs=("heave", "roll", "pitch"), speed=U,
                           heading=math.pi, dt=0.05, duration=600.0, initial_roll=0.035)
    result = run_simulation(sim)            # result.to_dataset(), seasim.results.write_result

Formulation (physics.md section 7; Perez & Fossen's seakeeping frame):

* state: G in the earth frame, Z-Y-X Euler angles, body-axis velocities of G, extra
  states of force models (``seasim.kernels.rigid_body``);
* Newton-Euler about G in body axes, (M_RB + A_inf) nu' + C_RB(nu) nu = sum of forces;
  A_inf on the left-hand side; the U-dependent added-mass and damping terms (STF's, from
  the zero-speed memory) are in the radiation force models, the Coriolis terms of A_inf
  quadratic in the perturbation velocities are dropped (``seasim.radiation.forward_speed``);
* hydrostatics + Froude-Krylov: the nonlinear pressure integral on the instantaneous
  wetted hull at the true pose, rotated into body axes; gravity is the weight at G; no
  linear stiffness matrix anywhere;
* radiation (state space or convolution) acts on the perturbation velocities
  nu - (U, 0, 0, 0, 0, 0) with the zero-speed memory plus its forward-speed terms;
  diffraction per component at its encounter frequency, from Capytaine's forward-speed
  coefficients where the database has them, else the zero-speed ones at |omega_e|;
* fixed DOFs hold their body-axis velocity (surge at U) with zero acceleration;
* classic RK4 at a fixed step, all forces at every stage, the whole loop compiled and
  generated once per combination of force models (``seasim.kernels.integrator``);
* a dt beyond RK4's reach for the fastest mode (radiation poles, natural frequencies
  with added mass, encounter frequency) is refused before the run
  (``seasim.simulator.time_step``);
* events (capsize, pitch near 90 deg, numerical divergence: a non-finite state or a
  runaway step) end a run with a reason and a message; deck-edge immersion is a flag
  (``seasim.simulator.deck_edge``).

Reduced models: any subset of DOFs (e.g. 3-DOF heave-roll-pitch) from the same code;
1-DOF roll with a GZ(phi, x_crest) table (``seasim.simulator.roll_gz_model``).
"""

from seasim.simulator.model import (
    DEFAULT_FORCES,
    DOF_NAMES,
    Simulation,
    SimulationSetupError,
    TimeStepWarning,
    body_origin_pose,
    build_simulation,
    equilibrium_state,
    ship_context,
)
from seasim.simulator.roll_gz_model import RollRecord, simulate_roll_gz, simulate_roll_in_waves
from seasim.simulator.run import SimulationResult, run_simulation
from seasim.simulator.summary import roll_summary
from seasim.simulator.time_step import TimeStepError, largest_safe_dt

__all__ = ["DEFAULT_FORCES", "DOF_NAMES", "RollRecord", "Simulation", "SimulationResult", "SimulationSetupError",
           "TimeStepError", "TimeStepWarning", "body_origin_pose", "largest_safe_dt", "build_simulation", "equilibrium_state", "roll_summary",
           "run_simulation", "ship_context", "simulate_roll_gz", "simulate_roll_in_waves"]
