#!/usr/bin/env python3
"""Writes the road maps in params/maps/ in two formats, Lanelet2 OSM (local_x/local_y) and
CommonRoad 2020a XML, from one description of each map, so that both formats hold the same
lanelets with the same ids; and the paper's highway, the curved road, the motorway, the
T-junction, the 4-arm junction and the roundabout in OpenDRIVE 1.6 too, from the same
parameters (OpenDRIVE's ids are its roads' and lanes').

Deterministic: the same run writes the same bytes. Standard library only.

    python3 scripts/gen_maps.py [OUT_DIR]     # default params/maps

Topology is derived once, here, the way a Lanelet2 reader derives it: a lanelet follows
another when its bounds start where the other's end; two lanelets are neighbours when they
share a bound (the same points; run the same way, the same direction of traffic, run the
other way, oncoming). The CommonRoad files state it explicitly.
"""

import math
import os
import sys

# Latitude and longitude written beside local_x/local_y (Autoware writes both; readers of
# local_x/local_y ignore them). An approximation about this origin, good to a few cm here.
ORIGIN = (49.0, 8.4)


def latlon(x, y):
    a, f = 6378137.0, 1 / 298.257223563
    e2 = f * (2 - f)
    lat0 = math.radians(ORIGIN[0])
    s = math.sin(lat0)
    m = a * (1 - e2) / (1 - e2 * s * s) ** 1.5  # meridian radius of curvature
    n = a / math.sqrt(1 - e2 * s * s)  # prime vertical radius of curvature
    return ORIGIN[0] + math.degrees(y / m), ORIGIN[1] + math.degrees(x / (n * math.cos(lat0)))


class Lanelet:
    def __init__(self, lid, left, right, kind, speed_kmh, left_marking="dashed",
                 right_marking="dashed", cr_type="highway"):
        self.id = lid
        self.left = [(round(x, 4), round(y, 4)) for x, y in left]
        self.right = [(round(x, 4), round(y, 4)) for x, y in right]
        self.kind = kind  # Lanelet2 subtype
        self.speed_kmh = speed_kmh
        self.left_marking = left_marking
        self.right_marking = right_marking
        self.cr_type = cr_type
        self.stop_line = None  # (p, q)
        self.succ = []
        self.pred = []
        self.adj_left = None  # (id, same_direction)
        self.adj_right = None


class Map:
    def __init__(self, name, tags, description):
        self.name = name
        self.tags = tags
        self.description = description
        self.lanelets = []
        self.right_of_way = []  # (id, right_of_way ids, yield ids, stop line, sign pos, sign)
        self.all_way_stop = []  # (id, yield ids, stop line per lanelet, sign pos per lanelet)
        self.intersections = []  # list of incomings: (incoming ids, right, straight, left)

    def add(self, lanelet):
        self.lanelets.append(lanelet)
        return lanelet

    def derive_topology(self):
        def key(p):
            return (round(p[0], 3), round(p[1], 3))

        for a in self.lanelets:
            for b in self.lanelets:
                if a is b:
                    continue
                if key(a.left[-1]) == key(b.left[0]) and key(a.right[-1]) == key(b.right[0]):
                    a.succ.append(b.id)
                    b.pred.append(a.id)

        def line(points):
            return tuple(key(p) for p in points)

        for a in self.lanelets:
            for side in ("left", "right"):
                mine = line(getattr(a, side))
                other = "right" if side == "left" else "left"
                found = None
                for b in self.lanelets:
                    if b is a:
                        continue
                    if line(getattr(b, other)) == mine:
                        found = (b.id, True)
                        break
                if found is None:
                    for b in self.lanelets:
                        if b is not a and line(getattr(b, side)) == mine[::-1]:
                            found = (b.id, False)
                            break
                setattr(a, "adj_" + side, found)


def arc(cx, cy, r, a0, a1, n=16):
    return [(cx + r * math.cos(a0 + (a1 - a0) * k / n), cy + r * math.sin(a0 + (a1 - a0) * k / n))
            for k in range(n + 1)]


def straight(p, q, n=1):
    return [(p[0] + (q[0] - p[0]) * k / n, p[1] + (q[1] - p[1]) * k / n) for k in range(n + 1)]


# --- paper_intersection ------------------------------------------------------------------
def paper_intersection():
    """The paper's 4-way intersection (section V-B, `road::Intersection::new`) as a lane graph:
    one 4 m lane each way on every arm, a 2w x 2w box centred at the origin, turns of radius
    w/2 (right) and 3w/2 (left) along their centrelines, 40 m of approach and exit."""
    w, far = 4.0, 44.0
    m = Map("paper_intersection", ["urban", "intersection", "turn_left", "turn_right"],
            "The paper's 4-way intersection: one 4 m lane each way on every arm, the box "
            "x, y in [-4, 4] centred at the origin, arms from 4 m to 44 m from the centre. "
            "Arms k = 1 (south), 2 (east), 3 (north), 4 (west), each the south arm turned by "
            "(k - 1) quarter turns: 100 k + 1 incoming, + 3 outgoing; in the box 100 k + 11 "
            "straight on, + 21 the left turn (centreline radius 6 m about the far corner), "
            "+ 22 the right turn (centreline radius 2 m about the near corner, whose inner "
            "bound is that corner: written as a 5 cm spike out of it and back). An all-way "
            "stop on every approach: no approach has priority, the vehicles settle the order "
            "among themselves (first to arrive, first to go), as on the paper's intersection. "
            "30 km/h.")
    h = math.pi / 2

    def turned(points, k):
        c, s_ = [(1, 0), (0, 1), (-1, 0), (0, -1)][k]
        return [(c * x - s_ * y, s_ * x + c * y) for x, y in points]

    stops, signs, incoming = [], [], []
    for k in range(4):
        base = 100 * (k + 1)
        add = lambda lid, left, right, kind="road", cr="urban", marks=("dashed", "solid"): m.add(
            Lanelet(lid, turned(left, k), turned(right, k), kind, 30, left_marking=marks[0],
                    right_marking=marks[1], cr_type=cr))
        # Incoming (northbound on the south arm, x in [0, w]), outgoing (southbound).
        add(base + 1, straight((0, -far), (0, -w), 8), straight((w, -far), (w, -w), 8))
        add(base + 3, straight((0, -w), (0, -far), 8), straight((-w, -w), (-w, -far), 8))
        inside = dict(cr="intersection", marks=("no_marking", "no_marking"))
        add(base + 11, straight((0, -w), (0, w), 8), straight((w, -w), (w, w), 8), **inside)
        # Left turn into the west arm's outgoing lane (y in [0, w], westbound), about (-w, -w).
        add(base + 21, arc(-w, -w, w, 0, h), arc(-w, -w, 2 * w, 0, h), **inside)
        # Right turn into the east arm's outgoing lane (y in [-w, 0], eastbound), about (w, -w).
        d = 0.05 / math.sqrt(2.0)
        add(base + 22, arc(w, -w, w, math.pi, h),
            [(w, -w), (w - d, -w + d), (w, -w)], **inside)
        stops.append(tuple(turned([(0.0, -w), (w, -w)], k)))
        signs.append(turned([(w + 1.0, -w - 1.0)], k)[0])
        incoming.append(base + 1)
        m.lanelets[-5].stop_line = stops[-1]
    m.all_way_stop.append({"id": 9001, "yield": incoming, "stop_lines": stops,
                           "sign_pos": signs, "sign": "de206"})
    return m


# --- paper_highway -----------------------------------------------------------------------

def paper_highway():
    m = Map("paper_highway", ["highway", "multi_lane"],
            "The paper's straight highway: 3 lanes of 5 m, 1000 m long, in 100 m lanelets; "
            "lane 1 (ids 101-110) is the rightmost, lane 3 (301-310) the leftmost; 130 km/h.")
    w, seg, n_seg = 5.0, 100.0, 10
    for lane in range(3):
        for j in range(n_seg):
            x0, x1 = j * seg, (j + 1) * seg
            right = straight((x0, lane * w), (x1, lane * w), 10)
            left = straight((x0, (lane + 1) * w), (x1, (lane + 1) * w), 10)
            m.add(Lanelet(100 * (lane + 1) + j + 1, left, right, "highway", 130,
                          left_marking="solid" if lane == 2 else "dashed",
                          right_marking="solid" if lane == 0 else "dashed"))
    return m


