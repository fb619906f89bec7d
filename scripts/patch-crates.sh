#!/usr/bin/env bash
# Applies pgame's patches (patches/<crate>-<version>/*.patch) to the pristine crates.io
# releases of RustDDS and ros2-client and points cargo at the result:
#   - the .crate comes from cargo's download cache ($CARGO_HOME/registry/cache), or else from
#     static.crates.io (curl, wget or python3), and must match patches/SHA256SUMS (the
#     checksum Cargo.lock recorded for the release before it was patched), or nothing is
#     unpacked;
#   - it is unpacked and patched into .patched/<crate>-<version> (git-ignored);
#   - .cargo/config.toml (git-ignored) gets a [patch.crates-io] entry for each crate, which
#     takes precedence over the placeholder of Cargo.toml's [patch.crates-io]
#     (patches/not-applied/, which only tells a build to run this script first).
# Idempotent: a crate whose patches have not changed is left as it is (a second run takes
# well under a second). launch_scripts/demo.sh, scripts/test.sh, the ament package and
# deploy/Dockerfile run it; run it by hand before a plain `cargo build`.
#   bash scripts/patch-crates.sh
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT="$PWD"
OUT="$ROOT/.patched"
CACHE="${CARGO_HOME:-$HOME/.cargo}/registry/cache"
mkdir -p "$OUT" "$ROOT/.cargo"

fail() { echo "patch-crates.sh: $*" >&2; exit 1; }

sha256() { sha256sum "$1" | cut -d' ' -f1; }

fetch() { # URL FILE
  if command -v curl >/dev/null; then
    curl -fsSL --retry 3 -o "$2" "$1"
  elif command -v wget >/dev/null; then
    wget -q -O "$2" "$1"
  elif command -v python3 >/dev/null; then
    python3 -c 'import sys, urllib.request; urllib.request.urlretrieve(sys.argv[1], sys.argv[2])' "$1" "$2"
  else
    fail "no curl, wget or python3 to download $1"
  fi
}

apply() { # DIR PATCH
  if command -v patch >/dev/null; then
    patch -d "$1" -p1 --quiet --forward --no-backup-if-mismatch <"$2"
  elif command -v git >/dev/null; then
    git -C "$1" apply --whitespace=nowarn "$2"
  else
    fail "neither patch nor git is installed to apply $2"
  fi
}

config="# Written by scripts/patch-crates.sh (do not edit): the patched crates it unpacked.
[patch.crates-io]"
while read -r want name version; do
  [ -z "${want:-}" ] || [ "${want:0:1}" = "#" ] && continue
  crate="$name-$version"
  dir="$OUT/$crate"
  patches=("$ROOT/patches/$crate"/*.patch)
  [ -e "${patches[0]}" ] || fail "no patches in patches/$crate"
  stamp="$(cat "${patches[@]}" | sha256sum | cut -d' ' -f1) $want"
  if [ -f "$dir/.pgame-patched" ] && [ "$(cat "$dir/.pgame-patched")" = "$stamp" ]; then
    config+=$'\n'"$name = { path = \".patched/$crate\" }"
    continue
  fi
  archive=""
  for f in "$CACHE"/*/"$crate.crate"; do
    if [ -f "$f" ]; then archive="$f"; break; fi
  done
  tmp="$(mktemp -d "$OUT/.tmp.XXXXXX")"
  trap 'rm -rf "$tmp"' EXIT
  if [ -z "$archive" ]; then
    echo "patch-crates.sh: downloading $crate from crates.io" >&2
    archive="$tmp/$crate.crate"
    fetch "https://static.crates.io/crates/$name/$crate.crate" "$archive"
  fi
  got="$(sha256 "$archive")"
  [ "$got" = "$want" ] || fail "$crate.crate has SHA-256 $got, not $want (patches/SHA256SUMS)"
  tar -xzf "$archive" -C "$tmp"
  [ -f "$tmp/$crate/Cargo.toml" ] || fail "$crate.crate does not unpack to $crate/"
  for p in "${patches[@]}"; do
    apply "$tmp/$crate" "$p" || fail "patches/$crate/$(basename "$p") does not apply to $crate"
  done
  echo "$stamp" >"$tmp/$crate/.pgame-patched"
  rm -rf "$dir"
  mv "$tmp/$crate" "$dir"
  rm -rf "$tmp"
  trap - EXIT
  echo "patch-crates.sh: $crate patched (${#patches[@]} patch(es)) in .patched/$crate" >&2
  config+=$'\n'"$name = { path = \".patched/$crate\" }"
done <"$ROOT/patches/SHA256SUMS"

if [ ! -f "$ROOT/.cargo/config.toml" ] || [ "$(cat "$ROOT/.cargo/config.toml")" != "$config" ]; then
  printf '%s\n' "$config" >"$ROOT/.cargo/config.toml"
fi
