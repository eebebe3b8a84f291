"""benchmarks/compareRevisions: both sides run the same tutorial in turn and the ratio is
reported; bad arguments are errors that say what was wrong. The revision side reuses the
current build (-revisionBuild), so the test builds nothing; it asserts no timing."""

import os
import re
import subprocess
import tempfile
import unittest

PROJECT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
SCRIPT = os.path.join(PROJECT, "benchmarks", "compareRevisions")
BUILD = os.path.dirname(os.environ.get("MPS_BINARY_DIR", os.path.join(PROJECT, "build", "bin")))


def compare(*arguments):
    with tempfile.TemporaryDirectory(prefix="mps-compareRevisions-") as scratch:
        done = subprocess.run([SCRIPT, "-scratch", scratch, "-build", BUILD] + list(arguments),
                              capture_output=True, text=True)
        return done.returncode, done.stdout, done.stderr


class CompareRevisions(unittest.TestCase):
    def test_both_sides_run_the_same_case_and_the_ratio_is_reported(self):
        code, out, err = compare("-case", "hydrostatic", "-l0", "0.02", "-endTime", "0.02", "-runs", "2",
                                 "-revisionBuild", BUILD, "HEAD")
        self.assertEqual(code, 0, err)
        self.assertEqual(len(re.findall(r"^pair \d: revision [0-9.]+ s, current [0-9.]+ s", out, re.M)), 2)
        steps = dict(re.findall(r"^(revision|current)\s+\S+\s+\S+\s+\S+\s+(\d+)", out, re.M))
        self.assertEqual(set(steps), {"revision", "current"}, out)
        self.assertEqual(steps["revision"], steps["current"])  # one code, one case: one step count
        self.assertGreater(int(steps["current"]), 0)
        self.assertRegex(out, r"current/revision wall time, pair by pair: min [0-9.e+-]+, median [0-9.e+-]+")

    def test_unknown_revision_is_an_error(self):
        code, out, err = compare("no-such-revision")
        self.assertEqual(code, 1)
        self.assertIn("'no-such-revision' names no commit", err)

    def test_bad_numbers_are_errors(self):
        self.assertIn("-runs takes a positive whole number, not 'x'", compare("-runs", "x", "HEAD")[2])
        self.assertIn("'-1' is not a positive number", compare("-l0", "-1", "HEAD")[2])
        self.assertIn("thread count is a positive whole number, not '0'", compare("-threads", "0", "HEAD")[2])

    def test_unknown_tutorial_is_an_error(self):
        code, out, err = compare("-case", "noSuchTutorial", "HEAD")
        self.assertEqual(code, 1)
        self.assertIn("no tutorial 'noSuchTutorial'", err)


if __name__ == "__main__":
    unittest.main()