# --- paper_curved ------------------------------------------------------------------------

def paper_curved():
    """Scenario 4's road: 3 lanes of 5 m whose right edge runs 60 m along +x from the origin,
    then curves left on a radius of 500 m for 1500 m."""
    m = Map("paper_curved", ["highway", "multi_lane", "curved"],
            "The paper's scenario 4 road: 3 lanes of 5 m; the right edge runs 60 m straight "
            "along +x from the origin, then curves left with radius 500 m for 1500 m. "
            "Lanelets break at 0, 60, 160, ..., 1560 m of the right edge; lane 1 (ids "
            "101-116) is the rightmost, lane 3 (301-316) the leftmost; 130 km/h.")
    w, straight_len, r, arc_len = 5.0, 60.0, 500.0, 1500.0
    breaks = [0.0, straight_len] + [straight_len + 100.0 * k for k in range(1, 16)]

    def at(s, d):
        if s <= straight_len:
            return (s, d)
        h = (s - straight_len) / r
        ex, ey = straight_len + r * math.sin(h), r - r * math.cos(h)
        return (ex - d * math.sin(h), ey + d * math.cos(h))

    for lane in range(3):
        for j in range(len(breaks) - 1):
            s0, s1 = breaks[j], breaks[j + 1]
            n = max(1, int(round((s1 - s0) / 5.0)))
            st = [s0 + (s1 - s0) * k / n for k in range(n + 1)]
            right = [at(x, lane * w) for x in st]
            left = [at(x, (lane + 1) * w) for x in st]
            m.add(Lanelet(100 * (lane + 1) + j + 1, left, right, "highway", 130,
                          left_marking="solid" if lane == 2 else "dashed",
                          right_marking="solid" if lane == 0 else "dashed"))
    return m


# --- motorway_ramps ----------------------------------------------------------------------

R_MOTORWAY = 1500.0
W_MOTORWAY = 3.75
STATIONS = [0, 100, 200, 300, 350, 400, 500, 600, 700, 800, 900, 1000, 1100, 1200]


def on_curve(s, d):
    """A point at arc length s along the right edge of the rightmost lane, d to its left."""
    r = R_MOTORWAY - d
    a = s / R_MOTORWAY
    return (r * math.sin(a), R_MOTORWAY - r * math.cos(a))


def band(s0, s1, d_right, d_left, shift=lambda s: 0.0, step=5.0):
    n = max(1, int(round((s1 - s0) / step)))
    ss = [s0 + (s1 - s0) * k / n for k in range(n + 1)]
    return ([on_curve(s, d_left - shift(s)) for s in ss], [on_curve(s, d_right - shift(s)) for s in ss])


def motorway_ramps():
    m = Map("motorway_ramps", ["highway", "multi_lane", "merging_lanes", "lane_drop"],
            "A motorway curving left on a 1500 m radius, 4 lanes of 3.75 m, 1200 m long. "
            "Lanes 1-3 (ids 2xx, 3xx, 4xx, rightmost first) run the whole length, 13 lanelets "
            "each (a split at 350 m where the on-ramp ends); lane 4 (5xx) is dropped at 900 m "
            "(lanelet 510 has no successor). The on-ramp 101 joins from the right over "
            "0-100 m, then runs beside lane 1 as an acceleration lane (102-104, left neighbour "
            "lane 1) and ends at 350 m, 250 m after joining (lanelet 104 has no successor). "
            "The off-ramp 601-602 leaves lane 1 to the right at 600 m (lanelet 207 has two "
            "successors, 208 and 601). 120 km/h on the motorway, 80 km/h on the ramps.")
    W = W_MOTORWAY
    n = len(STATIONS) - 1
    for lane in range(4):
        last = n if lane < 3 else 10  # lane 4 ends at 900 m
        for j in range(last):
            left, right = band(STATIONS[j], STATIONS[j + 1], lane * W, (lane + 1) * W)
            lm = "solid" if lane == 3 or (lane == 2 and j >= 10) else "dashed"
            rm = "solid" if lane == 0 and not (1 <= j <= 3) else "dashed"
            m.add(Lanelet(100 * (lane + 2) + j + 1, left, right, "highway", 120,
                          left_marking=lm, right_marking=rm, cr_type="mainCarriageWay"))
    # On-ramp: converges from 12 m right of its lane over the first 100 m, then 250 m beside
    # lane 1 until it ends at 350 m.
    left, right = band(0, 100, -W, 0, shift=lambda s: 12.0 * (1 - s / 100.0) ** 2)
    m.add(Lanelet(101, left, right, "highway", 80, left_marking="solid",
                  right_marking="solid", cr_type="accessRamp"))
    for j in (1, 2, 3):
        left, right = band(STATIONS[j], STATIONS[j + 1], -W, 0)
        m.add(Lanelet(101 + j, left, right, "highway", 80, left_marking="dashed",
                      right_marking="solid", cr_type="accessRamp"))
    # Off-ramp: leaves lane 1 at 600 m, 7.5 m to the right at 800 m, 15 m at 900 m.
    left, right = band(600, 800, 0, W, shift=lambda s: 7.5 * ((s - 600) / 200.0) ** 2)
    m.add(Lanelet(601, left, right, "highway", 80, left_marking="solid",
                  right_marking="solid", cr_type="exitRamp"))
    left, right = band(800, 900, 0, W, shift=lambda s: 7.5 + 0.075 * (s - 800))
    m.add(Lanelet(602, left, right, "highway", 80, left_marking="solid",
                  right_marking="solid", cr_type="exitRamp"))
    return m


# --- t_junction --------------------------------------------------------------------------

def t_junction():
    m = Map("t_junction", ["urban", "intersection", "turn_left", "turn_right"],
            "A T-junction. The priority road runs east-west, one 3.5 m lane each way "
            "(eastbound 11-13 south of y = 0, westbound 21-23 north of it), from x = -60 to "
            "60 m; the junction spans x in [-10, 10]. The side road comes from the south "
            "(northbound 31, southbound 32, either side of x = 0) and must give way: 31 has a "
            "stop line across its end at y = -10 and a stop sign; in Lanelet2 a right_of_way "
            "element gives 11 and 21 the right of way over 31. Turns: 41 (31 right into 13), "
            "42 (31 left into 23), 43 (21 left into 32), 44 (11 right into 32). 50 km/h on the "
            "priority road, 30 km/h on the side road and the turns.")
    w, far, j = 3.5, 60.0, 10.0
    # Eastbound: left bound y = 0, right bound y = -w.
    for k, (x0, x1) in enumerate([(-far, -j), (-j, j), (j, far)]):
        m.add(Lanelet(11 + k, straight((x0, 0), (x1, 0), 5), straight((x0, -w), (x1, -w), 5),
                      "road", 50, left_marking="solid", right_marking="solid",
                      cr_type="urban"))
    # Westbound: left bound y = 0, right bound y = w, running west.
    for k, (x0, x1) in enumerate([(far, j), (j, -j), (-j, -far)]):
        m.add(Lanelet(21 + k, straight((x0, 0), (x1, 0), 5), straight((x0, w), (x1, w), 5),
                      "road", 50, left_marking="solid", right_marking="solid",
                      cr_type="urban"))
    # Side road: northbound x in [0, w] (left bound x = 0), southbound x in [-w, 0].
    north = m.add(Lanelet(31, straight((0, -far), (0, -j), 5), straight((w, -far), (w, -j), 5),
                          "road", 30, left_marking="solid", right_marking="solid",
                          cr_type="urban"))
    north.stop_line = ((0.0, -j), (w, -j))
    m.add(Lanelet(32, straight((0, -j), (0, -far), 5), straight((-w, -j), (-w, -far), 5),
                  "road", 30, left_marking="solid", right_marking="solid", cr_type="urban"))
    h = math.pi / 2
    # 41: north -> east (right turn), about (j, -j).
    m.add(Lanelet(41, arc(j, -j, j, math.pi, h), arc(j, -j, j - w, math.pi, h), "road", 30,
                  left_marking="no_marking", right_marking="no_marking", cr_type="intersection"))
    # 42: north -> west (left turn), about (-j, -j).
    m.add(Lanelet(42, arc(-j, -j, j, 0, h), arc(-j, -j, j + w, 0, h), "road", 30,
                  left_marking="no_marking", right_marking="no_marking", cr_type="intersection"))
    # 43: west -> south (left turn), about (j, -j).
    m.add(Lanelet(43, arc(j, -j, j, h, math.pi), arc(j, -j, j + w, h, math.pi), "road", 30,
                  left_marking="no_marking", right_marking="no_marking", cr_type="intersection"))
    # 44: east -> south (right turn), about (-j, -j).
    m.add(Lanelet(44, arc(-j, -j, j, h, 0), arc(-j, -j, j - w, h, 0), "road", 30,
                  left_marking="no_marking", right_marking="no_marking", cr_type="intersection"))
    m.right_of_way.append({"id": 9001, "right_of_way": [11, 21], "yield": [31],
                           "stop_line": north.stop_line, "sign_pos": (w + 1.0, -j - 1.0),
                           "sign": "de206"})
    m.intersections.append([
        ([11], [44], [12], []),
        ([21], [], [22], [43]),
        ([31], [41], [], [42]),
    ])
    return m


