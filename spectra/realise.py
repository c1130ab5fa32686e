"""Seeded realisations of a sea state as discrete Airy components.

Seeding: the random numbers of wave system j of realisation r of seed s come
from ``numpy.random.Generator(PCG64(SeedSequence([s, r], spawn_key=(j,))))``
(what ``SeedSequence([s, r]).spawn(n)[j]`` returns), so realisation r of seed s
is the same on every machine and does not depend on how many realisations
are drawn. Only ``Generator.random`` (53-bit uniform doubles from the PCG64
bit stream) is used, in this order: N frequency offsets, N phases, N
direction-shuffle keys, then (Rayleigh amplitudes only) N amplitude draws.

Frequency grids (per wave system, N = ``n_components`` components on
[omega_min, omega_max]):

* ``"random-perturbed"``: N equal bins of width d omega; omega_j uniform in
  bin j; a_j = sqrt(2 E_j) with E_j = int_bin S domega (the bin's exact
  energy, so sum a_j^2/2 equals the spectrum's variance in the range).
  Repeat period: 2 pi / d omega (see ``WaveRealisation.repeat_period``).
* ``"equal-energy"``: bins of equal energy E/N (edges at the quantiles of the
  cumulative spectrum); omega_j at the quantile (j + u_j)/N, u_j uniform, so it
  falls in its bin with the spectrum's own density; a_j = sqrt(2 E / N).
  Repeat period: 2 pi N / (omega_max - omega_min), i.e. 2 pi over the mean
  bin width, which for equal-energy bins is also the energy-weighted mean
  width; the few wide tail bins individually resolve sooner (their widths
  are kept in ``WaveRealisation.bin_width``).

* ``"equal-wavenumber"``: N equal bins in wave number between k(omega_min) and
  k(omega_max); k_j at the same seeded fraction u_0 (the first frequency offset) of every
  bin, so the grid stays exactly uniform within a realisation and is shifted at random
  between realisations (ensemble statistics of a response narrower than dk are then
  unbiased); omega_j from the dispersion relation, a_j = sqrt(2 E_j) with E_j the exact
  energy of the bin's frequency range.
  The wave numbers are exactly equally spaced, so the force kernel sums them by phase
  recurrence (``seasim.kernels.wave_runs``: several times faster than the direct sum
  of the other grids).  The frequencies are not equally spaced (omega ~ sqrt(k)), so
  the record repeats only band by band: ``repeat_period`` is that of the band that repeats
  first at a fixed point, 2 pi / (c_g dk) of the longest waves (short-crested: divided by
  the number of directions, each direction's own grid being n_directions dk apart); what a
  moving ship sees is in ``spectra.grids``.  Short-crested systems:
  the directions take the bins in a fixed interleave (bin j gets direction
  perm[j mod n_directions], perm a seeded permutation), and the components are listed
  direction by direction, so that each direction holds its own uniform wavenumber grid
  (spacing n_directions dk) and no two components share a frequency.

Phases are uniform in [0, 2 pi). Rayleigh amplitudes: a_j -> a_j sqrt(-ln u_j)
(u_j uniform in (0, 1]), so E[a_j^2] is unchanged.

Directions (short-crested systems): ``n_directions`` equal-probability
directions of the spreading (each 1/n_directions of the energy); successive
blocks of n_directions frequency bins take them in a random order, so every
frequency band of n_directions bins holds the whole directional distribution
and no two components share a frequency (single-summation, no phase locking).

Default frequency range: where the system's S > 1e-4 max S, which for the
Pierson-Moskowitz shape keeps 99.8 % of m0 (Hs 0.1 % low).
"""

from __future__ import annotations

import math
import operator

import numpy as np

from .dispersion import group_velocity, wave_number
from .errors import bad_input, warn
from .realisation import WaveRealisation
from .regular import RegularWave
from .seastate import SeaState, WaveSystem
from .spectrum import Spectrum

__all__ = ["realise", "realise_ensemble", "GRIDS"]

GRIDS = ("random-perturbed", "equal-energy", "equal-wavenumber")
_RANGE_THRESHOLD = 1e-4
_CUMULATIVE_POINTS = 20001
_DEFAULT_DIRECTIONS = 18


def _count(field, value, minimum, fix):
    try:
        out = operator.index(value)
    except TypeError:
        raise bad_input(field, value, f"an integer >= {minimum}", fix) from None
    if out < minimum:
        raise bad_input(field, value, f"an integer >= {minimum}", fix)
    return out


def _as_sea_state(sea_state) -> SeaState:
    if isinstance(sea_state, SeaState):
        return sea_state
    if isinstance(sea_state, Spectrum):
        return SeaState.long_crested(sea_state)
    if isinstance(sea_state, WaveSystem):
        return SeaState(systems=[sea_state])
    raise bad_input("sea_state", sea_state, "a SeaState, WaveSystem, Spectrum or RegularWave",
                    "build one with SeaState(systems=[WaveSystem(spectrum=Jonswap(...))])")


