"""The real learner trained through the Python bridge template: `infosearch-cli train --env robot` for 10 trials
against hardware/bridge-template/bridge.py and its toy robot (docs/robot.md "Connecting your robot").

The toy's camera looks straight down on a wooden floor with the blue puck on it; the calibration is made the way a
lab makes one (floor marks' pixels -> `infosearch-cli calibrate`), so the studio's own tracker judges every swing.
Checked: the run ends with 10 counted trials and an intact trials.jsonl; every outcome is the toy's (a success where
the toy's physics put the puck, within 2 cm and 1 degree, or its no_ik failure); one execute reached the bridge per
trial the safety guard let through, each with that trial's parameters.

INFOSEARCH_CLI names the executable (CTest sets it).
"""
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bridge_process import TOY_HOOKS, BridgeProcess  # noqa: E402
from toy_robot_checks import CALIBRATE_PLANE, NAMES, check_toy_outcomes, load_toy, write_floor_marks  # noqa: E402

CLI = os.environ.get("INFOSEARCH_CLI", "")


@unittest.skipUnless(CLI and os.access(CLI, os.X_OK), "INFOSEARCH_CLI is not an executable")
class TestTrainThroughTemplate(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="bridge-template-train-")
        self.addCleanup(self.tmp.cleanup)
        self.dir = self.tmp.name

    def cli(self, *args, timeout=600):
        process = subprocess.Popen([CLI] + list(args), cwd=self.dir, stdin=subprocess.DEVNULL,
                                   stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                   env=dict(os.environ, QT_QPA_PLATFORM="offscreen"))
        try:
            out, err = process.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            process.kill()
            out, err = process.communicate()
            self.fail("infosearch-cli %s did not finish in %d s: %s" % (args[0], timeout, err.decode()[-2000:]))
        finally:
            if process.poll() is None:
                process.kill()
                process.wait()
        return process.returncode, out.decode("utf-8", "replace"), err.decode("utf-8", "replace")

    def calibrate(self, toy):
        points = os.path.join(self.dir, "marks.csv")
        write_floor_marks(points, toy)
        calibration = os.path.join(self.dir, "calibration.json")
        status, out, err = self.cli("calibrate", "--points", points, "--out", calibration, *CALIBRATE_PLANE,
                                    timeout=120)
        self.assertEqual(status, 0, err + out)
        return calibration

    def test_ten_trials(self):
        toy = load_toy(TOY_HOOKS)
        calibration = self.calibrate(toy)
        bridge = BridgeProcess(self.dir)
        self.addCleanup(bridge.kill)
        session = os.path.join(self.dir, "session")
        status, out, err = self.cli("train", "--preset", "paper-robot", "--env", "robot", "--host", "127.0.0.1",
                                    "--port", str(bridge.port), "--calibration", calibration, "--strategy",
                                    "informed", "--trials", "10", "--seed", "1", "--quiet", "--out", session)
        if status != 0:
            versions = sorted({r["received"].get("version") for r in bridge.log()
                               if r.get("received", {}).get("type") == "hello"} - {None}, key=str)
            self.fail("infosearch-cli train failed (the hellos the bridge received had versions %s; the template "
                      "speaks 2): %s" % (versions, err + out))
        self.assertEqual(bridge.terminate(), 0)

        with open(os.path.join(session, "trials.jsonl"), "rb") as f:
            raw = f.read()
        self.assertTrue(raw.endswith(b"\n"), "trials.jsonl does not end with a whole line")
        trials = [json.loads(line) for line in raw.decode("utf-8").splitlines()]
        self.assertTrue(all(isinstance(t, dict) for t in trials))
        counted = [t for t in trials if t["status"] != "unknown"]
        self.assertEqual(len(counted), 10)
        self.assertEqual([t["trial"] for t in trials], list(range(1, len(trials) + 1)))
        # The toy's camera is good enough for the tracker: no trial is unknown (puck_not_seen), none a miss.
        self.assertEqual(len(trials), 10, [t for t in trials if t["status"] == "unknown"])
        check_toy_outcomes(self, trials, toy)

        # One execute per trial the guard let through, with its parameters; a v2 hello.
        records = bridge.log()
        received = [r["received"] for r in records if "received" in r]
        hellos = [m for m in received if m.get("type") == "hello"]
        self.assertTrue(hellos)
        self.assertTrue(all(m.get("version") == 2 for m in hellos))
        sent = sorted(tuple(m["parameters"][n] for n in NAMES) for m in received if m.get("type") == "execute")
        allowed = sorted(tuple(t["params"]) for t in trials if "safety_violation" not in t["extras"])
        self.assertEqual(len(sent), len(allowed))
        for a, b in zip(sent, allowed):
            self.assertTrue(all(math.isclose(x, y, abs_tol=1e-12) for x, y in zip(a, b)), (a, b))


if __name__ == "__main__":
    unittest.main()
