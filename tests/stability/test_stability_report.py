"""tutorials/stability/stability.py on a synthetic run whose figures are known."""

import math
import os
import subprocess
import tempfile
import unittest

import stability

COLUMNS = ("time step deltaT particles freeSurface maxSpeed maxPressure minPairDistance "
           "densityDeviation removed kineticEnergy potentialEnergy totalEnergy energyChange "
           "speedRatio densityDeviationMax deepSurface pressureIterations pressureConverged outflow")


def write_run(folder, rows, log="ExecutionTime = 1.5 s  (3 steps)\n", status=0):
    statistics = os.path.join(folder, "postProcessing", "statistics", "0")
    os.makedirs(statistics)
    with open(os.path.join(statistics, "solverStatistics.dat"), "w") as stream:
        stream.write("# initialEnergy 10\n# referenceHeight 0\n# height 0.2\n# g 9.81\n")
        stream.write("# " + COLUMNS + "\n")
        for row in rows:
            stream.write(" ".join(str(value) for value in row) + "\n")
    with open(os.path.join(folder, "log.mpsSolve"), "w") as stream:
        stream.write(log)
    with open(os.path.join(folder, "runInfo"), "w") as stream:
        stream.write("case demo\nl0 0.01\nendTime 0.003\nmodels (gravity)\nstatus %d\n"
                     "wallTime 2.5\n" % status)


def row(time, min_pair, deviation, removed, energy_change, speed_ratio, converged, outflow=0):
    return (time, int(time * 1000), 0.001, 100, 5, 1.0, 10.0, min_pair, deviation, removed,
            1.0, 9.0, 10.0, energy_change, speed_ratio, 4 * deviation, 0, 12, converged, outflow)


class Summary(unittest.TestCase):
    def test_figures_of_a_run_are_its_extremes_and_means(self):
        with tempfile.TemporaryDirectory() as folder:
            write_run(folder, [row(0.001, 0.9, 0.01, 0, 0.001, 0.5, 1),
                               row(0.002, 0.4, 0.03, 1, 0.05, 1.5, 0),
                               row(0.003, 0.6, 0.02, 3, -0.01, 1.0, 1, outflow=1)])
            figures = stability.summarise(folder)
        self.assertEqual(figures["lost"], 2)  # removed, less the outflow through open faces
        self.assertEqual(figures["outflow"], 1)
        self.assertAlmostEqual(figures["minPairDistance"], 0.4)
        self.assertAlmostEqual(figures["maxSpeedRatio"], 1.5)
        self.assertAlmostEqual(figures["maxEnergyGrowth"], 0.05)
        self.assertEqual(figures["nonConverged"], 1)
        self.assertAlmostEqual(figures["densityErrorMean"], 0.02)
        self.assertAlmostEqual(figures["densityErrorMax"], 0.12)
        self.assertAlmostEqual(figures["solverTime"], 1.5)
        self.assertFalse(figures["nonFiniteOutput"])
        self.assertIsNone(figures["fatal"])

    def test_a_fatal_stop_and_garbage_are_told_apart_from_no_pairs(self):
        with tempfile.TemporaryDirectory() as folder:
            write_run(folder, [row(0.001, float("inf"), 0.0, 0, 0.0, 0.1, 1)],
                      log="\n--> FATAL ERROR: non-finite value after the pressure correction\n",
                      status=1)
            figures = stability.summarise(folder)
        self.assertFalse(figures["nonFiniteOutput"])  # inf pair distance: no pair at all
        self.assertTrue(math.isinf(figures["minPairDistance"]))
        self.assertIn("non-finite", figures["fatal"])
        with tempfile.TemporaryDirectory() as folder:
            write_run(folder, [row(0.001, 0.9, 0.0, 0, float("nan"), 0.1, 1)])
            self.assertFalse(stability.summarise(folder)["nonFiniteOutput"])
        with tempfile.TemporaryDirectory() as folder:
            garbage = list(row(0.001, 0.9, 0.0, 0, 0.0, 0.1, 1))
            garbage[10] = float("nan")  # kinetic energy
            write_run(folder, [tuple(garbage)])
            self.assertTrue(stability.summarise(folder)["nonFiniteOutput"])

    def test_a_statistics_file_without_column_names_is_an_error_naming_it(self):
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "solverStatistics.dat")
            with open(path, "w") as stream:
                stream.write("0.001 1 2\n")
            with self.assertRaisesRegex(ValueError, "solverStatistics.dat: no '# time step"):
                stability.read_statistics(path)


class RunCase(unittest.TestCase):
    """tutorials/stability/runCase's -settings: the set's #includeEtc lines end the copy's
    dictionaries; an unknown set is refused before anything runs."""

    STABILITY = os.path.dirname(os.path.abspath(stability.__file__))

    def test_an_unknown_settings_name_is_refused(self):
        with tempfile.TemporaryDirectory() as folder:
            dest = os.path.join(folder, "run")
            result = subprocess.run([os.path.join(self.STABILITY, "runCase"), "-settings", "nope",
                                     os.path.join(self.STABILITY, "stillTank"), dest],
                                    capture_output=True, text=True)
            self.assertEqual(result.returncode, 1)
            self.assertIn("runCase: no settings 'nope' (etc/caseDicts/nope/mpsSchemes)", result.stderr)
            self.assertFalse(os.path.exists(os.path.join(dest, "log.mpsSolve")))

    def test_the_paper_set_ends_each_dictionary_and_is_recorded(self):
        # Stand-ins for the tools on PATH: the copy's Allrun runs them, nothing is solved.
        with tempfile.TemporaryDirectory() as folder:
            tools = os.path.join(folder, "bin")
            os.makedirs(tools)
            for tool in ("mpsGenerate", "mpsSolve"):
                path = os.path.join(tools, tool)
                with open(path, "w") as stream:
                    stream.write("#!/bin/sh\nexit 0\n")
                os.chmod(path, 0o755)
            dest = os.path.join(folder, "run")
            environment = dict(os.environ, PATH=tools + os.pathsep + os.environ["PATH"])
            result = subprocess.run([os.path.join(self.STABILITY, "runCase"), "-settings", "paper",
                                     os.path.join(self.STABILITY, "stillTank"), dest],
                                    capture_output=True, text=True, env=environment)
            self.assertEqual(result.returncode, 0, result.stderr)
            for name in ("system/mpsSchemes", "constant/mpsModels", "system/controlDict"):
                with open(os.path.join(dest, name)) as stream:
                    last = stream.read().strip().splitlines()[-1]
                self.assertEqual(last, '#includeEtc "caseDicts/paper/%s"' % name.split("/")[1])
            with open(os.path.join(dest, "runInfo")) as stream:
                self.assertIn("settings paper\n", stream.read())


class Allreport(unittest.TestCase):
    """tutorials/stability/Allreport's variants: the default method (all), the paper's set
    (paper) and the default method without its models; any other name is refused before
    anything runs."""

    STABILITY = os.path.dirname(os.path.abspath(stability.__file__))

    def test_an_unknown_variant_is_refused_naming_the_known_ones(self):
        with tempfile.TemporaryDirectory() as folder:
            result = subprocess.run([os.path.join(self.STABILITY, "Allreport"), "-cases", "stillTank",
                                     "-variants", "all stabilised", "-runs", folder],
                                    capture_output=True, text=True)
            self.assertEqual(result.returncode, 1)
            self.assertIn("Allreport: unknown variant 'stabilised' (all paper noShifting noCollision neither)",
                          result.stderr)
            self.assertEqual(os.listdir(folder), [])


if __name__ == "__main__":
    unittest.main()
