"""A private ROS 1 graph per test: rosmaster on a free loopback port, ROS_HOME and ROS_LOG_DIR in the test's temporary
directory (nothing in $HOME), and the processes of the test, each in a session of its own so that its whole process
group is killed at the end. Every process started here carries INFOSEARCH_ROS_TEST=<the directory> in its
environment, so that one a tool started in a session of its own (roslaunch's nodes) is found and killed too.

Environment (CTest sets it): INFOSEARCH_CLI, INFOSEARCH_ROS_BRIDGE (the executables), INFOSEARCH_ROS_DIR (hardware/ros).
"""
import json
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time
import xmlrpc.client

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bridge_template"))
from toy_robot_checks import CALIBRATE_PLANE, load_toy, write_floor_marks  # noqa: E402

CLI = os.environ.get("INFOSEARCH_CLI", "")
BRIDGE = os.environ.get("INFOSEARCH_ROS_BRIDGE", "")
ROS_DIR = os.environ.get("INFOSEARCH_ROS_DIR", os.path.normpath(
    os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "hardware", "ros")))
FAKE_ROBOT = os.path.join(ROS_DIR, "fake_robot.py")
LAUNCH_FILE = os.path.join(ROS_DIR, "launch", "infosearch_bridge.launch")
PYTHON = "/usr/bin/python3"  # Debian's, which has rospy (a python3 earlier on PATH may not)
TOY_HOOKS = os.path.normpath(os.path.join(ROS_DIR, "..", "bridge-template", "robot_hooks.py"))

# The limits of the simulated robot, as the launch file sets them (docs/ros.md "Parameters").
LIMITS = {
    "parameters": {"l_x": [-0.5, 0.3], "l_y": [-0.3, 0.3], "r_x": [-0.2, 0.4], "r_y": [-0.3, 0.7],
                   "w": [-1.2, 0.6], "s": [0.25, 1.0]},
    "max_swing_s": 10.0,
    "workspace": {"left": {"x": [-0.3, 1.0], "y": [-0.4, 1.2], "z": [0.0, 2.0]},
                  "right": {"x": [-0.3, 1.0], "y": [-1.0, 0.6], "z": [0.0, 2.0]}},
}


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for(predicate, timeout, what):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(0.02)
    raise AssertionError("timed out after %.0f s waiting for %s" % (timeout, what))


def read_jsonl(path):
    if not os.path.exists(path):
        return []
    with open(path, encoding="utf-8") as f:
        return [json.loads(line) for line in f if line.endswith("\n") and line.strip()]


