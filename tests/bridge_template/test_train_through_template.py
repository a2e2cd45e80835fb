"""The real learner trained through the Python bridge template: `infosearch-cli train --env robot` for 10 trials
against hardware/bridge-template/bridge.py and its toy robot (docs/robot.md "Connecting your robot").

The toy's camera looks straight down on a wooden floor with the blue puck on it; the calibration is made the way a
lab makes one (floor marks' pixels -> `infosearch-cli calibrate`), so the studio's own tracker judges every swing.
Checked: the run ends with 10 counted trials and an intact trials.jsonl; every outcome is the toy's (a success where
the toy's physics put the puck, within 2 cm and 1 degree, or its no_ik failure); one execute reached the bridge per
trial the safety guard let through, each with that trial's parameters.

INFOSEARCH_CLI names the executable (CTest sets it).
"""
import importlib.util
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

NAMES = ["l_x", "l_y", "r_x", "r_y", "w", "s"]
CLI = os.environ.get("INFOSEARCH_CLI", "")


def load_toy():
    spec = importlib.util.spec_from_file_location("template_robot_hooks", TOY_HOOKS)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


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
        # Floor marks at the puck's top (2 cm: the toy's camera is straight above, so the plane is the puck's top
        # without a camera position), their pixels from the toy camera.
        points = os.path.join(self.dir, "marks.csv")
        with open(points, "w") as f:
            f.write("u,v,x,y\n")
            for x in (0.6, 1.5, 2.4, 3.3):
                for y in (-1.0, -0.35, 0.3, 1.0):
                    u, v = toy._toy.pixel(x, y)
                    f.write("%r,%r,%r,%r\n" % (u, v, x, y))
        calibration = os.path.join(self.dir, "calibration.json")
        status, out, err = self.cli("calibrate", "--points", points, "--out", calibration, "--plane-height", "0.02",
                                    "--origin", "0.45,-0.35", timeout=120)
        self.assertEqual(status, 0, err + out)
        return calibration

    def test_ten_trials(self):
        toy = load_toy()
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
        for t in trials:
            parameters = dict(zip(NAMES, t["params"]))
            if "safety_violation" in t["extras"]:
                self.assertEqual(t["status"], "constraint")
                continue
            reason, polar = toy._Toy.outcome(parameters)
            with self.subTest(trial=t["trial"]):
                if reason is not None:
                    self.assertEqual(t["status"], reason)
                    continue
                self.assertEqual(t["status"], "success", t)
                theta, length = polar
                self.assertAlmostEqual(t["angle"], theta, delta=1.0)
                self.assertAlmostEqual(t["distance"], length, delta=2.0)
        self.assertTrue(any(t["status"] == "success" for t in trials))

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
