"""infosearch-ros-bridge on a real ROS 1 graph (docs/ros.md): rosmaster, the bridge, the fake robot
(hardware/ros/fake_robot.py) and the real learner, `infosearch-cli train --env robot`.

- The launch file, as docs/ros.md "Launch file" says to run it (ROS_PACKAGE_PATH, INFOSEARCH_ROS_BRIDGE, roslaunch
  with its remappings and fake_robot:=true): 10 trials, every outcome the toy robot's (a success where its physics put
  the puck, within 2 cm and 1 degree, or its no_ik failure), one swing on the robot's topic per trial let through;
  then the learner leaves the robot idle: the e-stop is latched (a late subscriber gets it) until the operator's
  `infosearch-cli estop --release`, whose own connection does not latch it again.
- An e-stop mid-swing (docs/robot.md "Ctrl-C in the CLI"): the robot hangs in its 3rd swing, the CLI gets SIGINT; the
  latched e-stop reaches a subscriber that was there and one that subscribes afterwards; the robot saw it while
  hanging; the session keeps every trial recorded before, then the aborted one.
- --bag (docs/ros.md "Recording"): 3 trials; the bag holds each swing, reset and result, the before and after frames
  the learner was given (as images the tracker reads the same), and no e-stop before the learner left.
- image_transport (docs/ros.md "Camera"): a bridge asked for a transport whose plugin is missing stops at start.
- A killed robot (docs/ros.md "Link loss"): SIGKILL to the fake robot mid-swing; the bridge publishes the e-stop,
  stops serving and exits 3; the CLI ends with status 3 (unreachable) and an intact log.

Nothing is left running: every test ends with no process of its own alive (ros_fixture.RosGraph.close()).
"""
import json
import math
import os
import signal
import subprocess
import sys
import time
import unittest

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ros_fixture import (BRIDGE, CLI, LAUNCH_FILE, LIMITS, ROS_DIR, RosGraph, free_port,  # noqa: E402
                         read_jsonl, wait_for)
from toy_robot_checks import NAMES, check_toy_outcomes  # noqa: E402

# The robot's names for the bridge's topics, as in the launch file (docs/ros.md "Launch file").
REMAPS = ["swing:=/robot/swing_command", "reset:=/robot/reset_command", "result:=/robot/command_result",
          "estop:=/robot/estop", "image:=/camera/image_raw", "left_hand:=/robot/left_hand",
          "right_hand:=/robot/right_hand", "joint_states:=/robot/joint_states"]


def trials_of(path):
    with open(path, "rb") as f:
        raw = f.read()
    if raw:
        assert raw.endswith(b"\n"), "trials.jsonl does not end with a whole line"
    return [json.loads(line) for line in raw.decode("utf-8").splitlines()]


def estops_seen(path):
    """The data of every std_msgs/Bool a `rostopic echo -p` printed (a header line, then "time,1" or "time,0")."""
    if not os.path.exists(path):
        return []
    with open(path) as f:
        rows = [line.strip().split(",") for line in f if line.strip() and not line.startswith("%")]
    return [row[-1] in ("1", "True") for row in rows]


@unittest.skipUnless(CLI and os.access(CLI, os.X_OK) and BRIDGE and os.access(BRIDGE, os.X_OK),
                     "INFOSEARCH_CLI and INFOSEARCH_ROS_BRIDGE must name the executables")
