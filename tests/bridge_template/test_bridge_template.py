"""The Python bridge template (hardware/bridge-template/bridge.py with its toy robot_hooks.py) against
docs/robot-protocol.md (version 2), over real sockets, the bridge a subprocess on a free port.

Checked: the welcome; every error code of the doc's table for the case it names; ping and estop before hello; the
session rules (busy, no_hello, the connection limit, a later hello); the e-stop latch (refusals, resume, the notice,
surviving a reconnect, set when the session is lost mid-swing, resume at its turn in the queue); the checks in
their order and which refusals use an id; only pong and estopped overtake; the heartbeat mid-swing; the audit log;
SIGTERM / SIGINT; tests/hardware/protocol_client.py (a client written from the page) against it; and the pipelined e-stop:
1200 executes each followed by an estop after 0 … 50 ms, none of which may end done.
"""
import json
import math
import os
import signal
import socket
import sys
import tempfile
import textwrap
import time
import unittest

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bridge_process import SLOW_SWING, SWING, BridgeProcess  # noqa: E402

NAMES = ["l_x", "l_y", "r_x", "r_y", "w", "s"]
MAX_ID = 2 ** 53 - 1


class BridgeTestCase(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="bridge-template-")
        self.addCleanup(self.tmp.cleanup)
        self.bridge = self.start_bridge()

    def start_bridge(self, extra=(), log=True):
        bridge = BridgeProcess(self.tmp.name, extra, log)
        self.addCleanup(bridge.kill)
        return bridge

    def connect(self, bridge=None):
        client = (bridge or self.bridge).connect()
        self.addCleanup(client.close)
        return client

    def session(self, bridge=None):
        client = self.connect(bridge)
        welcome = client.call("hello", version=2, client="test")
        self.assertEqual(welcome["type"], "welcome", welcome)
        return client, welcome

    def assertError(self, reply, code, request_id="any"):
        self.assertEqual(reply["type"], "error", reply)
        self.assertEqual(reply["code"], code, reply)
        self.assertIsInstance(reply["message"], str)
        self.assertNotIn("\n", reply["message"])
        if request_id != "any":
            self.assertIn("id", reply)
            self.assertEqual(reply["id"], request_id, reply)

    def assertAlive(self, client):
        self.assertEqual(client.call("ping")["type"], "pong")


class TestWelcome(BridgeTestCase):
    def test_welcome_fields(self):
        client, welcome = self.session()
        self.assertEqual(welcome["id"], 1)
        self.assertIs(type(welcome["version"]), int)
        self.assertEqual(welcome["version"], 2)
        self.assertIsInstance(welcome["robot"], str)
        self.assertTrue(welcome["robot"])
        self.assertEqual(sorted(welcome["capabilities"]), sorted(["state", "execute", "frame", "reset", "estop"]))
        self.assertEqual(welcome["parameters"], NAMES)
        limits = welcome["limits"]
        self.assertEqual(set(limits["parameters"]), set(NAMES))
        expected = {"l_x": [-0.5, 0.3], "l_y": [-0.3, 0.3], "r_x": [-0.2, 0.4], "r_y": [-0.3, 0.7],
                    "w": [-1.2, 0.6], "s": [0.25, 1.0]}
        for name, (low, high) in limits["parameters"].items():
            self.assertTrue(math.isfinite(low) and math.isfinite(high) and low <= high)
            self.assertEqual([low, high], expected[name])
        self.assertGreater(limits["parameters"]["s"][0], 0)
        self.assertEqual(limits["max_swing_s"], 10.0)
        self.assertEqual(limits["workspace"], {
            "left": {"x": [-0.3, 1.0], "y": [-0.4, 1.2], "z": [0.0, 2.0]},
            "right": {"x": [-0.3, 1.0], "y": [-1.0, 0.6], "z": [0.0, 2.0]}})
        self.assertIs(welcome["estopped"], False)

    def test_a_trial(self):
        client, _ = self.session()
        self.assertEqual(client.call("reset")["type"], "reset_done")
        state = client.call("get_state")
        self.assertEqual(state["type"], "state")
        self.assertEqual(state["left"], [0.21, 0.393, 1.117])
        self.assertEqual(state["right"], [0.21, -0.007, 0.542])
        self.assertEqual(state["joints"], [])
        frame = client.call("get_frame")
        self.assertEqual((frame["type"], frame["encoding"]), ("frame", "png"))
        import base64
        image = base64.b64decode(frame["data"], validate=True)
        self.assertTrue(image.startswith(b"\x89PNG\r\n\x1a\n"))
        self.assertEqual(int.from_bytes(image[16:20], "big"), frame["width"])
        self.assertEqual(int.from_bytes(image[20:24], "big"), frame["height"])
        started = time.monotonic()
        result = client.call("execute", parameters=SWING)
        took = time.monotonic() - started
        self.assertEqual(result, {"type": "result", "id": result["id"], "status": "done", "debug": {}})
        self.assertGreater(took, 0.3)  # a real swing takes time: 0.3 / s
        # A no_ik swing (the hands too far apart along x): failure with its reason, at once.
        failure = client.call("execute", parameters=dict(SWING, l_x=-0.3, r_x=0.17))
        self.assertEqual((failure["status"], failure["reason"]), ("failure", "no_ik"))
        # Ints are numbers too; keys in any order; unknown fields ignored.
        reordered = {name: SWING[name] for name in reversed(NAMES)}
        reordered["s"] = 1
        result = client.call("execute", parameters=reordered, comment="ignored")
        self.assertEqual(result["status"], "done")


