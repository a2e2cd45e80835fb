#!/usr/bin/env python3
"""A minimal robot-protocol client written only from docs/robot-protocol.md (version 2, standard library only).

Usage: protocol_client.py HOST PORT. Drives one bridge through a whole trial, the heartbeat, the e-stop latch and
resume, a second connection and the errors, checks every reply against the document, and prints one JSON line with
what it saw. Exits 1 with one line on stderr when the bridge does not behave as documented.
tests/hardware/test_protocol_document_client.cpp runs it.
"""
import base64
import json
import socket
import sys

VERSION = 2
WORDS = set("abcdefghijklmnopqrstuvwxyz0123456789_")


def fail(why):
    sys.stderr.write("protocol client: " + why + "\n")
    sys.exit(1)


def reject_repeated_keys(pairs):
    # "No object may repeat a key" ("Lines").
    keys = [k for k, _ in pairs]
    if len(keys) != len(set(keys)):
        fail("a line repeats a key: %r" % keys)
    return dict(pairs)


class Client:
    def __init__(self, host, port):
        self.sock = socket.create_connection((host, port), timeout=10)
        self.buffer = b""
        self.next_id = 1
        self.notices = []  # notice lines, kept aside ("Messages": the only message sent unprompted)
        self.early = {}  # replies that overtook the one waited for, by id ("Ids": pair by id, never by order)

    def send_raw(self, data):
        self.sock.sendall(data)

    def send(self, message):
        # One JSON object per line, UTF-8, ended by "\n" ("Lines").
        self.send_raw(json.dumps(message).encode("utf-8") + b"\n")

    def read_line(self):
        while b"\n" not in self.buffer:
            chunk = self.sock.recv(65536)
            if not chunk:
                return None
            self.buffer += chunk
        line, self.buffer = self.buffer.split(b"\n", 1)
        if line.endswith(b"\r"):
            line = line[:-1]
        message = json.loads(line.decode("utf-8"), object_pairs_hook=reject_repeated_keys)
        if not isinstance(message, dict) or not isinstance(message.get("type"), str):
            fail("a line that is not an object with a type: %r" % line[:200])
        return message

    def read(self):
        while True:
            message = self.read_line()
            if message is None:
                fail("the bridge closed the connection")
            if message["type"] == "notice":
                if not isinstance(message.get("event"), str) or not isinstance(message.get("message"), str):
                    fail("a notice without event and message: %r" % message)
                self.notices.append(message)
                continue
            return message

    def request(self, type_, **fields):
        # Requests carry an id the client chooses and never reuses on a connection ("Ids").
        message = {"type": type_, "id": self.next_id}
        message.update(fields)
        self.next_id += 1
        self.send(message)
        return message["id"]

    def reply_to(self, request_id):
        while request_id not in self.early:
            reply = self.read()
            if reply.get("id") is None:
                self.early.setdefault(None, []).append(reply)
                continue
            self.early[reply["id"]] = reply
        return self.early.pop(request_id)

    def expect(self, request_id, type_):
        reply = self.reply_to(request_id)
        if reply["type"] != type_:
            fail("expected %s to id %d, got %r" % (type_, request_id, reply))
        return reply

    def expect_error(self, request_id, code):
        reply = self.expect(request_id, "error")
        if reply.get("code") != code or not isinstance(reply.get("message"), str):
            fail("expected error %s to id %d, got %r" % (code, request_id, reply))
        return reply

    def expect_null_error(self, code):
        # An error whose request had no readable id carries "id": null ("Ids").
        pending = self.early.get(None) or []
        reply = pending.pop(0) if pending else self.read()
        if reply["type"] != "error" or reply.get("code") != code or reply.get("id") is not None:
            fail("expected a %s error with id null, got %r" % (code, reply))
        return reply

    def hello(self):
        welcome = self.expect(self.request("hello", version=VERSION, client="protocol_client.py"), "welcome")
        check_welcome(welcome)
        return welcome


def check_welcome(welcome):
    if welcome.get("version") != VERSION:
        fail("welcome of version %r" % welcome.get("version"))
    for capability in ("state", "execute", "frame", "reset", "estop"):
        if capability not in welcome["capabilities"]:
            fail("capability %s missing" % capability)
    if not isinstance(welcome.get("estopped"), bool):
        fail("welcome without estopped: %r" % welcome)
    limits = welcome["limits"]
    for name in welcome["parameters"]:
        low, high = limits["parameters"][name]
        if not low <= high:
            fail("limits of %s are not [min, max]: %r" % (name, [low, high]))
    if not limits["max_swing_s"] > 0:
        fail("max_swing_s %r is not > 0" % limits["max_swing_s"])
    for hand in ("left", "right"):
        for axis in ("x", "y", "z"):
            low, high = limits["workspace"][hand][axis]
            if not low <= high:
                fail("workspace %s.%s is not [lo, hi]" % (hand, axis))


