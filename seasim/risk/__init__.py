"""How often: rates per hour of large roll angles and of capsize, at rates brute force
cannot reach.

One idea per module: :mod:`~seasim.risk.brute` (Poisson rates with exact intervals,
failures at their time), :mod:`~seasim.risk.epot` (envelope peaks over threshold with a
generalized Pareto tail, :mod:`~seasim.risk.gpd`), :mod:`~seasim.risk.split_time`
(upcrossings of an intermediate angle and restarts to the critical roll rate),
:mod:`~seasim.risk.sweep` (long-term rate over a scatter table),
:mod:`~seasim.risk.store` (HDF5, extendable) and :mod:`~seasim.risk.ensemble` (the
brute-force ensemble on workers or Dask). The model they are validated on is the 1-DOF
roll on a GZ surface in an irregular effective wave, :mod:`~seasim.risk.roll_model`.
Each module states its method's assumptions and where it fails; docs/risk.md collects them.
"""

from .brute import PoissonRate, garwood_interval, poisson_rate
from .epot import EpotFit, epot_rates, fit_epot
from .errors import RiskInputError, TailNotParetoError, TooFewEventsError
from .roll_model import RollModel, simulate_record
from .split_time import SplitTime, split_time_rate
from .sweep import SweepResult, sea_state_sweep

__all__ = ["EpotFit", "PoissonRate", "RiskInputError", "RollModel", "SplitTime", "SweepResult", "TailNotParetoError",
           "TooFewEventsError", "epot_rates", "fit_epot", "garwood_interval", "poisson_rate", "sea_state_sweep",
           "simulate_record", "split_time_rate"]
