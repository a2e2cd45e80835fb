#!/usr/bin/python3
"""A fake robot on the ROS graph, for infosearch-ros-bridge's tests and for trying the bridge without a robot
(docs/ros.md "The fake robot"). Python 3 + rospy, standard message types only.

It answers what the bridge publishes the way a lab's robot node would:
  swing   sensor_msgs/JointState  -> result std_msgs/String {"id", "status", "reason"?}   (header.frame_id = id)
  reset   std_msgs/UInt64         -> result {"id": data, "status": "done"}
  estop   std_msgs/Bool (latched)    true: stop now, refuse to move until false
and publishes, at ~rate Hz, the camera (sensor_msgs/Image rgb8 on "image") and the hands (geometry_msgs/PointStamped
on "left_hand", "right_hand").

The outcome model is the bridge template's toy robot (hardware/bridge-template/robot_hooks.py, `_Toy`): a swing takes
0.3 / s seconds, a few parameter combinations fail with no_ik, and a top-down camera sees the blue puck on a wooden
floor where the toy's physics put it, so the studio's own tracker judges every swing.

Private parameters:
  ~rate     camera and hand rate, Hz (default 20)
  ~hang_at  the N-th swing (1-based) never ends by itself: it runs until an e-stop (default 0: none)
  ~log      a file to append one JSON line per event to: swing, reset, estop, result (default: none)
"""
import importlib.util
import json
import os
import threading
import time

import rospy
from geometry_msgs.msg import PointStamped
from sensor_msgs.msg import Image, JointState
from std_msgs.msg import Bool, String, UInt64

HERE = os.path.dirname(os.path.abspath(__file__))
TOY_HOOKS = os.path.normpath(os.path.join(HERE, "..", "bridge-template", "robot_hooks.py"))


def load_toy():
    spec = importlib.util.spec_from_file_location("infosearch_toy_robot", TOY_HOOKS)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module._Toy


class FakeRobot:
    def __init__(self):
        self.toy_class = load_toy()
        self.toy = self.toy_class()
        self.rate = float(rospy.get_param("~rate", 20.0))
        self.hang_at = int(rospy.get_param("~hang_at", 0))
        log = rospy.get_param("~log", "")
        self.log_file = open(log, "a", encoding="utf-8") if log else None
        self.log_lock = threading.Lock()
        self.stop = threading.Event()  # the latched e-stop
        self.swings = 0
        self.frame_lock = threading.Lock()
        self.frame_puck = None
        self.frame_bytes = b""
        self.results = rospy.Publisher("result", String, queue_size=16)
        self.image = rospy.Publisher("image", Image, queue_size=1)
        self.left = rospy.Publisher("left_hand", PointStamped, queue_size=1)
        self.right = rospy.Publisher("right_hand", PointStamped, queue_size=1)
        rospy.Subscriber("estop", Bool, self.on_estop, queue_size=4)
        rospy.Subscriber("swing", JointState, self.on_swing, queue_size=4)
        rospy.Subscriber("reset", UInt64, self.on_reset, queue_size=4)

    def record(self, **event):
        if self.log_file is None:
            return
        event["t"] = time.time()
        with self.log_lock:
            self.log_file.write(json.dumps(event, sort_keys=True) + "\n")
            self.log_file.flush()

    def answer(self, request_id, status, reason=None):
        # The bridge sends its first command as soon as it counts this node's publisher, which can be before this
        # side has taken the bridge's subscription on: a result published then reaches nobody (not latched), and
        # the bridge takes the robot for lost. A robot node that has just started waits for its listener first.
        deadline = time.monotonic() + 5.0
        while self.results.get_num_connections() == 0 and time.monotonic() < deadline and not rospy.is_shutdown():
            time.sleep(0.01)
        message = {"id": request_id, "status": status}
        if reason:
            message["reason"] = reason
        self.results.publish(String(data=json.dumps(message)))
        self.record(event="result", id=request_id, status=status, reason=reason)

    def on_estop(self, message):
        if message.data:
            self.stop.set()
        else:
            self.stop.clear()
        self.record(event="estop", data=bool(message.data))

    def on_swing(self, message):
        request_id = int(message.header.frame_id)
        parameters = dict(zip(message.name, message.position))
        self.swings += 1
        self.record(event="swing", id=request_id, n=self.swings, parameters=parameters)
        if self.stop.is_set():
            self.answer(request_id, "unknown", "estopped")
            return
        if self.swings == self.hang_at:
            # A swing that does not end by itself: only the e-stop stops it.
            self.record(event="hanging", id=request_id)
            self.stop.wait()
            self.answer(request_id, "unknown", "aborted")
            return
        result = self.toy.swing(parameters, self.stop)
        if result["status"] == "done" and not self.stop.is_set():
            # The puck rests where it went; "done" only after two camera periods, as a robot reports a swing over
            # once its camera has seen the puck still: a frame drawn just before the puck moved, still on its way,
            # then reaches the bridge before the result does (the bridge's "after" frame is the first image to
            # arrive after the result; docs/ros.md "Camera").
            time.sleep(2.0 / self.rate)
        if self.stop.is_set():
            self.answer(request_id, "unknown", "aborted")
        else:
            self.answer(request_id, result["status"], result.get("reason"))

    def on_reset(self, message):
        self.record(event="reset", id=int(message.data))
        if self.stop.is_set():
            self.answer(int(message.data), "failure", "estopped")
            return
        self.toy.reset()
        self.answer(int(message.data), "done")

    def raw_frame(self):
        """The toy camera's picture as rgb8 rows (no PNG: a camera driver publishes raw pixels)."""
        toy, cls = self.toy, self.toy_class
        with toy.lock:
            puck = toy.puck
        with self.frame_lock:
            if puck == self.frame_puck:
                return self.frame_bytes
        row = bytes(cls.FLOOR_RGB) * cls.WIDTH
        image = bytearray(row * cls.HEIGHT)
        cu, cv = toy.pixel(*puck)
        r = cls.PUCK_RADIUS * cls.PIXELS_PER_M
        blue = bytes(cls.PUCK_RGB)
        for v in range(max(0, int(cv - r) - 1), min(cls.HEIGHT, int(cv + r) + 2)):
            for u in range(max(0, int(cu - r) - 1), min(cls.WIDTH, int(cu + r) + 2)):
                if (u - cu) ** 2 + (v - cv) ** 2 <= r * r:
                    at = v * len(row) + 3 * u
                    image[at:at + 3] = blue
        with self.frame_lock:
            self.frame_puck, self.frame_bytes = puck, bytes(image)
        return self.frame_bytes

    def spin(self):
        cls = self.toy_class
        period = rospy.Rate(self.rate)
        while not rospy.is_shutdown():
            stamp = rospy.Time.now()
            image = Image(height=cls.HEIGHT, width=cls.WIDTH, encoding="rgb8", is_bigendian=0, step=3 * cls.WIDTH,
                          data=self.raw_frame())
            image.header.stamp = stamp
            image.header.frame_id = "camera"
            self.image.publish(image)
            for publisher, hand in ((self.left, cls.LEFT_HAND), (self.right, cls.RIGHT_HAND)):
                point = PointStamped()
                point.header.stamp = stamp
                point.header.frame_id = "task"
                point.point.x, point.point.y, point.point.z = hand
                publisher.publish(point)
            try:
                period.sleep()
            except rospy.ROSInterruptException:
                break


def main():
    rospy.init_node("infosearch_fake_robot")
    robot = FakeRobot()
    robot.record(event="started", pid=os.getpid())
    robot.spin()


if __name__ == "__main__":
    main()
