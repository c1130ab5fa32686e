"""Wall time of a first run's compilation: the force kernels (while the simulation is built)
and the time loop (the first chunk), against a second, cached run.

    SEASIM_CACHE_DIR=$(mktemp -d) NUMBA_CACHE_DIR=$(mktemp -d) python tools/first_run_compile_time.py

Fresh cache folders make it a first run; the box barge in calm water with the default
forces (3 DOF), so the time is compilation, not simulation.
"""

import time

t0 = time.perf_counter()
from seasim.scenario.model import ShipSpec  # noqa: E402
from seasim.ship import ship_from_spec  # noqa: E402
from seasim.simulator import build_simulation, run_simulation  # noqa: E402

ship = ship_from_spec(ShipSpec(hull="box", resolution="1k", loading="even-keel"))
t1 = time.perf_counter()
sim = build_simulation(ship, None, dofs=("heave", "roll", "pitch"), dt=0.05, duration=0.05)
t2 = time.perf_counter()
run_simulation(sim)
t3 = time.perf_counter()
run_simulation(sim)
t4 = time.perf_counter()
print(f"import + ship {t1 - t0:.1f} s; build (equilibrium, force kernels) {t2 - t1:.1f} s; "
      f"first run (time-loop compile) {t3 - t2:.1f} s; second run {t4 - t3:.2f} s")
