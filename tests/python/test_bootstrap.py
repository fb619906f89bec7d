"""scripts/patch-crates.sh on a fresh clone: before it, a plain `cargo build` stops at once
and names the script (Cargo.toml's placeholders, patches/not-applied/); after it, cargo
resolves RustDDS and ros2-client to the patched copies with the committed Cargo.lock, and
the clone stays clean. A pristine crate whose checksum is not patches/SHA256SUMS' is
refused. No network: the crates come from cargo's download cache."""

import os
import pathlib
import shutil
import subprocess

from conftest import REPO


def clone(tmp_path):
    d = tmp_path / "clone"
    subprocess.run(["git", "clone", "--quiet", "--no-hardlinks", str(REPO), str(d)], check=True)
    return d


def cargo(d, *args, env=None):
    return subprocess.run(["cargo", *args], cwd=d, capture_output=True, text=True, timeout=300,
                          env={**os.environ, "CARGO_TARGET_DIR": str(d / "target"), **(env or {})})


def test_plain_build_on_a_fresh_clone_names_the_script_then_builds_the_patched_crates(tmp_path):
    d = clone(tmp_path)
    r = cargo(d, "build", "--locked", "--offline")
    assert r.returncode != 0
    assert "run_first = bash scripts/patch-crates.sh" in r.stderr, r.stderr
    assert "patches/not-applied/" in r.stderr, r.stderr
    assert not (d / "target").exists() or not any((d / "target").rglob("*.rlib")), "it compiled"

    s = subprocess.run(["bash", "scripts/patch-crates.sh"], cwd=d, capture_output=True,
                       text=True, timeout=120)
    assert s.returncode == 0, s.stderr
    r = cargo(d, "tree", "--locked", "--offline", "-p", "rustdds", "-p", "ros2-client",
              "--depth", "0")
    assert r.returncode == 0, r.stderr
    roots = sorted(line for line in r.stdout.splitlines() if line.strip())
    assert roots == [f"ros2-client v0.12.1 ({d / '.patched' / 'ros2-client-0.12.1'})",
                     f"rustdds v0.15.1 ({d / '.patched' / 'rustdds-0.15.1'})"], r.stdout
    qos = (d / ".patched" / "rustdds-0.15.1" / "src" / "dds" / "qos.rs").read_text()
    assert "pub fn with_user_data" in qos
    status = subprocess.run(["git", "status", "--porcelain"], cwd=d, capture_output=True,
                            text=True, check=True)
    assert status.stdout == "", status.stdout
    # a second run changes nothing
    again = subprocess.run(["bash", "scripts/patch-crates.sh"], cwd=d, capture_output=True,
                           text=True, timeout=60)
    assert again.returncode == 0 and again.stderr == "", again.stderr


def test_a_crate_with_another_checksum_is_refused(tmp_path):
    d = clone(tmp_path)
    home = tmp_path / "cargo_home"
    cache = home / "registry" / "cache" / "index.example"
    cache.mkdir(parents=True)
    real = next((pathlib.Path(os.environ.get("CARGO_HOME", pathlib.Path.home() / ".cargo"))
                 / "registry" / "cache").glob("*/rustdds-0.15.1.crate"))
    tampered = cache / "rustdds-0.15.1.crate"
    shutil.copy(real, tampered)
    with open(tampered, "ab") as f:
        f.write(b"\0")
    s = subprocess.run(["bash", "scripts/patch-crates.sh"], cwd=d, capture_output=True, text=True,
                       timeout=60, env={**os.environ, "CARGO_HOME": str(home)})
    assert s.returncode != 0
    assert "rustdds-0.15.1.crate has SHA-256" in s.stderr and "patches/SHA256SUMS" in s.stderr, s.stderr
    assert not (d / ".patched" / "rustdds-0.15.1").exists()
