"""ARCOS packet framing: checksum, building packets, argument decoding, and the robot-side
receiver (arcos-protocol.md §2-§5).

Frame: ``FA FB COUNT ID payload... CHK_HI CHK_LO`` with COUNT = 1 (ID) + payload + 2; the
checksum is a 16-bit sum of big-endian byte pairs over ID and payload, an odd last byte XORed
into the low byte, sent high byte first. Integer payload fields are little-endian.
"""
from __future__ import annotations

from dataclasses import dataclass

HEADER = b"\xFA\xFB"
MAX_PACKET = 200            # keep every packet <= 200 bytes (§2)
ARG_INT = 0x3B
ARG_NEG_INT = 0x1B
ARG_STR = 0x2B


def checksum(body: bytes) -> int:
    """§3 checksum over ``body`` = ID + payload."""
    c = 0
    n = len(body)
    i = 0
    while n > 1:
        c = (c + ((body[i] << 8) | body[i + 1])) & 0xFFFF
        n -= 2
        i += 2
    if n > 0:
        c ^= body[i]
    return c


def build_packet(packet_id: int, payload: bytes = b"") -> bytes:
    """A complete packet with header, count and checksum."""
    body = bytes((packet_id & 0xFF,)) + payload
    if len(body) + 5 > MAX_PACKET:
        raise ValueError(f"ARCOS packet of {len(body) + 5} bytes exceeds {MAX_PACKET}")
    c = checksum(body)
    return HEADER + bytes((len(body) + 2,)) + body + bytes((c >> 8, c & 0xFF))


def int_arg(args: bytes, default: int | None = None) -> int | None:
    """Decode an integer argument (``3B lo hi`` or ``1B`` + magnitude). Missing or incomplete
    arguments (``07 3B`` from ROS p2os) give ``default``."""
    if len(args) < 3 or args[0] not in (ARG_INT, ARG_NEG_INT):
        return default
    v = args[1] | (args[2] << 8)
    if args[0] == ARG_NEG_INT:
        return -v
    return v - 0x10000 if v >= 0x8000 else v          # Player sends raw two's complement bytes


def two_byte_arg(args: bytes) -> tuple[int, int] | None:
    """Decode a two-byte argument (VEL2, DIGOUT ...) as signed (high, low) bytes; works for
    ARIA's ``1B`` + magnitude form and Player's ``3B`` + raw bytes."""
    v = int_arg(args)
    if v is None:
        return None
    w = v & 0xFFFF

    def s8(b: int) -> int:
        return b - 256 if b >= 128 else b
    return s8(w >> 8), s8(w & 0xFF)


def str_arg(args: bytes) -> bytes | None:
    """Decode a string argument ``2B len bytes``."""
    if len(args) < 2 or args[0] != ARG_STR:
        return None
    return bytes(args[2: 2 + args[1]])


@dataclass(frozen=True)
class Packet:
    """A client packet with a valid checksum."""

    command: int
    args: bytes


@dataclass(frozen=True)
class BadChecksum:
    """A packet whose checksum did not match."""

    command: int


@dataclass(frozen=True)
class Skipped:
    """Bytes skipped while hunting for FA FB (e.g. ARIA's ``WMS2\\r`` wake-up string)."""

    count: int
    reason: str


PacketEvent = Packet | BadChecksum | Skipped


class PacketReceiver:
    """Robot-side parser: hunt FA FB; COUNT must be 3..197; a gap of ``max_gap`` seconds inside a
    packet drops it; a bad checksum resumes hunting from the byte after FA."""

    def __init__(self, max_gap: float = 0.1) -> None:
        self.max_gap = max_gap
        self._buf = bytearray()
        self._last_time = -1e18
        self.bad_checksums = 0
        self.skipped_bytes = 0

    def feed(self, data: bytes, now: float) -> list[PacketEvent]:
        """Add bytes received at ``now``; return the events they complete."""
        events: list[PacketEvent] = []
        if self._buf and now - self._last_time > self.max_gap:
            events.append(self._skip(len(self._buf), "partial packet timed out"))
            self._buf.clear()
        self._buf += data
        self._last_time = now
        buf = self._buf
        junk = 0
        while buf:
            if buf[0] != 0xFA:
                junk += 1
                del buf[0]
                continue
            if len(buf) < 2:
                break
            if buf[1] != 0xFB:
                junk += 1
                del buf[0]
                continue
            if len(buf) < 3:
                break
            count = buf[2]
            if count < 3 or count + 3 > MAX_PACKET:
                junk += 1
                del buf[0]
                continue
            if len(buf) < count + 3:
                break
            if junk:
                events.append(self._skip(junk, "no FA FB header"))
                junk = 0
            body = bytes(buf[3: count + 1])
            got = (buf[count + 1] << 8) | buf[count + 2]
            if checksum(body) == got:
                events.append(Packet(body[0], body[1:]))
                del buf[: count + 3]
            else:
                self.bad_checksums += 1
                events.append(BadChecksum(body[0]))
                del buf[0]
        if junk:
            events.append(self._skip(junk, "no FA FB header"))
        return events

    def reset(self) -> None:
        """Forget any partial packet."""
        self._buf.clear()

    def _skip(self, n: int, reason: str) -> Skipped:
        self.skipped_bytes += n
        return Skipped(n, reason)
