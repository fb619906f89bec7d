#!/usr/bin/env bash
# The whole test suite on a fresh machine: installs what the tests need (idempotent), then
# formatting, lints, the Rust tests and the DDS tests against an independent Cyclone DDS peer.
set -euo pipefail
cd "$(dirname "$0")/.."
# DDS tests (tests/python): the independent peer is PyPI cyclonedds; each test runs in its
# own network namespace (unshare/nsenter from util-linux, ip from iproute2); the two-host
# test (test_network.py) drops packets on its veth link with nftables (the kernel has no netem).
python3 -m pip install --quiet --disable-pip-version-check cyclonedds==11.0.1 pytest mcap==1.6.0
# The live view's protocol client (tests/python/live_peer.py): WebSocket and protobuf.
python3 -m pip install --quiet --disable-pip-version-check websockets==17.4 protobuf==7.37.1
# The ament package (ament/, tests/python/test_colcon.py): colcon from PyPI (the extensions
# `colcon build` and `colcon list` need: CMake and ROS package types, package selection,
# bash setup files, package information)
# and CMake.
python3 -m pip install --quiet --disable-pip-version-check colcon-core==0.21.3 colcon-cmake==0.2.30 \
  colcon-ros==0.5.0 colcon-package-selection==0.2.10 colcon-parallel-executor==0.4.0 \
  colcon-recursive-crawl==0.2.3 colcon-bash==0.5.0 colcon-package-information==0.4.1
if ! command -v cmake >/dev/null; then
  apt-get update -qq && apt-get install -y -qq cmake
fi
if ! command -v ip >/dev/null || ! command -v unshare >/dev/null || ! command -v nsenter >/dev/null \
  || ! command -v nft >/dev/null; then
  apt-get update -qq && apt-get install -y -qq iproute2 util-linux nftables
fi
# DDS Security (feature `security`, tests/python/test_security.py): RustDDS links the system
# OpenSSL (libssl-dev, found by pkg-config); the keystore script needs the openssl tool.
if ! command -v openssl >/dev/null || ! command -v pkg-config >/dev/null || ! pkg-config --exists openssl; then
  apt-get update -qq && apt-get install -y -qq openssl libssl-dev pkg-config
fi
# Property tests (proptest) draw their cases from one fixed seed here, so that the suite is a
# reproducible gate; `cargo test` alone draws fresh cases each run, and a failing case is kept
# in tests/<name>.proptest-regressions, which every later run replays first.
export PROPTEST_RNG_SEED="${PROPTEST_RNG_SEED:-20261224}"
# RustDDS and ros2-client with pgame's patches (patches/), which every build needs.
bash scripts/patch-crates.sh
cargo fmt --check
cargo clippy --all-targets --locked -- -D warnings
cargo clippy --all-targets --locked --features security -- -D warnings
# `cargo test` also builds the binaries (the integration tests run them), with the test
# profile (opt-level 2, debug assertions and overflow checks on): the DDS tests use those, so
# the suite compiles the dependencies once for the tests instead of once more for a release
# build (the same code at another optimisation level; IEEE results do not depend on it).
cargo test --locked --all-targets
# ROS 2 / DDS: both nodes as processes against a Cyclone DDS peer, in network namespaces.
PGAME_CARGO_PROFILE=test python3 -m pytest -q tests/python
