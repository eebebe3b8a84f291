"""etc/RunFunctions' runApplication, as every Allrun uses it: a tool that fails stops the
script with the tool's own exit code and the end of its log; a tool that succeeds lets the
script go on."""

import os
import subprocess
import tempfile
import unittest

RUN_FUNCTIONS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "etc", "RunFunctions")


def run_script(tool_body):
    """Runs `runApplication fakeTool; echo after` in a temporary case with a fake tool whose
    bash body is `tool_body`; returns (exit code, stdout, stderr, log.fakeTool)."""
    with tempfile.TemporaryDirectory(prefix="mps-runFunctions-") as case:
        tool = os.path.join(case, "fakeTool")
        with open(tool, "w") as f:
            f.write("#!/usr/bin/env bash\n" + tool_body + "\n")
        os.chmod(tool, 0o755)
        script = '. "%s"\ncd "%s" || exit 99\nrunApplication fakeTool\necho after\n' % (RUN_FUNCTIONS, case)
        env = dict(os.environ, PATH=case + os.pathsep + os.environ.get("PATH", ""))
        done = subprocess.run(["bash", "-c", script], capture_output=True, text=True, env=env)
        with open(os.path.join(case, "log.fakeTool")) as f:
            log = f.read()
        return done.returncode, done.stdout, done.stderr, log


class RunApplication(unittest.TestCase):
    def test_failing_tool_stops_the_script_with_its_exit_code(self):
        code, out, err, log = run_script('echo "FATAL ERROR: at step 9"; exit 3')
        self.assertEqual(code, 3)
        self.assertNotIn("after", out)
        self.assertIn("fakeTool failed (exit code 3)", err)
        self.assertIn("FATAL ERROR: at step 9", err)
        self.assertIn("FATAL ERROR: at step 9", log)

    def test_succeeding_tool_lets_the_script_go_on(self):
        code, out, err, log = run_script('echo "case $2"')
        self.assertEqual(code, 0)
        self.assertIn("after", out)
        self.assertEqual(log.strip(), "case .")


if __name__ == "__main__":
    unittest.main()
