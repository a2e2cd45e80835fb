"""The robot's hooks for the bridge template: robot_hooks.py (or the file given with --hooks) loaded and checked
once at start, the limits it declares enforced on an execute, and what its hooks return checked before it goes on
the wire (hardware/bridge-template/README.md "Replacing the hooks"). Standard library only.
"""
import importlib.util
import sys

from bridge_wire import STATUSES, ProtocolError, is_number, is_word, number_text, short


class Hooks:
    """robot_hooks.py, checked once at start: the welcome it gives, the limits an execute must keep and the calls the
    worker makes."""

    def __init__(self, module):
        self.module = module
        for name in ("move", "read_state", "grab_frame"):
            if not callable(getattr(module, name, None)):
                raise ValueError("%s: the hook %s() is missing" % (module.__file__, name))
        self.robot = getattr(module, "ROBOT", None)
        if not isinstance(self.robot, str) or not self.robot:
            raise ValueError("%s: ROBOT must be a non-empty string" % module.__file__)
        limits = getattr(module, "PARAMETER_LIMITS", None)
        if not isinstance(limits, dict) or not limits:
            raise ValueError("%s: PARAMETER_LIMITS must be a non-empty dict name -> (min, max)" % module.__file__)
        self.parameters = list(limits)
        self.limits = {}
        for name, pair in limits.items():
            if not is_word(name, upper=True):
                raise ValueError("%s: parameter name %r is not a word [A-Za-z0-9_]{1,64}" % (module.__file__, name))
            if (not isinstance(pair, (list, tuple)) or len(pair) != 2 or not all(is_number(v) for v in pair)
                    or pair[0] > pair[1]):
                raise ValueError("%s: PARAMETER_LIMITS[%r] must be (min, max), finite, min <= max, got %r"
                                 % (module.__file__, name, pair))
            self.limits[name] = [float(pair[0]), float(pair[1])]
        self.max_swing_s = getattr(module, "MAX_SWING_S", None)
        if not is_number(self.max_swing_s) or self.max_swing_s <= 0:
            raise ValueError("%s: MAX_SWING_S must be a number > 0" % module.__file__)
        workspace = getattr(module, "WORKSPACE", None)
        self.workspace = {}
        for hand in ("left", "right"):
            box = workspace.get(hand) if isinstance(workspace, dict) else None
            if not isinstance(box, dict):
                raise ValueError("%s: WORKSPACE[%r] must be {'x': (lo, hi), 'y': ..., 'z': ...}"
                                 % (module.__file__, hand))
            self.workspace[hand] = {}
            for axis in ("x", "y", "z"):
                pair = box.get(axis)
                if (not isinstance(pair, (list, tuple)) or len(pair) != 2 or not all(is_number(v) for v in pair)
                        or pair[0] > pair[1]):
                    raise ValueError("%s: WORKSPACE[%r][%r] must be (lo, hi), finite, lo <= hi, got %r"
                                     % (module.__file__, hand, axis, pair))
                self.workspace[hand][axis] = [float(pair[0]), float(pair[1])]
        self.reset = getattr(module, "reset", None)
        self.emergency_stop = getattr(module, "emergency_stop", None)
        self.resume = getattr(module, "resume", None)
        self.capabilities = ["state", "execute", "frame"] + (["reset"] if callable(self.reset) else []) + ["estop"]

    def welcome_fields(self):
        return {"robot": self.robot, "capabilities": list(self.capabilities), "parameters": list(self.parameters),
                "limits": {"parameters": {n: list(v) for n, v in self.limits.items()},
                           "max_swing_s": float(self.max_swing_s), "workspace": self.workspace}}

    def check_parameters(self, parameters, request_id):
        """Check 8: exactly the welcome's names (bad_request), each within its limits (out_of_limits)."""
        for name in parameters:
            if name not in self.limits:
                raise ProtocolError("bad_request", 'execute: field "parameters.%s": not a parameter of this robot '
                                    "(its parameters: %s)" % (short(name), ", ".join(self.parameters)),
                                    request_id)
        missing = [n for n in self.parameters if n not in parameters]
        if missing:
            raise ProtocolError("bad_request", 'execute: field "parameters.%s": expected a finite number, got '
                                "nothing (the parameter is missing; this robot takes %s)"
                                % (missing[0], ", ".join(self.parameters)), request_id)
        for name in self.parameters:
            low, high = self.limits[name]
            value = parameters[name]
            if not low <= value <= high:
                raise ProtocolError("out_of_limits", 'execute: parameter "%s" = %s is outside the bridge\'s limits '
                                    "[%s, %s]" % (name, number_text(value), number_text(low), number_text(high)),
                                    request_id)
        return {name: float(parameters[name]) for name in self.parameters}



def load_hooks(path):
    spec = importlib.util.spec_from_file_location("robot_hooks", path)
    if spec is None or spec.loader is None:
        raise ValueError("%s: cannot load it as a Python module" % path)
    module = importlib.util.module_from_spec(spec)
    sys.modules["robot_hooks"] = module
    spec.loader.exec_module(module)
    return Hooks(module)


def check_result(value):
    """move()'s return value as a result's fields; ValueError when it is not one."""
    if not isinstance(value, dict):
        raise ValueError("move() returned %r, expected a dict with 'status'" % (value,))
    status = value.get("status")
    if status not in STATUSES:
        raise ValueError("move() returned status %r, expected done, failure or unknown" % (status,))
    out = {"status": status}
    reason = value.get("reason")
    if status != "done" or reason is not None:
        if not is_word(reason):
            raise ValueError("move() returned reason %r for %s, expected a word [a-z0-9_]{1,64}" % (reason, status))
        out["reason"] = reason
    if value.get("debug") is not None:
        if not isinstance(value["debug"], dict):
            raise ValueError("move() returned debug %r, expected a dict" % (value["debug"],))
        out["debug"] = value["debug"]
    return out


def check_state(value):
    if not isinstance(value, (list, tuple)) or len(value) != 3:
        raise ValueError("read_state() returned %r, expected (left, right, joints)" % (value,))
    left, right, joints = value
    for name, hand in (("left", left), ("right", right)):
        if not isinstance(hand, (list, tuple)) or len(hand) != 3 or not all(is_number(v) for v in hand):
            raise ValueError("read_state(): %s = %r, expected [x, y, z] finite numbers (m)" % (name, hand))
    if not isinstance(joints, (list, tuple)) or not all(is_number(v) for v in joints):
        raise ValueError("read_state(): joints = %r, expected a list of finite numbers" % (joints,))
    return {"left": [float(v) for v in left], "right": [float(v) for v in right], "joints": [float(v) for v in joints]}


def check_frame(value):
    if not isinstance(value, (list, tuple)) or len(value) != 4:
        raise ValueError("grab_frame() returned %r, expected (encoding, width, height, bytes)" % (type(value),))
    encoding, width, height, data = value
    if encoding not in ("png", "jpeg"):
        raise ValueError("grab_frame(): encoding %r, expected 'png' or 'jpeg'" % (encoding,))
    for name, size in (("width", width), ("height", height)):
        if type(size) is not int or not 1 <= size <= 65536:
            raise ValueError("grab_frame(): %s %r, expected an integer in [1, 65536]" % (name, size))
    if not isinstance(data, (bytes, bytearray, memoryview)) or len(data) == 0:
        raise ValueError("grab_frame(): the image is not a non-empty bytes object")
    return encoding, width, height, bytes(data)
