"""Harness for the DDS tests: every test runs its processes in a private network
namespace (loopback only, multicast routed to lo) with its own ROS_DOMAIN_ID, and waits
for data with timeouts, never fixed sleeps.

Needs root (unshare/nsenter), iproute2, util-linux and the PyPI `cyclonedds` package.
Binaries are built once per session (`cargo build --profile $PGAME_CARGO_PROFILE --bins`,
`release` unless set; scripts/test.sh sets `test`, so the binaries are those `cargo test`
has just built); set PGAME_BIN_DIR to use prebuilt ones.
"""

import itertools
import json
import os
import pathlib
import signal
import subprocess
import sys
import time

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "launch_scripts"))

_domains = itertools.count(10 + os.getpid() % 50)


def cargo_profile() -> str:
    return os.environ.get("PGAME_CARGO_PROFILE", "release")


def cargo_build(*args: str) -> None:
    """`cargo build --profile $PGAME_CARGO_PROFILE --locked --bins ARGS`, after
    scripts/patch-crates.sh (the patched RustDDS and ros2-client the build needs)."""
    subprocess.run(["bash", str(REPO / "scripts" / "patch-crates.sh")], check=True)
    subprocess.run(["cargo", "build", "--profile", cargo_profile(), "--locked", "--bins", *args],
                   cwd=REPO, check=True)


def _bin_dir() -> pathlib.Path:
    if os.environ.get("PGAME_BIN_DIR"):
        return pathlib.Path(os.environ["PGAME_BIN_DIR"])
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    # Cargo's output directory of a profile: `dev` and `test` build into debug/.
    profile = cargo_profile()
    return target / ("debug" if profile in ("dev", "test") else profile)


@pytest.fixture(scope="session")
def bin_dir() -> pathlib.Path:
    if not os.environ.get("PGAME_BIN_DIR"):
        cargo_build()
    d = _bin_dir()
    assert (d / "pgame").exists(), f"no binaries in {d}"
    return d


class NetNs:
    """A network namespace held open by a sleeping process; commands enter it with
    nsenter. Processes started here are ended (SIGINT, then SIGKILL) on close."""

    def __init__(self, domain: int):
        self.domain = domain
        self.holder = subprocess.Popen(
            [
                "unshare",
                "-n",
                "--",
                "sh",
                "-c",
                "ip link set lo up && ip link set lo multicast on && "
                "ip route add 224.0.0.0/4 dev lo && echo ready && exec sleep 86400",
            ],
            stdout=subprocess.PIPE,
            text=True,
        )
        line = self.holder.stdout.readline().strip()
        if line != "ready":
            raise RuntimeError("cannot set up a network namespace (need root and iproute2)")
        self.procs = []

    def env(self, extra=None):
        env = dict(os.environ)
        env["ROS_DOMAIN_ID"] = str(self.domain)
        env["PYTHONPATH"] = str(REPO / "launch_scripts") + os.pathsep + env.get("PYTHONPATH", "")
        env.pop("RUST_LOG", None)
        if extra:
            env.update(extra)
        return env

    def argv(self, argv):
        return ["nsenter", "-t", str(self.holder.pid), "-n", "--"] + [str(a) for a in argv]

    def popen(self, argv, env=None, **kw):
        """Starts a process; its stderr goes to a temporary file (never an unread pipe,
        which would block a chatty process), shown by `logs()`."""
        import tempfile

        kw.setdefault("stdout", subprocess.PIPE)
        err = tempfile.TemporaryFile(mode="w+")
        kw.setdefault("stderr", err)
        p = subprocess.Popen(self.argv(argv), env=self.env(env), text=True, **kw)
        p.err_file = err
        self.procs.append(p)
        return p

    def logs(self, tail=4000):
        out = []
        for p in self.procs:
            f = getattr(p, "err_file", None)
            if f is not None:
                f.seek(0)
                out.append(f"--- {' '.join(map(str, p.args[5:]))}\n{f.read()[-tail:]}")
        return "\n".join(out)

    def run(self, argv, timeout, env=None, check=True):
        r = subprocess.run(
            self.argv(argv), env=self.env(env), text=True, capture_output=True, timeout=timeout
        )
        if check and r.returncode != 0:
            raise AssertionError(
                f"{argv} exited {r.returncode}\nstdout:\n{r.stdout}\nstderr:\n{r.stderr}"
            )
        return r

    def peer(self, script, *args, timeout=60, env=None):
        """Runs a Python peer script in the namespace; returns its last stdout line as JSON."""
        r = self.run([sys.executable, script, *args], timeout=timeout, env=env)
        lines = [l for l in r.stdout.splitlines() if l.strip()]
        assert lines, f"{script} printed nothing; stderr:\n{r.stderr}"
        return json.loads(lines[-1])

    @staticmethod
    def stop(p, timeout=5.0):
        if p.poll() is None:
            p.send_signal(signal.SIGINT)
            try:
                p.wait(timeout)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()

    def leftovers(self):
        """Processes still in this namespace besides its holder (e.g. one a launch script or a
        supervisor started and did not end): pid and command line."""
        try:
            mine = os.readlink(f"/proc/{self.holder.pid}/ns/net")
        except OSError:
            return []
        found = []
        for entry in os.listdir("/proc"):
            if not entry.isdigit() or int(entry) == self.holder.pid:
                continue
            try:
                if os.readlink(f"/proc/{entry}/ns/net") != mine:
                    continue
                with open(f"/proc/{entry}/cmdline", "rb") as f:
                    cmd = f.read().replace(b"\0", b" ").decode(errors="replace").strip()
            except OSError:
                continue  # ended meanwhile
            found.append((int(entry), cmd))
        return found

    def close(self):
        for p in self.procs:
            self.stop(p)
        # Whatever else still runs in the namespace would be orphaned with it: end it (SIGINT,
        # then SIGKILL) and say so, so a test that leaks a process is found.
        left = self.leftovers()
        for pid, cmd in left:
            print(f"NetNs.close: ending leftover process {pid}: {cmd}", file=sys.stderr)
            try:
                os.kill(pid, signal.SIGINT)
            except OSError:
                pass
        deadline = time.monotonic() + 3.0
        while left and time.monotonic() < deadline:
            time.sleep(0.05)
            left = self.leftovers()
        for pid, _ in left:
            try:
                os.kill(pid, signal.SIGKILL)
            except OSError:
                pass
        self.holder.kill()
        self.holder.wait()


