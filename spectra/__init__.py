"""spectra: ocean wave spectra, sea states and their seeded realisations.

Knows nothing of ships or of ``seasim``. SI units and radians throughout:
omega in rad/s, S(omega) in m^2 s/rad (one-sided), directions in rad (where the
waves travel TO), depth in m (inf = deep water).
"""

from .design_wave import DESIGN_WAVE_TABLE, design_wave_height
from .dispersion import G_STANDARD, group_velocity, phase_velocity, wave_frequency, wave_number
from .encounter import encounter_frequency
from .errors import SpectrumError, SpectrumWarning
from .grids import GridChoice, RepeatTimes, choose_grid, component_count, repeat_times
from .parametric import (ITTC, T1_OVER_TP_PM, TZ_OVER_TP_PM, Bretschneider, Jonswap,
                         OchiHubble, PiersonMoskowitz)
from .realisation import WaveRealisation, start_ramp
from .realise import GRIDS, realise, realise_ensemble
from .regular import RegularWave
from .scatter import ScatterTable, north_atlantic_scatter
from .seastate import SeaState, WaveSystem
from .spectrum import Spectrum, SpectrumSum
from .spreading import Cos2s, CosN, LongCrested, Spreading
from .table import TableSpectrum
from .wave_group import focused_wave_group
from .welch import RealisedSpectrum, realised_spectrum
from .report import plot_realisation, summarise_realisation

__all__ = [
    "Bretschneider", "Cos2s", "CosN", "DESIGN_WAVE_TABLE", "GRIDS", "G_STANDARD", "ITTC",
    "Jonswap", "LongCrested", "OchiHubble", "PiersonMoskowitz", "RealisedSpectrum",
    "RegularWave", "ScatterTable", "SeaState", "Spectrum", "SpectrumError", "SpectrumSum",
    "SpectrumWarning", "Spreading", "T1_OVER_TP_PM", "TZ_OVER_TP_PM", "TableSpectrum",
    "GridChoice", "RepeatTimes", "choose_grid", "component_count", "repeat_times",
    "WaveRealisation", "WaveSystem", "design_wave_height", "encounter_frequency",
    "focused_wave_group", "group_velocity", "north_atlantic_scatter", "phase_velocity",
    "plot_realisation", "realise", "realise_ensemble", "realised_spectrum", "start_ramp",
    "summarise_realisation", "wave_frequency", "wave_number",
]
