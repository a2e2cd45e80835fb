"""The bridge template's worker thread: the session's requests served one at a time, in the order read, through
the robot's hooks (hardware/bridge-template/README.md "Replacing the hooks": how the hooks are called). Standard
library only.
"""
import base64
import logging
import threading

from bridge_hooks import check_frame, check_result, check_state
from bridge_wire import MAX_LINE_BYTES, encode, short

log = logging.getLogger("bridge")


class BridgeWorker:
    """Bridge's worker-thread half, a base of Bridge (bridge.py): it runs on Bridge's lock, queue, latch and session
    and answers through its _queue_line, so the two halves share one lock and one order."""

    def _work(self):
        while True:
            with self.lock:
                while not self.jobs and not self.stopping:
                    self.jobs_changed.wait()
                if self.stopping:
                    return
                job = self.jobs.popleft()
                if job.conn.closed or job.conn is not self.session:
                    continue  # its connection is gone: its requests are not served
                if job.kind == "reply":
                    self._queue_line(job.conn, job.reply, encode(job.reply))
                    self.wake()
                    continue
                if job.kind in ("execute", "reset"):
                    if job.aborted:  # an estop came while it waited: it never starts
                        self._queue_line(job.conn, *self._aborted(job))
                        self.wake()
                        continue
                    if self.latched:  # check 9, at its turn: a resume queued before it has been served by now
                        refused = self.error("estopped", "%s: the e-stop latch is set; nothing moves until resume"
                                             % job.kind, job.id)
                        self._queue_line(job.conn, refused, encode(refused))
                        self.wake()
                        continue
                    job.stop_event = threading.Event()
                if job.kind != "close":
                    self.current = job
            if job.kind == "close":  # what it was owed is queued: it goes once that is written
                self.close_after_output(job.conn, job.reply)
                self.wake()
                continue
            try:
                reply = self._call(job)
            except Exception as e:
                what = {"get_state": "read_state()", "get_frame": "grab_frame()", "execute": "move()",
                        "reset": "reset()", "resume": "resume()"}[job.kind]
                log.exception("%s failed", what)
                reply = self.error("internal", "%s failed: %s" % (what, short(str(e) or type(e).__name__, 300)),
                                   job.id)
            try:
                line = encode(reply)
            except ValueError as e:
                reply = self.error("internal", "%s: the hook's answer is not JSON: %s" % (job.kind, e), job.id)
                line = encode(reply)
            if len(line) > MAX_LINE_BYTES + 1:
                reply = self.error("internal", "%s: the reply would be %d bytes, over the protocol's %d"
                                   % (job.kind, len(line), MAX_LINE_BYTES), job.id)
                line = encode(reply)
            with self.lock:
                self.current = None
                if job.aborted and job.kind in ("execute", "reset"):  # an estop came while it ran, or just after
                    reply, line = self._aborted(job)
                self._queue_line(job.conn, reply, line)
            self.wake()

    def _aborted(self, job):
        if job.kind == "execute":
            reply = {"type": "result", "id": job.id, "status": "unknown", "reason": "aborted"}
        else:
            reply = self.error("estopped", "reset: stopped by an e-stop", job.id)
        return reply, encode(reply)

    def _resume(self, job):
        """resume at its turn: releases the latch unless an estop was read after it (docs/robot-protocol.md
        "E-stop"); so an execute read before it while latched was refused, one read after it is served."""
        with self.lock:
            release = self.latched and not job.aborted
        if release and callable(self.hooks.resume):
            self.hooks.resume()  # if it raises, the latch stays set and the client gets error internal
        with self.lock:
            if release and not job.aborted:  # an estop read meanwhile keeps it set
                self.latched = False
                self.record({"resumed": True}, job.conn)
        return {"type": "resumed", "id": job.id}

    def _call(self, job):
        if job.kind == "resume":
            return self._resume(job)
        if job.kind == "get_state":
            reply = {"type": "state", "id": job.id}
            reply.update(check_state(self.hooks.module.read_state()))
            return reply
        if job.kind == "get_frame":
            encoding, width, height, data = check_frame(self.hooks.module.grab_frame())
            return {"type": "frame", "id": job.id, "encoding": encoding, "width": width, "height": height,
                    "data": base64.b64encode(data).decode("ascii")}
        if job.kind == "reset":
            self.hooks.reset(job.stop_event)
            return {"type": "reset_done", "id": job.id}
        result = check_result(self.hooks.module.move(dict(job.message), job.stop_event))
        reply = {"type": "result", "id": job.id}
        reply.update(result)
        return reply
