"""Readers of the tools' logs and of the reference data: the generator's per-shape counts,
and the MARIN wave-gauge record returned by gauge, not by its header's labels."""

import os
import tempfile
import unittest

import metrics
import readers

GENERATE_LOG = """Lattice: 3D, l0 0.02, origin (0 0 0)
Shapes (applied in order; wall > dummy > fluid, later wins among equals):
    0 tank        tank    wall    fluid 0, wall 10, dummy 20
    1 column      box     fluid   fluid 5, wall 0, dummy 0 (3 of its 8 sites taken by other shapes)
    2 obstacle    stl     wall    fluid 0, wall 3, dummy 0
Particles: 38 (fluid 5, wall 13, dummy 20)
"""


class GeneratorLog(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.TemporaryDirectory()
        self.path = os.path.join(self.folder.name, "log.mpsGenerate")

    def tearDown(self):
        self.folder.cleanup()

    def write(self, text):
        with open(self.path, "w") as stream:
            stream.write(text)

    def test_shapes_and_totals(self):
        self.write(GENERATE_LOG)
        log = readers.read_generator_log(self.path)
        self.assertEqual(list(log["shapes"]), ["tank", "column", "obstacle"])
        self.assertEqual(log["shapes"]["column"],
                         {"type": "box", "role": "fluid", "fluid": 5, "wall": 0, "dummy": 0, "taken": 3})
        self.assertEqual(log["shapes"]["obstacle"]["taken"], 0)
        self.assertEqual((log["particles"], log["fluid"], log["wall"], log["dummy"]), (38, 5, 13, 20))

    def test_log_without_counts_names_the_file(self):
        self.write("Lattice: 3D, l0 0.02, origin (0 0 0)\n")
        with self.assertRaisesRegex(ValueError, "log.mpsGenerate"):
            readers.read_generator_log(self.path)


class MarinRecord(unittest.TestCase):
    def test_gauges_by_position(self):
        # H4 stands in the 0.55 m column, the others start dry; the surge wets the gauge
        # nearest the column first: H3, then H2, then H1 behind the box.
        t, depths = readers.marin_wave_gauges()
        self.assertAlmostEqual(depths[4][0], 0.55, delta=0.01)
        wet = {gauge: metrics.first_rise(t, depths[gauge], 0.02) for gauge in (1, 2, 3)}
        self.assertTrue(all(depths[gauge][0] < 0.001 for gauge in wet))
        self.assertLess(wet[3], wet[2])
        self.assertLess(wet[2], wet[1])

    def test_only_measured_pressure_sensors(self):
        t, p = readers.kleefsman_pressure(1)
        self.assertEqual(len(t), len(p))
        with self.assertRaisesRegex(KeyError, "P2"):
            readers.kleefsman_pressure(2)


if __name__ == "__main__":
    unittest.main()
