"""Independent client of the planner's live view: speaks the Foxglove WebSocket protocol
(subprotocol `foxglove.sdk.v1`, https://github.com/foxglove/foxglove-sdk/blob/main/docs/spec)
with PyPI `websockets`, subscribes to every advertised channel, and decodes each message
data frame (opcode 1: subscription id u32, log time u64, payload; little endian): protobuf
channels with message classes built from the advertised FileDescriptorSet (PyPI
`protobuf`), JSON channels with `json`.

Usage: live_peer.py PORT SECONDS; prints one JSON line: the server's info, the advertised
channels, and per channel the decoded messages in arrival order (SceneUpdate as dicts).
"""

import asyncio
import base64
import json
import struct
import sys
import time

import websockets
from google.protobuf import descriptor_pb2, descriptor_pool, json_format, message_factory


def message_class(schema_name, schema_b64):
    fds = descriptor_pb2.FileDescriptorSet.FromString(base64.b64decode(schema_b64))
    pool = descriptor_pool.DescriptorPool()
    for f in fds.file:
        pool.Add(f)
    return message_factory.GetMessageClass(pool.FindMessageTypeByName(schema_name))


async def session(port, seconds):
    out = {"server": None, "channels": [], "messages": {}}
    url = f"ws://127.0.0.1:{port}"
    deadline = time.monotonic() + 20
    while True:  # the planner may not be listening yet
        try:
            ws = await websockets.connect(url, subprotocols=["foxglove.sdk.v1"], max_size=None)
            break
        except OSError:
            if time.monotonic() > deadline:
                raise
            await asyncio.sleep(0.2)
    async with ws:
        out["subprotocol"] = ws.subprotocol
        decoders, topics = {}, {}
        end = None
        while end is None or time.monotonic() < end:
            try:
                raw = await asyncio.wait_for(ws.recv(), timeout=0.5)
            except asyncio.TimeoutError:
                continue
            if isinstance(raw, str):
                m = json.loads(raw)
                if m["op"] == "serverInfo":
                    out["server"] = m
                elif m["op"] == "advertise":
                    subs = []
                    for ch in m["channels"]:
                        out["channels"].append({k: ch.get(k) for k in
                                                ("id", "topic", "encoding", "schemaName", "schemaEncoding")})
                        sid = len(topics) + 1
                        topics[sid] = ch["topic"]
                        if ch["encoding"] == "protobuf":
                            decoders[sid] = message_class(ch["schemaName"], ch["schema"])
                        subs.append({"id": sid, "channelId": ch["id"]})
                    await ws.send(json.dumps({"op": "subscribe", "subscriptions": subs}))
                    end = end or time.monotonic() + seconds
                continue
            opcode = raw[0]
            if opcode != 1:
                continue
            sid, log_time = struct.unpack_from("<IQ", raw, 1)
            payload = raw[13:]
            if sid in decoders:
                msg = decoders[sid].FromString(payload)
                body = json_format.MessageToDict(msg, preserving_proto_field_name=True)
            else:
                body = json.loads(payload)
            out["messages"].setdefault(topics[sid], []).append({"log_time": log_time, "body": body})
    return out


def main():
    print(json.dumps(asyncio.run(session(int(sys.argv[1]), float(sys.argv[2])))))


main()
