"""Accuracy metrics for the validation scripts: pure Python, so any python3 runs them.

Series are (t, y) pairs of equal-length sequences with t increasing. Every function is
tested on synthetic series with known answers in tests/validation/test_metrics.py.
"""

import bisect
import math


def interpolate(t, y, at):
    """Linear interpolation of the series (t, y) at time `at`; None outside its range."""
    if not t or at < t[0] or at > t[-1]:
        return None
    k = bisect.bisect_left(t, at)
    if t[k] == at:
        return y[k]
    t0, t1, y0, y1 = t[k - 1], t[k], y[k - 1], y[k]
    return y0 + (y1 - y0) * (at - t0) / (t1 - t0)


def first_rise(t, y, threshold):
    """First time the series exceeds `threshold`, interpolated between samples; None if never."""
    for k, value in enumerate(y):
        if value > threshold:
            if k == 0:
                return t[0]
            t0, t1, y0, y1 = t[k - 1], t[k], y[k - 1], y[k]
            return t0 + (threshold - y0) * (t1 - t0) / (y1 - y0)
    return None


def peak(t, y, start, end):
    """(time, value) of the largest sample with start <= t <= end; None if there is none."""
    best = None
    for tk, yk in zip(t, y):
        if start <= tk <= end and not math.isnan(yk) and (best is None or yk > best[1]):
            best = (tk, yk)
    return best


def rms_error(t, y, t_ref, y_ref, start=-math.inf, end=math.inf):
    """RMS of y - y_ref at the reference times within [start, end] that both series cover."""
    squares = []
    for tk, rk in zip(t_ref, y_ref):
        if start <= tk <= end:
            value = interpolate(t, y, tk)
            if value is not None and not math.isnan(value) and not math.isnan(rk):
                squares.append((value - rk) ** 2)
    if not squares:
        raise ValueError("the series share no time within [%g, %g]" % (start, end))
    return math.sqrt(sum(squares) / len(squares))


def moving_average(t, y, window):
    """Centred moving average of the piecewise-linear series over `window` (time units):
    the low-pass of the series. It integrates in time, so uneven sampling (adjustable time
    steps) is weighted correctly and a linear signal is reproduced exactly; near the ends
    the window is clipped to the series."""
    cumulative = [0.0]
    for k in range(1, len(t)):
        cumulative.append(cumulative[-1] + (t[k] - t[k - 1]) * (y[k] + y[k - 1]) / 2)

    def integral_to(x):
        k = min(max(bisect.bisect_right(t, x), 1), len(t) - 1)
        slope = (y[k] - y[k - 1]) / (t[k] - t[k - 1])
        dx = x - t[k - 1]
        return cumulative[k - 1] + dx * (y[k - 1] + slope * dx / 2)

    averaged = []
    for tk in t:
        lo, hi = max(t[0], tk - window / 2), min(t[-1], tk + window / 2)
        averaged.append((integral_to(hi) - integral_to(lo)) / (hi - lo))
    return averaged


def noise_rms(t, y, window, start=-math.inf, end=math.inf):
    """RMS of the series minus its moving average, over the samples within [start, end]:
    the high-frequency fluctuation that particle methods add to a pressure signal."""
    smooth = moving_average(t, y, window)
    squares = [(yk - sk) ** 2 for tk, yk, sk in zip(t, y, smooth) if start <= tk <= end]
    if not squares:
        raise ValueError("no sample within [%g, %g]" % (start, end))
    return math.sqrt(sum(squares) / len(squares))


def mean_period(t, y, band=0.0):
    """Mean period from the upward crossings of the series' mean, interpolated in time;
    None when there are fewer than two crossings. With `band` > 0 a crossing counts only
    after the series has been more than `band` below the mean since the last one, so noise
    around the mean does not add crossings (a Schmitt trigger)."""
    mean = sum(y) / len(y)
    crossings = []
    armed = band <= 0
    for k in range(1, len(y)):
        a, b = y[k - 1] - mean, y[k] - mean
        if a < -band:
            armed = True
        if armed and a < 0 <= b:
            crossings.append(t[k - 1] + (t[k] - t[k - 1]) * (-a) / (b - a))
            armed = band <= 0
    if len(crossings) < 2:
        return None
    return (crossings[-1] - crossings[0]) / (len(crossings) - 1)


