"""Metrics of tutorials/validation on synthetic series whose answers are known."""

import contextlib
import math
import os
import tempfile
import unittest

import metrics
import readers
import reference


@contextlib.contextmanager
def scratch_file(text, suffix):
    """A temporary file holding `text`, removed afterwards; yields its path."""
    with tempfile.NamedTemporaryFile("w", suffix=suffix, delete=False) as f:
        f.write(text)
    try:
        yield f.name
    finally:
        os.unlink(f.name)


def sampled(f, start, end, count):
    t = [start + (end - start) * k / (count - 1) for k in range(count)]
    return t, [f(tk) for tk in t]


class Interpolation(unittest.TestCase):
    def test_linear_series_is_reproduced_between_samples(self):
        t, y = sampled(lambda x: 3 * x + 1, 0, 2, 5)
        self.assertAlmostEqual(metrics.interpolate(t, y, 1.3), 4.9)
        self.assertIsNone(metrics.interpolate(t, y, 2.5))


class FirstRise(unittest.TestCase):
    def test_ramp_crosses_threshold_where_expected(self):
        t, y = sampled(lambda x: max(0.0, x - 2.0), 0, 4, 41)
        self.assertAlmostEqual(metrics.first_rise(t, y, 0.1), 2.1, places=9)

    def test_never_rising_series_has_no_rise(self):
        t, y = sampled(lambda x: 0.0, 0, 1, 11)
        self.assertIsNone(metrics.first_rise(t, y, 0.1))


class Peak(unittest.TestCase):
    def test_peak_of_gaussian_within_window(self):
        t, y = sampled(lambda x: 2 * math.exp(-(x - 3) ** 2) + math.exp(-(x - 7) ** 2), 0, 10, 1001)
        when, value = metrics.peak(t, y, 0, 5)
        self.assertAlmostEqual(when, 3.0, places=9)
        self.assertAlmostEqual(value, 2.0, places=6)  # the second bump adds exp(-16)
        when, value = metrics.peak(t, y, 5, 10)
        self.assertAlmostEqual(when, 7.0, places=9)

    def test_nan_samples_are_ignored(self):
        self.assertEqual(metrics.peak([0, 1, 2], [1.0, math.nan, 0.5], 0, 2), (0, 1.0))


class RmsError(unittest.TestCase):
    def test_constant_offset_gives_offset(self):
        t, y = sampled(math.sin, 0, 10, 2001)
        t_ref, y_ref = sampled(lambda x: math.sin(x) - 0.25, 0, 10, 301)
        self.assertAlmostEqual(metrics.rms_error(t, y, t_ref, y_ref, 2, 7), 0.25, places=6)

    def test_sine_difference_gives_amplitude_over_sqrt2(self):
        t, y = sampled(lambda x: 0.0, 0, 100, 11)
        t_ref, y_ref = sampled(lambda x: math.sin(2 * math.pi * x), 0, 100, 100001)
        self.assertAlmostEqual(metrics.rms_error(t, y, t_ref, y_ref), 1 / math.sqrt(2), places=4)

    def test_disjoint_series_are_an_error(self):
        with self.assertRaises(ValueError):
            metrics.rms_error([0, 1], [0, 0], [5, 6], [0, 0])


class Noise(unittest.TestCase):
    def test_fast_ripple_on_slow_signal_is_measured_alone(self):
        ripple = 0.1

        def signal(x):
            return x ** 2 / 10 + ripple * math.sin(2 * math.pi * 50 * x)

        t, y = sampled(signal, 0, 4, 40001)
        # A window of exactly one ripple period removes it from the low-pass.
        self.assertAlmostEqual(metrics.noise_rms(t, y, 1 / 50, 1, 3), ripple / math.sqrt(2), places=3)

    def test_smooth_signal_has_no_noise(self):
        t, y = sampled(lambda x: 2 * x + 1, 0, 1, 1001)
        self.assertLess(metrics.noise_rms(t, y, 0.05, 0.1, 0.9), 1e-9)


    def test_uneven_sampling_keeps_a_linear_signal(self):
        t = [0.0, 0.01, 0.05, 0.06, 0.2, 0.21, 0.22, 0.5, 0.7, 1.0]
        y = [4 * tk - 1 for tk in t]
        smooth = metrics.moving_average(t, y, 0.1)
        for tk, sk in zip(t, smooth):
            if 0.05 <= tk <= 0.95:
                self.assertAlmostEqual(sk, 4 * tk - 1, places=12)


class Period(unittest.TestCase):
    def test_period_of_shifted_sine(self):
        t, y = sampled(lambda x: 5 + math.sin(2 * math.pi * x / 1.3 + 0.4), 0, 13, 13001)
        self.assertAlmostEqual(metrics.mean_period(t, y), 1.3, places=4)

    def test_band_ignores_noise_around_the_mean(self):
        # A 1.3 s oscillation with a fast ripple that crosses the mean many times per period.
        t, y = sampled(lambda x: math.sin(2 * math.pi * x / 1.3) + 0.2 * math.sin(2 * math.pi * 40 * x),
                       0, 13, 26001)
        self.assertLess(metrics.mean_period(t, y), 0.5)
        self.assertAlmostEqual(metrics.mean_period(t, y, band=0.5), 1.3, delta=0.01)

    def test_standard_deviation_of_a_sine(self):
        t, y = sampled(lambda x: 3 + 2 * math.sin(2 * math.pi * x), 0, 1, 100001)
        self.assertAlmostEqual(metrics.standard_deviation(y), 2 / math.sqrt(2), places=4)

    def test_first_mode_deep_and_shallow_limits(self):
        # Deep water: T = 2 pi / sqrt(g k); shallow water: T = 2 L / sqrt(g h).
        self.assertAlmostEqual(metrics.sloshing_first_mode_period(1.0, 50.0),
                               2 * math.pi / math.sqrt(9.81 * math.pi), places=9)
        self.assertAlmostEqual(metrics.sloshing_first_mode_period(100.0, 0.01) /
                               (2 * 100.0 / math.sqrt(9.81 * 0.01)), 1.0, places=5)


