"""Whipping per slam: the 2-node ring amplitude that each slam adds (docs/theory/statistics.md §8).

In regular waves, each encounter's slam rings the girder at the wet 2-node frequency f2. At about
1 % damping, the ring of one slam is still there at the next, so the largest whipping VBM is a sum
of rings whose phases at each slam decide it. This module measures what each slam ADDS,
whatever the earlier rings left, by complex demodulation at f2:

    w_hp(t) = w(t) - B_T[w](t)                       high-pass: minus a one-ring-period mean
    c(t)    = B_L[2 w_hp e^{-i 2 pi f2 t}](t) / G     the complex envelope of the f2 ring

B_D is the centred moving average over a window D (T = 1/f2, L = `periods` T). G is their gain on a
free ring e^{s t}, s = lambda + i 2 pi f2. Between slams, c(t) decays as e^{lambda t};
lambda = -zeta 2 pi f_ring + i 2 pi (f_ring - f2) is fitted from those free decays (or zeta is
given). Slam k lasts from onset s_k to end e_k, and h = (T + L)/2 is half the filters' support. So
c at t- = s_k - h does not see slam k yet, and c at t+ = e_k + h sees only its ring. The slam adds

    a_k = [c(t+) - c(t-) e^{lambda (t+ - t-)}] e^{-lambda (t+ - e_k)}

a complex amplitude at the slam's end, |a_k| in the unit of w. For the rings
w = sum_k Re(a_k e^{s (t - e_k)}), this is exact up to the leakage of the negative-frequency half
of each ring through the filters (`leakage_bound`, about zeta / 2 of the ring amplitude at t).

Usage (a results.nc with split_whipping):
    >>> slams = slam_intervals(t, modal_force_2node, merge_gap=filter_support(f2))
    >>> result = whipping_per_slam(t, whipping_vbm, f2, slams)
    >>> steady = result.summary(after=ramp_end)     # mean, spread over the slams after the ramp
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

DEFAULT_PERIODS = 1          # low-pass window in ring periods: short, to leave free decays between slams
DEFAULT_THRESHOLD = 0.05     # slam = |modal force| above this fraction of its largest value


def window_gain(s, width):
    """Gain of the centred moving average over `width` seconds on e^{s t}: sinh(s D/2) / (s D/2)."""
    x = np.asarray(s, dtype=complex) * (0.5 * width)
    small = np.abs(x) < 1e-8
    return np.where(small, 1.0 + x * x / 6.0, np.sinh(x) / np.where(small, 1.0, x))


def filter_support(frequency, periods=DEFAULT_PERIODS):
    """Total support T + L (s) of the high-pass and low-pass windows: slams closer than this merge."""
    return (1.0 + periods) / frequency


def _moving_average(t, y, width):
    """Centred mean of y over [t - width/2, t + width/2] (the integral of the linear interpolant)."""
    integral = np.concatenate(([0.0], np.cumsum(0.5 * (y[1:] + y[:-1]) * np.diff(t))))

    def at(x):
        return np.interp(x, t, integral.real) + 1j * np.interp(x, t, integral.imag)

    return (at(t + 0.5 * width) - at(t - 0.5 * width)) / width


def demodulate(t, signal, frequency, periods=DEFAULT_PERIODS):
    """Unnormalised complex envelope 2 B_L[w_hp e^{-i 2 pi f t}] of `signal` at `frequency` (Hz),
    and a mask of the times whose windows lie inside the record (t0 + h <= t <= t_end - h)."""
    t = np.asarray(t, dtype=float)
    w = np.asarray(signal, dtype=float)
    if t.ndim != 1 or t.shape != w.shape or t.size < 3:
        raise ValueError(f"demodulate: t and signal must be 1-D of the same length >= 3, got {t.shape}, {w.shape}")
    if not (frequency > 0.0):
        raise ValueError(f"demodulate: frequency must be > 0 Hz, got {frequency}")
    if not (periods > 0.0):
        raise ValueError(f"demodulate: periods must be > 0, got {periods}")
    ring_period = 1.0 / frequency
    high_passed = w - _moving_average(t, w, ring_period).real
    shifted = 2.0 * high_passed * np.exp(-2j * math.pi * frequency * t)
    envelope = _moving_average(t, shifted, periods * ring_period)
    half = 0.5 * filter_support(frequency, periods)
    return envelope, (t >= t[0] + half) & (t <= t[-1] - half)


def component_gain(s, frequency, periods=DEFAULT_PERIODS):
    """The demodulation's gain on a component e^{s t} of w (s in 1/s, complex): the high-pass and
    the shifted low-pass turn it into (1 - K_T(s)) K_L(s - i 2 pi f) e^{(s - i 2 pi f) t}, with
    K_D = `window_gain(., D)`, T = 1/f and L = `periods` T."""
    s = np.asarray(s, dtype=complex)
    return (1.0 - window_gain(s, 1.0 / frequency)) * window_gain(s - 2j * math.pi * frequency, periods / frequency)


def filter_gain(decay, frequency, periods=DEFAULT_PERIODS):
    """G: the demodulation's gain on a free ring e^{(lambda + i 2 pi f) t}, lambda = `decay` (1/s)."""
    return complex(component_gain(decay + 2j * math.pi * frequency, frequency, periods))


