"""The equal-wavenumber grid as a default: repeat times as the ship sees the record,
the component-count rule, the automatic fall-back, and the record's statistics
(target spectrum, Gaussian elevation, short-crested seas)."""

import math

import numpy as np
import pytest

from spectra import (Cos2s, Jonswap, SeaState, WaveRealisation, WaveSystem, choose_grid, component_count, realise,
                     realised_spectrum, repeat_times)

KN = 1852.0 / 3600.0


def _track_record(r, speed, heading, duration, dt):
    """Elevation (m) the ship's origin sees, sailing at ``speed`` with the waves (first
    system, travelling to 0) arriving at ``heading`` mu (pi: head seas)."""
    t = np.arange(0.0, duration, dt)
    psi = -heading
    return t, r.elevation(speed * t * math.cos(psi), speed * t * math.sin(psi), t)


def _correlation(z, lag):
    a, b = z[:-lag], z[lag:]
    return float(np.corrcoef(a, b)[0, 1])


def _envelope_correlation(z, lag):
    """|correlation| of the analytic signals: 1 when the record repeats up to a carrier phase."""
    from scipy.signal import hilbert

    h = hilbert(z - z.mean())
    a, b = h[:-lag], h[lag:]
    return float(abs(np.vdot(a, b)) / math.sqrt(np.vdot(a, a).real * np.vdot(b, b).real))


@pytest.mark.parametrize("speed_kn,heading_deg", [(0.0, 180.0), (12.0, 180.0), (12.0, 120.0), (12.0, 45.0)])
def test_encounter_repeat_time_is_where_the_record_repeats(speed_kn, heading_deg):
    """Narrow band (omega 0.500-0.506 rad/s, c_g nearly constant), 30 components: the record
    along the track is nearly periodic and its autocorrelation peaks again within 3 % of
    the predicted T_e = 2 pi / (|c_g - U cos mu| dk) (the Doppler sign checked by head
    against following-quarter seas), and is low at a third of it.  It repeats up to a
    carrier phase, so the analytic signals' correlation is the measure."""
    sea = SeaState.long_crested(Jonswap(hs=2.0, tp=12.0))
    n, lo, hi = 30, 0.500, 0.506
    u, mu = speed_kn * KN, math.radians(heading_deg)
    with pytest.warns(UserWarning, match="hold only"):  # the narrow band holds a tenth of m0
        r = realise(sea, n_components=n, seed=5, grid="equal-wavenumber", omega_min=lo, omega_max=hi)
    pred = repeat_times(sea, n, "equal-wavenumber", u, mu, omega_min=lo, omega_max=hi).encounter_s
    dt = pred / 2000.0
    _, z = _track_record(r, u, mu, 1.4 * pred, dt)
    lags = np.arange(int(0.8 * pred / dt), int(1.2 * pred / dt))
    corr = np.array([_envelope_correlation(z, int(m)) for m in lags[::4]])
    best = lags[::4][int(np.argmax(corr))] * dt
    assert corr.max() > 0.9
    assert best == pytest.approx(pred, rel=0.03)
    assert _envelope_correlation(z, int(pred / 3 / dt)) < 0.6


def test_spatial_period_is_two_pi_over_dk():
    """At a fixed time the field repeats in space after 2 pi / dk up to one common phase:
    every component's phase advances by the same angle over the spatial period."""
    sea = SeaState.long_crested(Jonswap(hs=2.0, tp=10.0))
    r = realise(sea, n_components=200, seed=1, grid="equal-wavenumber")
    spatial = repeat_times(sea, 200, "equal-wavenumber").spatial_m
    advance = np.angle(np.exp(1j * (r.k - r.k[0]) * spatial))
    np.testing.assert_allclose(advance, 0.0, atol=1e-6)


def test_short_crested_runs_repeat_per_direction():
    """Each of n_directions directions holds a uniform k grid of step n_directions dk."""
    lc = SeaState.long_crested(Jonswap(hs=2.0, tp=10.0))
    sc = SeaState(systems=[WaveSystem(spectrum=Jonswap(hs=2.0, tp=10.0), spreading=Cos2s(10.0))])
    a = repeat_times(lc, 400, "equal-wavenumber", 0.0).fixed_point_s
    b = repeat_times(sc, 400, "equal-wavenumber", 0.0, n_directions=8).fixed_point_s
    assert a / b == pytest.approx(8.0, rel=1e-9)


@pytest.mark.parametrize("grid", ["random-perturbed", "equal-wavenumber"])
def test_component_count_rule_meets_the_run(grid):
    sea = SeaState.long_crested(Jonswap(hs=7.0, tp=13.0))
    n = component_count(sea, 1800.0, grid, 10 * KN, math.pi)
    assert repeat_times(sea, n, grid, 10 * KN, math.pi).encounter_s >= 1800.0
    assert repeat_times(sea, int(0.9 * n), grid, 10 * KN, math.pi).encounter_s < 1800.0 * 1.01
    # a longer run and a faster ship in head seas need more components
    assert component_count(sea, 3600.0, grid, 10 * KN, math.pi) > n
    assert component_count(sea, 1800.0, grid, 20 * KN, math.pi) > n


