"""Independent peer for the ecosystem's messages (PyPI cyclonedds; the Autoware and
nav_msgs types typed by hand in autoware_idl.py from the upstream .msg files).

  drive SECONDS KIND [QOS [EGO_UNTIL]]
                       publish the ego as nav_msgs/Odometry on /localization/kinematic_state
                       and the others as KIND (predicted | tracked) objects at 20 Hz: a slow
                       car ahead in the ego's lane (a lane change is worth it) and one in the
                       right lane; the ego is a kinematic bicycle driven by the /ego/command
                       it receives. From 1.5 s on, bad objects ride along (NaN speed, a zero
                       length box, shape type 5), and once, an array of 100 objects. Collects
                       /planner/trajectory, /planner/path, /planner/status, /ego/command and
                       /diagnostics; prints one JSON summary. KIND braking: predicted
                       objects whose car ahead brakes at 2 m/s^2 from 1 s on, with a predicted
                       path that says so, and a right-lane car with no path. QOS: reliable (default, the
                       ROS 2 default) or best_effort (rclcpp's SensorDataQoS reliability) for
                       the two input writers. EGO_UNTIL: stop publishing the odometry after
                       that many seconds (the planner falls back: "ego state stale").
"""

import json
import math
import struct
import sys
import time

import autoware_idl as a
import pgame_dds as p

from cyclonedds.internal import InvalidSample

LF = LR = 1.5
LANE_W = 5.0


def valid(samples):
    return [s for s in samples if not isinstance(s, InvalidSample)]


def ns_of(stamp):
    return stamp.sec * 1_000_000_000 + stamp.nanosec


def f32(x):
    return struct.unpack("f", struct.pack("f", x))[0]


def quat(yaw):
    return a.Quaternion(z=math.sin(0.5 * yaw), w=math.cos(0.5 * yaw))


def uuid(n):
    return a.UUID(uuid=[n] * 16)


def bbox(length, width):
    return a.Shape(type=0, dimensions=a.Vector3(x=length, y=width, z=1.5))


def fnv1a(n):
    """The planner's vehicle id of the object uuid(n) (FNV-1a of its 16 bytes)."""
    h = 0x811C9DC5
    for b in [n] * 16:
        h = ((h ^ b) * 0x01000193) & 0xFFFFFFFF
    return h


def braking_path(x, y, v, a_, steps=9, dt=0.5, floor=5.0):
    """Poses of a car at (x, y) with speed v braking at a_ (< 0) down to `floor` m/s."""
    out, s = [], 0.0
    for k in range(steps):
        out.append(a.Pose(position=a.Point(x=x + s, y=y), orientation=quat(0.0)))
        v_next = max(floor, v + a_ * dt)
        s += 0.5 * (v + v_next) * dt
        v = v_next
    return out


def predicted(n, x, y, v, shape):
    o = a.PredictedObject(object_id=uuid(n), existence_probability=1.0,
                          classification=[a.ObjectClassification(label=1, probability=1.0)], shape=shape)
    o.kinematics.initial_pose_with_covariance.pose = a.Pose(position=a.Point(x=x, y=y), orientation=quat(0.0))
    o.kinematics.initial_twist_with_covariance.twist.linear.x = v
    # one predicted path, constant speed (what the car does)
    o.kinematics.predicted_paths = [a.PredictedPath(
        path=[a.Pose(position=a.Point(x=x + v * 0.5 * k, y=y), orientation=quat(0.0)) for k in range(9)],
        time_step=a.Duration(sec=0, nanosec=500_000_000), confidence=1.0)]
    return o


def tracked(n, x, y, v, shape):
    o = a.TrackedObject(object_id=uuid(n), existence_probability=1.0,
                        classification=[a.ObjectClassification(label=1, probability=1.0)], shape=shape)
    o.kinematics.pose_with_covariance.pose = a.Pose(position=a.Point(x=x, y=y), orientation=quat(0.0))
    o.kinematics.twist_with_covariance.twist.linear.x = v
    o.kinematics.orientation_availability = 2
    return o


