"""mpsSolve -parallel on two processes (mpirun) gives the one-process run's results: the
hydrostatic and dam-break tutorials at coarse resolution with the pressure solved to 1e-10
and 1e-11, so that the tolerance's effect is small and can be told from the decomposition's. Every particle is
written once, in the one-process order; a run continues on another number of processes; bad
input stops every process with the error at its line. A build without MPI says so."""

import math
import os
import shutil
import subprocess
import tempfile
import unittest

import caseMetrics
import caseRunner
import readers
import variants

HAVE_MPI = os.environ.get("MPS_HAVE_MPI", "1") == "1"
TIGHT = {"system/mpsSolution": {"tolerance": "1e-10"}}
RHO_G = 1000 * 9.81


def final_time(folder):
    times = [name for name in os.listdir(folder) if name.replace(".", "", 1).isdigit()]
    return max(times, key=float)


def largest_difference(a, b):
    return max(abs(x - y) for x, y in zip(a, b))


def largest_distance(a, b):
    return max(math.dist(x, y) for x, y in zip(a, b))


def position_difference(one, two):
    """How far apart the same particle is in two runs at the last write, at most."""
    time = final_time(one)
    return largest_distance(readers.read_field(one, time, "position"), readers.read_field(two, time, "position"))


@unittest.skipUnless(HAVE_MPI, "this build has no MPI (-DMPS_MPI=OFF)")
class Parallel(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.scratch = tempfile.mkdtemp(prefix="mps-parallel-")
        os.environ["MPS_SCRATCH_DIR"] = cls.scratch

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.scratch, ignore_errors=True)

    def assertSameParticles(self, one, two, within=1e-6):
        """The same particles in the same order at the last write: types equal, positions
        within `within` (1 um)."""
        time = final_time(one)
        self.assertEqual(time, final_time(two))
        self.assertEqual(readers.read_field(one, time, "type"), readers.read_field(two, time, "type"))
        self.assertLess(position_difference(one, two), within)

    def test_hydrostatic_on_two_processes(self):
        runs = [variants.run("hydrostatic", l0=0.01, end_time=0.3, extra_changes=TIGHT, label="tight",
                             processes=processes) for processes in (None, 2)]
        log = readers.read_solver_log(os.path.join(runs[1], "log.mpsSolve"))
        self.assertEqual(log["removed"], 0)
        with open(os.path.join(runs[1], "log.mpsSolve")) as stream:
            text = stream.read()
        # The log gives the processes' shares and their communication.
        self.assertIn("Processes: 2, decomposeParDict method recursiveBisection", text)
        self.assertIn("processes: imbalance", text)
        self.assertIn("Pressure solver: PETSc CG (twoLevel)", text)
        for name in ("pressure", "bed"):
            _t, one = readers.sampler_series(runs[0], name, "p")
            _t, two = readers.sampler_series(runs[1], name, "p")
            for a, b in zip(one, two):
                self.assertLess(largest_difference(a, b), 1e-6 * RHO_G * caseMetrics.HYDROSTATIC_DEPTH)
        self.assertSameParticles(*runs)

    def pressure_difference(self, one, two):
        """The largest difference of the wall sensors between two runs; a sensor must be dry
        (NaN) in both or in neither."""
        _t, first = readers.sampler_series(one, "pressure", "p")
        _t, second = readers.sampler_series(two, "pressure", "p")
        largest = 0
        for a, b in zip(first, second):
            self.assertEqual([math.isnan(x) for x in a], [math.isnan(y) for y in b])
            largest = max(largest, largest_difference([x for x in a if not math.isnan(x)],
                                                      [y for y in b if not math.isnan(y)]))
        return largest

    def test_dam_break_on_two_processes(self):
        # To t* = 3.4: the surge has hit the wall (at about 0.49 s) and is rising up it. The
        # runs on one and two processes are compared with the pressure solved to 1e-10 and
        # to 1e-11: the difference after the impact (where the flow amplifies any) must
        # shrink with the tolerance, so it is the solver's tolerance and not a neighbour,
        # a row or a particle the decomposition lost. The two-process run must also lie
        # within twice what the tolerance itself moves the one-process run, as in
        # assertWithinToleranceEffect: how far round-off grows by t* = 3.4 is the flow's own
        # sensitivity (the free surface's flags are decisions at thresholds), not a fixed
        # fraction of rho g H.
        differences = {}
        one_process = {}
        for tolerance in ("1e-10", "1e-11"):
            changes = {"system/mpsSolution": {"tolerance": tolerance}}
            runs = [variants.run("damBreak", l0=0.02, end_time=0.6, extra_changes=changes,
                                 label="tolerance" + tolerance, processes=processes) for processes in (None, 2)]
            for run in runs:
                self.assertEqual(readers.read_solver_log(os.path.join(run, "log.mpsSolve"))["removed"], 0)
            differences[tolerance] = self.pressure_difference(*runs)
            one_process[tolerance] = runs[0]
        tolerance_effect = self.pressure_difference(one_process["1e-10"], one_process["1e-11"])
        # Measured with the compressibility term against the pressure's mean: 0.11 Pa at 1e-10
        # and 0.042 Pa at 1e-11; the tolerance moves one process by 0.14 Pa (the sensors read
        # up to 3 rho g H, 9000 Pa). At 1e-5 of the sensors' values the differences near the
        # floor of the two runs' summation orders, so they halve rather than fall tenfold
        # (with water's compressibility, 10.1 and 0.35 Pa: the free surface's flags amplified
        # the tolerance). A lost neighbour, row or particle would not shrink at all.
        self.assertLess(differences["1e-11"], 0.5 * differences["1e-10"])
        self.assertLess(differences["1e-11"], 2 * tolerance_effect)
        # The front (crossing the cut between the subdomains) to 1 um.
        t_one, (front_one, height_one) = readers.sampler_series(runs[0], "front", "surgeFront")
        t_two, (front_two, height_two) = readers.sampler_series(runs[1], "front", "surgeFront")
        self.assertEqual(t_one, t_two)
        self.assertLess(largest_difference(front_one, front_two), 1e-6)
        self.assertLess(largest_difference(height_one, height_two), 1e-6)
        self.assertSameParticles(*runs)

    def assertWithinToleranceEffect(self, tutorial, l0, end_time, label, changes=None):
        """Runs `tutorial` on one process (PETSc's solve, the pressure to 1e-11 and 1e-10)
        and on two (1e-11), and checks that the two-process run's wall pressures and
        particles differ from the one-process run's by no more than twice what the
        tolerance moves the one-process run, and its front (the farthest particle) by no
        more than twice that or 1 um. Returns the log of the two-process run."""
        def run(tolerance, processes):
            change_set = dict(changes or {})
            solution = [{"tolerance": tolerance}]
            if not processes:
                solution.append(lambda text: text.replace("tolerance", "solver PETSc;\n    tolerance", 1))
            change_set["system/mpsSolution"] = solution
            return variants.run(tutorial, l0=l0, end_time=end_time, extra_changes=change_set,
                                label=label + tolerance, processes=processes)
        one, coarser, two = run("1e-11", None), run("1e-10", None), run("1e-11", 2)
        self.assertLess(self.pressure_difference(one, two), 2 * self.pressure_difference(one, coarser))
        _t, (front_one, _h) = readers.sampler_series(one, "front", "surgeFront")
        _t, (front_two, _h) = readers.sampler_series(two, "front", "surgeFront")
        _t, (front_coarser, _h) = readers.sampler_series(coarser, "front", "surgeFront")
        self.assertLess(largest_difference(front_one, front_two),
                        max(1e-6, 2 * largest_difference(front_one, front_coarser)))
        self.assertSameParticles(one, two, within=2 * position_difference(one, coarser))
        with open(os.path.join(two, "log.mpsSolve")) as stream:
            return stream.read()

    def test_neumann_walls_on_two_processes(self):
        # The paper's wall condition: a wall takes its partner's pressure, and a partner
        # across the cut is another process's. Before the impact the runs on one and two
        # processes agree to the digits written; after it (where rounding grows as much as
        # the tolerance's effect) within twice what the tolerance moves one process
        # (measured: 1.5 Pa against 2.2 Pa, 19 um against 19 um).
        log = self.assertWithinToleranceEffect(
            "damBreak", 0.02, 0.6, "neumann",
            {"system/mpsSchemes": lambda text: text + "wallBoundary neumann;\n"})
        self.assertIn("Pressure solver: PETSc BiCGSTAB (BoomerAMG)", log)

    def test_dam_break3D_on_two_processes(self):
        # Lobovsky's tank in 3D at l0 = 0.025 m (1728 fluid particles) to t* = 3.4, the cut
        # across its length. Measured: the wall pressures 297 Pa apart, as far as the
        # tolerance moves one process (297 Pa, of 4076 Pa at the wall: the free surface's
        # neighbour count makes the flow after the impact this sensitive to rounding; 0.046
        # Pa without it), the front 18 um against 13 um.
        log = self.assertWithinToleranceEffect("damBreak3D", 0.025, 0.6, "tolerance")
        self.assertIn("Processes: 2, decomposeParDict method recursiveBisection", log)

    def test_rebalancing_keeps_the_shares_equal(self):
        # The dam break moves its water from one subdomain into the other: left alone the
        # larger share grows to 1.27 times the mean by 0.6 s; cut anew whenever it is above
        # 1.05 at a check (every 20 steps) it stays below 1.1, and the flow is the same.
        def imbalances(folder):
            with open(os.path.join(folder, "log.mpsSolve")) as stream:
                lines = stream.read().splitlines()
            values = [float(line.split()[2].rstrip(",")) for line in lines if line.startswith("    processes: imbalance")]
            return values, sum(line.startswith("Rebalancing before step") for line in lines)
        changes = {"system/mpsSolution": {"tolerance": "1e-11"}}
        plain = variants.run("damBreak", l0=0.02, end_time=0.6, extra_changes=changes, label="tolerance1e-11",
                             processes=2)
        self.assertGreater(max(imbalances(plain)[0]), 0.2)
        rebalance = dict(changes)
        rebalance["system/decomposeParDict"] = lambda text: text + "rebalance { interval 20; maxImbalance 0.05; }\n"
        balanced = variants.run("damBreak", l0=0.02, end_time=0.6, extra_changes=rebalance, label="rebalanced",
                                processes=2)
        values, count = imbalances(balanced)
        self.assertGreater(count, 0)
        self.assertLess(max(values), 0.1)
        one = variants.run("damBreak", l0=0.02, end_time=0.6, extra_changes=changes, label="tolerance1e-11")
        _t, (front_one, _h) = readers.sampler_series(one, "front", "surgeFront")
        _t, (front_two, _h) = readers.sampler_series(balanced, "front", "surgeFront")
        self.assertLess(largest_difference(front_one, front_two), 1e-6)
        self.assertSameParticles(one, balanced)

    def test_floating_box_on_two_processes(self):
        # The floating box, its particles on both processes (the cut runs through it): its
        # force sums over both, and its motion is the one-process run's. l0 = 0.02 to 0.2 s.
        changes = {"system/mpsSolution": {"tolerance": "1e-11"}}
        runs = [variants.run("floatingBox", l0=0.02, end_time=0.2, extra_changes=changes, label="tolerance1e-11",
                             processes=processes) for processes in (None, 2)]
        one, two = (readers.rigid_body_state(run, "bodies", "box") for run in runs)
        self.assertEqual(one["t"], two["t"])
        weight = max(abs(f[1]) for f in one["force"])
        for key, bound in (("centre", 1e-9), ("U", 1e-8), ("force", 1e-6 * weight)):
            self.assertLess(max(math.dist(a, b) for a, b in zip(one[key], two[key])), bound, key)
        self.assertSameParticles(*runs)

    def test_a_run_continues_on_another_number_of_processes(self):
        # One process to 0.3 s, then two to 0.6 s, against one process all the way.
        whole = variants.run("damBreak", l0=0.02, end_time=0.6, extra_changes=TIGHT, label="tight")
        folder = variants.run("damBreak", l0=0.02, end_time=0.3, extra_changes=TIGHT, label="tight-restart",
                              reuse=False)
        caseRunner.set_entry(os.path.join(folder, "system", "controlDict"), "endTime", "0.6")
        caseRunner.run_tool(folder, "mpsSolve", processes=2)
        with open(os.path.join(folder, "log.mpsSolve")) as stream:
            self.assertIn("Starting from time 0.3", stream.read())
        self.assertSameParticles(whole, folder)

    def test_bad_input_stops_every_process_at_its_line(self):
        folder = variants.run("hydrostatic", l0=0.02, end_time=0.01, label="bad-input")
        def fails(expected):
            with self.assertRaises(RuntimeError) as caught:
                caseRunner.run_tool(folder, "mpsSolve", processes=2)
            self.assertIn(expected, str(caught.exception))
        written = sorted(os.listdir(folder))
        decompose = os.path.join(folder, "system", "decomposeParDict")
        caseRunner.set_entry(decompose, "numberOfSubdomains", "3")
        fails("numberOfSubdomains is 3, but the run has 2 processes (mpirun -np 3 mpsSolve -parallel)\n"
              "    file: %s at line 19." % decompose)
        caseRunner.set_entry(decompose, "numberOfSubdomains", "2")
        caseRunner.set_entry(decompose, "method", "slabs")
        fails("unknown decomposition method 'slabs'; valid names: recursiveBisection simple")
        caseRunner.set_entry(decompose, "method", "recursiveBisection")
        solution = os.path.join(folder, "system", "mpsSolution")
        with open(solution) as stream:
            text = stream.read()
        with open(solution, "w") as stream:
            stream.write(text.replace("tolerance", "solver PCG;\n    tolerance", 1))
        fails("pressure solver PCG (twoLevel) runs on one process; with -parallel use 'solver PETSc;'")
        # Nothing was written over.
        self.assertEqual(sorted(os.listdir(folder)), written + ["log.mpsSolve"] * ("log.mpsSolve" not in written))


@unittest.skipIf(HAVE_MPI, "this build has MPI")
class WithoutMpi(unittest.TestCase):
    def test_parallel_says_this_build_has_no_mpi(self):
        with tempfile.TemporaryDirectory() as folder:
            result = subprocess.run(["mpsSolve", "-case", folder, "-parallel"], capture_output=True, text=True,
                                    env=caseRunner.tool_environment())
        self.assertEqual(result.returncode, 1)
        self.assertIn("this build has no MPI (configured with -DMPS_MPI=OFF)", result.stderr)


if __name__ == "__main__":
    unittest.main()