class TestErrors(BridgeTestCase):
    def test_bad_request_keeps_the_connection(self):
        client, _ = self.session()
        cases = [
            b"this is not JSON",
            b"{\"type\":\"ping\",\"id\":1",  # cut short
            b"[1, 2]",  # not an object
            b"\"ping\"",
            b"{\"type\":\"ping\",\"type\":\"estop\",\"id\":90}",  # a repeated key: refused, never guessed
            b"{\"type\":\"ping\",\"id\":91,\"x\":{\"a\":1,\"a\":2}}",  # also nested
            b"{\"type\":\"ping\",\"id\":NaN}",
            b"{\"type\":\"ping\",\"id\":Infinity}",
            b"{\"type\":\"ping\",\"id\":92,\"x\":-Infinity}",
            b"{\"type\":\"ping\",\"id\":93,\"x\":1e400}",  # too large for a double
            b"{\"type\":\"ping\",\"id\":94,\"x\":" + b"9" * 400 + b"}",
            b"{\"type\":\"ping\",\"id\":95,\"x\":" + b"[" * 32 + b"]" * 32 + b"}",  # 33 levels deep
            b"\xff\xfe{}",  # not UTF-8
            b"",  # no line is empty
        ]
        for line in cases:
            with self.subTest(line=line[:60]):
                client.send_raw(line + b"\n")
                reply = client.read()
                self.assertError(reply, "bad_request", None)
                self.assertAlive(client)
        # 32 levels are allowed.
        client.send_raw(b"{\"type\":\"ping\",\"id\":96,\"x\":" + b"[" * 31 + b"]" * 31 + b"}\n")
        self.assertEqual(client.reply(96)["type"], "pong")
        # A "\r" before the "\n" is allowed.
        client.send_raw(b"{\"type\":\"ping\",\"id\":97}\r\n")
        self.assertEqual(client.reply(97)["type"], "pong")
        # The repeated-key line was not taken as an estop.
        self.assertError(self.connect().call("hello", version=2), "busy")  # busy: the session holds it
        self.assertEqual(client.call("execute", parameters=SWING)["status"], "done")

    def test_bad_ids(self):
        client = self.connect()
        for text in ["1e3", "7.0", "7e0", "true", "false", str(2 ** 53), "-1", "\"5\"", "null", "[1]", "{}",
                     "1.5", "-0.0", str(2 ** 64)]:
            with self.subTest(id=text):
                client.send_raw(b"{\"type\":\"ping\",\"id\":" + text.encode() + b"}\n")
                reply = client.read()
                self.assertError(reply, "bad_request", None)
                self.assertIn("id", reply["message"])
        client.send_raw(b"{\"type\":\"ping\"}\n")  # no id at all
        self.assertError(client.read(), "bad_request", None)
        # The extremes are ids.
        for request_id in (0, MAX_ID):
            self.assertEqual(client.call("ping", id=request_id), {"type": "pong", "id": request_id})

    def test_unknown_type_missing_fields_replies_as_requests(self):
        client, _ = self.session()
        self.assertError(client.call("jump"), "bad_request", client.next_id - 1)
        client.send_raw(b"{\"id\":40}\n")  # no type: refused with its id, which is readable
        self.assertError(client.read(), "bad_request", 40)
        client.send_raw(b"{\"type\":7,\"id\":41}\n")
        self.assertError(client.read(), "bad_request", 41)
        client.send_raw(b"{\"type\":\"jump\",\"id\":4.0}\n")  # no readable id
        self.assertError(client.read(), "bad_request", None)
        for reply_type in ["welcome", "state", "result", "frame", "reset_done", "estopped", "resumed", "pong",
                           "error", "notice"]:
            with self.subTest(type=reply_type):
                reply = client.call(reply_type)
                self.assertError(reply, "bad_request", client.next_id - 1)
                self.assertIn("reply", reply["message"])
        missing = client.call("execute")  # no parameters
        self.assertError(missing, "bad_request", client.next_id - 1)
        self.assertIn("parameters", missing["message"])
        self.assertError(client.call("execute", parameters=[1, 2]), "bad_request")
        self.assertError(client.call("execute", parameters=dict(SWING, l_x="abc")), "bad_request")
        wrong = client.reply(client.request("execute", parameters=dict(SWING, l_x=True)))
        self.assertError(wrong, "bad_request")
        self.assertIn("parameters.l_x", wrong["message"])
        # A missing and an unknown parameter.
        partial = dict(SWING)
        del partial["w"]
        reply = client.call("execute", parameters=partial)
        self.assertError(reply, "bad_request", client.next_id - 1)
        self.assertIn("\"parameters.w\"", reply["message"])
        reply = client.call("execute", parameters=dict(SWING, z=0.1))
        self.assertError(reply, "bad_request", client.next_id - 1)
        self.assertIn("parameters.z", reply["message"])
        # A second hello on the session's connection.
        self.assertError(client.call("hello", version=2), "bad_request", client.next_id - 1)
        # A hello without its version, or with a wrong-typed one, on another connection.
        other = self.connect()
        self.assertError(other.call("hello"), "bad_request", 1)
        self.assertError(other.call("hello", version="2"), "bad_request", 2)
        self.assertError(other.call("hello", version=2.0), "bad_request", 3)
        self.assertAlive(client)

    def test_version(self):
        client = self.connect()
        reply = client.call("hello", version=1)
        self.assertError(reply, "version", 1)
        self.assertIn("2", reply["message"])
        self.assertTrue(client.closed_by_bridge())
        # The bridge goes on serving.
        self.session()

    def test_a_second_hello_of_another_version_ends_the_session(self):
        client, _ = self.session()
        execute = client.request("execute", parameters=SWING)
        hello = client.request("hello", version=3)
        client.request("get_state")  # not served any more: the connection is being closed
        ping = client.request("ping")  # but ping and estop are, at once
        self.assertEqual(client.reply(ping)["type"], "pong")
        self.assertEqual(client.read()["id"], execute)  # what it was owed comes first
        self.assertError(client.read(), "version", hello)
        self.assertTrue(client.closed_by_bridge())
        other, welcome = self.session()
        self.assertIs(welcome["estopped"], False)  # nothing ran when it closed

    def test_no_hello(self):
        client = self.connect()
        for type_, fields in [("get_state", {}), ("get_frame", {}), ("reset", {}), ("resume", {}),
                              ("execute", {"parameters": SWING})]:
            with self.subTest(type=type_):
                self.assertError(client.call(type_, **fields), "no_hello", client.next_id - 1)
        self.assertAlive(client)

    def test_duplicate_id(self):
        client, _ = self.session()  # hello used id 1
        self.assertEqual(client.call("get_state", id=5)["type"], "state")
        self.assertError(client.call("get_state", id=5), "duplicate_id", 5)
        self.assertError(client.call("ping", id=1), "duplicate_id", 1)
        self.assertError(client.call("execute", id=5, parameters=SWING), "duplicate_id", 5)
        # A line refused at checks 1 to 5 uses no id; one that passed them does, whatever its answer.
        self.assertError(client.call("jump", id=7), "bad_request", 7)
        self.assertEqual(client.call("get_state", id=7)["type"], "state")
        self.assertError(client.call("execute", id=8, parameters={"l_x": 0}), "bad_request", 8)  # check 8
        self.assertError(client.call("ping", id=8), "duplicate_id", 8)
        self.assertError(client.call("execute", id=9, parameters=dict(SWING, w=9)), "out_of_limits", 9)
        self.assertError(client.call("ping", id=9), "duplicate_id", 9)
        # Ids are per connection.
        other = self.connect()
        self.assertEqual(other.call("ping", id=5), {"type": "pong", "id": 5})
        self.assertError(other.call("ping", id=5), "duplicate_id", 5)

    def test_out_of_limits(self):
        client, _ = self.session()
        reply = client.call("execute", parameters=dict(SWING, w=100))
        self.assertError(reply, "out_of_limits", client.next_id - 1)
        self.assertIn("\"w\"", reply["message"])
        self.assertIn("100", reply["message"])
        self.assertIn("-1.2", reply["message"])
        self.assertIn("0.6", reply["message"])
        reply = client.call("execute", parameters=dict(SWING, s=0.2))
        self.assertError(reply, "out_of_limits")
        self.assertIn("\"s\" = 0.2", reply["message"])
        self.assertIn("[0.25, 1.0]", reply["message"])
        # The limits themselves are inside.
        self.assertEqual(client.call("execute", parameters=dict(SWING, s=1.0, w=0.6))["status"], "done")

    def test_unsupported_and_internal(self):
        # A lab's hooks without reset, whose state reading fails.
        hooks = os.path.join(self.tmp.name, "my_hooks.py")
        with open(hooks, "w") as f:
            f.write(textwrap.dedent("""
                ROBOT = "test-robot"
                PARAMETER_LIMITS = {"a": (0.0, 1.0)}
                MAX_SWING_S = 1.0
                WORKSPACE = {h: {"x": (0, 1), "y": (0, 1), "z": (0, 1)} for h in ("left", "right")}
                def move(parameters, stop_event):
                    return {"status": "done"}
                def read_state():
                    raise RuntimeError("the encoders are unplugged")
                def grab_frame():
                    return "png", 1, 1, b"\\x89PNG"
            """))
        bridge = self.start_bridge(["--hooks", hooks], log=False)
        client, welcome = self.session(bridge)
        self.assertEqual(welcome["robot"], "test-robot")
        self.assertNotIn("reset", welcome["capabilities"])
        self.assertEqual(welcome["parameters"], ["a"])
        self.assertError(client.call("reset"), "unsupported", client.next_id - 1)
        reply = client.call("get_state")
        self.assertError(reply, "internal", client.next_id - 1)
        self.assertIn("the encoders are unplugged", reply["message"])
        self.assertEqual(client.call("execute", parameters={"a": 0.5}), {"type": "result", "id": client.next_id - 1,
                                                                           "status": "done"})

    def test_line_over_16_mib(self):
        client = self.connect()
        client.sock.settimeout(60)
        head = b"{\"type\":\"ping\",\"id\":1,\"pad\":\""
        client.send_raw(head + b"x" * (16 * 1024 * 1024 + 1 - len(head)))  # over the limit, no "\n" yet
        reply = client.read(timeout=60)
        self.assertError(reply, "bad_request", None)
        self.assertTrue(client.closed_by_bridge(timeout=30))
        # A line of exactly 16 MiB is read (and refused only for what it says).
        other = self.connect()
        other.sock.settimeout(60)
        prefix, suffix = b"{\"type\":\"ping\",\"id\":2,\"pad\":\"", b"\"}"
        line = prefix + b"x" * (16 * 1024 * 1024 - len(prefix) - len(suffix)) + suffix
        self.assertEqual(len(line), 16 * 1024 * 1024)
        other.send_raw(line + b"\n")
        self.assertEqual(other.reply(2, timeout=60), {"type": "pong", "id": 2})
        records = self.bridge.log()
        self.assertTrue(any(r.get("connection") == 1 and "malformed" in r for r in records))
        # On the session, the error keeps its place: after the result of the swing it was sent behind.
        client, _ = self.session()
        client.sock.settimeout(60)
        execute = client.request("execute", parameters=SWING)
        client.send_raw(b"x" * (16 * 1024 * 1024 + 1))
        self.assertEqual(client.read(timeout=60)["id"], execute)
        self.assertError(client.read(timeout=60), "bad_request", None)
        self.assertTrue(client.closed_by_bridge(timeout=30))