# --- OpenDRIVE ---------------------------------------------------------------------------
# The same roads as OpenDRIVE 1.6 (reference lines, lane sections, junctions), written from
# the same parameters as the lanelets above rather than from the lanelets: OpenDRIVE
# describes a road by its reference line and lane widths. Right-hand traffic: lanes with
# negative ids drive along the reference line.


class XRoad:
    """One OpenDRIVE road: a list of planView geometries (x, y, hdg, length, shape) and lane
    sections (s, left lanes, right lanes), each lane (id, width, speed km/h, links). A shape
    is a curvature (0: a line, else an arc) or ("paramPoly3", (aU, bU, cU, dU), (aV, bV, cV,
    dV)) with pRange normalized; a width is a number (constant) or a list of width records
    (sOffset, a, b, c, d). A lane may add a sixth item, its type (else driving), and give
    no speed (None); offsets are laneOffset records (s, a, b, c, d)."""

    def __init__(self, rid, geometry, sections, junction="-1", pred=None, succ=None,
                 signals=(), offsets=()):
        self.id = rid
        self.geometry = geometry
        self.sections = sections
        self.junction = junction
        self.pred = pred  # (elementType, id, contactPoint or None)
        self.succ = succ
        self.signals = signals  # (id, s, t, type, orientation, lane)
        self.offsets = offsets

    def length(self):
        return sum(g[3] for g in self.geometry)


def xfmt(v):
    """OpenDRIVE numbers: headings and lengths to 1e-9 (an angle of 4 decimals would move a
    road's far end by a millimetre)."""
    s = "%.9f" % v
    return "0" if float(s) == 0 else s.rstrip("0").rstrip(".")


def xodr_text(name, roads, junctions):
    out = ['<?xml version="1.0" encoding="UTF-8"?>', "<OpenDRIVE>",
           '  <header revMajor="1" revMinor="6" name="%s" version="1"/>' % name]

    def link(tag, target):
        if target is None:
            return ""
        kind, eid, contact = target
        cp = ' contactPoint="%s"' % contact if contact else ""
        return '      <%s elementType="%s" elementId="%s"%s/>' % (tag, kind, eid, cp)

    for r in roads:
        out.append('  <road name="%s" length="%s" id="%s" junction="%s">'
                   % (r.id, xfmt(r.length()), r.id, r.junction))
        links = [x for x in (link("predecessor", r.pred), link("successor", r.succ)) if x]
        if links:
            out.append("    <link>")
            out.extend(links)
            out.append("    </link>")
        out.append("    <planView>")
        s = 0.0
        for (x, y, hdg, length, k) in r.geometry:
            if isinstance(k, tuple):
                _, cu, cv = k
                shape = ('<paramPoly3 %s pRange="normalized"/>'
                         % " ".join('%s%s="%s"' % (c, axis, xfmt(v))
                                    for axis, coef in (("U", cu), ("V", cv))
                                    for c, v in zip("abcd", coef)))
            else:
                shape = "<line/>" if k == 0 else '<arc curvature="%s"/>' % xfmt(k)
            out.append('      <geometry s="%s" x="%s" y="%s" hdg="%s" length="%s">%s</geometry>'
                       % (xfmt(s), xfmt(x), xfmt(y), xfmt(hdg), xfmt(length), shape))
            s += length
        out.append("    </planView>")
        out.append("    <lanes>")
        for record in r.offsets:
            out.append('      <laneOffset s="%s" a="%s" b="%s" c="%s" d="%s"/>'
                       % tuple(xfmt(v) for v in record))
        for (s0, left, right) in r.sections:
            out.append('      <laneSection s="%s">' % xfmt(s0))
            for side, lanes in (("left", left), ("right", right)):
                if not lanes:
                    continue
                out.append("        <%s>" % side)
                for lane in lanes:
                    lid, width, speed, pred, succ = lane[:5]
                    kind = lane[5] if len(lane) > 5 else "driving"
                    out.append('          <lane id="%d" type="%s" level="false">' % (lid, kind))
                    ends = [('<predecessor id="%d"/>' % pred) if pred is not None else "",
                            ('<successor id="%d"/>' % succ) if succ is not None else ""]
                    if any(ends):
                        out.append("            <link>%s</link>" % "".join(ends))
                    if isinstance(width, list):
                        for record in width:
                            out.append('            <width sOffset="%s" a="%s" b="%s" c="%s" '
                                       'd="%s"/>' % tuple(xfmt(v) for v in record))
                    else:
                        out.append('            <width sOffset="0" a="%s" b="0" c="0" d="0"/>'
                                   % xfmt(width))
                    if speed is not None:
                        out.append('            <speed sOffset="0" max="%d" unit="km/h"/>'
                                   % speed)
                    out.append("          </lane>")
                out.append("        </%s>" % side)
            out.append('        <center><lane id="0" type="none" level="false"/></center>')
            out.append("      </laneSection>")
        out.append("    </lanes>")
        if r.signals:
            out.append("    <signals>")
            for (sid, s_at, t, kind, orientation, lane) in r.signals:
                out.append('      <signal id="%s" s="%s" t="%s" dynamic="no" orientation="%s" '
                           'country="DE" type="%s" subtype="-1">'
                           % (sid, xfmt(s_at), xfmt(t), orientation, kind))
                out.append('        <validity fromLane="%d" toLane="%d"/>' % (lane, lane))
                out.append("      </signal>")
            out.append("    </signals>")
        out.append("  </road>")
    for (jid, connections) in junctions:
        out.append('  <junction id="%s" name="%s">' % (jid, jid))
        for k, (incoming, connecting, contact, lane_links) in enumerate(connections):
            out.append('    <connection id="%d" incomingRoad="%s" connectingRoad="%s" '
                       'contactPoint="%s">' % (k, incoming, connecting, contact))
            for (a, b) in lane_links:
                out.append('      <laneLink from="%d" to="%d"/>' % (a, b))
            out.append("    </connection>")
        out.append("  </junction>")
    out.append("</OpenDRIVE>")
    return "\n".join(out) + "\n"