def _cumulative(spectrum, lo, hi):
    """Fine grid and cumulative energy int_lo^omega S (m^2) on [lo, hi]."""
    w = np.linspace(lo, hi, _CUMULATIVE_POINTS)
    s = spectrum.density(w)
    cum = np.concatenate(([0.0], np.cumsum(0.5 * (s[1:] + s[:-1]) * np.diff(w))))
    return w, cum


def _invert(w, cum, levels):
    """omega at which the cumulative energy reaches ``levels`` (piecewise-linear inverse)."""
    # Keep strictly increasing cumulative values (flat parts carry no energy).
    keep = np.concatenate(([True], np.diff(cum) > 0.0))
    return np.interp(levels, cum[keep], w[keep])


def _frequency_grid(spectrum, n, lo, hi, grid, u, depth, g):
    """(omega, amplitude, bin_width, repeat_period, energy, k) of one system (k None:
    from the dispersion relation)."""
    w, cum = _cumulative(spectrum, lo, hi)
    total = cum[-1]
    if total <= 0.0:
        raise bad_input("omega_min/omega_max", (lo, hi), "a range holding wave energy",
                        "widen the range or leave it to the default")
    if grid == "random-perturbed":
        edges = np.linspace(lo, hi, n + 1)
        d = (hi - lo) / n
        omega = edges[:-1] + u * d
        energy = np.diff(np.interp(edges, w, cum))
        amp = np.sqrt(2.0 * np.maximum(energy, 0.0))
        width = np.full(n, d)
        period = 2.0 * math.pi / d
    elif grid == "equal-wavenumber":
        k_lo, k_hi = wave_number(lo, depth, g), wave_number(hi, depth, g)
        dk = (k_hi - k_lo) / n
        # one seeded offset for all bins (u[0]): the wave numbers stay exactly equally
        # spaced, and over the realisations each component sweeps its bin, so an ensemble
        # samples a response peak narrower than dk without bias (a fixed grid would not)
        k = k_lo + (np.arange(n) + u[0]) * dk
        k_edges = k_lo + np.arange(n + 1) * dk
        edges = np.clip(_omega_of_k(k_edges, depth, g), lo, hi)
        omega = _omega_of_k(k, depth, g)
        energy = np.diff(np.interp(edges, w, cum))
        amp = np.sqrt(2.0 * np.maximum(energy, 0.0))
        width = np.diff(edges)
        # fixed-point repeat of the widest-spaced (longest) waves, c_g dk (per direction: x n_dir)
        period = 2.0 * math.pi / (dk * float(np.max(group_velocity(omega, depth, g))))
        return omega, amp, width, period, total, k
    else:
        edges = _invert(w, cum, np.linspace(0.0, total, n + 1))
        omega = _invert(w, cum, (np.arange(n) + u) * (total / n))
        amp = np.full(n, math.sqrt(2.0 * total / n))
        width = np.diff(edges)
        period = 2.0 * math.pi * n / (hi - lo)
    return omega, amp, width, period, total, None


def _omega_of_k(k, depth, g):
    """omega = sqrt(g k tanh(k h)) (deep water: sqrt(g k)), rad/s."""
    k = np.asarray(k, dtype=float)
    if math.isinf(depth):
        return np.sqrt(g * k)
    return np.sqrt(g * k * np.tanh(k * depth))