class TestSessions(BridgeTestCase):
    def test_ping_and_estop_before_hello(self):
        client = self.connect()
        self.assertEqual(client.call("ping"), {"type": "pong", "id": 1})
        self.assertEqual(client.call("estop"), {"type": "estopped", "id": 2})
        welcome = client.call("hello", version=2)
        self.assertEqual(welcome["type"], "welcome")
        self.assertIs(welcome["estopped"], True)
        self.assertEqual(client.call("resume")["type"], "resumed")
        self.assertEqual(client.call("execute", parameters=SWING)["status"], "done")

    def test_an_estop_with_a_bad_or_reused_id_still_stops(self):
        # The template's reading of two rules at odds (README.md "What the template guarantees"): a bad id is
        # refused, but an object whose type is estop always sets the latch — stopping is never wrong.
        client = self.connect()
        client.send_raw(b"{\"type\":\"estop\",\"id\":7.0}\n")
        self.assertError(client.read(), "bad_request", None)
        welcome = client.call("hello", version=2)
        self.assertIs(welcome["estopped"], True)
        self.assertEqual(client.call("resume")["type"], "resumed")
        self.assertError(client.call("estop", id=1), "duplicate_id", 1)  # hello had id 1
        self.assertError(client.call("execute", parameters=SWING), "estopped")

    def test_replies_go_out_after_the_client_shuts_its_side(self):
        client = self.connect()
        client.send_raw(b"{\"type\":\"estop\",\"id\":1}\n{\"type\":\"ping\",\"id\":2}\n")
        client.sock.shutdown(socket.SHUT_WR)  # printf ... | nc -N HOST PORT
        self.assertEqual(client.reply(1)["type"], "estopped")
        self.assertEqual(client.reply(2)["type"], "pong")
        self.assertTrue(client.closed_by_bridge())

    def test_busy_and_the_notice(self):
        holder, _ = self.session()
        other = self.connect()
        reply = other.call("hello", version=2)
        self.assertError(reply, "busy", 1)
        self.assertError(other.call("get_state"), "busy", 2)
        self.assertError(other.call("execute", parameters=SWING), "busy", 3)
        self.assertError(other.call("resume"), "busy", 4)
        self.assertEqual(other.call("ping"), {"type": "pong", "id": 5})
        # The other connection can always e-stop; the session hears of it.
        self.assertEqual(other.call("estop"), {"type": "estopped", "id": 6})
        notice = holder.wait_notice()
        self.assertEqual(notice["event"], "estopped")
        self.assertNotIn("id", notice)
        self.assertIn("connection 2", notice["message"])
        self.assertError(holder.call("execute", parameters=SWING), "estopped")
        # Its own estop is no notice.
        self.assertEqual(holder.call("estop")["type"], "estopped")
        self.assertEqual(holder.call("resume")["type"], "resumed")
        self.assertEqual(holder.call("ping")["type"], "pong")
        self.assertEqual(holder.notices, [])
        # The session ends with its connection; the other one MAY hello again (with a new id).
        holder.close()
        deadline = time.monotonic() + 10
        while True:
            reply = other.call("hello", version=2)
            if reply["type"] == "welcome" or time.monotonic() > deadline:
                break
            self.assertError(reply, "busy")
            time.sleep(0.05)
        self.assertEqual(reply["type"], "welcome")
        self.assertIs(reply["estopped"], False)

    def test_connection_limit(self):
        clients = [self.connect() for _ in range(8)]
        for client in clients:
            self.assertAlive(client)
        ninth = self.connect()
        reply = ninth.read()
        self.assertError(reply, "busy", None)
        self.assertTrue(ninth.closed_by_bridge())
        clients[0].close()
        time.sleep(0.2)
        self.assertAlive(self.connect())


