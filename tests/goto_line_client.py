"""A raw GoTo client for system tests (goto_protocol/README.md): lines as they go on the wire, so a test
can send what no well-behaved vehicle would. Blocking, with timeouts, on wall time."""
import hashlib
import hmac
import re
import socket
import threading
import time

import rospy


def scheduler_port(param="/task_scheduler/bound_port", timeout_s=60.0):
    """The GoTo port the scheduler bound (it runs with port 0 and publishes it)."""
    deadline = time.time() + timeout_s
    while time.time() < deadline and not rospy.is_shutdown():
        if rospy.has_param(param):
            return int(rospy.get_param(param))
        time.sleep(0.05)  # wall time: the scheduler sets it once it has its graph
    raise RuntimeError("no %s after %.0f s: the scheduler is not listening" % (param, timeout_s))


def load_key(path):
    """The 32 bytes of a key file (64 hex digits)."""
    with open(path) as f:
        text = f.read().strip()
    if not re.fullmatch(r"[0-9a-fA-F]{64}", text):
        raise ValueError("key file '%s': not a key" % path)
    return bytes.fromhex(text)


def fleet_key(param="/task_scheduler/fleet_key_file"):
    """The scheduler's fleet key, read from the file its parameter names."""
    return load_key(rospy.get_param(param))


def vehicle_key(fleet, vehicle):
    """A vehicle's key: HMAC-SHA256(fleet key, vehicle id)."""
    return hmac.new(fleet, vehicle.encode("ascii"), hashlib.sha256).digest()


def hello_proof(key, nonce, vehicle, session="", last_seq=""):
    """The proof= of a HELLO (goto_protocol/README.md section 5)."""
    text = "GOTO2 HELLO nonce=%s vehicle=%s session=%s last_seq=%s" % (nonce, vehicle, session, last_seq)
    return hmac.new(key, text.encode("ascii"), hashlib.sha256).hexdigest()


class GotoLineClient:
    """heartbeat: send 0 HEARTBEAT every 0.5 s from a thread of its own (the scheduler drops a
    connection silent for 3 s), whatever the test is doing meanwhile."""

    def __init__(self, port, host="127.0.0.1", heartbeat=True):
        self.sock = socket.create_connection((host, port), timeout=5.0)
        self.sock.settimeout(0.1)
        self.buffer = b""
        self.seq = 0  # last data message numbered by send_data
        self.commands = []  # the scheduler's data messages (GOTO, LIFT) received, oldest first
        self.unread = []  # lines received and not yet looked at
        self.write_lock = threading.Lock()
        self.closed = threading.Event()
        if heartbeat:
            threading.Thread(target=self._beat, daemon=True).start()

    def _beat(self):
        while not self.closed.wait(0.5):
            try:
                self.send("0 HEARTBEAT")
            except OSError:
                return

    def send(self, line):
        with self.write_lock:
            self.sock.sendall(line.encode("ascii") + b"\n")

    def send_data(self, text):
        """Numbers a data message ('ARRIVED goto=3 node=4') and sends it; its seq."""
        self.seq += 1
        self.send("%d %s" % (self.seq, text))
        return self.seq

    def lines(self, timeout_s=0.1):
        """The complete lines received within timeout_s (at least one read)."""
        deadline = time.time() + timeout_s
        while True:
            try:
                data = self.sock.recv(65536)
                if not data:
                    raise EOFError("the scheduler closed the connection")
                self.buffer += data
            except socket.timeout:
                pass
            if b"\n" in self.buffer or time.time() >= deadline:
                break
        *complete, self.buffer = self.buffer.split(b"\n")
        return [line.decode("ascii") for line in complete]

    def wait_for(self, match, timeout_s=5.0, seen=None):
        """The first line received that satisfies match, or None at the timeout; every line read is
        appended to seen (if given). The scheduler's data messages are ACKed, as a vehicle must, and
        kept in commands."""
        deadline = time.time() + timeout_s
        while True:
            if not self.unread:
                self.unread = self.lines()
            while self.unread:
                line = self.unread.pop(0)
                if seen is not None:
                    seen.append(line)
                seq = line.split(" ", 1)[0]
                if seq.isdigit() and int(seq) > 0:
                    self.send("0 ACK ack=%s" % seq)
                    self.commands.append(line)
                if match(line):
                    return line
            if time.time() >= deadline:
                return None

    def next_command(self, timeout_s=5.0):
        """The oldest command (GOTO or LIFT line) not yet taken, waiting for one up to timeout_s."""
        if not self.commands:
            self.wait_for(lambda line: bool(self.commands), timeout_s=timeout_s)
        return self.commands.pop(0) if self.commands else None

    def challenge(self, timeout_s=5.0):
        """The nonce of the scheduler's CHALLENGE (its first line), or None."""
        line = self.wait_for(lambda line: line.startswith("0 CHALLENGE "), timeout_s=timeout_s)
        return fields(line).get("nonce") if line else None

    def hello(self, vehicle, key=None, proof=None):
        """Answers the CHALLENGE with a HELLO: proven with key (a vehicle key), or carrying the given
        proof, or none; the WELCOME or REFUSED line (None if neither came)."""
        nonce = self.challenge()
        line = "0 HELLO version=2 vehicle=%s" % vehicle
        if key is not None and nonce is not None:
            proof = hello_proof(key, nonce, vehicle)
        if proof is not None:
            line += " proof=%s" % proof
        self.send(line)
        return self.wait_for(lambda line: line.startswith("0 WELCOME") or line.startswith("0 REFUSED"))

    def close(self):
        self.closed.set()
        self.sock.close()


def fields(line):
    """The key=value fields of a line, as a dict."""
    return dict(token.split("=", 1) for token in line.split()[2:] if "=" in token)
