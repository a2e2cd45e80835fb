"""A connection to the bridge template and the jobs its session queues for the worker (hardware/bridge-template/
README.md "What the template guarantees": "Order"). Standard library only.
"""
import collections


class Connection:
    def __init__(self, sock, number, peer):
        self.sock = sock
        self.number = number
        self.peer = peer
        self.inbuf = bytearray()
        self.scan = 0  # inbuf[:scan] holds no "\n"
        self.out = collections.deque()  # bytes / memoryview, written by the main thread
        self.used_ids = set()
        self.closed = False
        self.closing = None  # the reason, once the connection is closed after its pending output
        self.ignoring = False  # being closed after its owed replies: only ping and estop are still served
        self.discarding = False  # being closed after a line over the limit: nothing more is read
        self.shut = False  # our side shut down; draining the peer until it closes or linger_deadline
        self.linger_deadline = None
        self.events = 0

    def describe(self):
        return "connection %d (%s)" % (self.number, self.peer)


class Job:
    """A session request for the worker, or a reply that must keep its place in the session's order."""

    def __init__(self, conn, kind, request_id=None, message=None, reply=None):
        self.conn = conn
        self.kind = kind  # "reply", "close", "get_state", "get_frame", "execute", "reset", "resume"
        self.id = request_id
        self.message = message
        self.reply = reply
        # An estop was read after this job was read: an execute or reset ends aborted (never starts), a resume
        # does not release the latch (docs/robot-protocol.md "E-stop").
        self.aborted = False
        self.stop_event = None
