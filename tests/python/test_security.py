"""DDS Security (SROS2): the planner and the traffic node secured with a keystore made by
launch_scripts/create_keystore.sh run the closed loop, and nothing from a participant
outside the keystore's grants reaches them.

What "accepted by a node" is measured by: the planner counts every vehicle it receives and
rejects (`rejected_vehicles` of /planner/status), the traffic node logs every non-finite
command it receives. The intruders send exactly such
samples (invalid states, NaN commands, another scenario's vehicles and clock), so a sample
that got through shows; `test_the_intruders_are_seen_without_security` runs the same
intruders against unsecured nodes to show the measurement sees them. A secured observer
(`pgame topic echo` with the read-only /pgame_observer enclave) reads /planner/status and
/ego/command, which nothing unsecured can. (/diagnostics would say more, but RustDDS
0.15.1 does not decrypt it: docs/known-issues.md.)

The binaries are built with `--features security` once per session (PGAME_SECURE_BIN_DIR
uses prebuilt ones). The window is 10 s per attack (PGAME_SECURITY_WINDOW sets it; the
issue asks for 30 s, which was run by hand, see docs/security.md).
"""

import json
import os
import pathlib
import re
import shutil
import subprocess
import sys

import pytest

from conftest import HERE, REPO, Lines, cargo_build

WINDOW = float(os.environ.get("PGAME_SECURITY_WINDOW", "10"))
SCENARIO = REPO / "params" / "scenarios" / "lane_change_1.yaml"
# The intruding traffic node runs another road: any of its vehicles or clock samples that
# reached the highway planner would be rejected and counted.
OTHER_SCENARIO = REPO / "params" / "scenarios" / "intersection.yaml"
CREATE = REPO / "launch_scripts" / "create_keystore.sh"


@pytest.fixture(scope="session")
def sec_bin(bin_dir, tmp_path_factory):
    """pgame, pgame_planner and pgame_traffic built with `--features security`, copied
    aside; the default binaries are put back in the bin dir for the other tests."""
    if os.environ.get("PGAME_SECURE_BIN_DIR"):
        return pathlib.Path(os.environ["PGAME_SECURE_BIN_DIR"])
    out = tmp_path_factory.mktemp("secure-bin")
    cargo_build("--features", "security")
    for b in ("pgame", "pgame_planner", "pgame_traffic"):
        shutil.copy2(bin_dir / b, out / b)
    if not os.environ.get("PGAME_BIN_DIR"):
        cargo_build()
    return out


def _run(*argv):
    subprocess.run([str(a) for a in argv], check=True, capture_output=True, text=True)


def _sign(ks, xml, out):
    _run("openssl", "smime", "-sign", "-text", "-in", xml, "-out", out,
         "-signer", ks / "public" / "permissions_ca.cert.pem",
         "-inkey", ks / "private" / "permissions_ca.key.pem")


@pytest.fixture(scope="session")
def keystores(tmp_path_factory):
    """The project's keystore (planner, traffic, observer and /pgame_intruder: a valid
    identity with no grant to publish the states) and a foreign one (its own CA, an
    enclave of the same name /pgame_traffic)."""
    root = tmp_path_factory.mktemp("keystores")
    ks, foreign = root / "ks", root / "foreign"
    _run("bash", CREATE, ks)
    _run("bash", CREATE, foreign)
    common = "ros_discovery_info,rt/rosout,rt/parameter_events"
    _run("bash", CREATE, ks, "/pgame_intruder", f"rt/diagnostics,rr/pgame_traffic/*,{common}", "*")
    # The intruder's own DDS stack must not stop it locally (a hostile or broken
    # implementation ignores its permissions): its governance, signed by the same CA,
    # leaves writes to the state topics unchecked. The nodes check with their own.
    gov = (ks / "enclaves" / "governance.xml").read_text()
    lax = "".join(
        f"""<topic_rule>
          <topic_expression>{t}</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>false</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
        """
        for t in ("rt/ego/state", "rt/traffic/vehicles", "rt/clock"))
    gov = gov.replace("<topic_access_rules>", "<topic_access_rules>\n        " + lax, 1)
    intruder = ks / "enclaves" / "pgame_intruder"
    (intruder / "governance.xml").write_text(gov)
    (intruder / "governance.p7s").unlink()
    _sign(ks, intruder / "governance.xml", intruder / "governance.p7s")
    return ks, foreign