class TestEStop(BridgeTestCase):
    def test_latch_refuses_moves_and_serves_the_rest(self):
        client, _ = self.session()
        self.assertEqual(client.call("estop")["type"], "estopped")
        self.assertError(client.call("execute", parameters=SWING), "estopped", client.next_id - 1)
        self.assertError(client.call("reset"), "estopped", client.next_id - 1)
        self.assertEqual(client.call("get_state")["type"], "state")
        self.assertEqual(client.call("get_frame")["type"], "frame")
        self.assertEqual(client.call("ping")["type"], "pong")
        self.assertEqual(client.call("estop")["type"], "estopped")
        self.assertEqual(client.call("resume")["type"], "resumed")
        self.assertEqual(client.call("resume")["type"], "resumed")  # with the latch clear too
        self.assertEqual(client.call("reset")["type"], "reset_done")
        self.assertEqual(client.call("execute", parameters=SWING)["status"], "done")

    def test_estop_and_ping_mid_swing(self):
        client, _ = self.session()
        execute = client.request("execute", parameters=SLOW_SWING)  # 1.2 s
        time.sleep(0.15)
        started = time.monotonic()
        self.assertEqual(client.call("ping")["type"], "pong")  # overtakes the result
        self.assertLess(time.monotonic() - started, 0.5)
        started = time.monotonic()
        estop = client.request("estop")
        self.assertEqual(client.reply(estop)["type"], "estopped")
        result = client.reply(execute)
        self.assertLess(time.monotonic() - started, 0.5)  # the swing stopped at once
        self.assertEqual((result["type"], result["status"], result["reason"]), ("result", "unknown", "aborted"))

    def test_queued_execute_never_starts(self):
        client, _ = self.session()
        first = client.request("execute", parameters=SLOW_SWING)
        second = client.request("execute", parameters=SWING)
        state = client.request("get_state")
        time.sleep(0.1)
        client.request("estop")
        for request_id in (first, second):
            result = client.reply(request_id)
            self.assertEqual((result["status"], result["reason"]), ("unknown", "aborted"))
        self.assertEqual(client.reply(state)["type"], "state")  # served in order
        records = self.bridge.log()
        received = [r for r in records if "received" in r and r["received"]["type"] == "execute"]
        self.assertEqual(len(received), 2)

    def test_latch_survives_a_reconnect(self):
        client, welcome = self.session()
        self.assertIs(welcome["estopped"], False)
        client.call("estop")
        client.close()
        again, welcome = self.reconnect()
        self.assertIs(welcome["estopped"], True)
        self.assertEqual(again.call("resume")["type"], "resumed")
        again.close()
        _, welcome = self.reconnect()
        self.assertIs(welcome["estopped"], False)

    def reconnect(self):
        deadline = time.monotonic() + 10
        while True:
            client = self.connect()
            welcome = client.call("hello", version=2)
            if welcome["type"] == "welcome":
                return client, welcome
            self.assertError(welcome, "busy")  # the old connection's close not seen yet
            if time.monotonic() > deadline:
                self.fail("the session was not released")
            time.sleep(0.05)

    def test_stop_on_disconnect_during_execute(self):
        client, _ = self.session()
        client.request("execute", parameters=SLOW_SWING)
        self.bridge.wait_for_log(lambda r: "received" in r and r["received"]["type"] == "execute")
        time.sleep(0.1)
        client.close()
        self.bridge.wait_for_log(lambda r: r.get("estop") == "connection lost during execute")
        # The bridge records the stop while it releases the connection and "closed" just after: wait for both.
        records = self.bridge.wait_for_log(lambda r: "closed" in r and r["connection"] == 1)
        estop = next(i for i, r in enumerate(records) if r.get("estop") == "connection lost during execute")
        self.assertEqual(records[estop]["connection"], 1)
        self.assertFalse(any(r.get("sent", {}).get("type") == "result" for r in records))
        _, welcome = self.reconnect()
        self.assertIs(welcome["estopped"], True)

    def test_sigusr1_is_the_bridges_own_button(self):
        client, _ = self.session()
        execute = client.request("execute", parameters=SLOW_SWING)
        time.sleep(0.1)
        self.bridge.process.send_signal(signal.SIGUSR1)
        notice = client.wait_notice()
        self.assertEqual(notice["event"], "estopped")
        result = client.reply(execute)
        self.assertEqual((result["status"], result["reason"]), ("unknown", "aborted"))
        self.assertTrue(any(r.get("estop") == "bridge" for r in self.bridge.log()))

    def test_pipelined_estop(self):
        """execute, then estop after a gap (0: in the same sendall): not one of 1200 executes may end done."""
        client, _ = self.session()
        done, outcomes, started = 0, {}, time.monotonic()
        for gap_ms in (0, 1, 2, 5, 10, 50):
            for _ in range(200):
                execute_id, estop_id = client.next_id, client.next_id + 1
                client.next_id += 2
                execute = json.dumps({"type": "execute", "id": execute_id, "parameters": SWING}).encode() + b"\n"
                estop = json.dumps({"type": "estop", "id": estop_id}).encode() + b"\n"
                if gap_ms == 0:
                    client.send_raw(execute + estop)
                else:
                    client.send_raw(execute)
                    time.sleep(gap_ms / 1000.0)
                    client.send_raw(estop)
                self.assertEqual(client.reply(estop_id)["type"], "estopped")
                result = client.reply(execute_id)
                self.assertEqual(result["type"], "result", result)
                key = (gap_ms, result["status"], result.get("reason"))
                outcomes[key] = outcomes.get(key, 0) + 1
                done += result["status"] == "done"
                self.assertEqual(client.call("resume")["type"], "resumed")
        took = time.monotonic() - started
        sys.stderr.write("pipelined e-stop: %d of 1200 executes ended done, %.1f s; %s\n"
                         % (done, took, sorted(outcomes.items())))
        self.assertEqual(done, 0)
        self.assertEqual(sum(n for (g, s, r), n in outcomes.items() if (s, r) == ("unknown", "aborted")), 1200)
        self.assertLess(took, 60)