class TestRosBridge(unittest.TestCase):
    def setUp(self):
        self.graph = RosGraph("ros-bridge-test-")
        self.addCleanup(self.check_nothing_left)

    def check_nothing_left(self):
        stray = self.graph.close()
        self.assertEqual(stray, [], "processes left behind (killed now)")

    def wait_cli(self, cli, timeout=120):
        try:
            return cli.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.fail("infosearch-cli did not finish in %d s: %s" % (timeout, self.graph.text("cli")[-2000:]))

    def test_launch_file_ten_trials(self):
        graph = self.graph
        calibration, toy = graph.calibration()
        port = free_port()
        # docs/ros.md "Launch file", literally: the package path, the bridge's executable, roslaunch with its args.
        graph.env["ROS_PACKAGE_PATH"] = ROS_DIR
        graph.env["INFOSEARCH_ROS_BRIDGE"] = BRIDGE
        robot_log = graph.path("fake_robot.jsonl")
        audit = graph.path("bridge-audit.jsonl")
        launch = graph.start("roslaunch", ["roslaunch", LAUNCH_FILE, "port:=%d" % port, "fake_robot:=true",
                                           "log:=" + audit, "fake_robot_log:=" + robot_log])
        wait_for(lambda: any(r.get("event") == "started" for r in read_jsonl(robot_log)) or launch.poll(), 30,
                 "the fake robot")
        wait_for(lambda: os.path.exists(audit) or launch.poll(), 30, "the bridge")
        self.assertIsNone(launch.poll(), graph.text("roslaunch", "out")[-3000:])
        cli = graph.train(port, calibration)
        status = self.wait_cli(cli)
        self.assertEqual(status, 0, graph.text("cli"))

        trials = trials_of(graph.path("session/trials.jsonl"))
        self.assertEqual(len(trials), 10, trials)  # none unknown: the camera and the results all came through
        self.assertEqual([t["trial"] for t in trials], list(range(1, 11)))
        check_toy_outcomes(self, trials, toy)

        # One swing on the robot's (remapped) topic per trial the guard let through, with its parameters, ids
        # counting up; one reset per trial.
        events = read_jsonl(robot_log)
        swings = [e for e in events if e["event"] == "swing"]
        allowed = [t["params"] for t in trials if "safety_violation" not in t["extras"]]
        self.assertEqual(len(swings), len(allowed))
        for swing, params in zip(swings, allowed):
            self.assertEqual(sorted(swing["parameters"]), sorted(NAMES))
            for name, value in zip(NAMES, params):
                self.assertTrue(math.isclose(swing["parameters"][name], value, abs_tol=1e-12), (swing, params))
        ids = [e["id"] for e in events if e["event"] in ("swing", "reset")]
        self.assertEqual(ids, sorted(ids))
        self.assertEqual(len(set(ids)), len(ids))
        self.assertGreaterEqual(sum(e["event"] == "reset" for e in events), len(allowed))
        # No e-stop during the run; once the learner is gone (the robot idle), the bridge latches it: the robot got
        # it after the last result, and a subscriber that comes later still gets it (docs/ros.md "Link loss").
        last_result = max(i for i, e in enumerate(events) if e["event"] == "result")
        self.assertEqual([e["event"] for e in events[:last_result + 1] if e["event"] == "estop"], [], events)
        wait_for(lambda: any(e["event"] == "estop" for e in read_jsonl(robot_log)), 10, "the e-stop at the robot")
        self.assertEqual([e.get("data") for e in read_jsonl(robot_log) if e["event"] == "estop"], [True])
        self.assertEqual(self.late_estop(), "data: True")
        self.assertTrue(any(r.get("estop") == "session lost" for r in read_jsonl(audit)))
        # Only the operator's release lets go of it, and its own connection's end does not latch again.
        release = subprocess.run([CLI, "estop", "--release", "--host", "127.0.0.1", "--port", str(port)], env=graph.env,
                                 capture_output=True, timeout=30, text=True)
        self.assertEqual(release.returncode, 0, release.stderr)
        wait_for(lambda: [e.get("data") for e in read_jsonl(robot_log) if e["event"] == "estop"] == [True, False], 10,
                 "the release at the robot")
        time.sleep(0.3)
        self.assertEqual(self.late_estop(), "data: False")
        # roslaunch stops its nodes on SIGINT (required="true" on the bridge).
        self.assertEqual(graph.stop(launch), 0)

    def late_estop(self):
        """What a subscriber that comes now gets on the latched e-stop topic."""
        late = subprocess.run(["rostopic", "echo", "-n", "1", "/robot/estop"], env=self.graph.env, capture_output=True,
                              timeout=30, text=True)
        return late.stdout.splitlines()[0] if late.stdout else late.stderr

    def start_direct(self, hang_at, extra=()):
        graph = self.graph
        watch = graph.watch_estop("/robot/estop")
        _, robot_log = graph.start_fake_robot(REMAPS, hang_at=hang_at)
        wait_for(lambda: any(r.get("event") == "started" for r in read_jsonl(robot_log)), 30, "the fake robot")
        bridge, port, audit = graph.start_bridge(REMAPS, extra=extra)
        return watch, robot_log, bridge, port, audit

    def test_bag_records_the_session(self):
        graph = self.graph
        calibration, _ = graph.calibration()
        bag_file = graph.path("session.bag")
        _, robot_log, bridge, port, _ = self.start_direct(hang_at=0, extra=["--bag", bag_file])
        status = self.wait_cli(graph.train(port, calibration, trials=3))
        self.assertEqual(status, 0, graph.text("cli"))
        self.assertEqual(graph.stop(bridge, signal.SIGTERM), 0, graph.text("bridge"))
        self.assertTrue(os.path.exists(bag_file), os.listdir(graph.dir))  # closed: no longer FILE.active

        import rosbag  # Debian's python3-rosbag (this runs under /usr/bin/python3)
        topics = {}
        with rosbag.Bag(bag_file) as bag:
            for topic, message, _ in bag.read_messages():
                topics.setdefault(topic, []).append(message)
        events = read_jsonl(robot_log)
        swings = [e for e in events if e["event"] == "swing"]
        results = [e for e in events if e["event"] == "result"]
        trials = trials_of(graph.path("session/trials.jsonl"))
        self.assertEqual(len(trials), 3)
        self.assertEqual([int(m.header.frame_id) for m in topics.get("/robot/swing_command", [])],
                         [e["id"] for e in swings])
        for message, event in zip(topics["/robot/swing_command"], swings):
            self.assertEqual(dict(zip(message.name, message.position)), event["parameters"])
        self.assertEqual([json.loads(m.data)["id"] for m in topics["/robot/command_result"]],
                         [e["id"] for e in results])
        self.assertEqual(len(topics["/robot/reset_command"]), sum(e["event"] == "reset" for e in events))
        # A frame before each swing and one after each done swing (the toy's failures are decided before moving,
        # so the learner asks no "after" frame then).
        done = sum(1 for t in trials if t["status"] == "success")
        frames = topics.get("/frames", [])
        self.assertEqual(len(frames), len(swings) + done, sorted(topics))
        self.assertTrue(all(f.encoding == "rgb8" and f.width == 640 and f.height == 480 for f in frames))
        # The only e-stop is the one the learner's leaving published, after the last result (docs/ros.md "Link loss").
        times = {}
        with rosbag.Bag(bag_file) as bag:
            for topic, _, t in bag.read_messages():
                times.setdefault(topic, []).append(t)
        self.assertTrue(all(m.data for m in topics.get("/robot/estop", [])))
        self.assertLessEqual(len(topics.get("/robot/estop", [])), 1)
        self.assertTrue(all(t >= times["/robot/command_result"][-1] for t in times.get("/robot/estop", [])))

    def test_estop_mid_swing(self):
        graph = self.graph
        calibration, _ = graph.calibration()
        watch, robot_log, bridge, port, audit = self.start_direct(hang_at=3)
        cli = graph.train(port, calibration)
        wait_for(lambda: any(e["event"] == "hanging" for e in read_jsonl(robot_log)) or cli.poll() is not None, 60,
                 "the robot's 3rd swing")
        self.assertIsNone(cli.poll(), graph.text("cli"))
        time.sleep(0.2)
        cli.send_signal(signal.SIGINT)  # Ctrl-C: the CLI's e-stop (docs/robot.md "Ctrl-C in the CLI")
        status = self.wait_cli(cli, 60)
        self.assertEqual(status, 1, graph.text("cli"))

        # The robot saw the e-stop while it hung, and then aborted its swing.
        events = read_jsonl(robot_log)
        hanging = next(i for i, e in enumerate(events) if e["event"] == "hanging")
        self.assertIn({"event": "estop", "data": True}, [{k: e.get(k) for k in ("event", "data")}
                                                         for e in events[hanging:]])
        # A subscriber that was there got it; one that subscribes now still gets it (latched).
        wait_for(lambda: True in estops_seen(watch), 10, "the e-stop at the watching subscriber")
        late = subprocess.run(["rostopic", "echo", "-n", "1", "/robot/estop"], env=graph.env, capture_output=True,
                              timeout=30, text=True)
        self.assertIn("data: True", late.stdout, late.stderr)
        # The bridge's own record: the e-stop request, then the aborted result.
        records = read_jsonl(audit)
        self.assertTrue(any(r.get("estop") == "request" for r in records), records[-5:])
        self.assertTrue(any(r.get("sent", {}).get("type") == "result" and r["sent"].get("reason") == "aborted"
                            for r in records))
        # The session keeps every trial recorded before, and the aborted one.
        trials = trials_of(graph.path("session/trials.jsonl"))
        self.assertEqual([t["trial"] for t in trials], list(range(1, len(trials) + 1)))
        self.assertEqual(trials[-1]["status"], "unknown", trials)
        self.assertEqual(trials[-1].get("reason"), "aborted", trials[-1])
        self.assertEqual(sum(1 for t in trials if t["status"] != "unknown"), 2)
        self.assertEqual(graph.stop(bridge, signal.SIGTERM), 0)

    def test_camera_goes_through_image_transport(self):
        """~image_transport picks the camera's transport: one whose plugin is not installed (Debian packages only raw)
        stops the bridge at start, naming it, which a plain sensor_msgs/Image subscription never would."""
        graph = self.graph
        graph.set_param("/infosearch_ros_bridge/limits", LIMITS)
        bridge = graph.start("bridge", [BRIDGE, "--port", "0", "__name:=infosearch_ros_bridge",
                                        "_image_transport:=compressed"] + REMAPS)
        self.assertEqual(bridge.wait(timeout=30), 1, graph.text("bridge"))
        self.assertIn("transport 'compressed'", graph.text("bridge"))

    def test_killed_robot_is_link_loss(self):
        graph = self.graph
        calibration, _ = graph.calibration()
        watch, robot_log, bridge, port, audit = self.start_direct(hang_at=3)
        robot = next(p for name, p in graph.processes if name == "fake_robot")
        cli = graph.train(port, calibration)
        wait_for(lambda: any(e["event"] == "hanging" for e in read_jsonl(robot_log)) or cli.poll() is not None, 60,
                 "the robot's 3rd swing")
        os.killpg(robot.pid, signal.SIGKILL)
        robot.wait()
        # The bridge notices, publishes the e-stop, stops serving and exits 3 by itself.
        self.assertEqual(bridge.wait(timeout=30), 3, graph.text("bridge"))
        self.assertIn("the robot is lost", graph.text("bridge"))
        self.assertIn(True, estops_seen(watch))
        status = self.wait_cli(cli, 60)
        self.assertEqual(status, 3, graph.text("cli"))
        self.assertIn("cannot connect to the robot", graph.text("cli"))
        trials = trials_of(graph.path("session/trials.jsonl"))
        self.assertEqual([t["trial"] for t in trials], list(range(1, len(trials) + 1)))
        self.assertEqual(sum(1 for t in trials if t["status"] != "unknown"), 2, trials)
        # The swing in flight: the learner lost its link, as to a bridge that went away (docs/robot.md "Link loss").
        self.assertEqual((trials[-1]["status"], trials[-1].get("reason")), ("unknown", "link_lost"), trials[-1])
        self.assertEqual(trials[-1]["extras"].get("step"), "execute", trials[-1])


if __name__ == "__main__":
    unittest.main()