def paper_highway_xodr():
    """One road along +x with its reference line on the left edge (y = 15): lanes -1 (the
    leftmost, lanelets 3xx) to -3 (the rightmost, 1xx), 5 m, in ten 100 m lane sections."""
    w, seg, n_seg = 5.0, 100.0, 10
    sections = []
    for j in range(n_seg):
        right = [(-k, w, 130, -k if j > 0 else None, -k if j < n_seg - 1 else None)
                 for k in (1, 2, 3)]
        sections.append((j * seg, [], right))
    road = XRoad(1, [(0.0, 3 * w, 0.0, n_seg * seg, 0.0)], sections)
    return xodr_text("paper_highway", [road], [])


def paper_curved_xodr():
    """Scenario 4's road: one road whose reference line is the left edge, (0, 15) along +x for
    60 m, then an arc curving left on a radius of 500 - 15 = 485 m for 1455 m (the right
    edge's 1500 m on 500 m); lanes -1 (the leftmost, lanelets 3xx) to -3 (the rightmost, 1xx),
    5 m; lane sections where the lanelets of paper_curved break (the right edge's 0, 60, 160,
    ..., 1560 m)."""
    w, straight_len, r, arc_len = 5.0, 60.0, 500.0, 1500.0
    r_ref = r - 3 * w
    scale = r_ref / r
    starts = [0.0, straight_len] + [straight_len + 100.0 * k * scale for k in range(1, 15)]
    sections = []
    for j, s0 in enumerate(starts):
        right = [(-k, w, 130, -k if j > 0 else None, -k if j < len(starts) - 1 else None)
                 for k in (1, 2, 3)]
        sections.append((s0, [], right))
    road = XRoad(1, [(0.0, 3 * w, 0.0, straight_len, 0.0),
                     (straight_len, 3 * w, 0.0, arc_len * scale, 1.0 / r_ref)], sections)
    return xodr_text("paper_curved", [road], [])


def motorway_ramps_xodr():
    """The motorway of motorway_ramps. Every reference line is an arc concentric with the
    motorway's (centre (0, R)), so that lane borders are offsets t of it as the lanelets'
    bounds are offsets d of the right edge: a reference line at d runs on radius R - d and
    its station is the right edge's times (R - d) / R.

    Roads 1 (0-600 m), 10 (600-700 m) and 2 (700-900 m): reference line the left edge of
    lane 4 (d = 15), lanes -1 (lane 4, 5xx) to -4 (lane 1, 2xx), a lane section at each
    break of the lanelets. On road 1's first section the on-ramp 101 is lane -6 (onRamp),
    held off lane 1 by lane -5, a restricted gore area whose width 12 (1 - s / 100)^2 is the
    ramp's shift; on the next three sections lane -5 is the acceleration lane 102-104
    (entry), which links to nothing at 350 m. Junction 100 at 600 m: road 1 into connecting
    roads 10 (the motorway, lanes -1 to -4) and 11 (the exit 601, from lane -4), whose
    reference line is lane 1's left edge (d = 3.75) and whose laneOffset is the exit's shift,
    -7.5 ((s - 600) / 200)^2; road 4 (602, 800-900 m) goes on from it with shift 7.5 +
    0.075 (s - 800). Road 3 (900-1200 m) follows road 2 on the same reference line with a
    laneOffset of -3.75: lanes -1 to -3 are lanes 3 to 1, and road 2's lane -1 (lane 4, 510)
    links to nothing (the lane drop)."""
    R, W = R_MOTORWAY, W_MOTORWAY
    d_ref, d_exit = 4 * W, W
    k = (R - d_ref) / R  # reference-line metres per metre of the right edge
    k_exit = (R - d_exit) / R

    def ref(s0, s1, d):
        x, y = on_curve(s0, d)
        return [(x, y, s0 / R, (s1 - s0) * (R - d) / R, 1.0 / (R - d))]

    def motorway(s0, s1, lanes, into=None, onto=None, extra=lambda j: []):
        """Sections at the breaks in [s0, s1), lanes -1 to -lanes (then extra(j)'s), linked
        lane by lane between them; into(n) / onto(n): the lane of the road before / after
        that lane -n links to (None: not linked, as at a junction)."""
        breaks = [s for s in STATIONS if s0 <= s < s1]
        sections = []
        for j, s in enumerate(breaks):
            lanes_ = []
            for n in range(1, lanes + 1):
                pred = n if j > 0 else into and into(n)
                succ = n if j < len(breaks) - 1 else onto and onto(n)
                lanes_.append((-n, W, 120, -pred if pred else None, -succ if succ else None))
            sections.append(((s - s0) * k, [], lanes_ + extra(j)))
        return sections

    def ramp(j):
        if j == 0:
            gore = [(0.0, 12.0, -0.24 / k, 0.0012 / k ** 2, 0.0)]
            return [(-5, gore, None, None, None, "restricted"), (-6, W, 80, None, -5, "onRamp")]
        if j <= 3:
            return [(-5, W, 80, -6 if j == 1 else -5, -5 if j < 3 else None, "entry")]
        return []

    roads = [
        XRoad(1, ref(0, 600, d_ref), motorway(0, 600, 4, extra=ramp),
              succ=("junction", 100, None)),
        XRoad(2, ref(700, 900, d_ref), motorway(700, 900, 4, onto=lambda n: n - 1),
              pred=("junction", 100, None), succ=("road", 3, "start")),
        XRoad(3, ref(900, 1200, d_ref), motorway(900, 1200, 3, into=lambda n: n + 1),
              pred=("road", 2, "end"), offsets=[(0.0, -W, 0.0, 0.0, 0.0)]),
        XRoad(4, ref(800, 900, d_exit), [(0.0, [], [(-1, W, 80, None, None, "offRamp")])],
              pred=("junction", 100, None),
              offsets=[(0.0, -7.5, -0.075 / k_exit, 0.0, 0.0)]),
        XRoad(10, ref(600, 700, d_ref), motorway(600, 700, 4, into=lambda n: n, onto=lambda n: n),
              junction="100", pred=("road", 1, "end"), succ=("road", 2, "start")),
        XRoad(11, ref(600, 800, d_exit), [(0.0, [], [(-1, W, 80, -4, -1, "offRamp")])],
              junction="100", pred=("road", 1, "end"), succ=("road", 4, "start"),
              offsets=[(0.0, 0.0, 0.0, -7.5 / (200.0 * k_exit) ** 2, 0.0)]),
    ]
    junction = (100, [
        (1, 10, "start", [(-n, -n) for n in range(1, 5)]),
        (1, 11, "start", [(-4, -1)]),
    ])
    return xodr_text("motorway_ramps", roads, [junction])


def t_junction_xodr():
    """The T-junction: arms 1 (west), 2 (east) and 3 (south, the side road, with a stop sign
    at its end), each one lane each way about its reference line; junction 100 of connecting
    roads 10 (straight on, both ways), 11 (31 right into 13 and 21 left into 32) and 12 (31
    left into 23 and 11 right into 32), whose reference lines are the bounds the two turns
    share."""
    w, far, j = 3.5, 60.0, 10.0
    h = math.pi / 2
    both = lambda speed, pred_l, succ_l, pred_r, succ_r: (
        [(1, w, speed, pred_l, succ_l)], [(-1, w, speed, pred_r, succ_r)])
    arm_w = XRoad(1, [(-far, 0.0, 0.0, far - j, 0.0)],
                  [(0.0,) + both(50, None, None, None, None)],
                  succ=("junction", 100, None))
    arm_e = XRoad(2, [(j, 0.0, 0.0, far - j, 0.0)],
                  [(0.0,) + both(50, None, None, None, None)],
                  pred=("junction", 100, None))
    arm_s = XRoad(3, [(0.0, -far, h, far - j, 0.0)],
                  [(0.0,) + both(30, None, None, None, None)],
                  succ=("junction", 100, None),
                  signals=[(901, far - j, -(w + 1.0), "206", "+", -1)])
    straight_on = XRoad(10, [(-j, 0.0, 0.0, 2 * j, 0.0)],
                        [(0.0,) + both(50, 1, 1, -1, -1)], junction="100",
                        pred=("road", 1, "end"), succ=("road", 2, "start"))
    quarter = j * h
    # Two-way connecting roads along the turns' shared bounds: 11 carries 41 (lane -1) and
    # 43 (lane 1, against its reference line), 12 carries 42 (lane -1) and 44 (lane 1).
    turn = lambda rid, hdg_k, succ, succ_r, succ_l: XRoad(
        rid, [(0.0, -j, h, quarter, hdg_k)], [(0.0,) + both(30, 1, succ_l, -1, succ_r)],
        junction="100", pred=("road", 3, "end"), succ=succ)
    roads = [
        arm_w, arm_e, arm_s, straight_on,
        turn(11, -1 / j, ("road", 2, "start"), -1, 1),
        turn(12, 1 / j, ("road", 1, "end"), 1, -1),
    ]
    junction = (100, [
        (1, 10, "start", [(-1, -1)]),
        (2, 10, "end", [(1, 1)]),
        (3, 11, "start", [(-1, -1)]),
        (2, 11, "end", [(1, 1)]),
        (3, 12, "start", [(-1, -1)]),
        (1, 12, "end", [(-1, 1)]),
    ])
    return xodr_text("t_junction", roads, [junction])


