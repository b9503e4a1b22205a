"""Tests of the whipping-per-slam statistic (python/hydroflex_post/whipping.py; docs/theory/statistics.md
§8) on synthetic whipping: decaying 2-node rings of known amplitudes started at known times, each
added to what the earlier rings left.

The tolerances come from the demodulation's known error, not from its output. On a free ring the
filters leave a fraction `leakage_bound` (about zeta / 2) of the ring's negative-frequency half in
c(t). By the triangle inequality, |c error at t| <= eps S(t), with S(t) the sum of the live rings'
envelopes. So the increment a_k = [c(t+) - c(t-) e^{lambda dt}] e^{-lambda (t+ - e_k)} is off by at
most eps [S(t+) + S(t-) e^{-sigma (t+ - t-)}] e^{sigma (t+ - e_k)}. Other components add the filters'
gain on them (`component_gain`) times their amplitude. The trapezoidal moving average adds a relative
(omega dt)^2 / 12 per window (its error on e^{i omega t})."""

import math
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

from hydroflex_post import whipping as W  # noqa: E402

F2 = 0.43              # Hz: the DTC's wet 2-node frequency
ZETA = 0.013           # the ring's damping at 18 kn (docs/validation.md, "Table 1 on the DTC")
DT = 0.019             # s: the Table 1 time step
ENCOUNTER = 11.12      # s: case 17's encounter period
AMPLITUDES = np.array([1.0, 0.6, 1.4, 0.9, 1.2, 0.7, 1.1, 0.8, 1.3])   # of each slam's ring
PHASES = np.linspace(0.3, 5.0, AMPLITUDES.size)
OMEGA_N = 2.0 * math.pi * F2
SIGMA = ZETA * OMEGA_N
OMEGA_D = OMEGA_N * math.sqrt(1.0 - ZETA ** 2)
QUADRATURE = (OMEGA_N * DT) ** 2 / 12.0


def _record(slam_times, amplitudes=AMPLITUDES, duration=110.0):
    t = np.arange(0.0, duration, DT)
    w = np.zeros_like(t)
    for a, t0, phase in zip(amplitudes, slam_times, PHASES):
        tau = t - t0
        w += np.where(tau >= 0.0, a * np.exp(-SIGMA * tau) * np.cos(OMEGA_D * tau + phase), 0.0)
    return t, w


def _live_envelope(x, slam_times, amplitudes=AMPLITUDES):
    """S(x): the sum of the envelopes of the rings started by x."""
    return sum(a * math.exp(-SIGMA * (x - t0)) for a, t0 in zip(amplitudes, slam_times) if t0 <= x)


def _bound(result, slam_times, relative_error, amplitudes=AMPLITUDES):
    """Per measured slam: eps [S(t+) + S(t-) e^{-sigma dt}] e^{sigma (t+ - e)}, eps = relative error of c."""
    half = 0.5 * W.filter_support(F2)
    out = []
    for onset, end in result.slams:
        before, after = onset - half, end + half
        s_after = _live_envelope(after, slam_times, amplitudes)
        s_before = _live_envelope(before, slam_times, amplitudes) * math.exp(-SIGMA * (after - before))
        out.append(relative_error * (s_after + s_before) * math.exp(SIGMA * (after - end)))
    return np.array(out)


def _truth(result, slam_times, amplitudes=AMPLITUDES):
    return np.array([amplitudes[list(slam_times).index(onset)] for onset, _ in result.slams])


SLAMS = 3.0 + ENCOUNTER * np.arange(AMPLITUDES.size)


def test_superposed_rings_give_each_slams_amplitude_with_the_damping_given():
    t, w = _record(SLAMS)
    result = W.whipping_per_slam(t, w, F2, [(x, x) for x in SLAMS], damping_ratio=ZETA * OMEGA_N / OMEGA_D)
    # The first slam is 3 s in: c(t-) would need data before t = 0, so it is skipped.
    assert len(result.slams) == AMPLITUDES.size - 1
    error = np.abs(result.amplitudes - _truth(result, SLAMS))
    assert np.all(error <= _bound(result, SLAMS, result.leakage + 2 * QUADRATURE))
    # What earlier rings left is of the order of the slam's own ring: the case the peak cannot separate.
    assert np.all(result.carried > 0.3)


def test_fitted_damping_and_frequency_of_the_free_decays():
    t, w = _record(SLAMS)
    result = W.whipping_per_slam(t, w, F2, [(x, x) for x in SLAMS])
    assert result.damping_fitted
    assert result.damping_ratio == pytest.approx(ZETA * OMEGA_N / OMEGA_D, rel=0.01)
    assert result.ring_frequency == pytest.approx(OMEGA_D / (2.0 * math.pi), rel=1e-4)
    # The fitted lambda's own error, propagated over t+ - t- onto what is carried, adds to the bound.
    sigma_error = abs(result.damping_ratio * 2 * math.pi * result.ring_frequency - SIGMA)
    omega_error = abs(2 * math.pi * result.ring_frequency - OMEGA_D)
    span = W.filter_support(F2)
    propagated = (math.exp((sigma_error + omega_error) * span) - 1.0) * result.carried
    error = np.abs(result.amplitudes - _truth(result, SLAMS))
    assert np.all(error <= _bound(result, SLAMS, result.leakage + 2 * QUADRATURE) + propagated)
    summary = result.summary(after=SLAMS[3] - 1.0)
    assert summary["count"] == AMPLITUDES.size - 3
    assert summary["mean"] == pytest.approx(AMPLITUDES[3:].mean(), rel=0.01)


