#!/usr/bin/python3
"""Measures infosearch-ros-bridge on a private ROS graph (docs/ros.md "Measured"): a rosmaster on a free loopback
port, the fake robot, the bridge, this script as the learner (raw protocol client) and as a ROS subscriber.

  e-stop latency   an "estop" line written to the bridge's socket -> the latched std_msgs/Bool true received by a
                   rospy subscriber in this process (the robot's view); released with "resume" between samples
  round trips      reset, get_state, get_frame (640x480 PNG from the raw rgb8 image), in the order a trial sends them
  trial rate       infosearch-cli train --env robot --trials N through the bridge (if --cli is given)

usage: hardware/ros/bench_ros_bridge.py --bridge build/hardware/ros/infosearch-ros-bridge [--cli build/app/infosearch-cli]
       [--samples 200] [--trials 30]
Not a test: it asserts nothing, it prints figures.
"""
import argparse
import json
import os
import socket
import statistics
import sys
import subprocess
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True
sys.path.insert(0, os.path.normpath(os.path.join(HERE, "..", "..", "tests", "hardware", "ros")))


class Client:
    def __init__(self, port):
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=30)
        self.sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        self.buffer = b""
        self.next_id = 0

    def send(self, kind, **fields):
        self.next_id += 1
        fields.update(type=kind, id=self.next_id)
        self.sock.sendall((json.dumps(fields) + "\n").encode())
        return self.next_id

    def reply(self, request_id):
        while True:
            while b"\n" in self.buffer:
                line, self.buffer = self.buffer.split(b"\n", 1)
                message = json.loads(line)
                if message.get("id") == request_id:
                    return message
            self.buffer += self.sock.recv(1 << 20)

    def call(self, kind, **fields):
        return self.reply(self.send(kind, **fields))


def summary(name, seconds):
    ms = sorted(1000.0 * s for s in seconds)
    print("%-28s n=%d  median %.2f ms  p90 %.2f ms  max %.2f ms" %
          (name, len(ms), statistics.median(ms), ms[int(0.9 * (len(ms) - 1))], ms[-1]))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--bridge", required=True)
    parser.add_argument("--cli", default="")
    parser.add_argument("--samples", type=int, default=200)
    parser.add_argument("--trials", type=int, default=30)
    options = parser.parse_args()
    os.environ["INFOSEARCH_ROS_BRIDGE"] = os.path.abspath(options.bridge)
    os.environ["INFOSEARCH_CLI"] = os.path.abspath(options.cli) if options.cli else ""
    import ros_fixture  # noqa: E402 (reads the two variables above)
    graph = ros_fixture.RosGraph("ros-bridge-bench-")
    try:
        os.environ.update({k: graph.env[k] for k in ("ROS_MASTER_URI", "ROS_HOME", "ROS_LOG_DIR", "ROS_HOSTNAME")})
        import rospy
        from std_msgs.msg import Bool
        _, robot_log = graph.start_fake_robot()
        ros_fixture.wait_for(lambda: os.path.exists(robot_log), 30, "the fake robot")
        _, port, _ = graph.start_bridge()
        rospy.init_node("infosearch_bench", anonymous=True, disable_signals=True)
        received = []
        changed = threading.Condition()

        def on_estop(message):
            with changed:
                received.append((time.perf_counter(), message.data))
                changed.notify_all()

        rospy.Subscriber("estop", Bool, on_estop, queue_size=100, tcp_nodelay=True)
        client = Client(port)
        assert client.call("hello", version=2)["type"] == "welcome"

        def wait_value(value, since):
            with changed:
                changed.wait_for(lambda: any(t >= since and d == value for t, d in received), timeout=10)
                return next(t for t, d in received if t >= since and d == value)

        # The subscriber's connection: one e-stop and release before measuring.
        client.call("estop")
        wait_value(True, 0.0)
        latencies = []
        for _ in range(options.samples):
            released = time.perf_counter()
            assert client.call("resume")["type"] == "resumed"
            wait_value(False, released)
            time.sleep(0.01)
            sent = time.perf_counter()
            request = client.send("estop")
            got = wait_value(True, sent)
            latencies.append(got - sent)
            client.reply(request)
        client.call("resume")
        print("infosearch-ros-bridge on %s, fake robot at 20 Hz, %s" % (graph.env["ROS_MASTER_URI"],
                                                                        time.strftime("%Y-%m-%d")))
        summary("e-stop: estop line -> Bool", latencies)
        trips = {"reset": [], "get_state": [], "get_frame": []}
        for _ in range(50):
            for kind in trips:
                start = time.perf_counter()
                answer = client.call(kind)
                trips[kind].append(time.perf_counter() - start)
                assert answer["type"] != "error", answer
        for kind, seconds in trips.items():
            summary(kind + " round trip", seconds)
        client.sock.close()
        if options.cli:
            # This session sent resets, so its end latched the e-stop (docs/ros.md "Link loss"): release it as an
            # operator would before training.
            time.sleep(0.5)
            subprocess.run([options.cli, "estop", "--release", "--host", "127.0.0.1", "--port", str(port)],
                           env=graph.env, check=True, timeout=30)
            calibration, toy = graph.calibration()
            start = time.perf_counter()
            cli = graph.train(port, calibration, trials=options.trials)
            status = cli.wait(timeout=600)
            wall = time.perf_counter() - start
            trials = [json.loads(line) for line in open(graph.path("session/trials.jsonl"))]
            swings = [e for e in ros_fixture.read_jsonl(robot_log) if e["event"] == "swing"]
            swing_s = sum(0.3 / e["parameters"]["s"] for e in swings
                          if toy._Toy.outcome(e["parameters"])[0] is None)
            print("train --trials %d: status %d, %d rows, %.1f s wall = %.2f trials/s (%.0f ms per trial; of it "
                  "%.0f ms the toy's swing motion)" % (options.trials, status, len(trials), wall,
                                                      len(trials) / wall, 1000 * wall / len(trials),
                                                      1000 * swing_s / len(trials)))
        rospy.signal_shutdown("done")
    finally:
        stray = graph.close()
        if stray:
            print("killed left-over processes:", stray)


if __name__ == "__main__":
    main()
