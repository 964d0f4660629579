"""SCIP 2.0 on the device side (scip2-protocol.md §3-§5, §9): host line reading, checksums, the
2/3/4-character encodings, reply and data-message layout, and the sensor's grouping rule.

Pure functions and one small stateful line reader; no clock, no I/O.
"""
from __future__ import annotations

LF = b"\n"
BLOCK_CHARS = 64                    # data characters per block; only the last may be shorter
MAX_TAG = 16                        # SCIP p.9: longer tags get 0G
TAG_CHARS = frozenset(b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789 ._+@")


def checksum(content: bytes) -> int:
    """§4: the byte sum of the content, low 6 bits, plus 0x30."""
    return (sum(content) & 0x3F) + 0x30


def with_sum(content: bytes) -> bytes:
    """``content`` followed by its checksum character (a status, time or data line, no LF)."""
    return content + bytes((checksum(content),))


def parameter_line(name: str, value: str, sum_before_comment: bool = False) -> bytes:
    """A VV/PP/II line ``NAME:value;s``; the ``;`` is not summed. ``sum_before_comment`` leaves a
    ``<-`` comment out of the sum (the UTM-30LX firmware quirk of §4, for fault injection)."""
    body = f"{name}:{value}".encode("ascii")
    summed = body
    if sum_before_comment and b"<-" in body:
        summed = body[:body.index(b"<-")]
    return body + b";" + bytes((checksum(summed),))


def encode(value: int, width: int) -> bytes:
    """§5: ``value`` in ``width`` characters of 6 bits each, most significant first."""
    if not 0 <= value < 1 << (6 * width):
        raise ValueError(f"{value} does not fit in {width} SCIP characters")
    return bytes(((value >> (6 * (width - 1 - i))) & 0x3F) + 0x30 for i in range(width))


def decode(chars: bytes) -> int:
    """The value of SCIP characters."""
    v = 0
    for c in chars:
        d = c - 0x30
        if not 0 <= d <= 63:
            raise ValueError(f"0x{c:02x} is not a SCIP character")
        v = (v << 6) | d
    return v


def status_reply(echo: bytes, status: str) -> bytes:
    """echo LF status+sum LF LF: every reply without a body."""
    return echo + LF + with_sum(status.encode("ascii")) + LF + LF


def body_reply(echo: bytes, status: str, lines: list[bytes]) -> bytes:
    """echo LF status+sum LF, each body line LF, LF."""
    out = bytearray(echo + LF + with_sum(status.encode("ascii")) + LF)
    for line in lines:
        out += line + LF
    return bytes(out + LF)


def data_blocks(data: bytes) -> list[bytes]:
    """§3: encoded values cut into blocks of 64 characters, each followed by its checksum."""
    return [with_sum(data[i:i + BLOCK_CHARS]) for i in range(0, len(data), BLOCK_CHARS)]


def scan_message(echo: bytes, status: str, stamp_ms: int, values: list[int], width: int) -> bytes:
    """A GD/GS reply or an MD/MS data message: echo, status, time stamp of step 0, data blocks."""
    data = b"".join(encode(v, width) for v in values)
    return body_reply(echo, status, [with_sum(encode(stamp_ms & 0xFFFFFF, 4))] + data_blocks(data))


def group_values(values: list[int], cluster: int, min_valid: int, uneven: str = "ceil") -> list[int]:
    """§9: with cluster count ``c`` > 1, each group of ``c`` adjacent steps becomes the smallest
    value that is not an error code (below ``min_valid``); a group of only error codes gives its
    first value (project choice, §18 question 3). An incomplete last group is emitted (``ceil``,
    as urg_stamped's simulator does) or dropped (``floor``, as HokuyoAIST counts)."""
    c = max(1, cluster)
    if c == 1:
        return list(values)
    out = []
    for i in range(0, len(values), c):
        group = values[i:i + c]
        if len(group) < c and uneven == "floor":
            break
        valid = [v for v in group if v >= min_valid]
        out.append(min(valid) if valid else group[0])
    return out


def split_tag(line: bytes) -> tuple[bytes, bytes | None]:
    """The request without and with its tag: ``(b"VV", b"id42")`` for ``b"VV;id42"``."""
    i = line.find(b";")
    if i < 0:
        return line, None
    return line[:i], line[i + 1:]


def tag_status(tag: bytes | None) -> str | None:
    """0G for a tag over 16 characters, 0H for a forbidden character, else None."""
    if tag is None:
        return None
    if len(tag) > MAX_TAG:
        return "0G"
    if any(c not in TAG_CHARS for c in tag):
        return "0H"
    return None


class HostLineReader:
    """Host requests end in LF, CR or CR LF (SCIP p.9); a CR LF pair ends one request, not two,
    even when it is split across reads. Empty lines are reported as ``b""`` (the firmware ignores
    them). Overlong garbage is cut at ``max_line`` bytes so it cannot grow without bound."""

    def __init__(self, max_line: int = 256) -> None:
        self.max_line = max_line
        self._buf = bytearray()
        self._after_cr = False

    def reset(self) -> None:
        self._buf.clear()
        self._after_cr = False

    def feed(self, data: bytes) -> list[bytes]:
        lines: list[bytes] = []
        for b in data:
            if b == 0x0A and self._after_cr:
                self._after_cr = False
                continue
            self._after_cr = b == 0x0D
            if b in (0x0A, 0x0D):
                lines.append(bytes(self._buf))
                self._buf.clear()
            elif len(self._buf) < self.max_line:
                self._buf.append(b)
        return lines