# --- four_arm --------------------------------------------------------------------------

def four_arm():
    """A 4-arm junction without signs, two 3.5 m lanes each way on every arm."""
    m = Map("four_arm", ["urban", "intersection", "turn_left", "turn_right"],
            "A 4-arm junction without signs or lights (right before left), centred at the "
            "origin; every arm has two 3.5 m lanes each way and runs from 14.25 m to 60 m from "
            "the centre. Arms k = 1 (south), 2 (east), 3 (north), 4 (west), each the south arm "
            "turned by (k - 1) quarter turns: 100 k + 1 / + 2 the outer / inner incoming "
            "lane, + 3 / + 4 the outer / inner outgoing lane; in the junction 100 k + 11 / + 12 "
            "straight on from the outer / inner lane, + 21 the left turn (inner lane to "
            "inner lane, radius 13 m with 3 m straight at either end), + 22 the right turn "
            "(outer to outer, radius 9 m). 50 km/h on the arms, 30 km/h in the junction.")
    w, far, jb = 3.5, 60.0, 14.25
    h = math.pi / 2

    def turned(points, k):
        c, s_ = [(1, 0), (0, 1), (-1, 0), (0, -1)][k]
        return [(c * x - s_ * y, s_ * x + c * y) for x, y in points]

    def chain(*parts):
        out = []
        for p in parts:
            out.extend(p if not out else p[1:])
        return out

    for k in range(4):
        base = 100 * (k + 1)
        arm = lambda lid, left, right, speed, kind="road", cr="urban": m.add(
            Lanelet(lid, turned(left, k), turned(right, k), kind, speed,
                    left_marking="dashed", right_marking="solid", cr_type=cr))
        # Incoming (northbound on the south arm), outer then inner.
        arm(base + 1, straight((w, -far), (w, -jb), 5), straight((2 * w, -far), (2 * w, -jb), 5), 50)
        arm(base + 2, straight((0, -far), (0, -jb), 5), straight((w, -far), (w, -jb), 5), 50)
        # Outgoing (southbound), outer then inner.
        arm(base + 3, straight((-w, -jb), (-w, -far), 5), straight((-2 * w, -jb), (-2 * w, -far), 5), 50)
        arm(base + 4, straight((0, -jb), (0, -far), 5), straight((-w, -jb), (-w, -far), 5), 50)
        cr = "intersection"
        arm(base + 11, straight((w, -jb), (w, jb), 10), straight((2 * w, -jb), (2 * w, jb), 10), 30, cr=cr)
        arm(base + 12, straight((0, -jb), (0, jb), 10), straight((w, -jb), (w, jb), 10), 30, cr=cr)
        # Left turn: 3 m straight, a quarter circle of radius 13 m about (-11.25, -11.25), 3 m.
        c = -jb + 3.0
        arm(base + 21,
            chain(straight((0, -jb), (0, c)), arc(c, c, -c, 0, h), straight((c, 0), (-jb, 0))),
            chain(straight((w, -jb), (w, c)), arc(c, c, w - c, 0, h), straight((c, w), (-jb, w))),
            30, cr=cr)
        # Right turn: a quarter circle of radius 9 m about (14.25, -14.25).
        arm(base + 22, arc(jb, -jb, jb - w, math.pi, h), arc(jb, -jb, jb - 2 * w, math.pi, h),
            30, cr=cr)
    m.intersections.append([
        ([100 * (k + 1) + 1, 100 * (k + 1) + 2], [100 * (k + 1) + 22],
         [100 * (k + 1) + 11, 100 * (k + 1) + 12], [100 * (k + 1) + 21])
        for k in range(4)
    ])
    return m


# --- roundabout --------------------------------------------------------------------------

def bezier_controls(p0, d0, p1, d1):
    """The inner control points of `bezier`'s cubic: 0.45 and 0.2 of the chord along the
    tangents."""
    dist = math.hypot(p1[0] - p0[0], p1[1] - p0[1])
    k0, k1 = 0.45 * dist, 0.2 * dist
    c0 = (p0[0] + k0 * d0[0], p0[1] + k0 * d0[1])
    c1 = (p1[0] - k1 * d1[0], p1[1] - k1 * d1[1])
    return c0, c1


