"""The Foxglove JSON messages our recordings use, written and read the way the Java library does.

``foxglove.LaserScan`` carries ranges in metres with ``0`` for every reading without a distance (JSON
has no NaN), plus the extension object ``laser_range_scan`` with the exact reading states and the
scan fields the Foxglove schema lacks (see docs/mcap.md). ``foxglove.FrameTransform`` carries planar
poses (translation in m, rotation about +z as a quaternion).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field

LASER_SCAN = "foxglove.LaserScan"
FRAME_TRANSFORM = "foxglove.FrameTransform"
SCENE_UPDATE = "foxglove.SceneUpdate"
EXTENSION = "laser_range_scan"

# RangeState names, in the Java enum's order
RANGE_STATES = ("VALID", "NO_ECHO", "TOO_FAR", "TOO_CLOSE", "DAZZLED", "OVERFLOW", "LOW_SIGNAL", "INVALID")

_TIME = {"type": "object", "properties": {"sec": {"type": "integer", "minimum": 0},
                                          "nsec": {"type": "integer", "minimum": 0, "maximum": 999999999}}}
_VEC3 = {"type": "object", "properties": {k: {"type": "number"} for k in "xyz"}}
_QUAT = {"type": "object", "properties": {k: {"type": "number"} for k in "xyzw"}}

LASER_SCAN_SCHEMA = {
    "title": LASER_SCAN,
    "description": "A single scan from a planar laser range finder",
    "type": "object",
    "properties": {
        "timestamp": _TIME,
        "frame_id": {"type": "string"},
        "pose": {"type": "object", "properties": {"position": _VEC3, "orientation": _QUAT}},
        "start_angle": {"type": "number", "description": "bearing of the first reading, rad"},
        "end_angle": {"type": "number", "description": "bearing of the last reading, rad"},
        "ranges": {"type": "array", "items": {"type": "number"},
                   "description": "m, equally spaced in angle; 0 for readings without a distance"},
        "intensities": {"type": "array", "items": {"type": "number"}},
        EXTENSION: {
            "type": "object",
            "description": "extension: the LaserRangeScanData fields foxglove.LaserScan lacks",
            "properties": {
                "scan_counter": {"type": "integer"},
                "angle_step": {"type": "number"},
                "max_range_mm": {"type": "integer"},
                "time_increment_ns": {"type": "integer"},
                "interlace_offset_ns": {"type": "integer"},
                "range_states": {"type": "object", "additionalProperties": {
                    "type": "array", "items": {"type": "integer", "minimum": 0}}},
            },
        },
    },
    "required": ["timestamp", "frame_id", "pose", "start_angle", "end_angle", "ranges", "intensities"],
}

FRAME_TRANSFORM_SCHEMA = {
    "title": FRAME_TRANSFORM,
    "description": "Position and orientation of a child frame in a parent frame",
    "type": "object",
    "properties": {
        "timestamp": _TIME,
        "parent_frame_id": {"type": "string"},
        "child_frame_id": {"type": "string"},
        "translation": _VEC3,
        "rotation": _QUAT,
    },
    "required": ["timestamp", "parent_frame_id", "child_frame_id", "translation", "rotation"],
}

LASER_SCAN_CHANNEL_METADATA = {
    "invalid_range_value": "0",
    "range_states": EXTENSION + ".range_states: RangeState name -> reading indices; others VALID",
}


def schema_bytes(schema: dict) -> bytes:
    return json.dumps(schema, indent=1).encode("utf-8")


def _time(nanos: int) -> dict:
    if nanos < 0:
        raise ValueError(f"timestamps must be >= 0: {nanos}")
    return {"sec": nanos // 1_000_000_000, "nsec": nanos % 1_000_000_000}


def _nanos(t: dict) -> int:
    return int(t["sec"]) * 1_000_000_000 + int(t["nsec"])


@dataclass
class Scan:
    """One laser scan: ranges in mm (meaningful where ``states[i] == "VALID"``), angles in rad."""

    timestamp_ns: int
    start_angle: float
    angle_step: float
    ranges_mm: list[int]
    states: list[str]
    frame_id: str = "laser"
    scan_counter: int = 0
    max_range_mm: int = 8183
    time_increment_ns: int = 0
    interlace_offset_ns: int = 0

    def angle(self, i: int) -> float:
        return self.start_angle + i * self.angle_step

    def valid(self, i: int) -> bool:
        return self.states[i] == "VALID"


@dataclass
class Pose:
    """A planar pose: x, y in mm, heading in rad."""

    x_mm: float
    y_mm: float
    heading: float


@dataclass
class Transform:
    timestamp_ns: int
    parent: str
    child: str
    pose: Pose
    z_m: float = 0.0


def encode_scan(scan: Scan) -> bytes:
    n = len(scan.ranges_mm)
    if len(scan.states) != n:
        raise ValueError("states and ranges differ in length")
    by_state: dict[str, list[int]] = {}
    for i, s in enumerate(scan.states):
        if s not in RANGE_STATES:
            raise ValueError(f"unknown range state {s!r}")
        if s != "VALID":
            by_state.setdefault(s, []).append(i)
    msg = {
        "timestamp": _time(scan.timestamp_ns),
        "frame_id": scan.frame_id,
        "pose": {"position": {"x": 0, "y": 0, "z": 0}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}},
        "start_angle": scan.start_angle,
        "end_angle": scan.angle(n - 1) if n else scan.start_angle,
        "ranges": [r / 1000.0 if s == "VALID" else 0 for r, s in zip(scan.ranges_mm, scan.states)],
        "intensities": [],
        EXTENSION: {
            "scan_counter": scan.scan_counter,
            "angle_step": scan.angle_step,
            "max_range_mm": scan.max_range_mm,
            "time_increment_ns": scan.time_increment_ns,
            "interlace_offset_ns": scan.interlace_offset_ns,
            "range_states": {s: by_state[s] for s in RANGE_STATES if s in by_state},
        },
    }
    return json.dumps(msg, separators=(",", ":")).encode("utf-8")


def decode_scan(data: bytes) -> Scan:
    """Decodes a foxglove.LaserScan JSON message (ours with the extension, or another writer's)."""
    m = json.loads(data)
    ranges = m["ranges"]
    n = len(ranges)
    ext = m.get(EXTENSION) or {}
    start = float(m["start_angle"])
    if "angle_step" in ext:
        step = float(ext["angle_step"])
    elif n >= 2:
        step = (float(m["end_angle"]) - start) / (n - 1)
    else:
        step = math.radians(0.5)
    if ext:
        states = ["VALID"] * n
        for name, indices in (ext.get("range_states") or {}).items():
            for i in indices:
                states[i] = name
    else:
        states = ["VALID" if r is not None and math.isfinite(r) and r > 0 else "INVALID" for r in ranges]
    mm = [int(round(r * 1000)) if s == "VALID" else 0 for r, s in zip(ranges, states)]
    return Scan(timestamp_ns=_nanos(m["timestamp"]), start_angle=start, angle_step=step, ranges_mm=mm,
                states=states, frame_id=m.get("frame_id", ""), scan_counter=int(ext.get("scan_counter", 0)),
                max_range_mm=int(ext.get("max_range_mm", 8183)),
                time_increment_ns=int(ext.get("time_increment_ns", 0)),
                interlace_offset_ns=int(ext.get("interlace_offset_ns", 0)))


def encode_transform(t: Transform) -> bytes:
    half = t.pose.heading / 2
    msg = {
        "timestamp": _time(t.timestamp_ns),
        "parent_frame_id": t.parent,
        "child_frame_id": t.child,
        "translation": {"x": t.pose.x_mm / 1000.0, "y": t.pose.y_mm / 1000.0, "z": t.z_m},
        "rotation": {"x": 0.0, "y": 0.0, "z": math.sin(half), "w": math.cos(half)},
    }
    return json.dumps(msg, separators=(",", ":")).encode("utf-8")


def decode_transform(data: bytes) -> Transform:
    m = json.loads(data)
    tr, q = m["translation"], m["rotation"]
    heading = 2 * math.atan2(float(q.get("z", 0)), float(q.get("w", 1)))
    heading = math.atan2(math.sin(heading), math.cos(heading))
    return Transform(_nanos(m["timestamp"]), m["parent_frame_id"], m["child_frame_id"],
                     Pose(float(tr.get("x", 0)) * 1000, float(tr.get("y", 0)) * 1000, heading),
                     float(tr.get("z", 0)))


@dataclass
class Cylinder:
    """A detected object from a foxglove.SceneUpdate: centre and radius in m, in ``frame_id``."""

    frame_id: str
    x_m: float
    y_m: float
    radius_m: float
    metadata: dict = field(default_factory=dict)


def decode_scene_update(data: bytes) -> list[Cylinder]:
    m = json.loads(data)
    out = []
    for e in m.get("entities", []):
        meta = {kv["key"]: kv["value"] for kv in e.get("metadata", [])}
        for c in e.get("cylinders", []):
            p = c["pose"]["position"]
            out.append(Cylinder(e.get("frame_id", ""), float(p["x"]), float(p["y"]),
                                float(c["size"]["x"]) / 2, meta))
    return out