def realise(sea_state, *, n_components=None, seed=None, realisation=0, omega_min=None,
            omega_max=None, n_directions=None, rayleigh_amplitudes=False,
            grid="random-perturbed", ramp_duration=0.0, duration=None) -> WaveRealisation:
    """Draw realisation ``realisation`` of seed ``seed`` of a sea state.

    ``sea_state``: a :class:`SeaState` (or a Spectrum / WaveSystem, taken as a
    deep-water sea; or a :class:`RegularWave`, returned as its one component).
    ``n_components``: components per wave system (total = n_systems x n_components).
    ``omega_min``/``omega_max`` (rad/s): default where S > 1e-4 max S, per system.
    ``n_directions``: equal-probability directions per short-crested system
    (default 18; 1 for long-crested). ``grid``: "random-perturbed",
    "equal-energy" or "equal-wavenumber" (see the module docstring; the last is the
    fast one for the force kernel). ``ramp_duration`` (s): cosine
    start ramp. ``duration`` (s, optional): the planned record length; a
    warning is given if it exceeds the grid's repeat period.
    """
    if isinstance(sea_state, RegularWave):
        return sea_state.realisation(ramp_duration=ramp_duration)
    sea = _as_sea_state(sea_state)
    n = _count("n_components", n_components, 1,
               "give the number of wave components per system, e.g. n_components=400")
    seed = _count("seed", seed, 0, "give a non-negative integer seed, e.g. seed=1")
    r = _count("realisation", realisation, 0, "realisations are numbered 0, 1, 2, ...")
    if grid not in GRIDS:
        raise bad_input("grid", grid, " or ".join(repr(g) for g in GRIDS),
                        "choose one of the frequency grids")
    rd = float(ramp_duration)
    if not math.isfinite(rd) or rd < 0.0:
        raise bad_input("ramp_duration", ramp_duration, "a time >= 0 in s",
                        "use 0 (no ramp) or a few peak periods")
    if duration is not None:
        duration = float(duration)
        if not math.isfinite(duration) or duration <= 0.0:
            raise bad_input("duration", duration, "a positive time in s",
                            "give the planned record length in seconds, or None")
    for field, val in (("omega_min", omega_min), ("omega_max", omega_max)):
        if val is not None and (not math.isfinite(float(val)) or float(val) < 0.0):
            raise bad_input(field, val, "a frequency >= 0 in rad/s", "give it in rad/s (2 pi / T)")

    parts = {key: [] for key in ("omega", "amplitude", "direction", "phase", "width", "k")}
    periods = []
    ranges = []
    for j, system in enumerate(sea.systems):
        spec = system.spectrum
        lo_default, hi_default = spec.significant_range(_RANGE_THRESHOLD)
        lo = lo_default if omega_min is None else float(omega_min)
        hi = hi_default if omega_max is None else float(omega_max)
        if hi <= lo:
            raise bad_input("omega_max", hi, f"a frequency above omega_min = {lo:g} rad/s",
                            "swap or widen the frequency range")
        nd = 1 if system.spreading.long_crested else (
            _DEFAULT_DIRECTIONS if n_directions is None else
            _count("n_directions", n_directions, 1, "give the number of directions, e.g. 18"))
        if nd > n:
            raise bad_input("n_directions", nd, f"at most n_components = {n}",
                            "raise n_components or lower n_directions")
        rng = np.random.Generator(np.random.PCG64(
            np.random.SeedSequence([seed, r], spawn_key=(j,))))
        u_freq = rng.random(n)
        u_phase = rng.random(n)
        u_dir = rng.random(n)
        omega, amp, width, period, energy, k_grid = _frequency_grid(spec, n, lo, hi, grid, u_freq,
                                                                    sea.depth, sea.g)
        m0 = spec.moment(0)
        if energy < 0.99 * m0:
            warn(f"omega_min/omega_max = {lo:.4g}/{hi:.4g} rad/s hold only {100 * energy / m0:.1f} % "
                 f"of system {j}'s variance; the realised Hs will be low: widen the range")
        if rayleigh_amplitudes:
            amp = amp * np.sqrt(-np.log1p(-rng.random(n)))
        rel = system.spreading.equal_probability_directions(nd)
        order = np.empty(n, dtype=np.int64)
        phase = 2.0 * math.pi * u_phase
        if k_grid is None:
            k_grid = wave_number(omega, sea.depth, sea.g)
            for start in range(0, n, nd):
                block = u_dir[start:start + nd]
                order[start:start + nd] = np.argsort(block, kind="stable")
            listing = np.arange(n)
        else:
            # fixed interleave, then listed direction by direction (see module doc)
            perm = np.argsort(u_dir[:nd], kind="stable")
            order = perm[np.arange(n) % nd]
            listing = np.argsort(order, kind="stable")
        parts["omega"].append(omega[listing])
        parts["amplitude"].append(amp[listing])
        parts["direction"].append((system.direction + rel[order])[listing])
        parts["phase"].append(phase[listing])
        parts["width"].append(width[listing])
        parts["k"].append(k_grid[listing])
        periods.append(period / nd if grid == "equal-wavenumber" else period)
        ranges.append((lo, hi))
    omega = np.concatenate(parts["omega"])
    repeat = min(periods)
    if duration is not None and duration > repeat:
        need = int(math.ceil(n * duration / repeat))
        warn(f"duration = {duration:g} s exceeds the repeat period {repeat:.4g} s of the "
             f"{grid} frequency grid: the record repeats itself; raise n_components to at "
             f"least {need}")
    return WaveRealisation(
        amplitude=np.concatenate(parts["amplitude"]), omega=omega,
        k=np.concatenate(parts["k"]), direction=np.concatenate(parts["direction"]),
        phase=np.concatenate(parts["phase"]), depth=sea.depth, g=sea.g, ramp_duration=rd,
        seed=seed, realisation=r, grid=grid, repeat_period=repeat,
        bin_width=np.concatenate(parts["width"]), source=sea,
        settings={"n_components_per_system": n, "rayleigh_amplitudes": bool(rayleigh_amplitudes),
                  "omega_ranges": [tuple(map(float, x)) for x in ranges],
                  "n_directions": n_directions})


def realise_ensemble(sea_state, n_realisations, *, first=0, **kwargs):
    """Realisations ``first`` ... ``first + n_realisations - 1`` (list); kwargs as :func:`realise`."""
    m = _count("n_realisations", n_realisations, 1, "ask for at least one realisation")
    f = _count("first", first, 0, "realisations are numbered from 0")
    return [realise(sea_state, realisation=i, **kwargs) for i in range(f, f + m)]
