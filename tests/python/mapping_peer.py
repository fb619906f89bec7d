"""Independent peer for "parameters on any RMW" (PyPI cyclonedds): calls one node's
get_parameters and set_parameters in both request/reply mappings ROS 2 uses, one after
the other, against a node started without RMW_IMPLEMENTATION:

- Enhanced framing (rmw_fastrtps_cpp, DDS-RPC's enhanced mapping): the bare request, no
  header in the payload. Cyclone DDS cannot send a related_sample_identity inline QoS, so
  this client is the "identity nowhere" case, which the enhanced mapping answers with the
  request's own sample identity. The reply must come without a header and carry, in its
  RTPS inline QoS, related_sample_identity = (this client's request writer's GUID, the request's
  sequence number): read from the wire with a packet socket on lo (root, as the tests run).
- Cyclone (rmw_cyclonedds_cpp): the {guid, seq} header before the request, echoed back.

Prints one JSON line.
"""

import json
import socket
import struct
import sys
import threading
import time
from dataclasses import dataclass

import cyclonedds.idl as idl
import cyclonedds.idl.types as t

import pgame_dds as p
import rcl_params as rp


@dataclass
class BareGetReq(idl.IdlStruct, typename=rp.S("GetParameters_Request")):
    names: t.sequence[str]


@dataclass
class BareGetResp(idl.IdlStruct, typename=rp.S("GetParameters_Response")):
    values: t.sequence[rp.ParameterValue]


@dataclass
class BareSetReq(idl.IdlStruct, typename=rp.S("SetParameters_Request")):
    parameters: t.sequence[rp.Parameter]


@dataclass
class BareSetResp(idl.IdlStruct, typename=rp.S("SetParameters_Response")):
    results: t.sequence[rp.SetParametersResult]


PID_RELATED_SAMPLE_IDENTITY = (0x0083, 0x800F)


class Sniffer:
    """Collects (writer GUID hex, seq) of every related_sample_identity inline QoS in
    RTPS DATA submessages seen on lo."""

    def __init__(self):
        self.sock = socket.socket(socket.AF_PACKET, socket.SOCK_RAW, socket.ntohs(0x0003))
        self.sock.bind(("lo", 0))
        self.sock.settimeout(0.2)
        self.related = []
        self.lock = threading.Lock()
        self.stop = False
        threading.Thread(target=self.run, daemon=True).start()

    def run(self):
        while not self.stop:
            try:
                frame = self.sock.recv(65535)
            except socket.timeout:
                continue
            self.parse(frame)

    def parse(self, frame):
        if len(frame) < 14 + 20 + 8 + 20 or frame[12:14] != b"\x08\x00":
            return
        ip = frame[14:]
        ihl = (ip[0] & 0x0F) * 4
        if ip[9] != 17:
            return
        rtps = ip[ihl + 8:]
        if rtps[:4] != b"RTPS":
            return
        off = 20
        while off + 4 <= len(rtps):
            sid, flags = rtps[off], rtps[off + 1]
            e = "<" if flags & 1 else ">"
            (length,) = struct.unpack(e + "H", rtps[off + 2:off + 4])
            body = rtps[off + 4:off + 4 + length]
            if sid == 0x15 and flags & 0x02 and len(body) >= 20:
                (to_qos,) = struct.unpack(e + "H", body[2:4])
                q = 4 + to_qos
                while q + 4 <= len(body):
                    pid, plen = struct.unpack(e + "HH", body[q:q + 4])
                    if pid == 0x0001:
                        break
                    if pid in PID_RELATED_SAMPLE_IDENTITY and plen >= 24:
                        guid = body[q + 4:q + 20].hex()
                        high, low = struct.unpack(e + "iI", body[q + 20:q + 28])
                        with self.lock:
                            self.related.append((guid, (high << 32) | low))
                    q += 4 + plen
            if length == 0:
                break
            off += 4 + length

    def seen(self):
        with self.lock:
            return list(self.related)


class BareService:
    def __init__(self, peer, node, service, req_t, resp_t):
        from cyclonedds.pub import DataWriter
        from cyclonedds.sub import DataReader
        from cyclonedds.topic import Topic

        rq = Topic(peer.dp, f"rq/{node}/{service}Request", req_t, qos=peer.qos)
        rr = Topic(peer.dp, f"rr/{node}/{service}Reply", resp_t, qos=peer.qos)
        self.w = DataWriter(peer.dp, rq, qos=peer.qos)
        self.r = DataReader(peer.dp, rr, qos=peer.qos)
        self.req_t = req_t
        self.writes = 0

    def guid(self):
        return self.w.guid.bytes.hex()

    def call(self, **fields):
        """One request (no resend: a resent set would apply twice); the first reply and the
        request's sequence number."""
        if not (p.wait_matched(self.w, 20) and p.wait_matched(self.r, 20)):
            return None, 0
        time.sleep(0.3)  # the server's reply writer matches this peer's reader a little later
        self.w.write(self.req_t(**fields))
        self.writes += 1
        got = p.take_within(self.r, 5.0, 1)
        return (got[0] if got else None), self.writes


def main():
    node = sys.argv[1].strip("/")
    sniff = Sniffer()
    peer = p.Peer()
    out = {}

    get = BareService(peer, node, "get_parameters", BareGetReq, BareGetResp)
    r, seq = get.call(names=["max_agents", "solver"])
    out["bare_get"] = None if r is None else [rp.plain(v) for v in r.values]
    out["bare_get_id"] = [get.guid(), seq]
    s = BareService(peer, node, "set_parameters", BareSetReq, BareSetResp)
    r, seq = s.call(parameters=[rp.Parameter(name="max_agents", value=rp.value(4))])
    out["bare_set"] = None if r is None else [[x.successful, x.reason] for x in r.results]
    out["bare_set_id"] = [s.guid(), seq]

    c = rp.ParamClient(peer, node)
    out["cyclone_get"] = c.get(["max_agents", "solver"])
    out["cyclone_set"] = c.set([("max_agents", 2)])
    out["cyclone_after"] = c.get(["max_agents"])
    time.sleep(0.2)
    sniff.stop = True
    out["related"] = sniff.seen()
    print(json.dumps(out))


main()