def test_auto_grid_is_equal_wavenumber_in_a_long_crested_head_sea():
    """KCS's shipped head sea (1800 s, 10 kn): the rule's equal-wavenumber grid, whose
    encountered record does not repeat within the run (the repeat time itself is
    checked against the record in the narrow-band test above)."""
    sea = SeaState.long_crested(Jonswap(hs=7.0, tp=13.0))
    c = choose_grid(sea, 1800.0, 10 * KN, math.pi)
    assert c.grid == "equal-wavenumber" and not c.fell_back
    assert c.repeat.encounter_s >= 1800.0
    r = realise(sea, n_components=c.n_components, seed=1, grid=c.grid, omega_max=c.omega_max)
    assert r.hs == pytest.approx(7.0, rel=0.005)  # the upper tail cut holds 99.5 % of m0
    assert r.hs < 7.0


def test_auto_grid_falls_back_with_a_reason():
    """A spread sea at speed: each direction's own k grid would repeat; random-perturbed."""
    sea = SeaState(systems=[WaveSystem(spectrum=Jonswap(hs=4.0, tp=9.0), spreading=Cos2s(10.0))])
    c = choose_grid(sea, 600.0, 15 * KN, math.radians(150.0), n_directions=12)
    assert c.grid == "random-perturbed" and c.fell_back
    assert "equal-wavenumber grid would need" in c.reason
    assert c.repeat.encounter_s >= 600.0
    # a given count that repeats on the fast grid also falls back, saying so
    c2 = choose_grid(SeaState.long_crested(Jonswap(hs=7.0, tp=13.0)), 1800.0, 10 * KN, math.pi, n_components=300)
    assert c2.fell_back and "would repeat after" in c2.reason
    # a named grid is kept, with the warning text
    c3 = choose_grid(sea, 600.0, 15 * KN, math.radians(150.0), grid="equal-wavenumber", n_components=300)
    assert c3.grid == "equal-wavenumber" and "REPEATS" in c3.reason


def test_equal_wavenumber_elevation_is_gaussian():
    """Skewness and excess kurtosis of a 6 h record (the rule's grid, 10 kn head seas,
    seen along the track): ~2,700 independent samples give standard errors 0.05 and 0.09;
    tolerances 4 sigma.  A grid whose components locked in phase would fail."""
    sea = SeaState.long_crested(Jonswap(hs=7.0, tp=13.0))
    c = choose_grid(sea, 6 * 3600.0, 10 * KN, math.pi)
    r = realise(sea, n_components=c.n_components, seed=3, grid=c.grid, omega_max=c.omega_max)
    # along the track x = -U t the components run at omega_e = omega + k U: the record is the
    # fixed-point record of the same components at their encounter frequencies
    seen = WaveRealisation(amplitude=r.amplitude, omega=r.omega + r.k * 10 * KN, k=r.k,
                           direction=r.direction, phase=r.phase)
    _, z = seen.time_series(6 * 3600.0, 1.0)
    np.testing.assert_allclose(z[:50], r.elevation(-10 * KN * np.arange(50.0), 0.0, np.arange(50.0)),
                               atol=1e-9)
    z = (z - z.mean()) / z.std()
    assert abs(np.mean(z**3)) < 0.2
    assert abs(np.mean(z**4) - 3.0) < 0.36


def test_short_crested_equal_wavenumber_spectrum_and_directions():
    """Short-crested equal-wavenumber sea (8 directions): the Welch spectrum at a point
    matches the target in 6 equal-energy bands (10 %, as the long-crested check), and each
    direction holds 1/8 of the variance (within the bin-energy spread, 10 %)."""
    spec = Jonswap(hs=4.0, tp=10.0)
    sea = SeaState(systems=[WaveSystem(spectrum=spec, spreading=Cos2s(10.0))])
    r = realise(sea, n_components=2000, seed=2, grid="equal-wavenumber", n_directions=8)
    share = [0.5 * np.sum(r.amplitude[np.isclose(r.direction, d)] ** 2) / r.variance
             for d in np.unique(r.direction)]
    assert len(share) == 8
    np.testing.assert_allclose(share, 1 / 8, rtol=0.1)
    _, z = r.time_series(6 * 3600.0, 0.5)
    est = realised_spectrum(z, 0.5, segment_duration=600.0)
    w = np.linspace(r.omega.min(), r.omega.max(), 20001)
    s = spec.density(w)
    cum = np.concatenate(([0.0], np.cumsum(0.5 * (s[1:] + s[:-1]) * np.diff(w))))
    edges = np.interp(np.linspace(0, cum[-1], 7), cum, w)
    target = np.diff(np.interp(edges, w, cum))
    np.testing.assert_allclose(est.band_energy(edges), target, rtol=0.10)