def main():
    host, port = sys.argv[1], int(sys.argv[2])
    seen = {}

    # Before hello, ping and estop are served; other requests need the session ("Sessions and connections").
    watcher = Client(host, port)
    watcher.expect(watcher.request("ping"), "pong")
    watcher.expect_error(watcher.request("get_state"), "no_hello")

    client = Client(host, port)
    welcome = client.hello()
    seen["robot"] = welcome["robot"]
    seen["parameters"] = welcome["parameters"]
    if welcome["estopped"]:
        client.expect(client.request("resume"), "resumed")
    # Now the robot is held: a hello elsewhere is busy, the connection stays open.
    watcher.expect_error(watcher.request("hello", version=VERSION), "busy")
    watcher.expect_error(watcher.request("get_state"), "busy")

    # A trial ("Order"): reset, get_state, get_frame, execute, get_frame.
    client.expect(client.request("reset"), "reset_done")
    state = client.expect(client.request("get_state"), "state")
    for hand in ("left", "right"):
        if len(state[hand]) != 3 or not all(isinstance(v, (int, float)) for v in state[hand]):
            fail("state %s is not [x, y, z]: %r" % (hand, state[hand]))
    seen["left"] = state["left"]
    frame = client.expect(client.request("get_frame"), "frame")
    image = base64.b64decode(frame["data"], validate=True)
    if frame["encoding"] == "png" and not image.startswith(b"\x89PNG\r\n\x1a\n"):
        fail("a png frame that is no PNG file")
    seen["frame"] = [frame["encoding"], frame["width"], frame["height"], len(image)]
    parameters = {"l_x": -0.1, "l_y": 0.05, "r_x": 0.0425, "r_y": 0.2, "w": -0.426, "s": 0.75}
    result = client.expect(client.request("execute", parameters=parameters), "result")
    if result["status"] not in ("done", "failure", "unknown"):
        fail("result status %r" % result["status"])
    if result["status"] != "done" and not result.get("reason"):
        fail("a %s result without a reason" % result["status"])
    seen["result"] = result["status"]
    seen["debug"] = result.get("debug", {})
    client.expect(client.request("get_frame"), "frame")

    # The bridge's limits and names ("Messages", "Errors").
    name = welcome["parameters"][0]
    beyond = dict(parameters)
    beyond[name] = welcome["limits"]["parameters"][name][1] + 1.0
    seen["out_of_limits"] = client.expect_error(client.request("execute", parameters=beyond), "out_of_limits")["message"]
    missing = dict(parameters)
    del missing[name]
    client.expect_error(client.request("execute", parameters=missing), "bad_request")
    extra = dict(parameters)
    extra["no_such_parameter"] = 0.0
    client.expect_error(client.request("execute", parameters=extra), "bad_request")

    # Heartbeat and the e-stop latch ("E-stop").
    client.expect(client.request("ping"), "pong")
    client.expect(client.request("estop"), "estopped")
    client.expect_error(client.request("execute", parameters=parameters), "estopped")
    client.expect_error(client.request("reset"), "estopped")
    client.expect(client.request("get_state"), "state")
    client.expect(client.request("resume"), "resumed")
    # An estop from another connection is told to the session as a notice.
    watcher.expect(watcher.request("estop"), "estopped")
    client.expect(client.request("ping"), "pong")
    while not client.notices:
        message = client.read()
        client.early[message.get("id")] = message
    if client.notices[0]["event"] != "estopped":
        fail("expected a notice estopped, got %r" % client.notices[0])
    seen["notice"] = client.notices[0]["event"]
    client.expect(client.request("resume"), "resumed")

    # Errors keep the connection ("Errors").
    client.send_raw(b"this is not JSON\n")
    client.expect_null_error("bad_request")
    client.send_raw(b'{"type":"ping","type":"estop","id":1000}\n')
    client.expect_null_error("bad_request")
    for id_text in (b"9007199254740993", b"1e3", b"7.0"):
        client.send_raw(b'{"type":"ping","id":' + id_text + b"}\n")
        client.expect_null_error("bad_request")
    client.expect_error(client.request("jump"), "bad_request")
    wrong = client.request("execute", parameters={"l_x": "far"})
    error = client.expect_error(wrong, "bad_request")
    if "parameters.l_x" not in error["message"]:
        fail("the error does not name the field: %r" % error["message"])
    seen["error"] = error["message"]
    served = client.request("ping")
    client.expect(served, "pong")
    client.send({"type": "get_state", "id": served})
    client.expect_error(served, "duplicate_id")
    client.expect_error(client.request("hello", version=VERSION), "bad_request")
    client.expect(client.request("ping"), "pong")

    # A hello of another version: error version, then the bridge closes ("Versions").
    other = Client(host, port)
    other.expect_error(other.request("hello", version=VERSION + 1), "version")
    try:
        after = other.read_line()
    except ConnectionError:
        after = None
    if after is not None:
        fail("the bridge kept the connection open after a version error")
    print(json.dumps(seen, sort_keys=True))


if __name__ == "__main__":
    main()
