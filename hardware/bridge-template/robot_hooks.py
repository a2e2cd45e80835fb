"""The robot behind the bridge: what a lab fills in.

bridge.py (the protocol, which you should not need to edit) imports this file and calls, on ONE worker thread, one
call at a time:

    HOOK 1  move(parameters, stop_event) -> result     one swing
    HOOK 2  read_state() -> (left, right, joints)      where the hands are
    HOOK 3  grab_frame() -> (encoding, width, height, image_bytes)   one camera image

plus, if defined, reset(stop_event) (puck back, robot in its start pose), and, from the socket thread at the very
moment an e-stop is read, emergency_stop() (and resume() when the latch is released). Above the hooks: the robot's
name, its parameters with their limits, the longest swing and the hands' workspace, which the bridge sends in its
welcome and ENFORCES before any call reaches you: move() only ever sees exactly the declared parameters, each a
float within its limits, and never runs while the e-stop latch is set.

What is below the hooks is a TOY robot, so the template runs out of the box: a swing takes real time (0.3 / s
seconds), a few parameter combinations fail with "no_ik", and a simulated top-down camera sees a blue puck on a
wooden floor where the toy's made-up physics put it (the studio's tracker finds it; see README.md). Replace the
bodies of the hooks with calls to your robot; delete the toy when you do.
"""
import math
import struct
import threading
import time
import zlib

# ======================================================================================================================
# 1. WHAT THE ROBOT IS — declare yours (docs/robot-protocol.md "Messages": welcome.limits)
# ======================================================================================================================

ROBOT = "bridge-template-toy"

# Every parameter execute takes, in order, with the [min, max] the bridge enforces (out_of_limits outside). These are
# the simulated robot's. For the studio's robot: l_x, l_y, r_x, r_y (hand displacements in the task frame, m), w
# (left wrist angle, rad) and s (speed coefficient; its min MUST be > 0).
PARAMETER_LIMITS = {
    "l_x": (-0.5, 0.3),
    "l_y": (-0.3, 0.3),
    "r_x": (-0.2, 0.4),
    "r_y": (-0.3, 0.7),
    "w": (-1.2, 0.6),
    "s": (0.25, 1.0),
}

# The longest an execute takes from being read to its result, motion and settling included (s). The studio's
# execute timeout is derived from it.
MAX_SWING_S = 10.0

# Where each hand can plausibly be (task frame, m): a state outside is not believed, a swing aiming outside is
# refused by the studio's safety guard.
WORKSPACE = {
    "left": {"x": (-0.3, 1.0), "y": (-0.4, 1.2), "z": (0.0, 2.0)},
    "right": {"x": (-0.3, 1.0), "y": (-1.0, 0.6), "z": (0.0, 2.0)},
}


# ======================================================================================================================
# HOOK 1 — move: one swing
# ======================================================================================================================

def move(parameters, stop_event):
    """Swing once with `parameters` (a dict name -> float, exactly PARAMETER_LIMITS' names, within the limits).

    Return a dict, one of
        {"status": "done", "debug": {...}}          moved as asked and still again (debug: optional, free JSON)
        {"status": "failure", "reason": "no_ik"}    could not / must not move ("no_ik", "fuse", "collision",
                                                    "constraint", or a word of your own [a-z0-9_])
        {"status": "unknown", "reason": "..."}      cannot tell what happened (the studio repeats the trial)

    stop_event (a threading.Event) is set when the robot must stop NOW: an e-stop on any connection, the session's
    connection lost mid-swing, or the bridge shutting down. Check it often (or wait on it) and return promptly once
    it is set — whatever you return then, the bridge answers unknown / aborted. An exception becomes an `internal`
    error reply carrying its text.
    """
    return _toy.swing(parameters, stop_event)


# ======================================================================================================================
# HOOK 2 — read_state: where the hands are
# ======================================================================================================================

def read_state():
    """Return (left, right, joints): each hand's position [x, y, z] (m, task frame) and the joint positions in the
    robot's own order (a list of numbers, rad or m; may be empty)."""
    return list(_toy.LEFT_HAND), list(_toy.RIGHT_HAND), []


# ======================================================================================================================
# HOOK 3 — grab_frame: one camera image
# ======================================================================================================================

def grab_frame():
    """Return (encoding, width, height, image) from the fixed camera that sees the floor: encoding "png" or "jpeg",
    image the encoded file's bytes (e.g. cv2.imencode(".png", frame)[1].tobytes()), width and height its size."""
    return "png", _toy.WIDTH, _toy.HEIGHT, _toy.frame()


# ======================================================================================================================
# Optional hooks (delete one and the bridge does without it)
# ======================================================================================================================

