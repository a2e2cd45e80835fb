"""Shared by the bridge template's tests: the bridge as a subprocess on a free port, and a raw protocol client.

INFOSEARCH_BRIDGE_TEMPLATE: the folder whose bridge.py is tested (default: hardware/bridge-template of this
repository; a lab points it at its own copy). The hooks are the repository's toy robot (INFOSEARCH_BRIDGE_HOOKS to
change that).

Standard library only. Every process started here is killed by its test's cleanup; every file goes to the test's
temporary directory (and no bytecode is written: python -B).
"""
import json
import os
import select
import socket
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TEMPLATE = os.environ.get("INFOSEARCH_BRIDGE_TEMPLATE",
                          os.path.normpath(os.path.join(HERE, "..", "..", "hardware", "bridge-template")))
BRIDGE = os.path.join(TEMPLATE, "bridge.py")
# The toy robot the tests drive, always the repository's own (never a lab's real robot: these tests send it
# thousands of requests), unless INFOSEARCH_BRIDGE_HOOKS names another hooks file.
TOY_HOOKS = os.environ.get("INFOSEARCH_BRIDGE_HOOKS", os.path.normpath(
    os.path.join(HERE, "..", "..", "hardware", "bridge-template", "robot_hooks.py")))
TIMEOUT = 15.0  # seconds for any one reply (a loaded 2-core machine)

# A swing the toy does (not a no_ik one): 0.3 / s seconds.
SWING = {"l_x": -0.1, "l_y": 0.05, "r_x": 0.0425, "r_y": 0.2, "w": -0.426, "s": 0.75}
SLOW_SWING = dict(SWING, s=0.25)  # 1.2 s


class BridgeProcess:
    """python3 bridge.py --host 127.0.0.1 --port 0 --log DIR/audit.jsonl, its port read from its first line."""

    def __init__(self, directory, extra=(), log=True):
        self.directory = directory
        self.log_path = os.path.join(directory, "audit.jsonl") if log else None
        self.stderr_path = os.path.join(directory, "bridge-stderr-%d.txt" % time.monotonic_ns())
        args = [sys.executable, "-B", BRIDGE, "--host", "127.0.0.1", "--port", "0"]
        if self.log_path:
            args += ["--log", self.log_path]
        if "--hooks" not in extra:
            args += ["--hooks", TOY_HOOKS]
        args += list(extra)
        env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
        self.stderr = open(self.stderr_path, "wb")
        self.process = subprocess.Popen(args, cwd=directory, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                        stderr=self.stderr, env=env)
        self.port = self._read_port()

    def _read_port(self):
        deadline = time.monotonic() + 30
        line = b""
        while not line.endswith(b"\n"):
            left = deadline - time.monotonic()
            if left <= 0 or self.process.poll() is not None:
                self.kill()
                raise AssertionError("the bridge printed no port line (stderr: %s)" % self.stderr_text())
            # The pipe's file descriptor itself: a buffered read could take more than the line into a buffer that
            # select() does not see.
            ready, _, _ = select.select([self.process.stdout.fileno()], [], [], left)
            if ready:
                line += os.read(self.process.stdout.fileno(), 64)
        return int(line.split(b"\n", 1)[0])

    def stderr_text(self):
        with open(self.stderr_path, "rb") as f:
            return f.read().decode("utf-8", "replace")

    def connect(self):
        return Client(self.port)

    def log(self):
        """The audit log's records so far."""
        with open(self.log_path, encoding="utf-8") as f:
            return [json.loads(line) for line in f if line.strip()]

    def wait_for_log(self, predicate, timeout=TIMEOUT):
        deadline = time.monotonic() + timeout
        while True:
            records = self.log()
            if any(predicate(r) for r in records):
                return records
            if time.monotonic() > deadline:
                raise AssertionError("no such audit record in %d records" % len(records))
            time.sleep(0.02)

    def terminate(self, signum=None):
        """Send SIGTERM (or signum) and wait: the exit status."""
        import signal
        self.process.send_signal(signum or signal.SIGTERM)
        try:
            return self.process.wait(timeout=30)
        finally:
            self.kill()

    def kill(self):
        if self.process.poll() is None:
            self.process.kill()
            self.process.wait(timeout=30)
        if self.process.stdout:
            self.process.stdout.close()
        if not self.stderr.closed:
            self.stderr.close()