def drive(seconds, kind, qos="reliable", ego_until=None):
    peer = p.Peer()
    from cyclonedds.core import Policy, Qos
    from cyclonedds.pub import DataWriter
    from cyclonedds.sub import DataReader
    from cyclonedds.topic import Topic

    def topic(name, cls):
        return Topic(peer.dp, "rt" + name, cls, qos=peer.qos)

    obj_cls, obj_topic, make = {
        "predicted": (a.PredictedObjects, "/perception/object_recognition/objects", predicted),
        "braking": (a.PredictedObjects, "/perception/object_recognition/objects", predicted),
        "tracked": (a.TrackedObjects, "/perception/object_recognition/tracking/objects", tracked),
    }[kind]
    # the input writers' QoS: the ROS 2 default, or best effort, keep last 5 (SensorDataQoS)
    in_qos = {"reliable": peer.qos,
              "best_effort": Qos(Policy.Reliability.BestEffort, Policy.Durability.Volatile,
                                 Policy.History.KeepLast(5))}[qos]
    odom_w = DataWriter(peer.dp, topic("/localization/kinematic_state", a.Odometry), qos=in_qos)
    obj_w = DataWriter(peer.dp, topic(obj_topic, obj_cls), qos=in_qos)
    traj_r = DataReader(peer.dp, topic("/planner/trajectory", a.Trajectory), qos=peer.qos)
    ctl_r = DataReader(peer.dp, topic("/control/command/control_cmd", a.Control), qos=peer.qos)
    cmd_r, st_r, dg_r = peer.reader("/ego/command"), peer.reader("/planner/status"), peer.reader("/diagnostics")
    path_r = peer.reader("/planner/path")
    ok = all(p.wait_matched(e, 20) for e in (traj_r, cmd_r, st_r, dg_r, path_r))
    # a writer the planner's readers refuse (QoS) never matches: waiting for it would only
    # delay the run, so its match is looked at once the readers have matched
    inputs_matched = all(p.wait_matched(e, 2) for e in (odom_w, obj_w))
    ego = dict(x=0.0, y=7.5, phi=0.0, v=25.0)
    lead = dict(x=40.0, v=15.0)
    right = dict(x=-30.0, v=22.0)
    accel, steer = 0.0, 0.0
    trajs, paths, statuses, cmds, controls, diag = [], {}, {}, {}, {}, None
    start = time.monotonic()
    last = start
    oversized_sent = False
    drives = {}
    while time.monotonic() - start < seconds:
        now = time.monotonic()
        dt, last = now - last, now
        # the ego: kinematic bicycle (reference at the centre of gravity) on the last command
        beta = math.atan(LR / (LF + LR) * math.tan(steer))
        ego["x"] += ego["v"] * math.cos(ego["phi"] + beta) * dt
        ego["y"] += ego["v"] * math.sin(ego["phi"] + beta) * dt
        ego["phi"] += ego["v"] / LR * math.sin(beta) * dt
        ego["v"] = max(0.0, ego["v"] + accel * dt)
        if kind == "braking" and now - start > 1.0:
            lead["v"] = max(5.0, lead["v"] - 2.0 * dt)
        lead["x"] += lead["v"] * dt
        right["x"] += right["v"] * dt
        t_ns = time.time_ns()
        hdr = a.Header(stamp=a.Time(sec=t_ns // 1_000_000_000, nanosec=t_ns % 1_000_000_000), frame_id="road")
        odom = a.Odometry(header=hdr, child_frame_id="base_link")
        odom.pose.pose = a.Pose(position=a.Point(x=ego["x"], y=ego["y"]), orientation=quat(ego["phi"]))
        odom.twist.twist.linear.x = ego["v"]
        if ego_until is None or now - start < float(ego_until):
            odom_w.write(odom)
        objs = [make(1, lead["x"], 7.5, lead["v"], bbox(4.5, 1.8)),
                make(2, right["x"], 2.5, right["v"], bbox(4.5, 1.8))]
        t = now - start
        if kind == "braking":
            # the perception stack's prediction: the car ahead brakes, once it does; the
            # right-lane car comes with no path
            braking = t > 1.0
            objs[0].kinematics.predicted_paths[0].path = braking_path(
                lead["x"], 7.5, lead["v"], -2.0 if braking else 0.0)
            objs[0].kinematics.predicted_paths[0].confidence = 0.8
            objs[1].kinematics.predicted_paths = []
        if t > 1.5 and kind != "braking":
            nan = make(3, ego["x"] + 60.0, 12.5, float("nan"), bbox(4.5, 1.8))
            zero = make(4, ego["x"] + 70.0, 12.5, 20.0, bbox(0.0, 1.8))
            odd = make(5, ego["x"] + 80.0, 12.5, 20.0, a.Shape(type=5, dimensions=a.Vector3(x=4.5, y=1.8, z=1.5)))
            objs += [nan, zero, odd]
        if t > 2.0 and not oversized_sent:
            obj_w.write(obj_cls(header=hdr, objects=[make(10 + k % 200, ego["x"] + 200.0 + 10 * k, 2.5, 20.0,
                                                          bbox(4.5, 1.8)) for k in range(100)]))
            oversized_sent = True
        obj_w.write(obj_cls(header=hdr, objects=objs))
        for c in valid(cmd_r.take(N=100)):
            accel, steer = c.drive.acceleration, c.drive.steering_angle
            cmds[ns_of(c.header.stamp)] = c.drive.acceleration
            drives[ns_of(c.header.stamp)] = (c.drive.acceleration, c.drive.steering_angle, c.drive.speed)
        trajs += valid(traj_r.take(N=100))
        for s in valid(path_r.take(N=100)):
            paths[ns_of(s.header.stamp)] = s
        for s in valid(st_r.take(N=100)):
            statuses[ns_of(s.header.stamp)] = s
        for c in valid(ctl_r.take(N=100)):
            controls[ns_of(c.stamp)] = (c.longitudinal.acceleration, c.lateral.steering_tire_angle,
                                        c.longitudinal.velocity)
        d = valid(dg_r.take(N=100))
        if d:
            diag = d[-1]
        time.sleep(0.05)

    # every trajectory against the path, status and command of its decision
    checked, mismatches, fallback_stops = 0, [], 0
    for tr in trajs:
        st = ns_of(tr.header.stamp)
        path, status = paths.get(st), statuses.get(st)
        if path is None or status is None or st not in cmds:
            continue
        checked += 1
        # a fallback's trajectory is its braking path carried on to a stop point (speed 0)
        stops = not status.fallback or (
            tr.points and tr.points[-1].longitudinal_velocity_mps == 0.0
            and tr.points[-1].acceleration_mps2 == 0.0)
        same_length = status.fallback or len(tr.points) == len(path.poses)
        if not same_length or not tr.points or not stops:
            mismatches.append((st, "length", len(tr.points), len(path.poses), status.fallback))
            continue
        if status.fallback:
            fallback_stops += 1
        for k, (pt, ps) in enumerate(zip(tr.points, path.poses)):
            same_pose = (pt.pose.position.x, pt.pose.position.y, pt.pose.orientation.z, pt.pose.orientation.w) == \
                (ps.pose.position.x, ps.pose.position.y, ps.pose.orientation.z, ps.pose.orientation.w)
            tfs = ns_of(pt.time_from_start)
            if not same_pose or tfs != ns_of(ps.header.stamp) - st:
                mismatches.append((st, "point", k))
                break
        a0 = tr.points[0].acceleration_mps2
        if a0 != f32(status.acceleration) or a0 != cmds[st]:
            mismatches.append((st, "acceleration", a0, status.acceleration, cmds[st]))
    keys = {}
    if diag is not None:
        for s in diag.status:
            if s.name.endswith("inputs"):
                keys = {kv.key: kv.value for kv in s.values}
    sts = [statuses[k] for k in sorted(statuses)]
    # per object (1: ahead, 2: right lane), its belief in each status: (most likely,
    # p_predicted_path, held to a prediction, p_constant_speed)
    beliefs = {n: [(b.most_likely, b.p_predicted_path, b.predicted, b.p_constant_speed)
                   for s in sts for b in s.beliefs
                   if b.id == fnv1a(n)] for n in (1, 2)}
    print(json.dumps(dict(
        beliefs=beliefs, fallback_stops=fallback_stops,
        matched=ok and inputs_matched, outputs_matched=ok, inputs_matched=inputs_matched,
        decisions=sum(1 for s in sts if not s.fallback),
        fallback_reasons=sorted({s.fallback_reason for s in sts if s.fallback}),
        trajectories=len(trajs), checked=checked, mismatches=mismatches[:5],
        controls=len(controls),
        # every Control is the /ego/command of its stamp
        controls_differing=[k for k, v in controls.items() if k in drives and drives[k] != v][:5],
        controls_matched=sum(1 for k in controls if k in drives), inputs=sts[-1].inputs if sts else "",
        lane_changes=sum(1 for s in sts if s.lane_change != 0),
        fallbacks=sum(1 for s in sts if s.fallback), final_y=ego["y"],
        rejected_vehicles=sts[-1].rejected_vehicles if sts else 0, diag=keys,
        points=len(trajs[-1].points) if trajs else 0,
        speeds_match=bool(trajs) and all(
            pt.longitudinal_velocity_mps >= 0.0 for pt in trajs[-1].points),
    )))


if __name__ == "__main__":
    if sys.argv[1] == "drive":
        drive(float(sys.argv[2]), sys.argv[3], *sys.argv[4:6])