class TimeAverage(unittest.TestCase):
    def test_linear_series_averages_to_its_midpoint_value(self):
        t = [0.0, 0.1, 0.15, 0.6, 1.0]
        y = [2 * tk + 1 for tk in t]
        self.assertAlmostEqual(metrics.time_average(t, y, 0.2, 0.8), 2.0, places=12)

    def test_uneven_steps_are_weighted_by_length(self):
        # 1 for nine tenths of the time, 0 for the last tenth: 0.9, whatever the sample count.
        t = [0.0, 0.3, 0.6, 0.9, 0.9000001, 0.95, 1.0]
        y = [1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0]
        self.assertAlmostEqual(metrics.time_average(t, y, 0, 1), 0.9, places=6)

    def test_window_outside_the_series_is_an_error(self):
        with self.assertRaises(ValueError):
            metrics.time_average([0, 1], [0, 0], 2, 3)


class Retreat(unittest.TestCase):
    def test_advancing_front_never_retreats(self):
        self.assertEqual(metrics.largest_retreat([0.1, 0.1, 0.2, 0.5, 0.5, 0.9]), 0.0)

    def test_worst_fall_below_the_running_maximum(self):
        self.assertAlmostEqual(metrics.largest_retreat([0, 3, 2.5, 4, 1.5, 5, 4.9]), 2.5)


class ParetoFront(unittest.TestCase):
    def test_dominated_points_are_left_out(self):
        points = [(10, 1.0), (1, 5.0), (5, 2.0), (6, 3.0), (5, 2.5), (20, 1.0)]
        self.assertEqual(metrics.pareto_front(points), [1, 2, 0])


class Readers(unittest.TestCase):
    def test_probe_file_with_nan_and_restart_folders(self):
        with tempfile.TemporaryDirectory() as case:
            for start, rows in (("0", [(0.0, 1.0, "NaN"), (0.1, 2.0, 3.0), (0.2, 9.0, 9.0)]),
                                ("0.15", [(0.2, 4.0, 5.0), (0.3, 6.0, 7.0)])):
                folder = os.path.join(case, "postProcessing", "probes", start)
                os.makedirs(folder)
                with open(os.path.join(folder, "p"), "w") as f:
                    f.write("# Probe 0 (1 0 0)\n# Probe 1 (2 0 0)\n#       Probe    0    1\n#       Time\n")
                    for row in rows:
                        f.write("%s %s %s\n" % row)
            t, series = readers.sampler_series(case, "probes", "p")
            self.assertEqual(t, [0.0, 0.1, 0.2, 0.3])
            self.assertEqual(series[0], [1.0, 2.0, 4.0, 6.0])
            self.assertTrue(math.isnan(series[1][0]))

    def test_bad_row_names_file_and_line(self):
        with scratch_file("# x y\n1 2\n3 oops\n", ".dat") as path:
            with self.assertRaisesRegex(ValueError, r"\.dat:3: expected numbers"):
                readers.read_columns(path)

    def test_solver_log_summary(self):
        log = ("Starting from time 0 (step 0): 450 fluid, 142 wall, 296 dummy particles\n"
               "Time = 0.001 deltaT = 0.001\n\nExecutionTime = 12.5 s  (100 steps)\nStage times:\n"
               "    stage                 seconds    share us/particle-step\n"
               "    neighbours             2.0000    20.0%           1.0000\n"
               "    solve                  8.0000    80.0%           4.0000\n"
               "    total                 10.0000   100.0%           5.0000\n"
               "Fluid particle-steps: 2e+06, 160000 per second, 6.25 us per particle-step\n"
               "Particles removed (left the domain): 3, of which 2 through its open faces; "
               "pressure solves not converged: 1\n")
        with scratch_file(log, ".log") as path:
            summary = readers.read_solver_log(path)
        self.assertEqual(summary["steps"], 100)
        self.assertEqual(summary["wallTime"], 12.5)
        self.assertEqual(summary["stages"], {"neighbours": 2.0, "solve": 8.0})
        self.assertEqual(summary["usPerParticleStep"], 6.25)
        self.assertEqual((summary["removed"], summary["outflow"], summary["failedSolves"]), (3, 2, 1))
        self.assertEqual(summary["fluidParticles"], 450)

    def test_unfinished_solver_log_is_named(self):
        with scratch_file("Time = 0.001 deltaT = 0.001\n", ".log") as path:
            with self.assertRaisesRegex(ValueError, r"\.log: no run summary"):
                readers.read_solver_log(path)

    def test_martin_moyce_front_starts_at_the_column_width(self):
        t, z = readers.martin_moyce_front()
        self.assertGreater(z[0], 1.0)
        self.assertLess(z[0], 1.3)
        self.assertEqual(metrics.largest_retreat(z), 0.0)

    def test_lobovsky_sensor_one_rises_where_the_data_readme_says(self):
        t, p = readers.lobovsky_pressure(1)
        self.assertAlmostEqual(metrics.first_rise(t, p, reference.LOBOVSKY_RISE_THRESHOLD),
                               reference.LOBOVSKY_FIRST_RISE, places=2)


if __name__ == "__main__":
    unittest.main()
