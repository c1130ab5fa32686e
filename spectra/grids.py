"""Which frequency grid, and how many components, a record of a given length needs.

A ship advancing at speed U at heading mu (wave direction relative to the ship: pi =
head seas) sees component j at the encounter frequency omega_e = omega - k U cos mu.
Neighbouring components of one direction beat at the difference of their encounter
frequencies; on a grid whose spacing varies smoothly, a band of them repeats, as the
ship sees it, after

    T_e = 2 pi / |d omega_e|,   d omega_e = |c_g(k) - U cos mu| dk   (uniform k step dk)
                                d omega_e = |1 - U cos mu / c_g| d omega  (uniform omega step)

with c_g = d omega / dk the group velocity.  U = 0 gives the repeat at a fixed point
(the temporal period), and at fixed time the field of one direction repeats in space
after 2 pi / dk (the spatial period, against the distance sailed U T).

* ``equal-wavenumber`` grid: the wave numbers of each direction are exactly equally
  spaced (step dk long-crested, n_directions dk per direction short-crested), so each
  direction's contribution repeats exactly (up to a carrier phase) after T_e taken at
  its worst wave number: the record is sound only if T_e > the run length.
* ``random-perturbed`` grid: the frequencies are jittered within their bins, so the
  record never repeats exactly; T_e of its nominal spacing is the time after which a
  longer record resolves no more spectral lines, and sets its component count.

T_e is taken over the band that holds the central ``BAND`` of each system's variance
(the few components of the far tails carry too little energy to matter), at the worst
of the directions of a short-crested system.  All SI: m, s, rad.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .dispersion import group_velocity, wave_number
from .errors import bad_input
from .seastate import SeaState

__all__ = ["GridChoice", "RepeatTimes", "repeat_times", "component_count", "choose_grid", "upper_frequency",
           "BAND", "UPPER_TAIL"]

BAND = 0.99  # share of a system's variance in the band the repeat is checked over
_RANGE_THRESHOLD = 1e-4  # as spectra.realise: the default range is where S > 1e-4 max S
_DEFAULT_DIRECTIONS = 18
_FINE = 4001
# the equal-wavenumber grid is taken only while it needs at most this many times the
# random-perturbed grid's components: its phase-recurrence sums cost 0.7-1.1 ns per point
# and component against 7-12 ns for the direct sums (tools/bench_peer.py --sweep), and
# break even near 6 times the count (S175's spread sea: 28,406 recurrence components
# 36.4 ms per force evaluation, 4,568 direct ones 38.0 ms), so 4 keeps a clear gain
MAX_COUNT_RATIO = 4.0
# equal-wavenumber grid chosen automatically: its upper frequency is where this share
# of each system's variance lies above (Hs 0.25 % low); uniform steps in k crowd the
# short-wave tail (k ~ omega^2), and cutting it there halves the count the rule needs
UPPER_TAIL = 0.005
MAX_COMPONENTS = 20000


@dataclass(frozen=True)
class RepeatTimes:
    """Repeat times (s) and the spatial period (m) of one grid, worst over the systems.

    ``encounter_s``: what the ship sees (T_e above); ``fixed_point_s``: the same at U = 0;
    ``spatial_m``: 2 pi / dk of one direction (inf for grids not uniform in k), to set
    against the distance sailed U x duration.
    """

    grid: str
    n_components: int
    encounter_s: float
    fixed_point_s: float
    spatial_m: float


@dataclass(frozen=True)
class GridChoice:
    """The grid and component count chosen for a run, and why (``reason``, one line)."""

    grid: str
    n_components: int
    repeat: RepeatTimes
    duration: float
    reason: str
    fell_back: bool = False
    omega_max: float | None = None  # rad/s, to pass to spectra.realise (None: its default)
    distance: float = 0.0  # m sailed in the run (the fastest speed x duration)

    def line(self) -> str:
        """One line of text for a report."""
        space = "" if not math.isfinite(self.repeat.spatial_m) else (
            f", spatial period {self.repeat.spatial_m:,.0f} m (sails {self.distance:,.0f} m)")
        return (f"{self.grid} grid, {self.n_components} components per system: encountered record "
                f"repeats after {self.repeat.encounter_s:,.0f} s (run {self.duration:,.0f} s, at a fixed point "
                f"{self.repeat.fixed_point_s:,.0f} s{space}); {self.reason}")


def upper_frequency(sea_state, tail=UPPER_TAIL) -> float:
    """Frequency (rad/s) above which ``tail`` of each system's variance lies, the highest
    over the systems (within each system's default range)."""
    out = 0.0
    for system in _sea(sea_state).systems:
        lo, hi = _ranges(system, None, None)
        w = np.linspace(lo, hi, 20 * _FINE)
        s = system.spectrum.density(w)
        cum = np.concatenate(([0.0], np.cumsum(0.5 * (s[1:] + s[:-1]) * np.diff(w))))
        out = max(out, float(np.interp((1.0 - tail) * cum[-1], cum, w)))
    return out


def _sea(sea_state) -> SeaState:
    if isinstance(sea_state, SeaState):
        return sea_state
    return SeaState.long_crested(sea_state)


def _system_band(system, lo, hi, depth, g):
    """Fine omega grid of the band holding the central BAND of the system's variance in [lo, hi]."""
    w = np.linspace(lo, hi, _FINE)
    s = system.spectrum.density(w)
    cum = np.concatenate(([0.0], np.cumsum(0.5 * (s[1:] + s[:-1]) * np.diff(w))))
    tail = 0.5 * (1.0 - BAND) * cum[-1]
    keep = (cum >= tail) & (cum <= cum[-1] - tail)
    if keep.sum() < 2:
        keep[:] = True
    band = w[keep]
    return band, wave_number(band, depth, g)


def _directions(system, nd, heading):
    if system.spreading.long_crested:
        return np.array([heading + system.direction])
    return heading + system.direction + system.spreading.equal_probability_directions(nd)


def _ranges(system, omega_min, omega_max):
    lo_d, hi_d = system.spectrum.significant_range(_RANGE_THRESHOLD)
    lo = lo_d if omega_min is None else float(omega_min)
    hi = hi_d if omega_max is None else float(omega_max)
    return lo, hi


def _n_dir(system, n_directions):
    if system.spreading.long_crested:
        return 1
    return _DEFAULT_DIRECTIONS if n_directions is None else int(n_directions)


def repeat_times(sea_state, n_components, grid, speed=0.0, heading=math.pi, *, n_directions=None,
                 omega_min=None, omega_max=None) -> RepeatTimes:
    """Repeat times of ``grid`` with ``n_components`` per system (see the module docstring).

    ``speed`` U (m/s) and ``heading`` mu (rad, 0 following, pi head seas) may be arrays:
    the worst (shortest) over all of them is returned.
    """
    sea = _sea(sea_state)
    n = int(n_components)
    if n < 1:
        raise bad_input("n_components", n_components, "an integer >= 1", "give a component count")
    if grid not in ("random-perturbed", "equal-wavenumber", "equal-energy"):
        raise bad_input("grid", grid, "'random-perturbed', 'equal-wavenumber' or 'equal-energy'",
                        "choose one of spectra.GRIDS")
    speeds = np.atleast_1d(np.asarray(speed, dtype=float))
    headings = np.atleast_1d(np.asarray(heading, dtype=float))
    enc = fix = spatial = math.inf
    for system in sea.systems:
        lo, hi = _ranges(system, omega_min, omega_max)
        nd = _n_dir(system, n_directions)
        band, kb = _system_band(system, lo, hi, sea.depth, sea.g)
        cg = group_velocity(band, sea.depth, sea.g)
        mus = np.concatenate([_directions(system, nd, h) for h in headings])
        drift = np.outer(speeds, np.cos(mus)).ravel()  # U cos mu, every speed and direction
        if grid == "equal-wavenumber":
            dk = nd * (wave_number(hi, sea.depth, sea.g) - wave_number(lo, sea.depth, sea.g)) / n
            rate = np.max(np.abs(cg[None, :] - drift[:, None])) * dk
            rate0 = float(np.max(cg)) * dk
            spatial = min(spatial, 2.0 * math.pi / dk)
        else:  # nominal spacing (equal-energy: its mean spacing) of all directions together
            dw = (hi - lo) / n
            rate = np.max(np.abs(1.0 - drift[:, None] / cg[None, :])) * dw
            rate0 = dw
        enc = min(enc, 2.0 * math.pi / rate if rate > 0 else math.inf)
        fix = min(fix, 2.0 * math.pi / rate0)
    return RepeatTimes(grid=grid, n_components=n, encounter_s=enc, fixed_point_s=fix, spatial_m=spatial)


def component_count(sea_state, duration, grid, speed=0.0, heading=math.pi, *, n_directions=None,
                    omega_min=None, omega_max=None, margin=1.1) -> int:
    """Components per system for which the encountered record of ``grid`` does not repeat
    within ``duration`` (s): T_e >= margin x duration (T_e scales with the count)."""
    d = float(duration)
    if not (math.isfinite(d) and d > 0):
        raise bad_input("duration", duration, "a positive time in s", "give the run length in seconds")
    one = repeat_times(sea_state, 1000, grid, speed, heading, n_directions=n_directions,
                       omega_min=omega_min, omega_max=omega_max).encounter_s
    need = int(math.ceil(1000 * margin * d / one)) if math.isfinite(one) else 1
    minimum = max(_n_dir(s, n_directions) for s in _sea(sea_state).systems)
    return max(need, minimum, 32)


def choose_grid(sea_state, duration, speed=0.0, heading=math.pi, *, grid="auto", n_components=None,
                n_directions=None, omega_min=None, omega_max=None) -> GridChoice:
    """The grid and component count of a run of ``duration`` s at ``speed``, ``heading``.

    The upper frequency of the equal-wavenumber grid, and of either grid when ``grid="auto"``,
    is, unless given, where ``UPPER_TAIL`` of the variance lies above (``upper_frequency``;
    passed on in ``omega_max``).
    ``grid="auto"``: the equal-wavenumber grid (the fast one) when its encountered record
    does not repeat within the run with ``n_components`` (or with the count of
    :func:`component_count` when None) and it needs at most ``MAX_COUNT_RATIO`` times the
    random-perturbed grid's count; else the random-perturbed grid, with ``fell_back`` set
    and ``reason`` saying why.  A named grid is kept (``reason`` says if it repeats).
    """
    kw = dict(n_directions=n_directions, omega_min=omega_min, omega_max=omega_max)
    d = float(duration)
    dist = float(np.max(np.atleast_1d(speed))) * d

    def count(g):
        return int(n_components) if n_components is not None else component_count(sea_state, d, g, speed,
                                                                                   heading, **kw)

    if grid == "equal-wavenumber" and omega_max is None:
        kw["omega_max"] = omega_max = upper_frequency(sea_state)
    if grid != "auto":
        n = count(grid)
        rep = repeat_times(sea_state, n, grid, speed, heading, **kw)
        ok = rep.encounter_s >= d
        reason = "does not repeat within the run" if ok else (
            f"REPEATS within the run: raise components to {component_count(sea_state, d, grid, speed, heading, **kw)}")
        return GridChoice(grid=grid, n_components=n, repeat=rep, duration=d, distance=dist, reason=reason,
                          omega_max=omega_max)
    # both grids in the automatic choice stop where UPPER_TAIL of the variance lies above:
    # the crowded short-wave tail sets the random-perturbed count too (d omega_e grows with
    # omega at speed), and the ship does not respond to it
    if omega_max is None:
        kw["omega_max"] = omega_max = upper_frequency(sea_state)
    n_rp = component_count(sea_state, d, "random-perturbed", speed, heading, **kw)
    kw_ek = dict(kw)
    n_ek = component_count(sea_state, d, "equal-wavenumber", speed, heading, **kw_ek)
    n = int(n_components) if n_components is not None else n_ek
    rep = repeat_times(sea_state, n, "equal-wavenumber", speed, heading, **kw_ek)
    if rep.encounter_s >= d and n_ek <= MAX_COUNT_RATIO * n_rp and n <= MAX_COMPONENTS:
        return GridChoice(grid="equal-wavenumber", n_components=n, repeat=rep, duration=d, distance=dist,
                          reason="does not repeat within the run (fast phase-recurrence sums)",
                          omega_max=kw_ek["omega_max"])
    if rep.encounter_s < d:
        why = (f"the equal-wavenumber grid with {n} components would repeat after {rep.encounter_s:,.0f} s "
               f"as the ship sees it (needs {n_ek})")
    else:
        why = (f"the equal-wavenumber grid would need {n_ek} components, more than {MAX_COUNT_RATIO:g} x "
               f"the random-perturbed grid's {n_rp}: no faster")
    n = int(n_components) if n_components is not None else n_rp
    rep = repeat_times(sea_state, n, "random-perturbed", speed, heading, **kw)
    return GridChoice(grid="random-perturbed", n_components=n, repeat=rep, duration=d, distance=dist,
                      reason=f"fell back to the random-perturbed grid: {why}", fell_back=True,
                      omega_max=omega_max)
