"""Writing and reading our MCAP recordings from Python (with the ``mcap`` package).

Topics (as the Java flight recorder writes them): ``laser/scan`` (foxglove.LaserScan), ``robot/pose``
(foxglove.FrameTransform world -> base_link), ``transforms/<laser frame>`` (the laser mounting,
base_link -> laser), ``objects/vectors`` (foxglove.SceneUpdate), ``landmarks/<id>`` (JSON records),
``lms200/raw`` (raw device bytes, schemaless). Readers take the recorder's JSON and protobuf encodings
(``--record-encoding``; protobuf decoded with ``mcap-protobuf-support`` from the file's descriptors, as
Foxglove SDK files too) and ROS 2 ``sensor_msgs/msg/LaserScan`` in CDR (rosbag2, ``--record-format
ros2``), decoded with ``mcap-ros2-support``. Protobuf and CDR carry readings without a distance as
REP 117 floats: +inf no return, -inf too close, nan error.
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

try:  # a protobuf message that does not parse counts as corrupt, like malformed JSON
    from google.protobuf.message import DecodeError as _ProtobufDecodeError
except ImportError:  # pragma: no cover - the protobuf package is pinned in requirements.txt
    class _ProtobufDecodeError(Exception):
        pass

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
    landmark_times: dict[str, int] = field(default_factory=dict)   # id -> log time of its first post
    first_time: int | None = None                                  # log time of the first message
    laser_mount: foxglove.Pose | None = None
    corrupt: int = 0


class _Decoders:
    """Decoders of the binary encodings, made on first use: CDR (mcap-ros2-support), protobuf
    (mcap-protobuf-support)."""

    def __init__(self, path):
        self._path = path
        self._factories = {}
        self._decoders = {}

    def decode(self, schema, channel, data: bytes):
        key = (channel.id, schema.id if schema is not None else 0)
        if key not in self._decoders:
            enc = channel.message_encoding
            if enc not in self._factories:
                try:
                    if enc == "cdr":
                        from mcap_ros2.decoder import DecoderFactory
                    elif enc == "protobuf":
                        from mcap_protobuf.decoder import DecoderFactory
                    else:
                        raise RuntimeError(f"{self._path}: {channel.topic} is in message encoding {enc!r}, "
                                           "which the tools do not decode")
                except ImportError as e:
                    package = "mcap-ros2-support" if enc == "cdr" else "mcap-protobuf-support"
                    raise RuntimeError(f"{self._path}: {channel.topic} holds {enc} messages; install {package}") from e
                self._factories[enc] = DecoderFactory()
            decoder = self._factories[enc].decoder_for(enc, schema)
            if decoder is None:
                raise RuntimeError(f"{self._path}: cannot decode {channel.topic} ({enc}, schema "
                                   f"{schema.name if schema else 'none'})")
            self._decoders[key] = decoder
        return self._decoders[key](data)


def _scan_from_floats(stamp_ns: int, frame: str, start: float, step: float, ranges, range_min: float,
                      range_max: float, sequence: int, max_range_mm: int, time_increment_ns: int) -> foxglove.Scan:
    """A scan from float ranges in m (REP 117: nan error, +inf no return, -inf too close)."""
    ranges_mm, states = [], []
    for r in ranges:
        if math.isnan(r):
            states.append("INVALID")
        elif r == math.inf:
            states.append("NO_ECHO")
        elif r == -math.inf:
            states.append("TOO_CLOSE")
        elif r <= 0:
            states.append("INVALID")
        elif r > range_max:
            states.append("TOO_FAR")
        elif r < range_min:
            states.append("TOO_CLOSE")
        else:
            states.append("VALID")
        ranges_mm.append(int(round(r * 1000)) if states[-1] == "VALID" else 0)
    return foxglove.Scan(stamp_ns, start, step, ranges_mm, states, frame, sequence, max_range_mm, time_increment_ns)


def _scan_from_ros2(msg, sequence: int) -> foxglove.Scan:
    stamp = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
    range_max = msg.range_max if msg.range_max > 0 else math.inf
    return _scan_from_floats(stamp, msg.header.frame_id, msg.angle_min, msg.angle_increment, msg.ranges,
                             msg.range_min, range_max, sequence, int(msg.range_max * 1000),
                             int(msg.time_increment * 1e9))


def _scan_from_protobuf(msg, sequence: int) -> foxglove.Scan:
    n = len(msg.ranges)
    step = (msg.end_angle - msg.start_angle) / (n - 1) if n >= 2 else math.radians(0.5)
    stamp = msg.timestamp.seconds * 1_000_000_000 + msg.timestamp.nanos
    return _scan_from_floats(stamp, msg.frame_id, msg.start_angle, step, list(msg.ranges), 0.0, math.inf, sequence,
                             8183, 0)


def _decode_scan(decoders: _Decoders, schema, channel, message) -> foxglove.Scan:
    if channel.message_encoding == "json":
        return foxglove.decode_scan(message.data)
    msg = decoders.decode(schema, channel, message.data)
    if channel.message_encoding == "protobuf":
        return _scan_from_protobuf(msg, message.sequence)
    return _scan_from_ros2(msg, message.sequence)


def _decode_transform(decoders: _Decoders, schema, channel, message) -> foxglove.Transform:
    if channel.message_encoding == "json":
        return foxglove.decode_transform(message.data)
    m = decoders.decode(schema, channel, message.data)
    heading = 2 * math.atan2(m.rotation.z, m.rotation.w)
    heading = math.atan2(math.sin(heading), math.cos(heading))
    return foxglove.Transform(m.timestamp.seconds * 1_000_000_000 + m.timestamp.nanos, m.parent_frame_id,
                              m.child_frame_id, foxglove.Pose(m.translation.x * 1000, m.translation.y * 1000, heading),
                              m.translation.z)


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
    decoders = _Decoders(path)
    with open(path, "rb") as f:
        reader = make_reader(f)
        for schema, channel, message in reader.iter_messages(log_time_order=True):
            if schema is None or schema.name not in SCAN_SCHEMAS:
                continue
            if topic is None:
                topic = channel.topic
            if channel.topic != topic:
                continue
            yield message.log_time, _decode_scan(decoders, schema, channel, message)


def read_run(path: Path, scan_topic: str | None = None, pose_topic: str = "robot/pose",
             objects_topic: str = "objects/vectors") -> Run:
    """Everything a top view needs. Messages that do not decode are counted in ``Run.corrupt``."""
    run = Run()
    decoders = _Decoders(path)
    with open(path, "rb") as f:
        reader = make_reader(f)
        for schema, channel, message in reader.iter_messages(log_time_order=True):
            name = schema.name if schema is not None else ""
            if run.first_time is None:
                run.first_time = message.log_time
            try:
                if channel.topic == pose_topic and name == foxglove.FRAME_TRANSFORM:
                    run.poses.append((message.log_time, _decode_transform(decoders, schema, channel, message).pose))
                elif channel.topic.startswith("transforms/") and name == foxglove.FRAME_TRANSFORM:
                    run.laser_mount = _decode_transform(decoders, schema, channel, message).pose
                elif channel.topic == objects_topic and name == foxglove.SCENE_UPDATE:
                    run.objects.append((message.log_time, foxglove.decode_scene_update(message.data)))
                elif channel.topic.startswith("landmarks/") and channel.message_encoding == "json":
                    m = json.loads(message.data)
                    lid = m.get("id", channel.topic)
                    run.landmarks[lid] = (float(m["x_m"]), float(m["y_m"]), float(m.get("radius_m", 0)))
                    run.landmark_times.setdefault(lid, message.log_time)
                elif name in SCAN_SCHEMAS and (scan_topic is None or channel.topic == scan_topic):
                    scan_topic = channel.topic
                    run.scans.append((message.log_time, _decode_scan(decoders, schema, channel, message)))
            except (ValueError, KeyError, TypeError, _ProtobufDecodeError):
                run.corrupt += 1
    return run
