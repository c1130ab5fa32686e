"""Statistics of roll ensembles (parametric roll is non-ergodic).

Works on arrays: the roll of each realisation (rad), sampled at dt (s).
Entry point: :func:`ensemble_statistics`. Building blocks:
:func:`realisation_variance` (autocorrelation-aware variance intervals),
:func:`ergodicity_check`, :func:`pooled_density`, :func:`moments`,
:func:`maxima_distribution`, :func:`exceedance_statistics`,
:func:`rice_upcrossing_rate`, :func:`kaplan_meier` and :func:`first_exceedance`
(survival over records of unequal length, :class:`RecordEnd`),
:func:`realisations_for_mean`, :func:`realisations_for_probability`.
"""

from .distribution import maxima_between_upcrossings, maxima_distribution, moments, pooled_density
from .ensemble import EnsembleStatistics, ensemble_statistics
from .ergodicity import ErgodicityCheck, ergodicity_check, ergodicity_of
from .errors import StatisticsInputError
from .exceedance import (ExceedanceStatistics, exceedance_statistics, kaplan_meier, rice_upcrossing_rate,
                         upcrossing_counts)
from .survival import FirstExceedance, RecordEnd, first_exceedance
from .sample_size import realisations_for_mean, realisations_for_probability
from .variance_confidence import (VarianceEstimate, autocovariance, iid_chi2_variance_interval,
                                  realisation_variance)

__all__ = [
    "EnsembleStatistics", "ErgodicityCheck", "ExceedanceStatistics", "FirstExceedance", "RecordEnd",
    "first_exceedance", "StatisticsInputError", "VarianceEstimate",
    "autocovariance", "ensemble_statistics", "ergodicity_check", "ergodicity_of", "exceedance_statistics",
    "iid_chi2_variance_interval", "kaplan_meier", "maxima_between_upcrossings", "maxima_distribution", "moments",
    "pooled_density", "realisation_variance", "realisations_for_mean", "realisations_for_probability",
    "rice_upcrossing_rate", "upcrossing_counts",
]
