"""The robot protocol's lines for the bridge template (docs/robot-protocol.md, version 2): decoding a line, the
checks of a request that need no session (its type, id and fields), the error a refused line gets, and encoding a
message. Standard library only; bridge.py imports it from its own folder.
"""
import json
import math
import sys

PROTOCOL_VERSION = 2
MAX_LINE_BYTES = 16 * 1024 * 1024  # "\n" excluded (a "\r" before it counts, as in BridgeServer)
MAX_DEPTH = 32
MAX_ID = 2 ** 53 - 1
MAX_DOUBLE = sys.float_info.max

REQUESTS = ("hello", "get_state", "execute", "get_frame", "reset", "estop", "resume", "ping")
REPLIES = ("welcome", "state", "result", "frame", "reset_done", "estopped", "resumed", "pong", "error", "notice")
# Requests that need the session (everything but hello, ping and estop).
SESSION_REQUESTS = ("get_state", "execute", "get_frame", "reset", "resume")
STATUSES = ("done", "failure", "unknown")


class ProtocolError(Exception):
    """A line or request the bridge refuses: the error reply's code, message and id (None: "id": null)."""

    def __init__(self, code, message, request_id=None):
        super().__init__(message)
        self.code = code
        self.message = message
        self.id = request_id


class Malformed(Exception):
    """A line that cannot be decoded at all (the audit log's "malformed")."""


def _no_duplicate_keys(pairs):
    # "No object may repeat a key": json keeps the last one silently; the protocol refuses the line.
    seen = set()
    for key, _ in pairs:
        if key in seen:
            raise Malformed('not a protocol line: the key "%s" appears twice in one object' % short(key))
        seen.add(key)
    return dict(pairs)


def _refuse_constant(name):
    # json.loads accepts NaN, Infinity and -Infinity by default; they are not JSON.
    raise Malformed("not JSON: %s is not a JSON number" % name)


def _parse_float(text):
    value = float(text)
    if not math.isfinite(value):
        raise Malformed("not JSON: the number %s is too large for a double" % short(text))
    return value


def _parse_int(text):
    if len(text) > 400:  # more digits than any double has
        raise Malformed("not JSON: the number %s is too large for a double" % short(text))
    value = int(text)
    if abs(value) > MAX_DOUBLE:
        raise Malformed("not JSON: the number %s is too large for a double" % short(text))
    return value


def _depth(value):
    """Nesting depth: 1 for an object of scalars."""
    deepest, stack = 0, [(value, 1)]
    while stack:
        item, level = stack.pop()
        if isinstance(item, dict):
            deepest = max(deepest, level)
            stack.extend((v, level + 1) for v in item.values())
        elif isinstance(item, list):
            deepest = max(deepest, level)
            stack.extend((v, level + 1) for v in item)
    return deepest


def decode_line(line):
    """bytes (no "\\n") -> the decoded JSON value; raises Malformed."""
    try:
        text = line.decode("utf-8")
    except UnicodeDecodeError as e:
        raise Malformed("not JSON: invalid UTF-8 at byte %d" % e.start) from None
    if not text.strip():
        raise Malformed("empty line (expected one JSON object)")
    try:
        value = json.loads(text, object_pairs_hook=_no_duplicate_keys, parse_constant=_refuse_constant,
                           parse_float=_parse_float, parse_int=_parse_int)
    except Malformed:
        raise
    except RecursionError:
        raise Malformed("not a protocol line: JSON nested deeper than %d levels" % MAX_DEPTH) from None
    except ValueError as e:  # json.JSONDecodeError, or int() over Python's digit limit
        raise Malformed("not JSON: %s" % short(str(e), 300)) from None
    if _depth(value) > MAX_DEPTH:
        raise Malformed("not a protocol line: JSON nested deeper than %d levels" % MAX_DEPTH)
    return value


def short(text, limit=64):
    text = str(text)
    return text if len(text) <= limit else text[:limit] + "..."