def leakage_bound(decay, frequency, periods=DEFAULT_PERIODS):
    """The relative error of c on a single free ring: the gain on the ring's negative-frequency half
    e^{(conj(lambda) - i 2 pi f) t} over G (about zeta / 2; docs/theory/statistics.md §8)."""
    image = component_gain(np.conj(decay) - 2j * math.pi * frequency, frequency, periods)
    return float(abs(image) / abs(filter_gain(decay, frequency, periods)))


def slam_intervals(t, force, threshold=DEFAULT_THRESHOLD, merge_gap=0.0):
    """(onset, end) times of the slams: where |force| exceeds `threshold` times its largest value.
    Intervals closer than `merge_gap` seconds merge into one slam (pass `filter_support(f2)`)."""
    t = np.asarray(t, dtype=float)
    f = np.abs(np.asarray(force, dtype=float))
    if t.shape != f.shape:
        raise ValueError(f"slam_intervals: t and force differ in shape, {t.shape} and {f.shape}")
    if not (0.0 < threshold < 1.0):
        raise ValueError(f"slam_intervals: threshold must be in (0, 1), got {threshold}")
    peak = float(f.max()) if f.size else 0.0
    if not (peak > 0.0):
        return []
    above = np.concatenate(([False], f > threshold * peak, [False]))
    edges = np.flatnonzero(np.diff(above.astype(int)))
    intervals = []
    for first, last in zip(edges[0::2], edges[1::2] - 1):
        onset, end = float(t[first]), float(t[last])
        if intervals and onset - intervals[-1][1] < merge_gap:
            intervals[-1] = (intervals[-1][0], end)
        else:
            intervals.append((onset, end))
    return intervals


@dataclasses.dataclass
class WhippingPerSlam:
    """What `whipping_per_slam` measured. Amplitudes are in the unit of the signal."""
    frequency: float            # Hz: the demodulation frequency f2
    ring_frequency: float       # Hz: f2 + Im(lambda) / 2 pi, the rings' frequency
    damping_ratio: float        # of the rings: fitted from the free decays, or as given
    damping_fitted: bool
    slams: list                 # [(onset, end)] of the slams measured
    increments: np.ndarray      # complex a_k at each slam's end
    carried: np.ndarray         # |c(t-)| e^{Re(lambda)(e_k - t-)}: what earlier rings left at e_k
    leakage: float              # relative error bound of |c| on a free ring (leakage_bound)

    @property
    def amplitudes(self):
        return np.abs(self.increments)

    def summary(self, after=-math.inf):
        """Mean, sample standard deviation, min, max and count of |a_k| over the slams with onset >= after."""
        pick = np.array([onset >= after for onset, _ in self.slams], dtype=bool)
        a = self.amplitudes[pick] if pick.size else np.array([])
        if a.size == 0:
            return {"mean": math.nan, "std": math.nan, "min": math.nan, "max": math.nan, "count": 0}
        return {"mean": float(a.mean()), "std": float(a.std(ddof=1)) if a.size > 1 else 0.0,
                "min": float(a.min()), "max": float(a.max()), "count": int(a.size)}


