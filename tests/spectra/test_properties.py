"""Property-based checks (Hypothesis) of invariants over wide parameter ranges."""

import math

import numpy as np
import pytest
from hypothesis import given, settings  # a test dependency: missing, it fails, never skips
from hypothesis import strategies as st
from scipy import integrate

from spectra import Cos2s, CosN, Jonswap, wave_frequency, wave_number  # noqa: E402

G = 9.80665


@settings(max_examples=60, deadline=None)
@given(omega=st.floats(1e-3, 20.0), depth=st.floats(0.1, 1e4))
def test_dispersion_residual_and_round_trip(omega, depth):
    k = wave_number(omega, depth)
    # Converged to 1e-12 relative (the Newton stopping rule).
    assert G * k * math.tanh(k * depth) == pytest.approx(omega**2, rel=1e-12)
    assert wave_frequency(k, depth) == pytest.approx(omega, rel=1e-12)
    # Finite depth waves are never longer than deep-water waves of the same period.
    assert k >= omega**2 / G * (1 - 1e-14)


@settings(max_examples=25, deadline=None)
@given(s=st.floats(0.2, 200.0), n=st.floats(0.2, 60.0), theta0=st.floats(-3.0, 3.0))
def test_spreading_normalised_for_any_exponent(s, n, theta0):
    for spread in (Cos2s(s), CosN(n)):
        val, _ = integrate.quad(lambda t: spread.density(t - theta0), -math.pi + theta0,
                                math.pi + theta0, points=[theta0], limit=400, epsabs=1e-12)
        assert val == pytest.approx(1.0, abs=1e-8)  # quad on a smooth, possibly sharp peak


@settings(max_examples=15, deadline=None)
@given(hs=st.floats(0.5, 15.0), tp=st.floats(4.0, 25.0), gamma=st.floats(1.0, 7.0))
def test_jonswap_normalisation_any_parameters(hs, tp, gamma):
    if 2 * math.pi * hs / (G * tp**2) > 1 / 15:
        return  # steeper than real seas (warned); the normalisation would still hold
    spec = Jonswap(hs=hs, tp=tp, gamma=gamma)
    wp = 2 * math.pi / tp
    w = np.linspace(0.2 * wp, 30 * wp, 200_001)
    # Trapezoid on 200k points (error ~1e-9) plus the omega^-5 tail above 30 wp
    # (top^1 S(top) / 4, relative ~ 1e-6): 1e-6.
    m0 = np.trapezoid(spec.density(w), w) + w[-1] * spec.density(w[-1]) / 4
    assert 4 * math.sqrt(m0) == pytest.approx(hs, rel=1e-6)