@pytest.fixture
def ns(request):
    n = NetNs(next(_domains) % 200)
    try:
        yield n
    finally:
        n.close()
        rep = getattr(request.node, "rep_call", None)
        if rep is not None and rep.failed:
            print(n.logs())


@pytest.hookimpl(tryfirst=True, hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    rep = outcome.get_result()
    if rep.when == "call":
        item.rep_call = rep


HERE = pathlib.Path(__file__).resolve().parent


class Lines:
    """Reads a process's stdout lines in a thread; `wait_for(pred, timeout)` returns the
    first JSON line (dict) satisfying pred, or None at the timeout."""

    def __init__(self, proc):
        import queue
        import threading

        self.q = queue.Queue()
        self.proc = proc

        def pump():
            for line in proc.stdout:
                self.q.put(line)
            self.q.put(None)

        threading.Thread(target=pump, daemon=True).start()

    def wait_for(self, pred, timeout):
        import queue

        deadline = time.monotonic() + timeout
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                return None
            try:
                line = self.q.get(timeout=left)
            except queue.Empty:
                return None
            if line is None:
                return None
            try:
                d = json.loads(line)
            except json.JSONDecodeError:
                continue
            if pred(d):
                return d


def start_planner(ns, bin_dir, *ros_args, env=None):
    """Starts pgame_planner in the namespace (stderr kept for diagnosis)."""
    argv = [bin_dir / "pgame_planner"]
    if ros_args:
        argv += ["--ros-args", *ros_args]
    return ns.popen(argv, env=env, stdout=subprocess.DEVNULL)


# --- Two hosts: two namespaces joined by a veth pair (tests/python/test_network.py)

VETH = "pgveth"


def link_namespaces(a, b, subnet="10.99.0"):
    """Joins namespaces `a` and `b` with a veth pair, as two hosts on one link: `a` gets
    SUBNET.1/24, `b` SUBNET.2/24 (interface `pgveth` in both), and multicast (DDS
    discovery) is routed over the link instead of lo. The pair is created inside `a`, so
    its names never clash with the host's or another test's."""
    a.run(["ip", "link", "add", VETH, "type", "veth", "peer", "name", VETH, "netns", str(b.holder.pid)], 10)
    a.link_addr, b.link_addr = f"{subnet}.1", f"{subnet}.2"
    a.peer_addr, b.peer_addr = b.link_addr, a.link_addr
    for ns in (a, b):
        ns.run(["sh", "-c", f"ip addr add {ns.link_addr}/24 dev {VETH} && ip link set {VETH} multicast on up && "
                f"ip route replace 224.0.0.0/4 dev {VETH}"], 10)


def set_udp_loss(hosts, tenths):
    """Drops `tenths`/10 of the UDP datagrams crossing the link between the two hosts
    (nftables `numgen random mod 10 < N drop`; the kernel here has no netem): each host
    drops on arrival what comes from the other's address, so each datagram, in either
    direction, is lost once with that probability, and what a host sends to itself
    (unicast over lo, or its own multicast looped back) is never touched. 10 drops all,
    0 none."""
    a, b = hosts
    for ns in (a, b):
        ns.run(["nft", "delete", "table", "inet", "pgame_loss"], 10, check=False)
        if tenths <= 0:
            continue
        drop = "drop" if tenths >= 10 else f"numgen random mod 10 < {tenths} drop"
        rules = (
            "table inet pgame_loss {\n"
            "  chain in { type filter hook input priority 0; policy accept;\n"
            f"    iifname \"{VETH}\" ip saddr {ns.peer_addr} meta l4proto udp {drop}\n  }}\n"
            "}\n"
        )
        ns.run(["sh", "-c", f"printf '%s' '{rules}' | nft -f -"], 10)


@pytest.fixture
def two_hosts(request):
    """Two namespaces on one ROS domain, linked by a veth pair (see `link_namespaces`)."""
    domain = next(_domains) % 200
    a, b = NetNs(domain), NetNs(domain)
    try:
        link_namespaces(a, b)
        yield a, b
    finally:
        for n in (a, b):
            n.close()
        rep = getattr(request.node, "rep_call", None)
        if rep is not None and rep.failed:
            print(a.logs())
            print(b.logs())