class RosGraph:
    def __init__(self, prefix):
        self.tmp = tempfile.TemporaryDirectory(prefix=prefix)
        self.dir = self.tmp.name
        self.processes = []
        self.master_port = free_port()
        self.env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % self.master_port,
                        ROS_HOME=os.path.join(self.dir, "ros_home"), ROS_LOG_DIR=os.path.join(self.dir, "ros_log"),
                        ROS_HOSTNAME="127.0.0.1", PYTHONDONTWRITEBYTECODE="1", PYTHONUNBUFFERED="1", INFOSEARCH_ROS_TEST=self.dir,
                        QT_QPA_PLATFORM="offscreen", XDG_CONFIG_HOME=os.path.join(self.dir, "xdg"))
        self.env.pop("ROS_IP", None)
        self.start("rosmaster", ["rosmaster", "--core", "-p", str(self.master_port)])
        self.master_uri = self.env["ROS_MASTER_URI"]
        wait_for(self._master_up, 20, "rosmaster on port %d" % self.master_port)

    def _master_up(self):
        try:
            with xmlrpc.client.ServerProxy(self.master_uri) as master:
                return master.getSystemState("/test")[0] == 1
        except OSError:
            return False

    def path(self, name):
        return os.path.join(self.dir, name)

    def start(self, name, args, stdout=None):
        out = open(self.path(name + ".out"), "wb") if stdout is None else stdout
        err = open(self.path(name + ".err"), "wb")
        process = subprocess.Popen(args, cwd=self.dir, env=self.env, stdin=subprocess.DEVNULL, stdout=out,
                                   stderr=err, start_new_session=True)
        out.close()  # the child has its own descriptors
        err.close()
        self.processes.append((name, process))
        return process

    def text(self, name, kind="err"):
        path = self.path("%s.%s" % (name, kind))
        if not os.path.exists(path):
            return ""
        with open(path, "rb") as f:
            return f.read().decode("utf-8", "replace")

    def set_param(self, name, value):
        with xmlrpc.client.ServerProxy(self.master_uri) as master:
            code, message, _ = master.setParam("/test", name, value)
        assert code == 1, message

    def start_fake_robot(self, remaps=(), hang_at=0, name="fake_robot"):
        log = self.path(name + ".jsonl")
        args = [PYTHON, "-B", FAKE_ROBOT, "__name:=" + name, "_hang_at:=%d" % hang_at, "_log:=" + log] + list(remaps)
        return self.start(name, args), log

    def start_bridge(self, remaps=(), name="infosearch_ros_bridge", extra=()):
        """The bridge with the launch file's limits as its private parameters; returns (process, port, audit log)."""
        self.set_param("/%s/limits" % name, LIMITS)
        audit = self.path("bridge-audit.jsonl")
        out = open(self.path("bridge.out"), "wb")
        process = self.start("bridge", [BRIDGE, "--port", "0", "--log", audit] + list(extra) + ["__name:=" + name] +
                             list(remaps), stdout=out)
        port = wait_for(lambda: self._first_line("bridge.out") or process.poll() is not None and -1, 30,
                        "the bridge's port line")
        assert port > 0, "the bridge exited: " + self.text("bridge")
        return process, port, audit

    def _first_line(self, name):
        with open(self.path(name), "rb") as f:
            line = f.readline()
        return int(line) if line.endswith(b"\n") else 0

    def watch_estop(self, topic):
        """`rostopic echo -p TOPIC` into a file from now on: every e-stop message, as a subscriber sees it."""
        self.start("estop_watch", ["rostopic", "echo", "-p", topic])
        return self.path("estop_watch.out")

    def calibration(self):
        """The toy camera's calibration, made the way a lab makes one (floor marks' pixels -> calibrate)."""
        toy = load_toy(TOY_HOOKS, "infosearch_toy_hooks")
        marks = self.path("marks.csv")
        write_floor_marks(marks, toy)
        out = self.path("calibration.json")
        subprocess.run([CLI, "calibrate", "--points", marks, "--out", out, *CALIBRATE_PLANE], cwd=self.dir,
                       env=self.env, check=True, stdout=subprocess.DEVNULL, timeout=60)
        return out, toy

    def train(self, port, calibration, trials=10, session="session"):
        """infosearch-cli train --env robot through the bridge, started (not waited for)."""
        args = [CLI, "train", "--preset", "paper-robot", "--env", "robot", "--host", "127.0.0.1", "--port", str(port),
                "--calibration", calibration, "--strategy", "informed", "--trials", str(trials), "--seed", "1",
                "--quiet", "--out", self.path(session)]
        return self.start("cli", args)

    def leftovers(self):
        """Processes of this test still alive (by the INFOSEARCH_ROS_TEST marker in their environment)."""
        marker = ("INFOSEARCH_ROS_TEST=" + self.dir).encode()
        found = []
        for entry in os.listdir("/proc"):
            if not entry.isdigit() or int(entry) == os.getpid():
                continue
            try:
                with open("/proc/%s/environ" % entry, "rb") as f:
                    if marker in f.read().split(b"\0"):
                        with open("/proc/%s/stat" % entry) as s:
                            if s.read().rsplit(")", 1)[1].split()[0] != "Z":
                                found.append(int(entry))
            except OSError:
                continue
        return found

    def stop(self, process, sig=signal.SIGINT, timeout=15):
        """Signal one process and wait for it; its exit status."""
        if process.poll() is None:
            process.send_signal(sig)
        try:
            return process.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            os.killpg(process.pid, signal.SIGKILL)
            return process.wait()

    def close(self):
        """Stops everything in reverse order (SIGINT, then SIGKILL to the process group); returns the pids that were
        still alive after that and had to be killed by their marker (empty when everything stopped by itself)."""
        for _, process in reversed(self.processes):
            if process.poll() is None:
                try:
                    os.killpg(process.pid, signal.SIGINT)
                except ProcessLookupError:
                    pass
                try:
                    process.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    pass
            try:
                os.killpg(process.pid, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass
            process.wait()
        deadline = time.monotonic() + 3
        while self.leftovers() and time.monotonic() < deadline:
            time.sleep(0.05)
        stray = self.leftovers()
        for pid in stray:
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        self.tmp.cleanup()
        return stray
