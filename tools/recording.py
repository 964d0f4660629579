"""Writing and reading our MCAP recordings from Python (with the ``mcap`` package).

Topics (as the Java flight recorder writes them): ``laser/scan`` (foxglove.LaserScan), ``robot/pose``
(foxglove.FrameTransform world -> base_link), ``transforms/<laser frame>`` (the laser mounting,
base_link -> laser), ``objects/vectors`` (foxglove.SceneUpdate), ``landmarks/<id>`` (JSON records),
``lms200/raw`` (raw device bytes, schemaless). Readers also accept ROS 2 ``sensor_msgs/msg/LaserScan``
in CDR (rosbag2), decoded with ``mcap-ros2-support`` when it is installed.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import BinaryIO, Iterator

from mcap.reader import make_reader
from mcap.writer import CompressionType, Writer

from . import foxglove

ROS2_LASER_SCAN = "sensor_msgs/msg/LaserScan"
SCAN_SCHEMAS = (foxglove.LASER_SCAN, ROS2_LASER_SCAN)
COMPRESSION = {"zstd": CompressionType.ZSTD, "lz4": CompressionType.LZ4, "none": CompressionType.NONE}


class RecordingWriter:
    """An MCAP file with our schemas registered on first use. Use as a context manager."""

    def __init__(self, out: Path | BinaryIO, compression: str = "zstd", library: str = "robot tools"):
        self._own = isinstance(out, (str, Path))
        self._stream = open(out, "wb") if self._own else out
        self._writer = Writer(self._stream, compression=COMPRESSION[compression])
        self._writer.start(profile="", library=library)
        self._schemas: dict[str, int] = {}
        self._channels: dict[tuple, int] = {}
        self.messages = 0

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _schema(self, name: str, schema: dict) -> int:
        if name not in self._schemas:
            self._schemas[name] = self._writer.register_schema(name, "jsonschema", foxglove.schema_bytes(schema))
        return self._schemas[name]

    def channel(self, topic: str, schema_name: str, schema: dict | None, encoding: str = "json",
                metadata: dict | None = None) -> int:
        key = (topic, schema_name)
        if key not in self._channels:
            schema_id = 0 if schema is None else self._schema(schema_name, schema)
            self._channels[key] = self._writer.register_channel(topic, encoding, schema_id, metadata or {})
        return self._channels[key]

    def write(self, channel: int, log_time: int, data: bytes, sequence: int = 0):
        self._writer.add_message(channel, log_time, data, log_time, sequence)
        self.messages += 1

    def scan(self, topic: str, log_time: int, scan: foxglove.Scan):
        ch = self.channel(topic, foxglove.LASER_SCAN, foxglove.LASER_SCAN_SCHEMA,
                          metadata=dict(foxglove.LASER_SCAN_CHANNEL_METADATA))
        self.write(ch, log_time, foxglove.encode_scan(scan), scan.scan_counter & 0xFFFFFFFF)

    def transform(self, topic: str, log_time: int, t: foxglove.Transform):
        ch = self.channel(topic, foxglove.FRAME_TRANSFORM, foxglove.FRAME_TRANSFORM_SCHEMA)
        self.write(ch, log_time, foxglove.encode_transform(t))

    def raw(self, topic: str, log_time: int, data: bytes, metadata: dict | None = None):
        ch = self.channel(topic, "", None, encoding="application/octet-stream", metadata=metadata)
        self.write(ch, log_time, data)

    def metadata(self, name: str, values: dict):
        self._writer.add_metadata(name, {str(k): str(v) for k, v in values.items()})

    def close(self):
        if self._writer is not None:
            self._writer.finish()
            self._writer = None
            if self._own:
                self._stream.close()


@dataclass
class Run:
    """What a recording holds for plotting: scans, poses, objects and landmarks, times in ns."""

    scans: list[tuple[int, foxglove.Scan]] = field(default_factory=list)
    poses: list[tuple[int, foxglove.Pose]] = field(default_factory=list)
    objects: list[tuple[int, list[foxglove.Cylinder]]] = field(default_factory=list)
    landmarks: dict[str, tuple[float, float, float]] = field(default_factory=dict)
    laser_mount: foxglove.Pose | None = None
    corrupt: int = 0


def _ros2_decoder():
    try:
        from mcap_ros2.decoder import DecoderFactory
    except ImportError:
        return None
    return DecoderFactory()


def _scan_from_ros2(msg, sequence: int) -> foxglove.Scan:
    ranges_mm, states = [], []
    for r in msg.ranges:
        if math.isnan(r):
            states.append("INVALID")
        elif r == math.inf or r > msg.range_max:
            states.append("NO_ECHO" if r == math.inf else "TOO_FAR")
        elif r == -math.inf or r < msg.range_min:
            states.append("TOO_CLOSE")
        else:
            states.append("VALID")
        ranges_mm.append(int(round(r * 1000)) if states[-1] == "VALID" else 0)
    stamp = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
    return foxglove.Scan(stamp, msg.angle_min, msg.angle_increment, ranges_mm, states, msg.header.frame_id,
                         sequence, int(msg.range_max * 1000), int(msg.time_increment * 1e9))


def scan_topics(path: Path) -> list[str]:
    with open(path, "rb") as f:
        summary = make_reader(f).get_summary()
    if summary is None:
        return []
    out = []
    for ch in summary.channels.values():
        schema = summary.schemas.get(ch.schema_id)
        if schema is not None and schema.name in SCAN_SCHEMAS and ch.topic not in out:
            out.append(ch.topic)
    return out


def iter_scans(path: Path, topic: str | None = None) -> Iterator[tuple[int, foxglove.Scan]]:
    """(log time, scan) of every scan on ``topic`` (default: laser/scan, else the only scan topic)."""
    ros2 = None
    with open(path, "rb") as f:
        reader = make_reader(f)
        for schema, channel, message in reader.iter_messages(log_time_order=True):
            if schema is None or schema.name not in SCAN_SCHEMAS:
                continue
            if topic is None:
                topic = channel.topic
            if channel.topic != topic:
                continue
            if schema.name == foxglove.LASER_SCAN:
                yield message.log_time, foxglove.decode_scan(message.data)
            else:
                ros2 = ros2 or _ros2_decoder()
                if ros2 is None:
                    raise RuntimeError(f"{path}: {topic} holds ROS 2 CDR scans; install mcap-ros2-support")
                decode = ros2.decoder_for(channel.message_encoding, schema)
                yield message.log_time, _scan_from_ros2(decode(message.data), message.sequence)


def read_run(path: Path, scan_topic: str | None = None, pose_topic: str = "robot/pose",
             objects_topic: str = "objects/vectors") -> Run:
    """Everything a top view needs. Messages that do not decode are counted in ``Run.corrupt``."""
    run = Run()
    with open(path, "rb") as f:
        reader = make_reader(f)
        for schema, channel, message in reader.iter_messages(log_time_order=True):
            name = schema.name if schema is not None else ""
            try:
                if channel.topic == pose_topic and name == foxglove.FRAME_TRANSFORM:
                    run.poses.append((message.log_time, foxglove.decode_transform(message.data).pose))
                elif channel.topic.startswith("transforms/") and name == foxglove.FRAME_TRANSFORM:
                    run.laser_mount = foxglove.decode_transform(message.data).pose
                elif channel.topic == objects_topic and name == foxglove.SCENE_UPDATE:
                    run.objects.append((message.log_time, foxglove.decode_scene_update(message.data)))
                elif channel.topic.startswith("landmarks/") and channel.message_encoding == "json":
                    m = json.loads(message.data)
                    run.landmarks[m.get("id", channel.topic)] = (float(m["x_m"]), float(m["y_m"]),
                                                                 float(m.get("radius_m", 0)))
                elif name == foxglove.LASER_SCAN and (scan_topic is None or channel.topic == scan_topic):
                    scan_topic = channel.topic
                    run.scans.append((message.log_time, foxglove.decode_scan(message.data)))
            except (ValueError, KeyError, TypeError):
                run.corrupt += 1
    return run
