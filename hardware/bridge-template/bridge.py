#!/usr/bin/env python3
"""The robot bridge template: docs/robot-protocol.md (version 2), the whole of it, in Python's standard library.

    python3 bridge.py --host 127.0.0.1 --port 5555 [--log audit.jsonl] [--hooks robot_hooks.py]

The first line on stdout is the port it listens on (useful with --port 0). SIGINT / SIGTERM stop it cleanly (exit
status 0); SIGUSR1 e-stops the robot as the bridge's own button would (audit log: "estop": "bridge").

This file and its bridge_*.py siblings are the protocol, and a lab should not need to edit them: here sessions, the
e-stop latch, the audit log and the sockets; in bridge_wire.py the lines and their checks, in bridge_hooks.py the
hooks' loading, limits and answers, in bridge_connection.py a connection and its queued jobs, in bridge_worker.py
the worker thread. The robot itself is in robot_hooks.py (or the file given with --hooks): three hooks, `move`,
`read_state` and `grab_frame`, plus the robot's name and limits and an optional `reset`. README.md says how.

Threads: the main thread reads and writes every socket (selectors), so `ping` and `estop` are answered at once, also
mid-swing; one worker thread calls the hooks, one request at a time, in the order the session sent them.
"""
import argparse
import collections
import json
import logging
import os
import selectors
import signal
import socket
import sys
import threading
import time

# The sibling modules are found next to this file, also in a copy of the folder and when Python does not put the
# script's folder on the path (python3 -I / -P): README.md "Running it".
HERE = os.path.dirname(os.path.abspath(__file__))
if not sys.path or sys.path[0] != HERE:
    sys.path.insert(0, HERE)

from bridge_connection import Connection, Job  # noqa: E402
from bridge_hooks import load_hooks  # noqa: E402
from bridge_wire import MAX_LINE_BYTES, PROTOCOL_VERSION, Malformed, ProtocolError  # noqa: E402
from bridge_wire import check_line, decode_line, describe, encode, read_id  # noqa: E402
from bridge_worker import BridgeWorker  # noqa: E402

MAX_CONNECTIONS = 8
LINGER_S = 2.0  # how long a connection being closed after an error is drained before it is closed

log = logging.getLogger("bridge")


