"""Independent peer for the wire test: publishes random messages of every type on
/wire/in/<type>, expects them back unchanged on /wire/out/<type> (relayed by the Rust
node, which decodes each into its typed struct and re-encodes it). Prints a JSON summary.
"""

import json
import math
import random
import struct
import sys

import pgame_dds as p

N = int(sys.argv[1]) if len(sys.argv) > 1 else 3
rng = random.Random(1234)

INT_RANGES = {
    "int8": (-(2**7), 2**7 - 1),
    "uint8": (0, 2**8 - 1),
    "byte": (0, 255),
    "char": (0, 255),
    "int16": (-(2**15), 2**15 - 1),
    "uint16": (0, 2**16 - 1),
    "int32": (-(2**31), 2**31 - 1),
    "uint32": (0, 2**32 - 1),
    "int64": (-(2**63), 2**63 - 1),
    "uint64": (0, 2**64 - 1),
}
SPECIAL = [float("nan"), float("inf"), -float("inf"), -0.0, 5e-324, 1.7976931348623157e308]


def f32(x):
    return struct.unpack("<f", struct.pack("<f", x))[0]


def value(base, depth):
    if base in INT_RANGES:
        lo, hi = INT_RANGES[base]
        return rng.choice([lo, hi, rng.randint(lo, hi)])
    if base == "bool":
        return rng.random() < 0.5
    if base == "float64":
        return rng.choice(SPECIAL) if rng.random() < 0.3 else rng.uniform(-1e6, 1e6)
    if base == "float32":
        return f32(rng.choice(SPECIAL[:4]) if rng.random() < 0.3 else rng.uniform(-1e4, 1e4))
    if base == "string":
        alphabet = "abcXYZ 019_/:\"'\\\n\té€漢"
        return "".join(rng.choice(alphabet) for _ in range(rng.randint(0, 12)))
    return sample(base, depth + 1)


def sample(ros_type, depth=0):
    kwargs = {}
    for f in p.fields_of(ros_type):
        if f.kind == "scalar":
            kwargs[f.name] = value(f.base, depth)
        else:
            n = f.size if f.kind == "array" else rng.randint(0, 3 if depth < 2 else 1)
            kwargs[f.name] = [value(f.base, depth) for _ in range(n)]
    return p.msg_type(ros_type)(**kwargs)


def topic_of(ros_type):
    return ros_type.replace("/msg/", "_").replace("/", "_")


def main():
    peer = p.Peer()
    results = {}
    pairs = []
    for ty in p.ALL_TYPES:
        w = peer.writer(f"/wire/in/{topic_of(ty)}", ty)
        r = peer.reader(f"/wire/out/{topic_of(ty)}", ty)
        pairs.append((ty, w, r))
    for ty, w, r in pairs:
        if not (p.wait_matched(w, 20) and p.wait_matched(r, 20)):
            results[ty] = "relay not discovered within 20 s"
            continue
        # Discovery is asymmetric: this peer can see the relay matched before the relay has
        # matched this peer, and a sample sent then is lost (volatile durability). So first
        # send warm-up samples until one comes back, drain the stragglers, then test.
        warm = False
        for _ in range(40):
            w.write(sample(ty))
            if p.take_within(r, 0.5, 1):
                warm = True
                break
        if not warm:
            results[ty] = "no warm-up sample came back within 20 s"
            continue
        p.take_within(r, 0.5, 1000)
        sent = [sample(ty) for _ in range(N)]
        for m in sent:
            w.write(m)
        got = p.take_within(r, 10, N)
        if len(got) != N:
            results[ty] = f"received {len(got)} of {N}"
            continue
        bad = [
            (p.to_plain(a), p.to_plain(b))
            for a, b in zip(sent, got)
            if not p.same(p.to_plain(a), p.to_plain(b))
        ]
        results[ty] = "ok" if not bad else f"changed: sent {bad[0][0]!r} got {bad[0][1]!r}"
    print(json.dumps(results, default=str))


main()