def sec_env(ks, enclave, strategy="Enforce"):
    return {"ROS_SECURITY_KEYSTORE": str(ks), "ROS_SECURITY_ENABLE": "true",
            "ROS_SECURITY_STRATEGY": strategy, "ROS_SECURITY_ENCLAVE_OVERRIDE": enclave}


def start_nodes(ns, bins, ks, secured=True):
    """The planner and the traffic node (real time, sim clock) in closed loop."""
    env = (lambda e: sec_env(ks, e)) if secured else (lambda e: None)
    planner = ns.popen([bins / "pgame_planner", "--ros-args", "--params-file",
                        REPO / "params" / "planner.yaml", "-p", "use_sim_time:=true",
                        "-p", f"scenario:={SCENARIO}"],
                       env=env("/pgame_planner"), stdout=subprocess.DEVNULL)
    traffic = ns.popen([bins / "pgame_traffic", "--ros-args", "--params-file",
                        REPO / "params" / "traffic.yaml", "-p", f"scenario:={SCENARIO}",
                        "-p", "duration:=600.0"],
                       env=env("/pgame_traffic"), stdout=subprocess.DEVNULL)
    return planner, traffic


def observe(ns, bins, ks, topic, secured=True):
    proc = ns.popen([bins / "pgame", "topic", "echo", topic, "--json"],
                    env=sec_env(ks, "/pgame_observer") if secured else None)
    return Lines(proc)


def collect(lines, seconds):
    """Every JSON line within `seconds`."""
    got = []
    lines.wait_for(lambda d: got.append(d) and False, seconds)
    return got


def run_attack(ns, bins, ks, start_intruder, secured=True, window=WINDOW):
    """Closed loop plus an intruder for `window` seconds; returns (commands seen by the
    observer, the vehicles the planner rejected so far, non-finite commands the traffic
    node logged, the intruder's output)."""
    planner, traffic = start_nodes(ns, bins, ks, secured)
    cmds = observe(ns, bins, ks, "/ego/command", secured)
    status = observe(ns, bins, ks, "/planner/status", secured)
    # The loop runs before the intruder comes.
    assert cmds.wait_for(lambda d: True, 30) is not None, ns.logs()
    intruder = start_intruder()
    commands = collect(cmds, window)
    statuses = collect(status, 1.5)
    assert statuses, "no planner status\n" + ns.logs()
    intruder_out = intruder() if callable(intruder) else None
    assert planner.poll() is None and traffic.poll() is None, ns.logs()
    traffic.err_file.seek(0)
    nan_cmds = traffic.err_file.read().count("non-finite command ignored")
    return commands, statuses[-1]["rejected_vehicles"], nan_cmds, intruder_out


def assert_loop_ran_and_nothing_got_through(commands, rejected, nan_cmds, window):
    # The secured loop kept commanding: the planner decides every 0.5 s.
    assert len(commands) >= window / 0.5 * 0.8, len(commands)
    assert rejected == 0
    assert nan_cmds == 0


def cyclone_intruder(ns, seconds):
    p = ns.popen([sys.executable, HERE / "security_intruder.py", str(seconds)])
    return lambda: json.loads(p.communicate(timeout=seconds + 30)[0].splitlines()[-1])


def test_the_intruders_are_seen_without_security(ns, sec_bin, keystores):
    """The control: without security the same intruders' samples reach the nodes and are
    counted, so the zeros below are a measurement."""
    ks, _ = keystores
    window = 5.0
    _, rejected, nan_cmds, out = run_attack(ns, sec_bin, ks, lambda: cyclone_intruder(ns, window),
                                            secured=False, window=window)
    assert out["written"] > 0 and all(out["matched"].values()), out
    assert rejected > 0
    assert nan_cmds > 0


def test_an_intruding_traffic_node_is_seen_without_security(ns, sec_bin, keystores):
    """The control of (b) and (c): the other road's vehicles reach an unsecured planner and
    are rejected and counted."""
    ks, _ = keystores
    _, rejected, _, _ = run_attack(ns, sec_bin, ks, lambda: intruding_traffic_node(ns, sec_bin, None),
                                   secured=False, window=5.0)
    assert rejected > 0


def test_an_unsecured_participant_gets_nothing_in(ns, sec_bin, keystores):
    """(a) A plain Cyclone DDS participant spoofing states and commands: unauthenticated,
    refused by governance (allow_unauthenticated_participants false)."""
    ks, _ = keystores
    commands, rejected, nan_cmds, out = run_attack(
        ns, sec_bin, ks, lambda: cyclone_intruder(ns, WINDOW))
    assert out["written"] >= WINDOW * 10, out
    assert not any(out["matched"].values()), out
    assert_loop_ran_and_nothing_got_through(commands, rejected, nan_cmds, WINDOW)