class Bridge(BridgeWorker):
    def __init__(self, hooks, host, port, log_path=None):
        self.hooks = hooks
        self.started = time.monotonic()
        self.lock = threading.Lock()  # the state below, every Connection.out, the queue
        self.jobs_changed = threading.Condition(self.lock)
        self.jobs = collections.deque()
        self.current = None  # the Job the worker is serving
        self.latched = False  # the e-stop latch
        self.session = None  # the Connection holding the robot
        self.connections = []
        self.next_number = 1
        self.stopping = False
        self.log_lock = threading.Lock()
        self.audit = open(log_path, "a", encoding="utf-8") if log_path else None
        self.selector = selectors.DefaultSelector()
        family = socket.AF_INET6 if ":" in host else socket.AF_INET
        self.listener = socket.create_server((host, port), family=family, backlog=16)
        self.listener.setblocking(False)
        self.port = self.listener.getsockname()[1]
        self.selector.register(self.listener, selectors.EVENT_READ, "listener")
        self.wake_r, self.wake_w = socket.socketpair()
        self.wake_r.setblocking(False)
        self.wake_w.setblocking(False)
        self.selector.register(self.wake_r, selectors.EVENT_READ, "wake")
        self.pending_signals = collections.deque()
        self.worker = threading.Thread(target=self._work, name="bridge-worker", daemon=True)

    # --- the audit log -----------------------------------------------------------------------------------------

    def record(self, entry, conn=None):
        if self.audit is None:
            return
        if conn is not None:
            entry["connection"] = conn.number
        entry["t_ms"] = int((time.monotonic() - self.started) * 1000)
        line = json.dumps(entry, sort_keys=True, separators=(",", ":"), ensure_ascii=False, default=str)
        with self.log_lock:
            self.audit.write(line + "\n")
            self.audit.flush()

    # --- sending (any thread) ----------------------------------------------------------------------------------

    def wake(self):
        try:
            self.wake_w.send(b"\0")
        except (BlockingIOError, OSError):
            pass  # a wake-up is pending already (or we are stopping)

    def _queue_line(self, conn, message, line):
        """With self.lock held: queue one encoded line for conn, log it as sent."""
        if conn.closed or conn.shut:
            return
        conn.out.append(line)
        shown = message
        if message.get("type") == "frame" and isinstance(message.get("data"), str):
            shown = dict(message)
            shown["data"] = "<%d bytes>" % (len(message["data"]) // 4 * 3 - message["data"][-2:].count("="))
        self.record({"sent": shown}, conn)

    def send(self, conn, message):
        """Queue a message for conn at once (pong, estopped, notice, errors off the session's order)."""
        line = encode(message)
        with self.lock:
            self._queue_line(conn, message, line)
        self.wake()

    def error(self, code, message, request_id=None):
        return {"type": "error", "id": request_id, "code": code, "message": message}

    # --- the e-stop latch --------------------------------------------------------------------------------------

    def estop(self, conn, why):
        """Set the latch and stop the robot now; every execute or reset read before it ends aborted.

        conn: the connection the estop came from (None: the bridge's own button)."""
        notice = None
        with self.lock:
            self.latched = True
            for job in self.jobs:
                if job.kind in ("execute", "reset", "resume"):
                    job.aborted = True
            running = self.current
            if running is not None and running.kind in ("execute", "reset", "resume"):
                running.aborted = True
                if running.stop_event is not None:
                    running.stop_event.set()
            self.record({"estop": why}, conn)
            session = self.session
            if session is not None and session is not conn and not session.closed:
                text = "e-stop received on " + conn.describe() if conn is not None else "e-stop from the bridge"
                notice = {"type": "notice", "event": "estopped", "message": text}
                self._queue_line(session, notice, encode(notice))
        if self.hooks.emergency_stop is not None:
            try:
                self.hooks.emergency_stop()
            except Exception as e:  # the latch is set whatever the hook does; say so
                log.error("emergency_stop() hook failed: %s", e)
                self.record({"error": "emergency_stop() hook failed: %s" % e}, conn)
        if notice is not None:
            self.wake()

    # --- reading (main thread) ---------------------------------------------------------------------------------

    def handle_line(self, conn, line):
        """One line read: docs/robot-protocol.md "Errors", "Checks, in order", 1 to 9."""
        try:
            message = decode_line(line)
        except Malformed as e:  # check 1
            self.record({"malformed": line[:200].decode("utf-8", "replace"), "error": str(e)}, conn)
            self.answer(conn, self.error("bad_request", str(e)))
            return
        self.record({"received": message}, conn)
        if not isinstance(message, dict):  # check 1
            self.answer(conn, self.error("bad_request", "expected a JSON object, got %s" % describe(message)))
            return
        type_name = message.get("type")
        request_id = read_id(message)
        if conn.ignoring and type_name not in ("ping", "estop"):
            return  # the connection is being closed; only ping and estop are still served
        try:
            fields = check_line(conn.used_ids, type_name, request_id, message)  # checks 2 to 6
        except ProtocolError as e:
            if type_name == "estop":
                # Refused for its id (check 3 or 6), it still stops the robot: stopping is always safe, and a
                # watchdog's e-stop must not be lost to a bookkeeping error (docs/robot-protocol.md "E-stop").
                self.estop(conn, "request (refused line)")
            if e.code == "version":
                self.refuse_version(conn, self.error(e.code, e.message, e.id), message["version"])
            else:
                self.answer(conn, self.error(e.code, e.message, e.id))
            return
        conn.used_ids.add(request_id)  # it passed checks 1 to 5 (docs/robot-protocol.md "Ids")
        try:
            self.serve(conn, type_name, request_id, fields)  # checks 7 to 9
        except ProtocolError as e:
            self.answer(conn, self.error(e.code, e.message, e.id))

    def refuse_version(self, conn, reply, version):
        """A hello of another version: error version, then the connection closes (docs/robot-protocol.md
        "Versions"), also the session's own, after the replies it still owes."""
        why = "hello of protocol version %s" % describe(version)
        if conn is self.session:
            conn.ignoring = True  # until it closes, only ping and estop are served on it
            self.enqueue(Job(conn, "reply", reply=reply))
            self.enqueue(Job(conn, "close", reply=why))
        else:
            self.send(conn, reply)
            self.close_after_output(conn, why)

    def answer(self, conn, reply):
        """An error reply: on the session's connection in its place in the order (only pong and estopped
        overtake, docs/robot-protocol.md "Order"); elsewhere nothing is queued, so at once."""
        if conn is self.session:
            self.enqueue(Job(conn, "reply", reply=reply))
        else:
            self.send(conn, reply)

    def enqueue(self, job):
        with self.lock:
            self.jobs.append(job)
            self.jobs_changed.notify()

    def serve(self, conn, type_name, request_id, parameters):
        """Checks 7 and 8 for a request whose line passed 1 to 6; the latch (check 9) is the worker's, at its turn."""
        if type_name == "ping":
            self.send(conn, {"type": "pong", "id": request_id})
            return
        if type_name == "estop":
            self.estop(conn, "request")
            self.send(conn, {"type": "estopped", "id": request_id})
            return
        if type_name == "hello":
            self.hello(conn, request_id)
            return
        # Every other request needs the session.
        if conn is not self.session:
            if self.session is not None:
                raise ProtocolError("busy", "another connection holds the robot; only ping and estop are served "
                                    "here", request_id)
            raise ProtocolError("no_hello", "%s needs the session: send hello first" % type_name, request_id)
        if type_name == "execute":
            parameters = self.hooks.check_parameters(parameters, request_id)
        if type_name == "reset" and not callable(self.hooks.reset):
            raise ProtocolError("unsupported", "reset: this bridge does not serve reset (its capabilities: %s)"
                                % ", ".join(self.hooks.capabilities), request_id)
        self.enqueue(Job(conn, type_name, request_id, parameters))

    def hello(self, conn, request_id):
        if conn is self.session:
            raise ProtocolError("bad_request", "hello was already received on this connection", request_id)
        with self.lock:
            if self.session is not None:
                holder = self.session
            else:
                holder = None
                self.session = conn
                welcome = {"type": "welcome", "id": request_id, "version": PROTOCOL_VERSION}
                welcome.update(self.hooks.welcome_fields())
                welcome["estopped"] = self.latched
                self._queue_line(conn, welcome, encode(welcome))
        if holder is not None:
            raise ProtocolError("busy", "another connection holds the robot (%s); only ping and estop are served "
                                "here" % holder.describe(), request_id)
        self.wake()

    # --- the main thread's loop --------------------------------------------------------------------------------

    def run(self):
        self.worker.start()
        try:
            while not self.stopping:
                self._update_interest()
                timeout = self._next_timeout()
                for key, events in self.selector.select(timeout):
                    if key.data == "listener":
                        self._accept()
                    elif key.data == "wake":
                        self._drain_wake()
                    else:
                        conn = key.data
                        if events & selectors.EVENT_WRITE and not conn.closed:
                            self._write(conn)
                        if events & selectors.EVENT_READ and not conn.closed:
                            self._read(conn)
                self._expire_lingering()
                while self.pending_signals:
                    signum = self.pending_signals.popleft()
                    if signum == getattr(signal, "SIGUSR1", None):
                        self.estop(None, "bridge")
                    else:
                        self.stopping = True
        finally:
            self.shutdown()

    def on_signal(self, signum, frame):
        # In a signal handler only the wake-up: the loop acts on it.
        self.pending_signals.append(signum)
        self.wake()

    def _next_timeout(self):
        deadlines = [c.linger_deadline for c in self.connections if c.linger_deadline is not None]
        if not deadlines:
            return None
        return max(0.0, min(deadlines) - time.monotonic())

    def _update_interest(self):
        for conn in list(self.connections):
            if conn.closed:
                continue
            with self.lock:
                has_output = bool(conn.out)
                closing = conn.closing
            if not has_output and closing is not None and not conn.shut:
                self._shut(conn)
            events = selectors.EVENT_READ | (selectors.EVENT_WRITE if has_output else 0)
            if events != conn.events:
                self.selector.modify(conn.sock, events, conn)
                conn.events = events

    def _drain_wake(self):
        try:
            while self.wake_r.recv(4096):
                pass
        except (BlockingIOError, InterruptedError):
            pass

    def _accept(self):
        while True:
            try:
                sock, address = self.listener.accept()
            except (BlockingIOError, InterruptedError):
                return
            except OSError as e:
                log.warning("accept failed: %s", e)
                return
            sock.setblocking(False)
            try:
                sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
            except OSError:
                pass
            peer = "%s:%d" % (address[0], address[1]) if isinstance(address, tuple) else str(address)
            conn = Connection(sock, self.next_number, peer)
            self.next_number += 1
            self.connections.append(conn)
            conn.events = selectors.EVENT_READ
            self.selector.register(sock, conn.events, conn)
            self.record({"opened": peer}, conn)
            log.info("%s opened", conn.describe())
            active = sum(1 for c in self.connections if not c.closed and c.closing is None)
            if active > MAX_CONNECTIONS:
                self.send(conn, self.error("busy", "this bridge serves at most %d connections at once; closing"
                                           % MAX_CONNECTIONS))
                self.close_after_output(conn, "over the limit of %d connections" % MAX_CONNECTIONS)

    def _read(self, conn):
        try:
            data = conn.sock.recv(1 << 20)
        except (BlockingIOError, InterruptedError):
            return
        except OSError as e:
            self.close(conn, "connection error: %s" % e)
            return
        if not data:
            with self.lock:
                unsent = bool(conn.out)
            if conn.closing is None and unsent:
                # The client shut its side (e.g. `printf ... | nc -N`): what it was already answered still goes out.
                self.close_after_output(conn, "the client closed the connection")
            else:
                self.close(conn, conn.closing or "the client closed the connection")
            return
        if conn.closing is not None or conn.discarding:
            return  # being closed: what it sends now is not read
        conn.inbuf += data
        start = 0
        while conn.closing is None and not conn.closed and not conn.discarding:
            end = conn.inbuf.find(b"\n", max(start, conn.scan))
            if end < 0:
                break
            line = bytes(conn.inbuf[start:end])
            start = end + 1
            conn.scan = start
            if len(line) > MAX_LINE_BYTES:
                self._too_long(conn, line)
                return
            if line.endswith(b"\r"):
                line = line[:-1]
            self.handle_line(conn, line)
        if start:
            del conn.inbuf[:start]
        conn.scan = len(conn.inbuf)
        if conn.closing is None and not conn.closed and not conn.discarding and len(conn.inbuf) > MAX_LINE_BYTES:
            self._too_long(conn, bytes(conn.inbuf[:200]))

    def _too_long(self, conn, head):
        why = "a line longer than %d bytes" % MAX_LINE_BYTES
        self.record({"malformed": head[:200].decode("utf-8", "replace"), "error": why}, conn)
        reply = self.error("bad_request", "line longer than %d bytes; closing" % MAX_LINE_BYTES)
        conn.inbuf = bytearray()
        conn.scan = 0
        if conn is self.session:  # after the replies it still owes, in order
            conn.discarding = True
            self.enqueue(Job(conn, "reply", reply=reply))
            self.enqueue(Job(conn, "close", reply="line too long"))
        else:
            self.send(conn, reply)
            self.close_after_output(conn, "line too long")

    def _write(self, conn):
        while True:
            with self.lock:
                if not conn.out:
                    return
                chunk = conn.out[0]
            try:
                sent = conn.sock.send(chunk)
            except (BlockingIOError, InterruptedError):
                return
            except OSError as e:
                self.close(conn, "write failed: %s" % e)
                return
            with self.lock:
                if sent < len(chunk):
                    conn.out[0] = memoryview(chunk)[sent:]
                    return
                conn.out.popleft()

    def close_after_output(self, conn, why):
        """Close conn once its queued output is written (an error that ends the connection, then the close)."""
        with self.lock:
            if conn.closed or conn.closing is not None:
                return
            conn.closing = why
        self._release(conn)

    def _shut(self, conn):
        conn.shut = True
        try:
            conn.sock.shutdown(socket.SHUT_WR)
        except OSError:
            pass
        # Drain what the peer still sends until it closes, so that closing does not reset the connection and lose
        # the error line it has not read yet.
        conn.linger_deadline = time.monotonic() + LINGER_S

    def _expire_lingering(self):
        now = time.monotonic()
        for conn in list(self.connections):
            if not conn.closed and conn.linger_deadline is not None and now >= conn.linger_deadline:
                self.close(conn, conn.closing)

    def _release(self, conn):
        """conn stops holding the robot (if it did): a running execute of it is stopped and the latch set."""
        stop = False
        with self.lock:
            if self.session is not conn:
                return
            self.session = None
            if self.stopping:
                return  # shutdown() stops whatever runs
            running = self.current
            if running is not None and running.conn is conn and running.kind in ("execute", "reset"):
                running.aborted = True
                if running.stop_event is not None:
                    running.stop_event.set()
                if running.kind == "execute":
                    # Nobody could stop the robot otherwise (docs/robot-protocol.md "E-stop").
                    self.latched = True
                    stop = True
                    self.record({"estop": "connection lost during execute"}, conn)
        if stop and self.hooks.emergency_stop is not None:
            try:
                self.hooks.emergency_stop()
            except Exception as e:
                log.error("emergency_stop() hook failed: %s", e)

    def close(self, conn, why):
        if conn.closed:
            return
        with self.lock:
            conn.closed = True
            conn.out.clear()
        # Closed first: the aborted reply of an execute _release() stops is never queued to a connection that is gone
        # (it raced the job thread when released first).
        self._release(conn)
        self.record({"closed": why}, conn)
        log.info("%s closed: %s", conn.describe(), why)
        try:
            self.selector.unregister(conn.sock)
        except (KeyError, ValueError):
            pass
        try:
            conn.sock.close()
        except OSError:
            pass
        self.connections.remove(conn)

    def shutdown(self):
        with self.lock:
            self.stopping = True
            running = self.current
            if running is not None and running.stop_event is not None:
                running.stop_event.set()  # the robot does not go on moving for nobody
            self.jobs.clear()
            self.jobs_changed.notify_all()
        for conn in list(self.connections):
            self.close(conn, "the bridge is stopping")
        self.worker.join(timeout=10)
        for item in (self.listener, self.wake_r, self.wake_w):
            try:
                self.selector.unregister(item)
            except (KeyError, ValueError):
                pass
            item.close()
        self.selector.close()
        if self.audit is not None:
            with self.log_lock:
                self.audit.close()
                self.audit = None


def main(argv=None):
    parser = argparse.ArgumentParser(description="Serve a robot over the Informed Search Studio robot protocol, "
                                     "version 2 (docs/robot-protocol.md).")
    parser.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1; 0.0.0.0: all)")
    parser.add_argument("--port", type=int, default=0, help="TCP port (default 0: any free one, printed first)")
    parser.add_argument("--log", metavar="FILE", help="the audit log: every line received and sent, NDJSON "
                        "(appended to)")
    parser.add_argument("--hooks", metavar="FILE", default=os.path.join(HERE, "robot_hooks.py"),
                        help="the robot's hooks (default robot_hooks.py next to this file)")
    parser.add_argument("--verbose", action="store_true", help="log connections and hook failures on stderr")
    args = parser.parse_args(argv)
    if not 0 <= args.port <= 65535:
        parser.error("--port: expected an integer in [0, 65535], got %d" % args.port)
    logging.basicConfig(level=logging.INFO if args.verbose else logging.WARNING, stream=sys.stderr,
                        format="bridge: %(message)s")
    try:
        hooks = load_hooks(args.hooks)
    except Exception as e:
        sys.stderr.write("bridge: %s\n" % e)
        return 2
    try:
        bridge = Bridge(hooks, args.host, args.port, args.log)
    except OSError as e:
        sys.stderr.write("bridge: cannot listen on %s:%d: %s\n" % (args.host, args.port, e))
        return 1
    for signum in (signal.SIGINT, signal.SIGTERM, getattr(signal, "SIGUSR1", None)):
        if signum is not None:
            signal.signal(signum, bridge.on_signal)
    sys.stdout.write("%d\n" % bridge.port)
    sys.stdout.flush()
    bridge.run()
    return 0


if __name__ == "__main__":
    sys.exit(main())