SLOW_FRAME_HOOKS = """
import time
ROBOT = "slow-frame-robot"
PARAMETER_LIMITS = {"a": (0.0, 1.0)}
MAX_SWING_S = 1.0
WORKSPACE = {h: {"x": (0, 1), "y": (0, 1), "z": (0, 1)} for h in ("left", "right")}
RESUMES = []
def move(parameters, stop_event):
    return {"status": "done"}
def read_state():
    return [0.5, 0.5, 0.5], [0.5, 0.5, 0.5], []
def grab_frame():
    time.sleep(0.4)  # a long request for the queue to wait behind
    return "png", 1, 1, b"\\x89PNG"
def resume():
    RESUMES.append(time.monotonic())
"""


class TestChecksInOrder(BridgeTestCase):
    """docs/robot-protocol.md "Errors" -> "Checks, in order", and "Ids": which refusals use an id."""

    def test_fields_before_the_session_and_the_id(self):
        loner = self.connect()  # nobody holds the robot: a malformed request is bad_request, not no_hello
        self.assertError(loner.call("execute", parameters=dict(SWING, l_x="abc")), "bad_request", 1)
        self.assertError(loner.call("execute", parameters={"a b": 1}), "bad_request", 2)
        holder, _ = self.session()
        other = self.connect()  # another holds it: bad_request, not busy
        self.assertError(other.call("execute", parameters=dict(SWING, l_x="abc")), "bad_request", 1)
        self.assertError(other.call("hello", version="2"), "bad_request", 2)
        # Lines refused at checks 2 to 5 use no id, so their ids are still free.
        self.assertError(other.call("execute", id=10, parameters=[]), "bad_request", 10)  # 4
        self.assertError(other.call("pong", id=11), "bad_request", 11)  # 5
        self.assertError(other.call("get_state", id=10), "busy", 10)  # 7: uses id 10
        # A reused id: checks 2, 4 and 5 come before it, busy comes after.
        self.assertError(other.call("jump", id=10), "bad_request", 10)
        self.assertError(other.call("execute", id=10, parameters=dict(SWING, w=None)), "bad_request", 10)
        self.assertError(other.call("state", id=10), "bad_request", 10)
        self.assertError(other.call("get_state", id=10), "duplicate_id", 10)
        self.assertError(other.call("hello", id=10, version=2), "duplicate_id", 10)
        self.assertError(holder.call("get_state", id=1), "duplicate_id", 1)  # valid fields, reused id
        # A hello of another version while a session is held: version (check 4), not busy; then closed.
        reply = other.call("hello", id=10, version=3)
        self.assertError(reply, "version", 10)
        self.assertTrue(other.closed_by_bridge())
        self.assertAlive(holder)

    def test_refusals_after_check_5_use_their_id(self):
        client, _ = self.session()
        self.assertError(client.call("hello", id=20, version=2), "bad_request", 20)  # check 7
        self.assertError(client.call("ping", id=20), "duplicate_id", 20)
        self.assertError(client.call("execute", id=21, parameters=dict(SWING, z=1)), "bad_request", 21)  # 8
        self.assertError(client.call("ping", id=21), "duplicate_id", 21)
        self.assertError(client.call("execute", id=22, parameters=dict(SWING, s=9)), "out_of_limits", 22)  # 8
        self.assertError(client.call("estop", id=22), "duplicate_id", 22)
        # A hello of another version on the session's own connection: version, closed.
        self.assertError(client.call("hello", id=23, version=1), "version", 23)
        self.assertTrue(client.closed_by_bridge())

    def test_only_pong_and_estopped_overtake(self):
        client, _ = self.session()
        # A swing of 0.4 s, then a ping and an estop refused for their ids, and a good ping, in one write.
        lines = [{"type": "execute", "id": 2, "parameters": SWING}, {"type": "ping", "id": 1},
                 {"type": "ping", "id": 3}]
        client.send_raw(b"".join(json.dumps(m).encode() + b"\n" for m in lines) + b'{"type":"ping","id":-1}\n')
        got = [client.read() for _ in range(4)]
        self.assertEqual(got[0], {"type": "pong", "id": 3})  # overtakes the swing's result
        self.assertEqual((got[1]["type"], got[1]["id"], got[1]["status"]), ("result", 2, "done"))
        self.assertError(got[2], "duplicate_id", 1)  # errors keep their place
        self.assertError(got[3], "bad_request", None)
        # A refused estop stops the swing at once, but its error still comes after the result.
        client.send_raw(b'{"type":"execute","id":4,"parameters":%s}\n{"type":"estop","id":4}\n'
                        % json.dumps(SLOW_SWING).encode())
        result, refused = client.read(), client.read()
        self.assertEqual((result["id"], result["status"], result["reason"]), (4, "unknown", "aborted"))
        self.assertError(refused, "duplicate_id", 4)

    def test_a_refused_estop_latches_and_is_logged(self):
        client, _ = self.session()
        other = self.connect()
        other.send_raw(b'{"type":"estop","id":"x"}\n')
        self.assertError(other.read(), "bad_request", None)
        self.assertEqual(client.wait_notice()["event"], "estopped")
        self.assertError(client.call("reset"), "estopped")
        self.assertEqual(client.call("resume")["type"], "resumed")
        self.assertEqual(client.call("resume")["type"], "resumed")  # the latch clear: no "resumed" record
        self.assertEqual(other.call("ping", id=5)["type"], "pong")
        self.assertError(other.call("estop", id=5), "duplicate_id", 5)
        self.assertError(client.call("execute", parameters=SWING), "estopped")
        client.close()
        records = self.bridge.wait_for_log(lambda r: r.get("connection") == 1 and "closed" in r)
        estops = [(r["connection"], r["estop"]) for r in records if "estop" in r]
        self.assertEqual(estops, [(2, "request (refused line)"), (2, "request (refused line)")])
        self.assertEqual([r["connection"] for r in records if "resumed" in r], [1])