def bezier(p0, d0, p1, d1, n=16):
    """A cubic from p0 leaving along unit d0 to p1 arriving along unit d1, n pieces; the
    control points 0.45 and 0.2 of the chord along the tangents keep the turn near p1."""
    c0, c1 = bezier_controls(p0, d0, p1, d1)
    out = []
    for i in range(n + 1):
        t = i / n
        a, b, c, d = (1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t * t * (1 - t), t ** 3
        out.append((a * p0[0] + b * c0[0] + c * c1[0] + d * p1[0],
                    a * p0[1] + b * c0[1] + c * c1[1] + d * p1[1]))
    return out


def roundabout():
    """A single-lane roundabout: the ring (inner radius 12 m, outer 16 m) runs
    counter-clockwise; four arms, one 3.5 m lane each way, give way to it."""
    m = Map("roundabout", ["urban", "roundabout"],
            "A single-lane roundabout centred at the origin: the ring between radii 12 and 16 m "
            "runs counter-clockwise; arms k = 1 (south), 2 (east), 3 (north), 4 (west), one "
            "3.5 m lane each way from 30 m to 70 m from the centre. On arm k: 100 k + 1 "
            "incoming, + 2 outgoing, + 3 the entry onto the ring (30 degrees past the arm), "
            "+ 4 the exit off it (30 degrees before the arm); the ring lanelet + 5 runs past "
            "the arm (from its exit to its entry), + 6 on to the next arm's exit. Entries give "
            "way to the ring (a give-way sign and line at the entry). 30 km/h.")
    w, r_in, r_out, r0, far = 3.5, 12.0, 16.0, 30.0, 70.0
    off = math.radians(30.0)

    def turned(points, k):
        c, s_ = [(1, 0), (0, 1), (-1, 0), (0, -1)][k]
        return [(c * x - s_ * y, s_ * x + c * y) for x, y in points]

    def ring(r, a0, a1):
        return arc(0.0, 0.0, r, a0, a1, 12)

    def on(r, a):
        return (r * math.cos(a), r * math.sin(a))

    def tangent(a):
        return (-math.sin(a), math.cos(a))

    south = -math.pi / 2
    entry, exit_ = south + off, south - off
    for k in range(4):
        base = 100 * (k + 1)
        add = lambda lid, left, right, kind="road": m.add(Lanelet(
            lid, turned(left, k), turned(right, k), kind, 30, left_marking="dashed",
            right_marking="solid", cr_type="urban"))
        add(base + 1, straight((0, -far), (0, -r0), 4), straight((w, -far), (w, -r0), 4))
        add(base + 2, straight((0, -r0), (0, -far), 4), straight((-w, -r0), (-w, -far), 4))
        north = (0.0, 1.0)
        entering = add(base + 3, bezier((0, -r0), north, on(r_in, entry), tangent(entry)),
                       bezier((w, -r0), north, on(r_out, entry), tangent(entry)))
        south_dir = (0.0, -1.0)
        add(base + 4, bezier(on(r_in, exit_), tangent(exit_), (0, -r0), south_dir),
            bezier(on(r_out, exit_), tangent(exit_), (-w, -r0), south_dir))
        add(base + 5, ring(r_in, exit_, entry), ring(r_out, exit_, entry))
        add(base + 6, ring(r_in, entry, exit_ + math.pi / 2), ring(r_out, entry, exit_ + math.pi / 2))
        line = turned([(0.0, -r0), (w, -r0)], k)
        entering.stop_line = (line[0], line[1])
        m.right_of_way.append({"id": 9001 + k, "right_of_way": [base + 5], "yield": [base + 3],
                               "stop_line": (line[0], line[1]),
                               "sign_pos": turned([(w + 1.0, -r0 - 1.0)], k)[0],
                               "sign": "de205"})
    return m


# --- four_arm and roundabout in OpenDRIVE ------------------------------------------------

def xturned(x, y, hdg, k):
    """Point (x, y) and heading hdg of the south arm's frame turned by k quarter turns, as
    the lanelet maps' `turned` turns their points (heading wrapped to (-pi, pi])."""
    c, s_ = [(1, 0), (0, 1), (-1, 0), (0, -1)][k]
    h = hdg + k * math.pi / 2
    return (c * x - s_ * y, s_ * x + c * y, math.atan2(math.sin(h), math.cos(h)))


def four_arm_xodr():
    """The unsigned 4-arm junction: arms 1 (south) to 4 (west), each a road from the far end
    to 14.25 m from the centre along its reference line (the centre line of the arm, lanes
    -1 / -2 the inner / outer incoming lane, 1 / 2 the inner / outer outgoing lane, 3.5 m);
    junction 100 of connecting roads 10 (south-north) and 11 (east-west) straight on, four
    lanes like the arms, 21-24 the left turns of arms 1-4 (3 m line, arc of radius 11.25 m,
    3 m line: the turn's left bound) and 31-34 their right turns (an arc of radius 10.75 m,
    the turn's left bound), one lane each. No signals: right before left."""
    w, far, jb = 3.5, 60.0, 14.25
    h = math.pi / 2
    c = -jb + 3.0
    two = lambda speed, links: (
        [(2, w, speed) + links[2], (1, w, speed) + links[1]],
        [(-1, w, speed) + links[-1], (-2, w, speed) + links[-2]])
    unlinked = {lane: (None, None) for lane in (1, 2, -1, -2)}
    roads, connections = [], []
    for k in range(4):
        arm = k + 1
        x, y, hdg = xturned(0.0, -far, h, k)
        roads.append(XRoad(arm, [(x, y, hdg, far - jb, 0.0)], [(0.0,) + two(50, unlinked)],
                           succ=("junction", 100, None)))
    for k in range(2):
        x, y, hdg = xturned(0.0, -jb, h, k)
        # Lane -n from arm k + 1's lane -n into arm k + 3's lane n, lane n the other way.
        links = {n: (n, -n) for n in (1, 2, -1, -2)}
        roads.append(XRoad(10 + k, [(x, y, hdg, 2 * jb, 0.0)], [(0.0,) + two(30, links)],
                           junction="100", pred=("road", k + 1, "end"),
                           succ=("road", k + 3, "end")))
    for k in range(4):
        arm, left_arm, right_arm = k + 1, (k + 3) % 4 + 1, (k + 1) % 4 + 1
        r_left = -c
        parts = [(0.0, -jb, h, 3.0, 0.0), (0.0, c, h, r_left * h, 1.0 / r_left),
                 (c, 0.0, math.pi, 3.0, 0.0)]
        geometry = [xturned(px, py, ph, k) + (length, kk) for (px, py, ph, length, kk) in parts]
        roads.append(XRoad(21 + k, geometry, [(0.0, [], [(-1, w, 30, -1, 1)])],
                           junction="100", pred=("road", arm, "end"),
                           succ=("road", left_arm, "end")))
        r_right = jb - w
        x, y, hdg = xturned(w, -jb, h, k)
        roads.append(XRoad(31 + k, [(x, y, hdg, r_right * h, -1.0 / r_right)],
                           [(0.0, [], [(-1, w, 30, -2, 2)])], junction="100",
                           pred=("road", arm, "end"), succ=("road", right_arm, "end")))
        straight_on = (10 + k % 2, "start" if k < 2 else "end",
                       [(-1, -1), (-2, -2)] if k < 2 else [(-1, 1), (-2, 2)])
        connections += [(arm,) + straight_on, (arm, 21 + k, "start", [(-1, -1)]),
                        (arm, 31 + k, "start", [(-2, -1)])]
    roads.sort(key=lambda r: r.id)
    return xodr_text("four_arm", roads, [(100, connections)])


def cubic_points(p0, c0, c1, p1):
    """The power-basis coefficients of the cubic Bezier p0, c0, c1, p1 per axis."""
    return [(a, 3 * (b - a), 3 * (a - 2 * b + c), d - a + 3 * (b - c))
            for a, b, c, d in zip(p0, c0, c1, p1)]


def cubic_eval(coef, t):
    return tuple(a + t * (b + t * (c + t * d)) for a, b, c, d in coef)


def cubic_slope(coef, t):
    return tuple(b + t * (2 * c + t * 3 * d) for a, b, c, d in coef)


def cubic_length(coef, panels=64):
    """Arc length of a cubic curve, 5-point Gauss-Legendre on equal panels of t."""
    xs = [0.0, -0.5384693101056831, 0.5384693101056831, -0.906179845938664, 0.906179845938664]
    ws = [0.5688888888888889, 0.4786286704993665, 0.4786286704993665, 0.2369268850561891,
          0.2369268850561891]
    total = 0.0
    for i in range(panels):
        mid, half = (i + 0.5) / panels, 0.5 / panels
        for x, wt in zip(xs, ws):
            du, dv = cubic_slope(coef, mid + half * x)
            total += half * wt * math.hypot(du, dv)
    return total


def bezier_lane(p0, d0, p1, d1, q0, e0, q1, e1, pieces=16):
    """A lane whose left bound is `bezier(p0, d0, p1, d1)` and right bound `bezier(q0, e0, q1,
    e1)`: the left bound as a paramPoly3 reference line (x, y, hdg, length, shape) and the
    width records that put the lane's right border on the right bound. paramPoly3's
    parameter is the station over the length (p = s / length, as OpenDRIVE defines it and
    the reader evaluates it); the width at a station is the distance along the reference
    line's normal there to the right bound, fitted piecewise by cubic Hermite records."""
    left = cubic_points(p0, *bezier_controls(p0, d0, p1, d1), p1)
    right = cubic_points(q0, *bezier_controls(q0, e0, q1, e1), q1)
    length = cubic_length(left)
    hdg = math.atan2(d0[1], d0[0])
    ch, sh = math.cos(hdg), math.sin(hdg)
    u = tuple(cx * ch + cy * sh for cx, cy in zip(left[0], left[1]))
    v = tuple(-cx * sh + cy * ch for cx, cy in zip(left[0], left[1]))
    u = (0.0,) + u[1:]
    v = (0.0,) + v[1:]

    def width(s):
        t = min(max(s / length, 0.0), 1.0)
        px, py = cubic_eval(left, t)
        tx, ty = cubic_slope(left, t)
        n = math.hypot(tx, ty)
        tx, ty = tx / n, ty / n
        # The point of the right bound on the normal: (q(r) - p) . tangent = 0, by bisection
        # over the whole bound (the function rises along it).
        def f(r):
            qx, qy = cubic_eval(right, r)
            return (qx - px) * tx + (qy - py) * ty

        lo, hi = 0.0, 1.0
        if f(lo) >= 0.0:
            hi = lo
        elif f(hi) <= 0.0:
            lo = hi
        for _ in range(80):
            if hi - lo < 1e-15:
                break
            mid = 0.5 * (lo + hi)
            if f(mid) < 0.0:
                lo = mid
            else:
                hi = mid
        qx, qy = cubic_eval(right, 0.5 * (lo + hi))
        return (qx - px) * ty - (qy - py) * tx

    def slope(s):
        e = 1e-4 * length
        a, b = max(s - e, 0.0), min(s + e, length)
        return (width(b) - width(a)) / (b - a)

    records = []
    for i in range(pieces):
        s0, s1 = length * i / pieces, length * (i + 1) / pieces
        span = s1 - s0
        w0, w1, m0, m1 = width(s0), width(s1), slope(s0), slope(s1)
        records.append((s0, w0, m0, (3 * (w1 - w0) / span - 2 * m0 - m1) / span,
                        (m0 + m1 - 2 * (w1 - w0) / span) / (span * span)))
    return (p0[0], p0[1], hdg, length, ("paramPoly3", u, v)), records


def roundabout_xodr():
    """The single-lane roundabout: arms 1 (south) to 4 (west), roads from the far end to 30 m
    from the centre with their reference lines on the arms' centre lines (lane -1 incoming,
    1 outgoing, 3.5 m); ring roads 11-14 (from arm k's entry to arm k + 1's exit, the ring
    lanelets 100 k + 6) outside the junctions, reference line on the inner circle (radius 12
    m, counter-clockwise), lane -1 of 4 m; junctions 101-104, one per arm, of connecting
    roads 21-24 (the entries, 100 k + 3), 31-34 (the exits, + 4) and 41-44 (the ring past the
    arm, + 5). Entries and exits are paramPoly3s, the lanelets' left bounds, with widths
    fitted to their right bounds. Entries give way to the ring: a give-way signal (205) at
    the start of each entry with its stop line there, and a priority-road signal (306) on
    the ring past the arm, as the CommonRoad file's signs."""
    w, r_in, r_out, r0, far = 3.5, 12.0, 16.0, 30.0, 70.0
    off = math.radians(30.0)
    h = math.pi / 2
    south = -math.pi / 2
    entry, exit_ = south + off, south - off

    def on(r, a):
        return (r * math.cos(a), r * math.sin(a))

    def tangent(a):
        return (-math.sin(a), math.cos(a))

    def turned_point(p, k):
        x, y, _ = xturned(p[0], p[1], 0.0, k)
        return (x, y)

    def turned_dir(d, k):
        c, s_ = [(1, 0), (0, 1), (-1, 0), (0, -1)][k]
        return (c * d[0] - s_ * d[1], s_ * d[0] + c * d[1])

    def ring(a0, a1, k):
        x, y, hdg = xturned(r_in * math.cos(a0), r_in * math.sin(a0), a0 + h, k)
        return [(x, y, hdg, r_in * (a1 - a0), 1.0 / r_in)]

    roads, junctions = [], []
    for k in range(4):
        arm, prev = k + 1, (k + 3) % 4 + 1
        j, j_next = 101 + k, 101 + (k + 1) % 4
        x, y, hdg = xturned(0.0, -far, h, k)
        roads.append(XRoad(arm, [(x, y, hdg, far - r0, 0.0)],
                           [(0.0, [(1, w, 30, None, None)], [(-1, w, 30, None, None)])],
                           succ=("junction", j, None)))
        roads.append(XRoad(10 + arm, ring(entry, exit_ + h, k),
                           [(0.0, [], [(-1, r_out - r_in, 30, None, None)])],
                           pred=("junction", j, None), succ=("junction", j_next, None)))
        north, south_dir = (0.0, 1.0), (0.0, -1.0)
        tp, td = lambda p: turned_point(p, k), lambda d: turned_dir(d, k)
        geometry, widths = bezier_lane(
            tp((0.0, -r0)), td(north), tp(on(r_in, entry)), td(tangent(entry)),
            tp((w, -r0)), td(north), tp(on(r_out, entry)), td(tangent(entry)))
        roads.append(XRoad(20 + arm, [geometry], [(0.0, [], [(-1, widths, 30, -1, -1)])],
                           junction=str(j), pred=("road", arm, "end"),
                           succ=("road", 10 + arm, "start"),
                           signals=[(901 + 2 * k, 0.0, -(w + 1.0), "205", "+", -1)]))
        geometry, widths = bezier_lane(
            tp(on(r_in, exit_)), td(tangent(exit_)), tp((0.0, -r0)), td(south_dir),
            tp(on(r_out, exit_)), td(tangent(exit_)), tp((-w, -r0)), td(south_dir))
        roads.append(XRoad(30 + arm, [geometry], [(0.0, [], [(-1, widths, 30, -1, 1)])],
                           junction=str(j), pred=("road", 10 + prev, "end"),
                           succ=("road", arm, "end")))
        roads.append(XRoad(40 + arm, ring(exit_, entry, k),
                           [(0.0, [], [(-1, r_out - r_in, 30, -1, -1)])], junction=str(j),
                           pred=("road", 10 + prev, "end"), succ=("road", 10 + arm, "start"),
                           signals=[(902 + 2 * k, 0.0, -(r_out - r_in + 1.0), "306", "+", -1)]))
        junctions.append((j, [(arm, 20 + arm, "start", [(-1, -1)]),
                              (10 + prev, 30 + arm, "start", [(-1, -1)]),
                              (10 + prev, 40 + arm, "start", [(-1, -1)])]))
    roads.sort(key=lambda r: r.id)
    return xodr_text("roundabout", roads, junctions)


# --- writers -----------------------------------------------------------------------------

def fmt(v):
    s = "%.4f" % v
    return "0.0000" if s == "-0.0000" else s


def write_lanelet2(m, path):
    nodes = {}  # key -> id
    node_order = []
    ways = {}  # tuple of node ids -> way id
    way_order = []  # (id, node ids, tags)
    next_node, next_way = [1], [10001]

    def node(p):
        k = (round(p[0], 3), round(p[1], 3))
        if k not in nodes:
            nodes[k] = next_node[0]
            node_order.append((next_node[0], p))
            next_node[0] += 1
        return nodes[k]

    def way(points, tags):
        ids = tuple(node(p) for p in points)
        if ids in ways:
            return ways[ids]
        if ids[::-1] in ways:
            return ways[ids[::-1]]
        ways[ids] = next_way[0]
        way_order.append((next_way[0], ids, tags))
        next_way[0] += 1
        return ways[ids]

    def bound_tags(marking):
        if marking == "no_marking":
            return [("type", "virtual")]
        return [("type", "line_thin"), ("subtype", marking)]

    relations = []
    regs_of = {}
    regs = []
    for r in m.right_of_way:
        stop = way(list(r["stop_line"]), [("type", "stop_line")])
        sx, sy = r["sign_pos"]
        sign = way([(sx, sy), (sx + 0.6, sy)], [("type", "traffic_sign"), ("subtype", r["sign"])])
        members = [("way", stop, "ref_line"), ("way", sign, "refers")]
        members += [("relation", lid, "right_of_way") for lid in r["right_of_way"]]
        members += [("relation", lid, "yield") for lid in r["yield"]]
        regs.append((r["id"], members, [("subtype", "right_of_way"),
                                        ("type", "regulatory_element")]))
        for lid in r["right_of_way"] + r["yield"]:
            regs_of.setdefault(lid, []).append(r["id"])
    for r in m.all_way_stop:
        members = []
        for lid, line, (sx, sy) in zip(r["yield"], r["stop_lines"], r["sign_pos"]):
            stop = way(list(line), [("type", "stop_line")])
            sign = way([(sx, sy), (sx + 0.6, sy)],
                       [("type", "traffic_sign"), ("subtype", r["sign"])])
            members += [("relation", lid, "yield"), ("way", stop, "ref_line"),
                        ("way", sign, "refers")]
        regs.append((r["id"], members, [("subtype", "all_way_stop"),
                                        ("type", "regulatory_element")]))
        for lid in r["yield"]:
            regs_of.setdefault(lid, []).append(r["id"])
    for ll in m.lanelets:
        left = way(ll.left, bound_tags(ll.left_marking))
        right = way(ll.right, bound_tags(ll.right_marking))
        members = [("way", left, "left"), ("way", right, "right")]
        members += [("relation", rid, "regulatory_element") for rid in regs_of.get(ll.id, [])]
        speed = ("%d" % ll.speed_kmh) if m.name == "paper_highway" else ("%d km/h" % ll.speed_kmh)
        tags = [("location", "urban" if ll.kind == "road" else "nonurban"),
                ("one_way", "yes"), ("participant:vehicle", "yes"),
                ("speed_limit", speed), ("subtype", ll.kind), ("type", "lanelet")]
        relations.append((ll.id, members, tags))

    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           '<osm version="0.6" generator="pgame scripts/gen_maps.py">']
    for nid, p in node_order:
        lat, lon = latlon(*p)
        out.append('  <node id="%d" lat="%.11f" lon="%.11f">' % (nid, lat, lon))
        out.append('    <tag k="local_x" v="%s"/>' % fmt(p[0]))
        out.append('    <tag k="local_y" v="%s"/>' % fmt(p[1]))
        out.append('    <tag k="ele" v="0.0000"/>')
        out.append('  </node>')
    for wid, ids, tags in way_order:
        out.append('  <way id="%d">' % wid)
        out += ['    <nd ref="%d"/>' % i for i in ids]
        out += ['    <tag k="%s" v="%s"/>' % kv for kv in tags]
        out.append('  </way>')
    for rid, members, tags in relations + regs:
        out.append('  <relation id="%d">' % rid)
        out += ['    <member type="%s" ref="%d" role="%s"/>' % mem for mem in members]
        out += ['    <tag k="%s" v="%s"/>' % kv for kv in tags]
        out.append('  </relation>')
    out.append('</osm>')
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write("\n".join(out) + "\n")


