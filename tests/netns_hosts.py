"""Hosts made of Linux network namespaces on one switch, for the system tests across machines
(tests/netns_s1.py). Needs root (CAP_SYS_ADMIN and CAP_NET_ADMIN) and iproute2.

Every host is a namespace with one veth, eth0, whose other end is a port of a Linux bridge in a
switch namespace of its own: nothing is created in the caller's namespace, so no address or route of
the machine is touched, and two networks built at once (two test runs) never see each other.
Namespace names carry a prefix of the caller's choosing (the test's PID), so they do not collide.
A host's processes share the file system with the caller (the workspace, the key file), not the
network: they reach one another only through the switch, at their eth0 addresses.

Cleanup, whatever happened: stop_all() ends the processes started with start() (their process
groups: SIGINT first, so roslaunch stops its nodes, then SIGKILL), then any other process still
inside a namespace of this network (only ours can be: the namespaces are new); close() does that
and deletes the namespaces.
"""
import os
import signal
import subprocess
import time


def ip(*args):
    """Runs `ip ARGS`; raises with ip's own message on failure."""
    done = subprocess.run(["ip"] + list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        raise RuntimeError("ip %s: %s" % (" ".join(args), done.stderr.strip() or "exit %d" % done.returncode))
    return done.stdout


def netns_unavailable():
    """Why network namespaces cannot be built here, or None if they can (a throwaway one is tried)."""
    if os.geteuid() != 0:
        return "not root (euid %d): ip netns needs CAP_SYS_ADMIN and CAP_NET_ADMIN" % os.geteuid()
    probe = "netns-probe-%d" % os.getpid()
    try:
        ip("netns", "add", probe)
    except (OSError, RuntimeError) as e:
        return "ip netns add fails: %s" % e
    try:
        ip("-n", probe, "link", "add", "name", "a", "type", "veth", "peer", "name", "b")
    except RuntimeError as e:
        return "veth pairs cannot be made: %s" % e
    finally:
        subprocess.run(["ip", "netns", "del", probe], stderr=subprocess.DEVNULL)
    return None


class Host:
    def __init__(self, role, netns, address):
        self.role = role  # also the name of its port on the switch (at most 15 characters)
        self.netns = netns
        self.address = address


class HostNetwork:
    """prefix: names the namespaces (<prefix>-<role>, <prefix>-switch); subnet: the first three
    octets of the /24 the hosts are numbered in, from .1 up."""

    def __init__(self, prefix, subnet):
        self.prefix = prefix
        self.subnet = subnet
        self.hosts = {}
        self.processes = []  # (description, Popen)
        self.namespaces = []
        try:
            self.switch = self._add_namespace("switch")
            ip("-n", self.switch, "link", "add", "name", "br0", "type", "bridge")
            ip("-n", self.switch, "link", "set", "dev", "br0", "up")
        except BaseException:
            self.close()
            raise

    def _add_namespace(self, role):
        name = "%s-%s" % (self.prefix, role)
        ip("netns", "add", name)  # fails if it exists: never reuse another run's namespace
        self.namespaces.append(name)
        return name

    def add_host(self, role):
        netns = self._add_namespace(role)
        address = "%s.%d" % (self.subnet, len(self.hosts) + 1)
        # Both ends made where they belong: nothing passes through the caller's namespace.
        ip("-n", netns, "link", "add", "name", "eth0", "type", "veth", "peer", "name", role, "netns", self.switch)
        ip("-n", netns, "addr", "add", address + "/24", "dev", "eth0")
        ip("-n", netns, "link", "set", "dev", "lo", "up")
        ip("-n", netns, "link", "set", "dev", "eth0", "up")
        ip("-n", self.switch, "link", "set", "dev", role, "master", "br0", "up")
        host = Host(role, netns, address)
        self.hosts[role] = host
        return host

    def cut(self, role):
        """Takes the host's eth0 down, as a pulled cable: its address stays, its route goes until
        restore() (the kernel puts a connected route back when the link comes up)."""
        ip("-n", self.hosts[role].netns, "link", "set", "dev", "eth0", "down")

    def restore(self, role):
        ip("-n", self.hosts[role].netns, "link", "set", "dev", "eth0", "up")

    def start(self, role, argv, env, log_path):
        """Starts argv inside the host, in a process group of its own, output into log_path."""
        log = open(log_path, "w")
        process = subprocess.Popen(["ip", "netns", "exec", self.hosts[role].netns] + list(argv), env=env,
                                   stdin=subprocess.DEVNULL, stdout=log, stderr=subprocess.STDOUT,
                                   start_new_session=True)
        log.close()  # the child holds it
        self.processes.append(("%s: %s" % (role, " ".join(argv)), process))
        return process

    def start_piped(self, role, argv, env, stderr_path):
        """As start(), with stdout as a pipe to read (text, line-buffered)."""
        err = open(stderr_path, "w")
        process = subprocess.Popen(["ip", "netns", "exec", self.hosts[role].netns] + list(argv), env=env,
                                   stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=err, text=True,
                                   bufsize=1, start_new_session=True)
        err.close()
        self.processes.append(("%s: %s" % (role, " ".join(argv)), process))
        return process

    def stop_all(self, grace_s=15.0):
        """SIGINT to every process group (roslaunch then stops its nodes), all at once; SIGKILL to
        the groups still there after grace_s. A group is signalled only while its leader lives: one
        whose leader is gone may be empty, and its number another's; what is left of it is swept
        from the namespaces, as is anything else still inside them."""
        running = [p for _, p in self.processes if p.poll() is None]
        for process in running:
            _signal_group(process, signal.SIGINT)
        deadline = time.time() + grace_s
        for process in running:
            try:
                process.wait(max(0.0, deadline - time.time()))
            except subprocess.TimeoutExpired:
                _signal_group(process, signal.SIGKILL)
                process.wait()
        self.processes = []
        for netns in self.namespaces:
            _kill_inside(netns)

    def close(self):
        """Ends every process of the network and deletes its namespaces; safe to call twice."""
        self.stop_all()
        for netns in self.namespaces:
            subprocess.run(["ip", "netns", "del", netns], stderr=subprocess.DEVNULL)
        self.namespaces = []


def _kill_inside(netns):
    """SIGKILL to whatever still runs inside netns (a node that outlived its roslaunch): the
    namespace is new, so anything in it is ours."""
    for _ in range(50):
        listed = subprocess.run(["ip", "netns", "pids", netns], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                                text=True).stdout.split()
        pids = [int(p) for p in listed if p.isdigit()]
        if not pids:
            return
        for pid in pids:
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        time.sleep(0.1)


def _signal_group(process, sig):
    try:
        os.killpg(process.pid, sig)
    except (ProcessLookupError, PermissionError):
        pass