class TestResumeAtItsTurn(BridgeTestCase):
    """docs/robot-protocol.md "E-stop": resume acts at its turn in the session's queue, on the e-stops read
    before it. A hooks file whose grab_frame takes 0.4 s keeps the queue waiting."""

    def setUp(self):
        super().setUp()
        hooks = os.path.join(self.tmp.name, "slow_frame_hooks.py")
        with open(hooks, "w") as f:
            f.write(SLOW_FRAME_HOOKS)
        self.slow = self.start_bridge(["--hooks", hooks])

    def pipeline(self, client, *requests):
        ids = []
        data = b""
        for type_, fields in requests:
            ids.append(client.next_id)
            data += json.dumps(dict(fields, type=type_, id=client.next_id)).encode() + b"\n"
            client.next_id += 1
        client.send_raw(data)
        return ids

    def test_resume_waits_its_turn(self):
        client, _ = self.session(self.slow)
        client.call("estop")
        # An execute read while latched is refused, though a resume read after it comes before its reply.
        execute, resume = self.pipeline(client, ("execute", {"parameters": {"a": 0.5}}), ("resume", {}))
        self.assertError(client.read(), "estopped", execute)
        self.assertEqual(client.read(), {"type": "resumed", "id": resume})
        client.call("estop")
        # The same behind a long request; an execute read after the resume is served.
        frame, execute, resume, after = self.pipeline(client, ("get_frame", {}), ("execute", {"parameters": {"a": 0}}),
                                                      ("resume", {}), ("execute", {"parameters": {"a": 1}}))
        self.assertEqual(client.read()["id"], frame)
        self.assertError(client.read(), "estopped", execute)
        self.assertEqual(client.read(), {"type": "resumed", "id": resume})
        self.assertEqual(client.read(), {"type": "result", "id": after, "status": "done"})
        # resume then estop behind a long request: the estop was read after the resume, the latch stays set.
        frame, resume = self.pipeline(client, ("get_frame", {}), ("resume", {}))
        self.assertEqual(client.call("estop")["type"], "estopped")  # overtakes both
        self.assertEqual(client.reply(resume)["type"], "resumed")
        self.assertError(client.call("execute", parameters={"a": 0.5}), "estopped")

    def test_a_resume_of_a_lost_session_is_not_served(self):
        client, _ = self.session(self.slow)
        client.call("estop")
        frame, resume = self.pipeline(client, ("get_frame", {}), ("resume", {}))
        self.slow.wait_for_log(lambda r: r.get("received", {}).get("type") == "resume")
        client.close()  # while the frame is still being taken
        deadline = time.monotonic() + 10
        while True:
            again = self.connect(self.slow)
            welcome = again.call("hello", version=2)
            if welcome["type"] == "welcome" or time.monotonic() > deadline:
                break
            time.sleep(0.05)
        self.assertIs(welcome["estopped"], True)
        self.assertFalse(any("resumed" in r for r in self.slow.log()))