def write_commonroad(m, path):
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           '<commonRoad timeStepSize="0.1" commonRoadVersion="2020a" author="pgame" '
           'affiliation="pgame" source="pgame scripts/gen_maps.py" benchmarkID="ZAM_%s-1_1_T-1" '
           'date="2024-01-01">' % "".join(p.capitalize() for p in m.name.split("_")),
           '  <location>', '    <geoNameId>-999</geoNameId>',
           '    <gpsLatitude>999</gpsLatitude>', '    <gpsLongitude>999</gpsLongitude>',
           '  </location>', '  <scenarioTags>']
    out += ['    <%s/>' % t for t in m.tags]
    out.append('  </scenarioTags>')
    # One speed-limit sign per speed, ids from 801; stop and priority signs from 901.
    speeds = sorted({ll.speed_kmh for ll in m.lanelets})
    speed_sign = {v: 801 + k for k, v in enumerate(speeds)}
    stop_sign, priority_sign = {}, {}
    signs = []
    for k, r in enumerate(m.right_of_way):
        sid = 901 + 2 * k
        for lid in r["yield"]:
            stop_sign[lid] = sid
        for lid in r["right_of_way"]:
            priority_sign[lid] = sid + 1
        signs.append((sid, r["sign"][2:] if r["sign"].startswith("de") else r["sign"], None,
                      r["sign_pos"]))
        signs.append((sid + 1, "306", None, None))
    first_of_speed = {}
    for ll in m.lanelets:
        first_of_speed.setdefault(ll.speed_kmh, ll.left[0])

    def points(pts, indent):
        res = []
        for x, y in pts:
            res += [indent + '<point>', indent + '  <x>%s</x>' % fmt(x),
                    indent + '  <y>%s</y>' % fmt(y), indent + '</point>']
        return res

    for ll in m.lanelets:
        out.append('  <lanelet id="%d">' % ll.id)
        for side, pts, mark in (("leftBound", ll.left, ll.left_marking),
                                ("rightBound", ll.right, ll.right_marking)):
            out.append('    <%s>' % side)
            out += points(pts, "      ")
            out.append('      <lineMarking>%s</lineMarking>' % mark)
            out.append('    </%s>' % side)
        out += ['    <predecessor ref="%d"/>' % i for i in ll.pred]
        out += ['    <successor ref="%d"/>' % i for i in ll.succ]
        for side, adj in (("adjacentLeft", ll.adj_left), ("adjacentRight", ll.adj_right)):
            if adj:
                out.append('    <%s ref="%d" drivingDir="%s"/>'
                           % (side, adj[0], "same" if adj[1] else "opposite"))
        if ll.stop_line:
            out.append('    <stopLine>')
            out += points(ll.stop_line, "      ")
            out.append('      <lineMarking>solid</lineMarking>')
            if ll.id in stop_sign:
                out.append('      <trafficSignRef ref="%d"/>' % stop_sign[ll.id])
            out.append('    </stopLine>')
        out.append('    <laneletType>%s</laneletType>' % ll.cr_type)
        out.append('    <userOneWay>vehicle</userOneWay>')
        out.append('    <trafficSignRef ref="%d"/>' % speed_sign[ll.speed_kmh])
        for table in (stop_sign, priority_sign):
            if ll.id in table:
                out.append('    <trafficSignRef ref="%d"/>' % table[ll.id])
        out.append('  </lanelet>')
    for v in speeds:
        signs.insert(0, (speed_sign[v], "274", v / 3.6, first_of_speed[v]))
    for sid, code, value, pos in sorted(signs):
        out.append('  <trafficSign id="%d">' % sid)
        out.append('    <trafficSignElement>')
        out.append('      <trafficSignID>%s</trafficSignID>' % code)
        if value is not None:
            out.append('      <additionalValue>%.4f</additionalValue>' % value)
        out.append('    </trafficSignElement>')
        if pos is not None:
            out.append('    <position>')
            out += points([pos], "      ")
            out.append('    </position>')
        out.append('    <virtual>%s</virtual>' % ("false" if code == "206" else "true"))
        out.append('  </trafficSign>')
    for k, incomings in enumerate(m.intersections):
        iid = 950 + 10 * k
        out.append('  <intersection id="%d">' % iid)
        for n, (inc, right, straight_, left) in enumerate(incomings):
            out.append('    <incoming id="%d">' % (iid + 1 + n))
            out += ['      <incomingLanelet ref="%d"/>' % i for i in inc]
            out += ['      <successorsRight ref="%d"/>' % i for i in right]
            out += ['      <successorsStraight ref="%d"/>' % i for i in straight_]
            out += ['      <successorsLeft ref="%d"/>' % i for i in left]
            out.append('    </incoming>')
        out.append('  </intersection>')
    out.append('</commonRoad>')
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write("\n".join(out) + "\n")


def main():
    out_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "params", "maps")
    os.makedirs(out_dir, exist_ok=True)
    for make in (paper_highway, paper_curved, motorway_ramps, t_junction, four_arm, roundabout,
                 paper_intersection):
        m = make()
        m.derive_topology()
        write_lanelet2(m, os.path.join(out_dir, m.name + ".osm"))
        # CommonRoad 2020a has no all-way stop sign: the paper's intersection is Lanelet2 only.
        if not m.all_way_stop:
            write_commonroad(m, os.path.join(out_dir, m.name + ".xml"))
        print("%s: %d lanelets" % (m.name, len(m.lanelets)))
    for name, make in (("paper_highway", paper_highway_xodr), ("paper_curved", paper_curved_xodr),
                       ("motorway_ramps", motorway_ramps_xodr), ("t_junction", t_junction_xodr),
                       ("four_arm", four_arm_xodr), ("roundabout", roundabout_xodr)):
        with open(os.path.join(out_dir, name + ".xodr"), "w") as f:
            f.write(make())
        print("%s.xodr" % name)


if __name__ == "__main__":
    main()
