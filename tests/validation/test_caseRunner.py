"""Changing a tutorial's dictionaries for a run: entries replaced in place, models removed
from the list, and the errors for an entry or model that is not there."""

import os
import tempfile
import unittest

import caseRunner
import variants

MODELS = "// comment\nmodels          (gravity collision shifting);\nshiftingCoeffs { r0 0.99; }\n"


class Changes(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.TemporaryDirectory()
        self.path = os.path.join(self.folder.name, "dict")

    def tearDown(self):
        self.folder.cleanup()

    def write(self, text):
        with open(self.path, "w") as stream:
            stream.write(text)

    def read(self):
        with open(self.path) as stream:
            return stream.read()

    def test_first_entry_is_replaced_and_the_rest_kept(self):
        self.write("l0          0.005;   // spacing\nsub { l0 1; }\n")
        caseRunner.set_entry(self.path, "l0", "0.02")
        self.assertEqual(self.read(), "l0          0.02;   // spacing\nsub { l0 1; }\n")

    def test_nested_entry_is_found(self):
        self.write("pressure\n{\n    solver BiCGSTAB;\n    tolerance       1e-8;\n}\n")
        caseRunner.set_entry(self.path, "tolerance", "1e-4")
        self.assertIn("    tolerance       1e-4;\n", self.read())

    def test_missing_entry_names_file_and_key(self):
        self.write("endTime 1;\n")
        with self.assertRaisesRegex(KeyError, r"dict: no entry 'l0' to change"):
            caseRunner.set_entry(self.path, "l0", "0.02")

    def test_an_edited_input_changes_the_digest(self):
        os.makedirs(os.path.join(self.folder.name, "system"))
        self.path = os.path.join(self.folder.name, "system", "controlDict")
        self.write("endTime 1;\n")
        before = caseRunner.inputs_digest(self.folder.name)
        self.assertEqual(caseRunner.inputs_digest(self.folder.name), before)
        self.write("endTime 2;\n")
        self.assertNotEqual(caseRunner.inputs_digest(self.folder.name), before)

    def test_an_edited_setting_set_changes_the_settings_digest(self):
        os.makedirs(os.path.join(self.folder.name, "caseDicts", "paper"))
        self.path = os.path.join(self.folder.name, "caseDicts", "paper", "mpsSchemes")
        self.write("gradientCorrection yes;\n")
        before = caseRunner.settings_digest(self.folder.name)
        self.assertEqual(caseRunner.settings_digest(self.folder.name), before)
        self.write("gradientCorrection no;\n")
        self.assertNotEqual(caseRunner.settings_digest(self.folder.name), before)

    def test_model_is_taken_off_the_list(self):
        self.assertEqual(variants.without_model("shifting")(MODELS),
                         MODELS.replace("(gravity collision shifting)", "(gravity collision)"))

    def test_missing_model_is_an_error(self):
        with self.assertRaisesRegex(KeyError, "no model 'frameAcceleration'"):
            variants.without_model("frameAcceleration")(MODELS)

    def test_unknown_variant_lists_the_valid_ones(self):
        with self.assertRaisesRegex(KeyError, "unknown variant 'fast'; valid variants: default"):
            variants.changes("fast")


if __name__ == "__main__":
    unittest.main()
