"""The tutorials run to completion on copies with a shorter end time and a coarser l0, each
showing its key physics: hydrostatic pressure (in 2D and 3D), the impact at P1 (in 2D and
3D), a surge front that only advances, sloshing at the forcing period (with the tank as a
frame and as moving walls), a piston's waves against wave-maker theory, and a surge that
hits a box read from an STL file. The runs go to a temporary folder."""

import math
import os
import shutil
import tempfile
import unittest

import caseMetrics
import caseRunner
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
        # The default method keeps the tank at rest: RMS probe speed over 0.5-1 s within 2 %
        # of sqrt(g H).
        folder = variants.run("hydrostatic", l0=0.01, end_time=1.0)
        m = caseMetrics.hydrostatic(folder)
        self.assertLess(m["speedRms"], 0.02 * m["speedScale"])

    def test_hydrostatic_without_shifting_stays_up_and_shifting_calms_it(self):
        # The base scheme needs no shifting to survive: without it the still tank (l0 = 0.01,
        # 3 s) loses nothing and stays within the rest bound (RMS probe speed over the
        # second half within 2 % of sqrt(g H), about 0.8 % here); shifting lowers that
        # noise (1e-4 with it), as the paper says it should.
        without = variants.run("hydrostatic", l0=0.01, variant="noShifting", end_time=3.0)
        with_shifting = variants.run("hydrostatic", l0=0.01, end_time=3.0)
        self.assertEqual(readers.read_solver_log(os.path.join(without, "log.mpsSolve"))["removed"], 0)
        m_without = caseMetrics.hydrostatic(without)
        m_with = caseMetrics.hydrostatic(with_shifting)
        self.assertLess(m_without["speedRms"], 0.02 * m_without["speedScale"])
        for error in m_without["probeErrors"]:
            self.assertLess(abs(error), 0.05)
        self.assertLess(m_with["speedRms"], 0.5 * m_without["speedRms"])

    def test_hydrostatic_fine_stays_at_rest(self):
        # At l0 = 0.005 (4800 fluid particles) to 1.6 s: without the free surface's neighbour
        # count (`neighbours 0`) a pair drawn apart beside the bed sensor becomes a p = 0 hole
        # after 1.25 s and the sensor reads 0 to 3 rho g H. With the default count every bed
        # sample after 0.5 s stays within 0.5 % of rho g H of the first fluid layer's
        # hydrostatic pressure, rho g (H - l0) (the top layer's p = 0 sits l0/2 below the
        # water's top, the sensor l0/2 above the bed); without it the largest error is 1.32.
        l0 = 0.005
        folder = variants.run("hydrostatic", l0=l0, end_time=1.6)
        depth = caseMetrics.HYDROSTATIC_DEPTH
        t, (bed,) = readers.sampler_series(folder, "bed", "p")
        expected = 1 - l0 / depth
        late = [p / (caseMetrics.HYDROSTATIC_RHO * caseMetrics.G * depth) for tk, p in zip(t, bed) if tk >= 0.5]
        self.assertGreater(len(late), 100)
        self.assertLess(max(abs(p - expected) for p in late), 0.005)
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
        # 3D: 10 x 30 x 10 fluid particles at l0 = 0.01 for 0.3 s. The surface particles,
        # the top layer's centres l0/2 below the water's top, carry p = 0, so the pressure
        # is rho g (H - l0/2 - y): the bed and the probes sit l0 / (2 H) below rho g (H - y),
        # within 0.5 % of rho g H; the water stays at rest within 2 % of sqrt(g H).
        l0 = 0.01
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

    def test_dam_break_obstacle3D_band_of_the_stl_box(self):
        # At the tutorial's l0 the generator puts the box's band (fill no, 3 layers) on the
        # lattice sites counted here from the box's faces, the column on the sites inside
        # it, and no shape takes another's sites: the band stands on the bed's layers.
        l0 = variants.tutorial_l0("damBreakObstacle3D")
        folder = caseRunner.run_case(variants.tutorial_dir("damBreakObstacle3D"),
                                     variants.run_folder("damBreakObstacle3D", l0, "generate"),
                                     {}, tools=("mpsGenerate",))
        log = readers.read_generator_log(os.path.join(folder, "log.mpsGenerate"))
        obstacle = log["shapes"]["obstacle"]
        self.assertEqual(obstacle["type"], "stl")
        self.assertEqual((obstacle["wall"], obstacle["dummy"]), box_band(*reference.MARIN_BOX, l0, 3))
        length, _height, width = reference.MARIN_TANK
        column = ((reference.MARIN_COLUMN_X, 0, 0), (length, reference.MARIN_H, width))
        self.assertEqual(log["shapes"]["column"]["fluid"], len(box_sites(*column, l0)))
        self.assertEqual([shape["taken"] for shape in log["shapes"].values()], [0, 0, 0])

    def test_dam_break_obstacle3D_surge_hits_the_box(self):
        # l0 = 0.0625 (2880 fluid particles, the box 2 x 3 x 6 wall particles) to 0.55 s.
        l0 = 0.0625
        end = 0.55
        folder = variants.run("damBreakObstacle3D", l0=l0, end_time=end)
        self.assertEqual(readers.read_solver_log(os.path.join(folder, "log.mpsSolve"))["removed"], 0)
        m = caseMetrics.damBreakObstacle(folder)
        # H4, in the column, reads its height (the lattice's within l0/2) at the start.
        self.assertLess(abs(m["initialDepthH4"] - reference.MARIN_H), l0 / 2)
        # The surge wets H3, then H2 (both between the column and the box), neither before
        # a Ritter front (2 sqrt(g H), the frictionless dam break's; the lattice's front may
        # lead by l0) could be there; H2 by the end, 2.5 times Ritter's time (the record: 1.7).
        speed = 2 * math.sqrt(caseMetrics.G * reference.MARIN_H)
        for gauge in (3, 2):
            distance = reference.MARIN_COLUMN_X - reference.MARIN_GAUGE_X[gauge]
            self.assertGreater(m["wet"][gauge], (distance - l0) / speed)
        self.assertLess(m["wet"][3], m["wet"][2])
        self.assertLess(m["wet"][2], end)
        # It hits the box: P1 on the face towards the water rises above P* = 1/2, the
        # stagnation pressure rho u^2 / 2 of a surge at half Ritter's speed, u = sqrt(g H)
        # (the record's peak: 2.0; without the box the sensor reads nothing by 0.55 s).
        self.assertGreater(m["pressure"][1]["peak"], 0.5)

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

    def test_sloshing_moving_tank_matches_the_frame(self):
        # The sloshing tank moved as walls (rigidBodies) gives the flow of the tank as a
        # moving frame (frameAcceleration): over each of the first two forcing periods the
        # first-mode elevations differ by less than 15 % of their RMS and peak within 5 %
        # of each other (the later, breaking periods diverge further, as any two
        # round-off-different runs of a breaking flow do).
        frame = variants.run("sloshing", l0=0.01, end_time=4.0)
        walls = variants.run("sloshingMovingTank", l0=0.01, end_time=4.0)
        forcing = 2 * math.pi / 4.8332
        m = caseMetrics.twoRoutes(frame, walls, forcing, (0.0, 2 * forcing))
        self.assertEqual(len(m["windows"]), 2)
        for start, difference, largest_frame, largest_walls in m["windows"]:
            self.assertLess(difference, 0.15, "period from %g s" % start)
            self.assertAlmostEqual(largest_walls / largest_frame, 1.0, delta=0.05)

    def test_sloshing_moving_tank_sensors_over_time_folders(self):
        # mpsProbes over the written time folders samples the sensors that move with the
        # tank where mpsSolve had them at those times (the tank's motion recovered from its
        # particles): the same wall pressures and elevations to round-off.
        walls = variants.run("sloshingMovingTank", l0=0.01, end_time=4.0)
        renamed = os.path.join(tempfile.mkdtemp(dir=self.scratch), "overTimeFolders")
        with open(os.path.join(walls, "system", "controlDict")) as stream:
            text = stream.read()
        functions = text[text.index("functions"):]
        functions = functions.replace("    pressure\n", "    pressureAfter\n").replace("    gauges\n", "    gaugesAfter\n")
        with open(renamed, "w") as stream:
            stream.write(functions)
        caseRunner.run_tool(walls, "mpsProbes", "-dict", renamed, "-noZero")
        for during, after, field, scale in (("pressure", "pressureAfter", "p", 1000 * 9.81 * 0.12),
                                            ("gauges", "gaugesAfter", "height", 0.12)):
            t_during, values_during = readers.sampler_series(walls, during, field)
            t_after, values_after = readers.sampler_series(walls, after, field)
            self.assertEqual(len(t_after), 80)   # a time folder every 0.05 s
            # The pressure is sampled every step, the gauges every fifth: the times both have.
            at = {round(t, 9): k for k, t in enumerate(t_during)}
            common = [k for k, t in enumerate(t_after) if round(t, 9) in at]
            self.assertGreaterEqual(len(common), 80 if during == "pressure" else 10)
            for k in common:
                t = t_after[k]
                for sensor, series in enumerate(values_after):
                    value, expected = series[k], values_during[sensor][at[round(t, 9)]]
                    message = "%s %d at %g" % (during, sensor, t)
                    if math.isnan(expected):   # a dry sensor: dry in both
                        self.assertTrue(math.isnan(value), message)
                    else:
                        self.assertAlmostEqual(value, expected, delta=1e-6 * scale, msg=message)

    def test_wave_maker_makes_the_theory_s_wave(self):
        # At l0 = 0.02 (12 particles over the depth) in a 3 m flume, the piston three
        # particles thick: the wave at 0.5 m, between the wave train's arrival and the far
        # wall's reflection, within 25 % of linear wave-maker theory's height (17.7 % low on
        # 21 December 2026; 6 % at the tutorial's l0 = 0.01, docs/validation.md), and no
        # higher than it; the water neither lost nor leaking past the piston.
        def shorter(text):
            for old, new in (("max     (6 0.45 0);", "max     (3 0.45 0);"),
                             ("max     (6 0.25 0);", "max     (3 0.25 0);"),
                             ("min     (-0.03 0 0);", "min     (-0.06 0 0);")):
                if old not in text:
                    raise KeyError("waveMaker system/generateDict: no '%s'" % old)
                text = text.replace(old, new)
            return text
        folder = variants.run("waveMaker", l0=0.02, end_time=4.6, label="short",
                              extra_changes={"system/generateDict": shorter,
                                             "system/controlDict": {"maxDeltaT": "0.002"}})
        m = caseMetrics.waveMaker(folder)
        near = m["gauges"][0]
        self.assertEqual(near["x"], 0.5)
        self.assertGreater(near["window"][1] - near["window"][0], 1.5)  # whole periods fitted
        self.assertGreater(near["error"], -0.25)
        self.assertLess(near["error"], 0.05)
        self.assertEqual(readers.read_solver_log(os.path.join(folder, "log.mpsSolve"))["removed"], 0)


def box_sites(lower, upper, l0):
    """(x, y, z) of the lattice sites (centres (i + 1/2) l0 from the origin) inside the box,
    those within the generator's tolerance (1e-6 l0) of a face outside."""
    tolerance = 1e-6 * l0
    axes = [[(i + 0.5) * l0 for i in range(int(low / l0) - 1, int(high / l0) + 2)
             if low + tolerance < (i + 0.5) * l0 < high - tolerance] for low, high in zip(lower, upper)]
    return [(x, y, z) for x in axes[0] for y in axes[1] for z in axes[2]]


def box_band(lower, upper, l0, layers):
    """(wall, dummy) counts of a `fill no` band inside a box: sites closer than layers l0 to
    the nearest face, wall within l0 (geometry/Fill.hpp)."""
    depths = [min(min(c - low, high - c) for c, low, high in zip(site, lower, upper))
              for site in box_sites(lower, upper, l0)]
    return (sum(1 for d in depths if d < l0), sum(1 for d in depths if l0 <= d < layers * l0))


if __name__ == "__main__":
    unittest.main()