def _fit_decay(t, envelope, free):
    """Pooled within-interval weighted least squares of log|c| and unwrapped arg c against t: one
    common slope over all free intervals, an intercept per interval; weights |c|^2."""
    sxx = sxy_log = sxy_arg = 0.0
    for mask in free:
        tt, c = t[mask], envelope[mask]
        if tt.size < 3 or not np.all(np.abs(c) > 0.0):
            continue
        weight = np.abs(c) ** 2
        dt = tt - np.average(tt, weights=weight)
        log_amplitude = np.log(np.abs(c))
        phase = np.unwrap(np.angle(c))
        sxx += float(np.sum(weight * dt * dt))
        sxy_log += float(np.sum(weight * dt * (log_amplitude - np.average(log_amplitude, weights=weight))))
        sxy_arg += float(np.sum(weight * dt * (phase - np.average(phase, weights=weight))))
    if sxx <= 0.0:
        return None
    return sxy_log / sxx, sxy_arg / sxx


def whipping_per_slam(t, whipping, frequency, slams, damping_ratio=None, periods=DEFAULT_PERIODS,
                      min_free_periods=0.5, fit_after=-math.inf):
    """The ring amplitude |a_k| each slam adds to `whipping` (e.g. whipping_vertical_bending_moment
    at a cut) at `frequency` (Hz, the wet 2-node frequency). `slams`: [(onset, end)] in s, sorted,
    at least the filter support apart (`slam_intervals(..., merge_gap=filter_support(f))`).

    lambda is fitted from the free decays between slams after `fit_after` (s; pass the ramp's end:
    during the ramp the wave still grows), intervals of >= `min_free_periods` ring periods once the
    filters' half support h is cut off both ends; with `damping_ratio` given only its frequency
    part is fitted. Slams too near the record's ends to have c at t- and t+ are
    skipped. Raises ValueError on slams out of order or too close, or when lambda cannot be fitted
    and no damping_ratio is given."""
    t = np.asarray(t, dtype=float)
    envelope, inside = demodulate(t, whipping, frequency, periods)
    ring_period = 1.0 / frequency
    half = 0.5 * filter_support(frequency, periods)
    slams = [(float(a), float(b)) for a, b in slams]
    for k, (onset, end) in enumerate(slams):
        if end < onset:
            raise ValueError(f"whipping_per_slam: slam {k} ends ({end} s) before its onset ({onset} s)")
        if k and onset - slams[k - 1][1] < 2.0 * half - 1e-9:
            raise ValueError(f"whipping_per_slam: slams {k - 1} and {k} are {onset - slams[k - 1][1]:.3f} s apart, "
                             f"less than the filter support {2.0 * half:.3f} s: merge them "
                             "(slam_intervals(..., merge_gap=filter_support(f)))")
    # Free decays: between the slams, each end trimmed by h, inside the record.
    bounds = [t[0]] + [x for slam in slams for x in slam] + [t[-1]]
    free = []
    for start, stop in zip(bounds[0::2], bounds[1::2]):
        start = max(start + half, fit_after)
        if stop - half - start >= min_free_periods * ring_period:
            free.append(inside & (t >= start) & (t <= stop - half))
    slopes = _fit_decay(t, envelope, free)
    if slopes is None:
        if damping_ratio is None:
            raise ValueError("whipping_per_slam: no free decay of at least "
                             f"{min_free_periods} ring periods between the slams to fit the damping; give damping_ratio")
        slopes = (None, 0.0)
    ring_frequency = frequency + slopes[1] / (2.0 * math.pi)
    if damping_ratio is None:
        zeta = -slopes[0] / (2.0 * math.pi * ring_frequency)
    else:
        zeta = float(damping_ratio)
    decay = complex(-zeta * 2.0 * math.pi * ring_frequency, slopes[1])
    envelope = envelope / filter_gain(decay, frequency, periods)

    def at(x):
        return complex(np.interp(x, t, envelope.real), np.interp(x, t, envelope.imag))

    measured, increments, carried = [], [], []
    for onset, end in slams:
        before, after = onset - half, end + half
        if before < t[0] + half or after > t[-1] - half:
            continue
        left = at(before) * np.exp(decay * (after - before))
        increments.append((at(after) - left) * np.exp(-decay * (after - end)))
        carried.append(abs(at(before)) * math.exp(decay.real * (end - before)))
        measured.append((onset, end))
    return WhippingPerSlam(frequency=float(frequency), ring_frequency=float(ring_frequency),
                           damping_ratio=float(zeta), damping_fitted=damping_ratio is None, slams=measured,
                           increments=np.array(increments, dtype=complex), carried=np.array(carried),
                           leakage=leakage_bound(decay, frequency, periods))