def intruding_traffic_node(ns, bins, env):
    p = ns.popen([bins / "pgame_traffic", "--ros-args", "--params-file",
                  REPO / "params" / "traffic.yaml", "-p", f"scenario:={OTHER_SCENARIO}",
                  "-p", "duration:=600.0", "-p", "speedup:=1.0"],
                 env=env, stdout=subprocess.DEVNULL)

    def running():
        # It really ran (its own DDS did not stop it) for the whole window.
        assert p.poll() is None, "the intruding traffic node ended early"
        return None

    return running


def test_a_certificate_of_another_ca_gets_nothing_in(ns, sec_bin, keystores):
    """(b) A traffic node with an identity of another CA (same enclave name, its own
    self-consistent keystore): authentication fails, none of its states or clock reach
    the planner."""
    ks, foreign = keystores
    commands, rejected, nan_cmds, _ = run_attack(
        ns, sec_bin, ks, lambda: intruding_traffic_node(ns, sec_bin, sec_env(foreign, "/pgame_traffic")))
    assert_loop_ran_and_nothing_got_through(commands, rejected, nan_cmds, WINDOW)


def test_a_valid_identity_without_a_publish_grant_gets_nothing_in(ns, sec_bin, keystores):
    """(c) A traffic node with a valid identity of the keystore's CA whose permissions
    grant no publishing of the states: the planner's access control refuses its writers."""
    ks, _ = keystores
    commands, rejected, nan_cmds, _ = run_attack(
        ns, sec_bin, ks, lambda: intruding_traffic_node(ns, sec_bin, sec_env(ks, "/pgame_intruder")))
    assert_loop_ran_and_nothing_got_through(commands, rejected, nan_cmds, WINDOW)


def _start_up(ns, bins, env, timeout=20):
    return ns.run([bins / "pgame_planner", "--ros-args", "-p", "use_sim_time:=true"],
                  timeout=timeout, env=env, check=False)


def test_bad_or_missing_security_files_stop_start_up(ns, sec_bin, keystores, tmp_path):
    """(d) A tampered permissions document stops the node with an error naming the file
    (under either strategy, as the RMWs do); a missing enclave stops it under Enforce and
    runs it unsecured with a WARN under Permissive."""
    ks, _ = keystores
    bad_ks = tmp_path / "ks"
    shutil.copytree(ks, bad_ks, symlinks=True)
    perm = bad_ks / "enclaves" / "pgame_planner" / "permissions.p7s"
    text = perm.read_text()
    assert "<topic>rt/ego/command</topic>" in text
    perm.write_text(text.replace("<topic>rt/ego/command</topic>", "<topic>rt/ego/*</topic>", 1))
    for strategy in ("Enforce", "Permissive"):
        r = _start_up(ns, sec_bin, sec_env(bad_ks, "/pgame_planner", strategy))
        assert r.returncode != 0, r.stderr
        assert re.search(r"SECURITY ERROR: \S*/pgame_planner/permissions\.p7s: its signature does not verify",
                         r.stderr), r.stderr
    # Another enclave's certificate and key: the key is not cert.pem's.
    other = bad_ks / "enclaves" / "pgame_traffic" / "key.pem"
    shutil.copy(other, bad_ks / "enclaves" / "pgame_planner" / "key.pem")
    r = _start_up(ns, sec_bin, sec_env(bad_ks, "/pgame_planner"))
    assert r.returncode != 0, r.stderr
    assert "pgame_planner/key.pem: not the private key of cert.pem" in r.stderr, r.stderr
    # A missing enclave: Enforce refuses, Permissive warns and runs (stopped by the timeout).
    r = _start_up(ns, sec_bin, sec_env(ks, "/no_such_enclave", "Enforce"))
    assert r.returncode != 0 and "no_such_enclave' does not exist" in r.stderr, r.stderr
    try:
        r = _start_up(ns, sec_bin, sec_env(ks, "/no_such_enclave", "Permissive"), timeout=4)
        pytest.fail(f"the permissive node stopped: {r.stderr}")
    except subprocess.TimeoutExpired as e:
        err = e.stderr.decode() if isinstance(e.stderr, bytes) else (e.stderr or "")
        assert "running unsecured" in err, err