class Client:
    """One connection: lines out, lines in; replies paired with requests by id, notices kept aside."""

    def __init__(self, port):
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=TIMEOUT)
        self.sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        self.buffer = b""
        self.next_id = 1
        self.pending = []  # messages read but not asked for yet
        self.notices = []

    def close(self):
        try:
            self.sock.close()
        except OSError:
            pass

    def send_raw(self, data):
        self.sock.sendall(data)

    def send(self, message):
        self.sock.sendall(json.dumps(message).encode("utf-8") + b"\n")

    def request(self, type_, **fields):
        """Send a request with a fresh id; returns the id."""
        request_id = fields.pop("id", None)
        if request_id is None:
            request_id = self.next_id
            self.next_id += 1
        message = {"type": type_, "id": request_id}
        message.update(fields)
        self.send(message)
        return request_id

    def read_line(self, timeout=TIMEOUT):
        """The next raw line (bytes, no newline); b"" when the bridge closed the connection."""
        deadline = time.monotonic() + timeout
        while b"\n" not in self.buffer:
            left = deadline - time.monotonic()
            if left <= 0:
                raise AssertionError("no line from the bridge within %.1f s" % timeout)
            self.sock.settimeout(left)
            try:
                chunk = self.sock.recv(1 << 20)
            except socket.timeout:
                continue
            except ConnectionResetError:
                chunk = b""
            if not chunk:
                if self.buffer:
                    raise AssertionError("the bridge closed the connection mid-line: %r" % self.buffer[:200])
                return b""
            self.buffer += chunk
        line, self.buffer = self.buffer.split(b"\n", 1)
        return line

    def read(self, timeout=TIMEOUT):
        """The next message (a notice too); raises when the connection closed."""
        if self.pending:
            return self.pending.pop(0)
        line = self.read_line(timeout)
        if not line:
            raise AssertionError("the bridge closed the connection")
        message = json.loads(line.decode("utf-8"))
        assert isinstance(message, dict) and isinstance(message.get("type"), str), line
        return message

    def reply(self, request_id, timeout=TIMEOUT):
        """The reply carrying request_id (others read meanwhile are kept; notices go to self.notices)."""
        for i, message in enumerate(self.pending):
            if message.get("id") == request_id and message["type"] != "notice":
                return self.pending.pop(i)
        deadline = time.monotonic() + timeout
        while True:
            line = self.read_line(max(0.01, deadline - time.monotonic()))
            if not line:
                raise AssertionError("the bridge closed the connection before the reply to id %r" % (request_id,))
            message = json.loads(line.decode("utf-8"))
            if message["type"] == "notice":
                self.notices.append(message)
                continue
            if message.get("id") == request_id:
                return message
            self.pending.append(message)

    def call(self, type_, **fields):
        return self.reply(self.request(type_, **fields))

    def wait_notice(self, timeout=TIMEOUT):
        deadline = time.monotonic() + timeout
        while not self.notices:
            line = self.read_line(max(0.01, deadline - time.monotonic()))
            if not line:
                raise AssertionError("the bridge closed the connection before a notice")
            message = json.loads(line.decode("utf-8"))
            (self.notices if message["type"] == "notice" else self.pending).append(message)
        return self.notices.pop(0)

    def closed_by_bridge(self, timeout=TIMEOUT):
        """True once the bridge has closed the connection (everything it still sends is skipped)."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            try:
                line = self.read_line(max(0.01, deadline - time.monotonic()))
            except AssertionError:
                return False
            if not line:
                return True
        return False