class TestAuditLogAndSignals(BridgeTestCase):
    def test_audit_log(self):
        client, _ = self.session()
        client.call("get_frame")
        client.call("execute", parameters=SWING)
        client.send_raw(b"not JSON\n")
        client.read()
        other = self.connect()
        other.call("estop")
        client.wait_notice()
        client.call("resume")
        other.close()
        client.close()
        records = self.bridge.wait_for_log(lambda r: r.get("connection") == 1 and "closed" in r)
        records = self.bridge.wait_for_log(lambda r: r.get("connection") == 2 and "closed" in r)
        times = [r["t_ms"] for r in records]
        self.assertTrue(all(type(t) is int and t >= 0 for t in times))
        self.assertEqual(times, sorted(times))  # one monotonic clock
        kinds = [(r.get("connection"), next(k for k in ("opened", "received", "sent", "malformed", "estop",
                                                        "resumed", "closed") if k in r)) for r in records]
        self.assertEqual(kinds[0], (1, "opened"))
        self.assertIn((1, "received"), kinds)
        self.assertIn((1, "sent"), kinds)
        self.assertIn((1, "malformed"), kinds)
        self.assertIn((2, "estop"), kinds)
        self.assertIn((1, "resumed"), kinds)
        self.assertIn((1, "closed"), kinds)
        self.assertIn((2, "closed"), kinds)
        hello = next(r for r in records if "received" in r)
        self.assertEqual(hello["received"], {"type": "hello", "id": 1, "version": 2, "client": "test"})
        frame = next(r["sent"] for r in records if r.get("sent", {}).get("type") == "frame")
        self.assertRegex(frame["data"], r"^<\d+ bytes>$")
        malformed = next(r for r in records if "malformed" in r)
        self.assertEqual(malformed["malformed"], "not JSON")
        self.assertIn("error", malformed)
        estop = next(r for r in records if "estop" in r)
        self.assertEqual(estop["estop"], "request")
        notice = next(r["sent"] for r in records if r.get("sent", {}).get("type") == "notice")
        self.assertEqual(notice["event"], "estopped")
        opened = next(r for r in records if r.get("connection") == 2 and "opened" in r)
        self.assertRegex(opened["opened"], r"^127\.0\.0\.1:\d+$")

    def test_sigterm_and_sigint(self):
        for signum in (signal.SIGTERM, signal.SIGINT):
            with self.subTest(signal=signum):
                bridge = self.start_bridge(log=False)
                client, _ = self.session(bridge)
                client.request("execute", parameters=SLOW_SWING)  # mid-swing
                time.sleep(0.1)
                started = time.monotonic()
                self.assertEqual(bridge.terminate(signum), 0)
                self.assertLess(time.monotonic() - started, 5)
                self.assertEqual(bridge.stderr_text(), "")
                self.assertTrue(client.closed_by_bridge())
        self.assertEqual(self.bridge.terminate(), 0)

    def test_port_in_use(self):
        holder = socket.socket()
        self.addCleanup(holder.close)
        holder.bind(("127.0.0.1", 0))
        holder.listen()
        import subprocess
        from bridge_process import BRIDGE
        run = subprocess.run([sys.executable, "-B", BRIDGE, "--port", str(holder.getsockname()[1])],
                             capture_output=True, timeout=60, cwd=self.tmp.name)
        self.assertEqual(run.returncode, 1)
        self.assertIn(b"cannot listen", run.stderr)


class TestDocumentClient(BridgeTestCase):
    """tests/hardware/protocol_client.py, a client written from the protocol page alone, against the template."""

    def test_protocol_client(self):
        import subprocess
        client = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "hardware",
                                               "protocol_client.py"))
        if not os.path.exists(client):
            self.skipTest("no tests/hardware/protocol_client.py")
        run = subprocess.run([sys.executable, "-B", client, "127.0.0.1", str(self.bridge.port)], capture_output=True,
                             timeout=120, cwd=self.tmp.name, stdin=subprocess.DEVNULL)
        self.assertEqual(run.returncode, 0, run.stderr.decode("utf-8", "replace"))
        seen = json.loads(run.stdout.decode("utf-8").strip().splitlines()[-1])
        self.assertEqual(seen.get("robot"), "bridge-template-toy")


if __name__ == "__main__":
    unittest.main()
