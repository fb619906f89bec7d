"""Independent peer for the `/planner/markers` test (PyPI cyclonedds, ROS 2 naming).

Publishes a fixed highway scene at 20 Hz for SECONDS and collects what the planner sends
on `/planner/status` (types generated from the .msg files by pgame_dds) and
`/planner/markers`, read with the `visualization_msgs/msg/MarkerArray` type written out
below by hand from the upstream Jazzy definitions (ros2/common_interfaces, branch jazzy:
visualization_msgs/msg/Marker.msg and the messages it uses), not from this repository's
.msg copies or the Rust structs: a field out of place on pgame's side garbles what follows it.

    markers_peer.py SCENE SECONDS     SCENE: plain | envelope

plain: the ego and three cars of distinct sizes, none close enough to bind the envelope; envelope: a leader 7.5 m
ahead of the ego's bumper at the ego's speed, which the safety envelope binds on.
Prints one JSON line: the scene sent, the statuses and the marker arrays received.
"""

import json
import sys
import time
from dataclasses import dataclass

import cyclonedds.idl as idl
import cyclonedds.idl.types as t
from cyclonedds.internal import InvalidSample

import pgame_dds as p


# --- visualization_msgs/msg/MarkerArray, Jazzy layout (field order as upstream)


@dataclass
class Time(idl.IdlStruct, typename="builtin_interfaces::msg::dds_::Time_"):
    sec: t.int32
    nanosec: t.uint32


@dataclass
class Duration(idl.IdlStruct, typename="builtin_interfaces::msg::dds_::Duration_"):
    sec: t.int32
    nanosec: t.uint32


@dataclass
class Header(idl.IdlStruct, typename="std_msgs::msg::dds_::Header_"):
    stamp: Time
    frame_id: str


@dataclass
class Point(idl.IdlStruct, typename="geometry_msgs::msg::dds_::Point_"):
    x: t.float64
    y: t.float64
    z: t.float64


@dataclass
class Quaternion(idl.IdlStruct, typename="geometry_msgs::msg::dds_::Quaternion_"):
    x: t.float64
    y: t.float64
    z: t.float64
    w: t.float64


@dataclass
class Pose(idl.IdlStruct, typename="geometry_msgs::msg::dds_::Pose_"):
    position: Point
    orientation: Quaternion


@dataclass
class Vector3(idl.IdlStruct, typename="geometry_msgs::msg::dds_::Vector3_"):
    x: t.float64
    y: t.float64
    z: t.float64


@dataclass
class ColorRGBA(idl.IdlStruct, typename="std_msgs::msg::dds_::ColorRGBA_"):
    r: t.float32
    g: t.float32
    b: t.float32
    a: t.float32


@dataclass
class CompressedImage(idl.IdlStruct, typename="sensor_msgs::msg::dds_::CompressedImage_"):
    header: Header
    format: str
    data: t.sequence[t.uint8]


@dataclass
class UVCoordinate(idl.IdlStruct, typename="visualization_msgs::msg::dds_::UVCoordinate_"):
    u: t.float32
    v: t.float32


@dataclass
class MeshFile(idl.IdlStruct, typename="visualization_msgs::msg::dds_::MeshFile_"):
    filename: str
    data: t.sequence[t.uint8]


@dataclass
class Marker(idl.IdlStruct, typename="visualization_msgs::msg::dds_::Marker_"):
    header: Header
    ns: str
    id: t.int32
    type: t.int32
    action: t.int32
    pose: Pose
    scale: Vector3
    color: ColorRGBA
    lifetime: Duration
    frame_locked: bool
    points: t.sequence[Point]
    colors: t.sequence[ColorRGBA]
    texture_resource: str
    texture: CompressedImage
    uv_coordinates: t.sequence[UVCoordinate]
    text: str
    mesh_resource: str
    mesh_file: MeshFile
    mesh_use_embedded_materials: bool


@dataclass
class MarkerArray(idl.IdlStruct, typename="visualization_msgs::msg::dds_::MarkerArray_"):
    markers: t.sequence[Marker]


# --- the scenes (lane width 5 m: lane 1's centre is y = 7.5)


def car(id, x, lane, speed, length, width):
    return dict(id=id, x=x, y=2.5 + 5.0 * lane, speed=speed, phi=0.0, beta=0.0, length=length,
                width=width, lane=lane, route="", desired_speed=speed)


SCENES = {
    "plain": [car(0, 0.0, 1, 25.0, 4.5, 1.8), car(1, 60.0, 1, 25.0, 4.2, 1.7),
              car(2, 70.0, 0, 22.0, 12.0, 2.5), car(3, 45.0, 2, 27.0, 5.2, 2.1)],
    "envelope": [car(0, 0.0, 1, 25.0, 4.5, 1.8), car(5, 12.0, 1, 25.0, 4.5, 1.8),
                 car(6, -60.0, 0, 22.0, 4.6, 1.9)],
}


def stamp_s(h):
    return h.stamp.sec + h.stamp.nanosec * 1e-9


def main(scene, seconds):
    from cyclonedds.sub import DataReader
    from cyclonedds.topic import Topic

    peer = p.Peer()
    ego_w, tr_w = peer.writer("/ego/state"), peer.writer("/traffic/vehicles")
    st_r = peer.reader("/planner/status")
    mk_r = DataReader(peer.dp, Topic(peer.dp, "rt/planner/markers", MarkerArray, qos=peer.qos), qos=peer.qos)
    ok = all(p.wait_matched(e, 20) for e in (ego_w, tr_w, st_r, mk_r))
    vehicles = SCENES[scene]
    hdr = p.new("std_msgs/msg/Header", frame_id="road")
    ego, others = vehicles[0], vehicles[1:]
    statuses, arrays = [], []
    start = time.monotonic()
    k = 0
    while time.monotonic() - start < seconds:
        ego_w.write(p.new("pgame_msgs/msg/VehicleState", header=hdr, **ego))
        tr_w.write(p.new("pgame_msgs/msg/VehicleStateArray", header=hdr,
                         vehicles=[p.new("pgame_msgs/msg/VehicleState", header=hdr, **c) for c in others]))
        for s in st_r.take(N=20):
            if not isinstance(s, InvalidSample):
                statuses.append(dict(p.to_plain(s), stamp=stamp_s(s.header)))
        for a in mk_r.take(N=20):
            if not isinstance(a, InvalidSample):
                arrays.append(dict(stamp=stamp_s(a.markers[0].header) if a.markers else None,
                                   markers=p.to_plain(a)["markers"]))
        k += 1
        time.sleep(max(0.0, start + k * 0.05 - time.monotonic()))
    print(json.dumps(dict(matched=ok, scene=vehicles, statuses=statuses, arrays=arrays),
                     default=lambda x: None))


if __name__ == "__main__":
    main(sys.argv[1], float(sys.argv[2]))
