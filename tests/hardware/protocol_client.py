#!/usr/bin/env python3
"""A minimal robot-protocol client written only from docs/robot-protocol.md (standard library only).

Usage: protocol_client.py HOST PORT. Drives one bridge through a whole trial and the other requests, checks every
reply against the document, and prints one JSON line with what it saw. Exits 1 with one line on stderr when the
bridge does not behave as documented. tests/hardware/test_protocol_document_client.cpp runs it.
"""
import base64
import json
import socket
import sys


class Client:
    def __init__(self, host, port):
        self.sock = socket.create_connection((host, port), timeout=10)
        self.buffer = b""
        self.next_id = 1

    def send(self, message):
        # One JSON object per line, UTF-8, ended by "\n" ("Lines").
        self.sock.sendall(json.dumps(message).encode("utf-8") + b"\n")

    def send_raw(self, data):
        self.sock.sendall(data)

    def read(self):
        while b"\n" not in self.buffer:
            chunk = self.sock.recv(65536)
            if not chunk:
                fail("the bridge closed the connection")
            self.buffer += chunk
        line, self.buffer = self.buffer.split(b"\n", 1)
        message = json.loads(line.decode("utf-8"))
        if not isinstance(message, dict) or not isinstance(message.get("type"), str):
            fail("a reply that is not an object with a type: %r" % line[:200])
        return message

    def request(self, type_, **fields):
        # Requests carry an id the client chooses; the reply echoes it ("Ids").
        message = {"type": type_, "id": self.next_id}
        message.update(fields)
        self.next_id += 1
        self.send(message)
        return message["id"]

    def expect(self, request_id, type_):
        reply = self.read()
        if reply.get("id") != request_id:
            fail("expected the reply to id %d, got %r" % (request_id, reply))
        if reply["type"] != type_:
            fail("expected %s, got %r" % (type_, reply))
        return reply


def fail(why):
    sys.stderr.write("protocol client: " + why + "\n")
    sys.exit(1)


def main():
    host, port = sys.argv[1], int(sys.argv[2])
    client = Client(host, port)
    seen = {}

    # Handshake ("Versions"): hello with version 1, welcome with version, robot, capabilities, parameters.
    welcome = client.expect(client.request("hello", version=1, client="protocol_client.py"), "welcome")
    if welcome["version"] != 1:
        fail("welcome of version %r" % welcome["version"])
    for capability in ("state", "execute", "frame", "reset", "estop"):
        if capability not in welcome["capabilities"]:
            fail("capability %s missing" % capability)
    seen["robot"] = welcome["robot"]
    seen["parameters"] = welcome["parameters"]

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

    # Heartbeat and e-stop ("Messages", "E-stop").
    client.expect(client.request("ping"), "pong")
    client.expect(client.request("estop"), "estopped")

    # Errors keep the connection ("Errors"): a line that is not JSON, an unknown type, a wrong-typed field.
    client.send_raw(b"this is not JSON\n")
    error = client.read()
    if error["type"] != "error" or error["code"] != "bad_request" or error.get("id") is not None:
        fail("expected a bad_request error with id null, got %r" % error)
    error_id = client.request("jump")
    error = client.expect(error_id, "error")
    wrong = client.request("execute", parameters={"l_x": "far"})
    error = client.expect(wrong, "error")
    if "parameters.l_x" not in error["message"]:
        fail("the error does not name the field: %r" % error["message"])
    seen["error"] = error["message"]
    client.expect(client.request("ping"), "pong")
    print(json.dumps(seen, sort_keys=True))


if __name__ == "__main__":
    main()