def reset(stop_event):
    """Put the puck back at its start and the robot in its start pose; return when done (a rig may wait for an
    operator here). Without this function the bridge does not offer the "reset" capability (the studio needs it).
    stop_event as for move(): an e-stop ends the reset (the bridge then answers error estopped)."""
    _toy.reset()


def emergency_stop():
    """Called at once, on the socket thread, when the e-stop latch is set (an estop line, SIGUSR1 to the bridge, or
    the session lost mid-swing), in addition to stop_event. Cut the drives here if your robot has a way to; it must
    not block. The toy has nothing to cut."""


def resume():
    """Called when `resume` releases the latch (re-enable the drives). The toy has nothing to do."""


# ======================================================================================================================
# The toy robot (delete it when your hooks drive a real one)
# ======================================================================================================================

class _Toy:
    LEFT_HAND = (0.21, 0.393, 1.117)  # the simulated robot's start pose (docs/robot-sim.md "Stick")
    RIGHT_HAND = (0.21, -0.007, 0.542)
    PUCK_START = (0.45, -0.35)  # floor frame, m
    PUCK_RADIUS = 0.038
    # A camera straight above the floor: image up = +x (forward), image right = the robot's right (-y). Pixel
    # (u, v) is centred at integer u, v (OpenCV's convention): u = (Y_LEFT - y)·k, v = (X_FAR - x)·k.
    WIDTH, HEIGHT = 640, 480
    PIXELS_PER_M = 125.0
    X_FAR = 3.9
    Y_LEFT = 2.5
    FLOOR_RGB = (176, 132, 86)  # wood
    PUCK_RGB = (20, 60, 200)  # the puck's blue (docs/robot-vision.md)

    def __init__(self):
        self.lock = threading.Lock()
        self.puck = self.PUCK_START

    def pixel(self, x, y):
        return ((self.Y_LEFT - y) * self.PIXELS_PER_M, (self.X_FAR - x) * self.PIXELS_PER_M)

    def floor(self, u, v):
        return (self.X_FAR - v / self.PIXELS_PER_M, self.Y_LEFT - u / self.PIXELS_PER_M)

    @staticmethod
    def outcome(p):
        """The toy's physics: (failure reason or None, (θ°, L cm) about the puck's start)."""
        # Hands too far apart along x, or the right hand too far out sideways: no inverse kinematics (about one
        # swing in five of the studio's grid).
        if p["l_x"] - p["r_x"] < -0.35 or p["r_y"] - p["l_y"] > 0.55:
            return "no_ik", None
        theta = 12.0 + 25.0 * (p["w"] + 0.285) + 20.0 * (p["r_y"] - 0.2) - 10.0 * p["l_y"]
        length = 60.0 + 140.0 * p["s"] + 150.0 * p["r_x"] - 100.0 * p["l_x"]
        return None, (theta, max(length, 20.0))

    def swing(self, p, stop_event):
        reason, polar = self.outcome(p)
        if reason is not None:
            return {"status": "failure", "reason": reason}  # checked before moving: the robot does not move
        duration = 0.3 / p["s"]  # 0.3 s at full speed, 1.2 s at s = 0.25
        deadline = time.monotonic() + duration
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                break
            if stop_event.wait(min(left, 0.01)):  # small slices: an e-stop ends the swing within milliseconds
                return {"status": "unknown", "reason": "aborted"}
        theta, length = polar
        with self.lock:
            self.puck = (self.PUCK_START[0] + length / 100.0 * math.cos(math.radians(theta)),
                         self.PUCK_START[1] + length / 100.0 * math.sin(math.radians(theta)))
        return {"status": "done", "debug": {}}

    def reset(self):
        with self.lock:
            self.puck = self.PUCK_START

    def frame(self):
        with self.lock:
            puck = self.puck
        row = b"\x00" + bytes(self.FLOOR_RGB) * self.WIDTH  # filter byte 0, then RGB pixels
        image = bytearray(row * self.HEIGHT)
        cu, cv = self.pixel(*puck)
        r = self.PUCK_RADIUS * self.PIXELS_PER_M
        blue = bytes(self.PUCK_RGB)
        for v in range(max(0, int(cv - r) - 1), min(self.HEIGHT, int(cv + r) + 2)):
            for u in range(max(0, int(cu - r) - 1), min(self.WIDTH, int(cu + r) + 2)):
                if (u - cu) ** 2 + (v - cv) ** 2 <= r * r:
                    at = v * len(row) + 1 + 3 * u
                    image[at:at + 3] = blue
        return png(self.WIDTH, self.HEIGHT, bytes(image))


def png(width, height, raw_rows):
    """An 8-bit RGB PNG file from rows that each start with a filter byte (0) and hold width RGB pixels."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)  # 8 bits, colour type 2 (RGB)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw_rows, 6))
            + chunk(b"IEND", b""))


_toy = _Toy()
