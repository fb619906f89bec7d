"""Hand-built RTPS datagrams for the reliability tests (no DDS library involved).

`huge_data_frag()` is the one-datagram memory attack (docs/known-issues.md, "One datagram
allocates 4 GiB"): an RTPS message with a single DATA_FRAG submessage (RTPS 2.x, section
9.4.5.16) announcing a sample of 2^32-1 bytes, addressed to the SPDP built-in reader every
participant has. A receiver that allocates the whole sample when the first fragment
arrives (rustdds 0.15.1 does) asks for 4 GiB at once.

`unicast_ports(ns, pid)` finds the UDP ports a process of a NetNs has bound (with `ss`),
minus the domain's shared multicast ones: the process's own unicast locators.
"""

import re
import struct
import sys

RTPS_VERSION = bytes([2, 4])
VENDOR = bytes([0x01, 0x99])  # not a registered vendor: nobody's special case
SPDP_READER = bytes([0x00, 0x01, 0x00, 0xC7])
SPDP_WRITER = bytes([0x00, 0x01, 0x00, 0xC2])
DATA_FRAG = 0x16
LITTLE_ENDIAN = 0x01


def huge_data_frag(sample_size=0xFFFFFFFF, fragment_size=64, guid_prefix=b"pgame-attack"):
    """One RTPS message: header + DATA_FRAG carrying fragment 1 of a `sample_size` sample."""
    assert len(guid_prefix) == 12
    header = b"RTPS" + RTPS_VERSION + VENDOR + guid_prefix
    payload = b"\x00\x01\x00\x00" + bytes(fragment_size - 4)  # CDR_LE encapsulation, zeros
    body = (
        struct.pack("<HH", 0, 28)  # extraFlags, octetsToInlineQos (to the end of sampleSize)
        + SPDP_READER
        + SPDP_WRITER
        + struct.pack("<iI", 0, 1)  # writerSN = 1
        + struct.pack("<IHHI", 1, 1, fragment_size, sample_size)  # start, count, size, sample
        + payload
    )
    return header + struct.pack("<BBH", DATA_FRAG, LITTLE_ENDIAN, len(body)) + body


def multicast_ports(domain):
    """The ports every participant of `domain` shares (RTPS port mapping, PB 7400, DG 250)."""
    return {7400 + 250 * domain, 7400 + 250 * domain + 1}


def unicast_ports(ns, pid):
    out = ns.run(["ss", "-uanp"], timeout=10).stdout
    ports = set()
    for line in out.splitlines():
        if f"pid={pid}," not in line:
            continue
        m = re.search(r"\s(\S+):(\d+)\s+\S+:\S+\s", line)
        if m:
            ports.add(int(m.group(2)))
    return sorted(ports - multicast_ports(ns.domain))


SEND = (
    "import socket, sys\n"
    "d = bytes.fromhex(sys.argv[1])\n"
    "s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)\n"
    "for p in sys.argv[2:]:\n"
    "    s.sendto(d, ('127.0.0.1', int(p)))\n"
)


def send(ns, datagram, ports):
    """Sends `datagram` to 127.0.0.1:port for each port, from inside the namespace."""
    ns.run([sys.executable, "-c", SEND, datagram.hex(), *map(str, ports)], timeout=10)