def standard_deviation(y):
    mean = sum(y) / len(y)
    return math.sqrt(sum((v - mean) ** 2 for v in y) / len(y))


def sloshing_first_mode_period(length, depth, g=9.81):
    """Linear first-mode period of a rectangular tank: 2 pi / sqrt(g k tanh(k h)), k = pi / L."""
    k = math.pi / length
    return 2 * math.pi / math.sqrt(g * k * math.tanh(k * depth))


def wave_number(period, depth, g=9.81):
    """k of linear waves of this period in water this deep: omega^2 = g k tanh(k h), by
    fixed-point iteration from the deep-water value."""
    omega = 2 * math.pi / period
    k = omega * omega / g
    for _ in range(200):
        k = omega * omega / (g * math.tanh(k * depth))
    return k


def piston_height_ratio(period, depth, g=9.81):
    """Wave height over piston stroke of linear wave-maker theory (Dean & Dalrymple,
    "Water wave mechanics for engineers and scientists", 1991, section 6.2):
    H/S = 2 (cosh 2kh - 1) / (sinh 2kh + 2kh)."""
    kh2 = 2 * wave_number(period, depth, g) * depth
    return 2 * (math.cosh(kh2) - 1) / (math.sinh(kh2) + kh2)


def group_velocity(period, depth, g=9.81):
    """c_g = (omega/k) (1 + 2kh / sinh 2kh) / 2: the speed the front of a wave train moves at."""
    k = wave_number(period, depth, g)
    kh2 = 2 * k * depth
    return 2 * math.pi / period / k * 0.5 * (1 + kh2 / math.sinh(kh2))


def harmonic_amplitude(t, y, period, start, end):
    """The amplitude of the series' component at this period over [start, end]: the least-
    squares fit of mean + a cos(omega t) + b sin(omega t) to the samples, sqrt(a^2 + b^2).
    Over whole periods it leaves out the mean and the higher harmonics of a steep wave."""
    omega = 2 * math.pi / period
    rows = [(1.0, math.cos(omega * tk), math.sin(omega * tk), yk) for tk, yk in zip(t, y) if start <= tk <= end]
    if len(rows) < 4:
        raise ValueError("too few samples in [%g, %g]" % (start, end))
    # Normal equations of the 3-parameter fit, solved by Gaussian elimination.
    a = [[sum(r[i] * r[j] for r in rows) for j in range(3)] + [sum(r[i] * r[3] for r in rows)] for i in range(3)]
    for i in range(3):
        for j in range(i + 1, 3):
            f = a[j][i] / a[i][i]
            a[j] = [x - f * y for x, y in zip(a[j], a[i])]
    c = [0.0, 0.0, 0.0]
    for i in (2, 1, 0):
        c[i] = (a[i][3] - sum(a[i][j] * c[j] for j in range(i + 1, 3))) / a[i][i]
    return math.hypot(c[1], c[2])


def time_average(t, y, start, end):
    """Mean of the piecewise-linear series over [start, end] (clipped to the series), by the
    trapezoidal rule, so uneven time steps are weighted by their length."""
    lo, hi = max(start, t[0]), min(end, t[-1])
    if hi <= lo:
        raise ValueError("the series does not cover [%g, %g]" % (start, end))
    points = [(lo, interpolate(t, y, lo))]
    points += [(tk, yk) for tk, yk in zip(t, y) if lo < tk < hi]
    points.append((hi, interpolate(t, y, hi)))
    area = sum((b[0] - a[0]) * (a[1] + b[1]) / 2 for a, b in zip(points, points[1:]))
    return area / (hi - lo)


def largest_retreat(y):
    """How far the series falls below its running maximum at worst: 0 for a series that
    never goes back (a surge front that only advances)."""
    highest, retreat = -math.inf, 0.0
    for value in y:
        highest = max(highest, value)
        retreat = max(retreat, highest - value)
    return retreat


def pareto_front(points):
    """Indices of the (cost, error) points that no other point beats in both: cheaper or as
    cheap and at least as accurate, one of them strictly. Sorted by cost."""
    front = []
    for i, (cost, error) in enumerate(points):
        dominated = any(c <= cost and e <= error and (c < cost or e < error)
                        for j, (c, e) in enumerate(points) if j != i)
        if not dominated:
            front.append(i)
    return sorted(front, key=lambda i: points[i][0])