def describe(value):
    """A JSON value as an error message shows it."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return "null"
    if isinstance(value, (int, float)):
        return number_text(value)
    if isinstance(value, str):
        return json.dumps(short(value))
    if isinstance(value, list):
        return "an array"
    return "an object"


def number_text(value):
    if isinstance(value, bool):
        return describe(value)
    if isinstance(value, int):
        return str(value)
    return repr(float(value))  # as read: 7.0 stays 7.0


def is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def is_word(text, upper=False):
    if not isinstance(text, str) or not 1 <= len(text) <= 64:
        return False
    allowed = "abcdefghijklmnopqrstuvwxyz0123456789_" + ("ABCDEFGHIJKLMNOPQRSTUVWXYZ" if upper else "")
    return all(c in allowed for c in text)


def read_id(message):
    """The request's id, or None when it has no readable one (then the reply's "id" is null)."""
    value = message.get("id")
    # bool is a subclass of int in Python: true is not an id. A float (7.0, 1e3) is not one either, even if whole.
    if type(value) is int and 0 <= value <= MAX_ID:
        return value
    return None


def id_problem(type_name, message):
    got = "nothing (the field is missing)" if "id" not in message else describe(message["id"])
    return '%s: field "id": expected an integer in [0, %d], got %s' % (type_name, MAX_ID, got)


def check_hello(message, request_id):
    """Check 4 for a hello: its version (bad_request when not an integer, version when not ours), its client."""
    version = message.get("version")
    if "version" not in message or type(version) is not int:
        raise ProtocolError("bad_request", 'hello: field "version": expected an integer, got %s'
                            % ("nothing (the field is missing)" if "version" not in message else describe(version)),
                            request_id)
    if version != PROTOCOL_VERSION:
        raise ProtocolError("version", 'hello: field "version": expected %d (this bridge speaks protocol version %d), '
                            "got %d; closing" % (PROTOCOL_VERSION, PROTOCOL_VERSION, version), request_id)
    if "client" in message and not isinstance(message["client"], str):
        raise ProtocolError("bad_request", 'hello: field "client": expected a string, got %s'
                            % describe(message["client"]), request_id)


def check_execute_fields(message, request_id):
    """Check 4 for an execute: "parameters" is an object of words to finite numbers. Whether they are this
    robot's names and within its limits is check 8 (Hooks.check_parameters)."""
    parameters = message.get("parameters")
    if not isinstance(parameters, dict):
        got = "nothing (the field is missing)" if "parameters" not in message else describe(parameters)
        raise ProtocolError("bad_request", 'execute: field "parameters": expected an object of parameter names to '
                            "numbers, got %s" % got, request_id)
    for name, value in parameters.items():
        if not is_word(name, upper=True):
            raise ProtocolError("bad_request", 'execute: field "parameters": expected parameter names that are words '
                                "[A-Za-z0-9_], got %s" % describe(name), request_id)
        if not is_number(value):
            raise ProtocolError("bad_request", 'execute: field "parameters.%s": expected a finite number, got %s'
                                % (name, describe(value)), request_id)
    return parameters


def check_line(used_ids, type_name, request_id, message):
    """Checks 2 to 6 of a decoded object (used_ids: the ids its connection used); returns the request's checked
    fields (execute: its parameters)."""
    if "type" not in message:
        raise ProtocolError("bad_request", 'message: field "type": expected one of %s, got nothing (the field '
                            "is missing)" % ", ".join(REQUESTS), request_id)
    if not isinstance(type_name, str):
        raise ProtocolError("bad_request", 'message: field "type": expected a string, got %s'
                            % describe(type_name), request_id)
    if type_name not in REQUESTS + REPLIES:
        raise ProtocolError("bad_request", 'unknown message type "%s" (requests: %s)'
                            % (short(type_name), ", ".join(REQUESTS)), request_id)
    if request_id is None:
        raise ProtocolError("bad_request", id_problem(type_name, message))
    fields = None
    if type_name == "hello":
        check_hello(message, request_id)
    elif type_name == "execute":
        fields = check_execute_fields(message, request_id)
    if type_name in REPLIES:
        raise ProtocolError("bad_request", '"%s" is a reply, not a request' % type_name, request_id)
    if request_id in used_ids:
        raise ProtocolError("duplicate_id", "%s: id %d was already used on this connection; not served"
                            % (type_name, request_id), request_id)
    return fields


def encode(message):
    """A message as one protocol line (bytes, with its "\\n"). Raises ValueError for what JSON cannot carry."""
    return (json.dumps(message, allow_nan=False, separators=(",", ":"), ensure_ascii=False) + "\n").encode("utf-8")
