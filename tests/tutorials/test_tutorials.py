"""The tutorials run to completion on copies with a shorter end time and a coarser l0, each
showing its key physics: hydrostatic pressure (in 2D and 3D), the impact at P1 (in 2D and
3D), a surge front that only advances, and sloshing at the forcing period. The runs go to a
temporary folder."""

import math
import os
import shutil
import tempfile
import unittest

import caseMetrics
import metrics
import readers
import reference
import variants


class Tutorials(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.scratch = tempfile.mkdtemp(prefix="mps-tutorials-")
        os.environ["MPS_SCRATCH_DIR"] = cls.scratch

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.scratch, ignore_errors=True)

    def test_hydrostatic_stays_at_rest(self):
        # The tutorial's stabilised settings (docs/solver.md, "Two sets of settings") keep
        # the tank at rest: RMS probe speed over 0.5-1 s within 2 % of sqrt(g H).
        folder = variants.run("hydrostatic", l0=0.01, end_time=1.0)
        m = caseMetrics.hydrostatic(folder)
        self.assertLess(m["speedRms"], 0.02 * m["speedScale"])

    def test_hydrostatic_pressure(self):
        # 0.3 s: the still tank settles after about 0.1 s.
        folder = variants.run("hydrostatic", l0=0.01, end_time=0.3)
        m = caseMetrics.hydrostatic(folder)
        # Bed and probes within 5 % of rho g H of the hydrostatic pressure, averaged over
        # the second half of the run; the water stays at rest within 2 % of sqrt(g H).
        self.assertLess(abs(m["bedError"]), 0.05)
        for error in m["probeErrors"]:
            self.assertLess(abs(error), 0.05)
        self.assertLess(m["speedRms"], 0.02 * m["speedScale"])

    def test_hydrostatic3D_pressure_and_rest(self):
        # 3D: 10 x 10 x 10 fluid particles at l0 = 0.02 for 0.3 s. The surface particles,
        # the top layer's centres l0/2 below the water's top, carry p = 0, so the pressure
        # is rho g (H - l0/2 - y): the bed and the probes sit l0 / (2 H) below rho g (H - y),
        # within 0.5 % of rho g H; the water stays at rest within 2 % of sqrt(g H).
        l0 = 0.02
        folder = variants.run("hydrostatic3D", l0=l0, end_time=0.3)
        m = caseMetrics.hydrostatic(folder, caseMetrics.HYDROSTATIC3D_DEPTH)
        surfaceOffset = l0 / 2 / caseMetrics.HYDROSTATIC3D_DEPTH
        self.assertLess(abs(m["bedError"] + surfaceOffset), 0.005)
        for error in m["probeErrors"]:
            self.assertLess(abs(error + surfaceOffset), 0.005)
        self.assertLess(m["speedRms"], 0.02 * m["speedScale"])

    def test_dam_break_impact_at_P1(self):
        folder = variants.run("damBreak", l0=0.02, end_time=0.6)
        m = caseMetrics.damBreak(folder)
        # The surge reaches the wall near the measured first rise, with a positive peak.
        self.assertLess(abs(m["riseError"]), 0.4)
        self.assertGreater(m["peaks"][1], 0.5)

    def test_dam_break3D_impact_at_P1(self):
        # 3D at l0 = 0.025 (1728 fluid particles, 6 across the tank's width) to t* = 3.4: the
        # surge reaches the sensors on the downstream wall's centre line near the measured
        # first rise, with a positive peak and nothing lost; the wave gauge at x = 0.3 m, a
        # vertical line at (x, z), reads the column's height H (within l0/2) before the
        # rarefaction wave reaches it (t = 0.3 m / sqrt(g H) = 0.17 s).
        l0 = 0.025
        folder = variants.run("damBreak3D", l0=l0, end_time=0.6)
        m = caseMetrics.damBreak(folder)
        self.assertLess(abs(m["riseError"]), 0.4)
        self.assertGreater(m["peaks"][1], 0.5)
        self.assertEqual(readers.read_solver_log(os.path.join(folder, "log.mpsSolve"))["removed"], 0)
        _t, (h1, *_others) = readers.sampler_series(folder, "gauges", "height")
        self.assertLess(abs(h1[0] - reference.LOBOVSKY_H), l0 / 2)

    def test_martin_moyce_front_advances(self):
        folder = variants.run("damBreakMartinMoyce", l0=0.01, end_time=0.15)
        T, Z = caseMetrics.martinMoyce_series(folder)
        l0 = caseMetrics.case_l0(folder)
        # The front only advances (within the l0/2 of a particle), and has moved by T = 2.
        self.assertLess(metrics.largest_retreat(Z), 0.5 * l0 / caseMetrics.MARTIN_MOYCE_WIDTH)
        self.assertGreater(metrics.interpolate(T, Z, 2.0), 1.5)

    def test_sloshing_follows_the_forcing_period(self):
        folder = variants.run("sloshing", l0=0.01, end_time=4.0)
        m = caseMetrics.sloshing(folder, skip=1.3)
        forcing = 2 * math.pi / 4.8332
        t, heights = m["elevation"]
        left = [h for tk, h in zip(t, heights[0]) if tk > 1.3]
        self.assertGreater(max(left) - min(left), 0.02)   # it oscillates, by centimetres
        self.assertAlmostEqual(m["period"] / forcing, 1.0, delta=0.1)


if __name__ == "__main__":
    unittest.main()
