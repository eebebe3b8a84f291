"""-threads N on the tools that compute: the log says how many threads run (by default the
cores the process may use), and a count below one is an error that names the option."""

import os
import re
import shutil
import subprocess
import tempfile
import unittest

PROJECT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
BIN = os.environ.get("MPS_BINARY_DIR", os.path.join(PROJECT, "build", "bin"))


def set_entry(path, key, value):
    with open(path) as f:
        text = f.read()
    text, count = re.subn(r"^(%s\s+)[^;]+;" % key, r"\g<1>%s;" % value, text, flags=re.M)
    assert count == 1, (path, key)
    with open(path, "w") as f:
        f.write(text)


class Threads(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.case = tempfile.mkdtemp(prefix="mps-threads-")
        for folder in ("system", "constant"):
            shutil.copytree(os.path.join(PROJECT, "tutorials", "hydrostatic", folder), os.path.join(cls.case, folder))
        set_entry(os.path.join(cls.case, "system", "generateDict"), "l0", "0.02")
        set_entry(os.path.join(cls.case, "system", "controlDict"), "endTime", "0.002")
        cls.tool("mpsGenerate")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.case, ignore_errors=True)

    @classmethod
    def tool(cls, name, *arguments, threadsVariable=None, cores=None):
        env = dict(os.environ, MPS_PROJECT_DIR=PROJECT)
        env.pop("OMP_NUM_THREADS", None)
        if threadsVariable:
            env["OMP_NUM_THREADS"] = threadsVariable
        # cores: run the tool on that many of this process's cores (its CPU affinity).
        pin = (lambda: os.sched_setaffinity(0, sorted(os.sched_getaffinity(0))[:cores])) if cores else None
        return subprocess.run([os.path.join(BIN, name), "-case", cls.case] + list(arguments),
                              capture_output=True, text=True, env=env, preexec_fn=pin)

    def test_solver_log_says_how_many_threads(self):
        done = self.tool("mpsSolve", "-threads", "2")
        self.assertEqual(done.returncode, 0, done.stdout[-2000:] + done.stderr)
        self.assertRegex(done.stdout, r"Threads: 2\b")
        done = self.tool("mpsSolve")
        self.assertEqual(done.returncode, 0, done.stderr)
        # Without OMP_NUM_THREADS: the cores this process may run on.
        self.assertRegex(done.stdout, r"Threads: %d\b" % len(os.sched_getaffinity(0)))

    def test_solver_takes_omp_num_threads_unless_told_otherwise(self):
        done = self.tool("mpsSolve", threadsVariable="1")
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertRegex(done.stdout, r"Threads: 1\b")
        done = self.tool("mpsSolve", "-threads", "2", threadsVariable="1")
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertRegex(done.stdout, r"Threads: 2\b")

    def test_more_threads_than_cores_run_with_a_warning(self):
        done = self.tool("mpsSolve", "-threads", "3", cores=1)
        self.assertEqual(done.returncode, 0, done.stdout[-2000:] + done.stderr)
        self.assertRegex(done.stdout, r"Threads: 3\b")
        # Once, though mpsSolve and its solver both ask for the count.
        self.assertEqual((done.stdout + done.stderr).count("3 threads, more than the 1 core(s) this process may run on"), 1)
        # By default the threads follow the cores, and nothing is said.
        done = self.tool("mpsSolve", cores=1)
        self.assertRegex(done.stdout, r"Threads: 1\b")
        self.assertNotIn("more than the", done.stdout + done.stderr)

    def test_post_processing_tools_take_threads(self):
        for name in ("mpsProbes", "mpsFreeSurface"):
            done = self.tool(name, "-threads", "2", "-time", "0")
            self.assertEqual(done.returncode, 0, name + ": " + done.stdout[-2000:] + done.stderr)
            self.assertIn("Threads: 2", done.stdout, name)

    def test_thread_count_below_one_is_an_error(self):
        for name in ("mpsSolve", "mpsProbes", "mpsFreeSurface"):
            done = self.tool(name, "-threads", "0")
            self.assertNotEqual(done.returncode, 0, name)
            self.assertIn("option -threads: expected a thread count of at least 1, not 0",
                          done.stdout + done.stderr, name)


if __name__ == "__main__":
    unittest.main()