def test_the_3node_ring_and_the_slow_sag_are_rejected_to_the_filters_gain_on_them():
    f3, zeta3, three_node_share = 1.04, 0.02, 0.1
    sag_frequency, sag_amplitude = 1.0 / ENCOUNTER, 0.5
    t, w = _record(SLAMS)
    s3 = complex(-zeta3 * 2 * math.pi * f3, 2 * math.pi * f3)
    for a, t0 in zip(AMPLITUDES, SLAMS):
        tau = t - t0
        w += np.where(tau >= 0.0, three_node_share * a * np.exp(s3.real * tau) * np.sin(s3.imag * tau), 0.0)
    w += sag_amplitude * np.sin(2 * math.pi * sag_frequency * t + 0.4)
    result = W.whipping_per_slam(t, w, F2, [(x, x) for x in SLAMS], damping_ratio=ZETA * OMEGA_N / OMEGA_D)
    gain = abs(W.filter_gain(complex(-SIGMA, OMEGA_D - OMEGA_N), F2))
    three_node = (abs(W.component_gain(s3, F2)) + abs(W.component_gain(np.conj(s3), F2))) / gain
    sag = sag_amplitude * (abs(W.component_gain(2j * math.pi * sag_frequency, F2))
                           + abs(W.component_gain(-2j * math.pi * sag_frequency, F2))) / gain
    # The 3-node rings decay faster than the 2-node ones: bounding their envelope sum by S(t) is safe.
    bound = _bound(result, SLAMS, result.leakage + 2 * QUADRATURE + three_node_share * three_node)
    bound += 2.0 * sag * math.exp(SIGMA * 0.5 * W.filter_support(F2))
    error = np.abs(result.amplitudes - _truth(result, SLAMS))
    assert np.all(error <= bound)
    # The one-period low-pass passes a quarter of the 3-node ring (a longer window rejects more but
    # leaves no free decay between the DTC's slams; at midship the 3-node mode bends little); the
    # high-pass takes out the slow sag.
    assert three_node < 0.3 and sag < 0.05 * sag_amplitude


def test_the_damping_is_fitted_after_the_ramp_only():
    ramp = 20.0
    slams = ramp + ENCOUNTER * np.arange(7)
    t, w = _record(slams, duration=ramp + 7 * ENCOUNTER + 5.0)
    # During the ramp the wave, so the ring, grows: here at 0.05 1/s up to the first slam's start.
    growing = t < ramp
    w[growing] = 0.5 * np.exp(0.05 * (t[growing] - ramp)) * np.cos(OMEGA_D * t[growing])
    w[~growing] += 0.5 * np.exp(-SIGMA * (t[~growing] - ramp)) * np.cos(OMEGA_D * t[~growing])
    intervals = [(x, x) for x in slams]
    fitted = W.whipping_per_slam(t, w, F2, intervals, fit_after=ramp)
    assert fitted.damping_ratio == pytest.approx(ZETA * OMEGA_N / OMEGA_D, rel=0.02)
    biased = W.whipping_per_slam(t, w, F2, intervals)
    assert abs(biased.damping_ratio - ZETA) > 0.2 * ZETA


def test_one_ring_alone_is_its_amplitude():
    t, w = _record([30.0], amplitudes=[2.0], duration=80.0)
    result = W.whipping_per_slam(t, w, F2, [(30.0, 30.0)], damping_ratio=ZETA * OMEGA_N / OMEGA_D)
    assert result.amplitudes[0] == pytest.approx(2.0, rel=result.leakage + 2 * QUADRATURE)
    # Nothing before it but the sampled onset: its jump, linearly interpolated over one step, reaches
    # into the window's edge at t- by at most amplitude x step / one-period window.
    assert result.carried[0] == pytest.approx(0.0, abs=2.0 * DT * F2)


def test_slam_intervals_from_the_modal_force_merge_what_the_filters_cannot_separate():
    t = np.arange(0.0, 60.0, DT)
    force = np.zeros_like(t)
    for onset, length, peak in ((10.0, 0.8, 1.0), (11.0, 0.5, 0.4), (30.0, 1.2, 0.7)):
        pulse = (t >= onset) & (t <= onset + length)
        force[pulse] += peak * np.sin(math.pi * (t[pulse] - onset) / length)
    separate = W.slam_intervals(t, force, threshold=0.05)
    assert len(separate) == 3
    merged = W.slam_intervals(t, -force, threshold=0.05, merge_gap=W.filter_support(F2))
    assert len(merged) == 2
    assert merged[0][0] == pytest.approx(10.0, abs=0.1) and merged[0][1] == pytest.approx(11.5, abs=0.1)
    assert merged[1][0] == pytest.approx(30.0, abs=0.1) and merged[1][1] == pytest.approx(31.2, abs=0.1)
    assert W.slam_intervals(t, np.zeros_like(t)) == []


def test_bad_input_is_refused_with_the_reason():
    t, w = _record(SLAMS)
    with pytest.raises(ValueError, match="less than the filter support"):
        W.whipping_per_slam(t, w, F2, [(20.0, 20.5), (22.0, 22.5)])
    with pytest.raises(ValueError, match="ends .* before its onset"):
        W.whipping_per_slam(t, w, F2, [(20.0, 19.0)])
    with pytest.raises(ValueError, match="give damping_ratio"):
        W.whipping_per_slam(t[:500], w[:500], F2, [(5.0, 5.0)])
    with pytest.raises(ValueError, match="frequency must be > 0"):
        W.demodulate(t, w, 0.0)
    with pytest.raises(ValueError, match="threshold"):
        W.slam_intervals(t, w, threshold=1.5)
