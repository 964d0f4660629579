"""Host-side parsers used by the tests (what a driver would do; lms200-protocol.md §20.2 and
arcos-protocol.md §5)."""
from __future__ import annotations

from sim.devices.arcos.packet import checksum
from sim.devices.lms200.telegram import crc16


class LmsHostParser:
    """Byte-wise resynchronising LMS200 receive parser: yields ("ACK"|"NAK"|"JUNK"|"CRC_ERROR"|
    "FRAME", bytes) items."""

    def __init__(self) -> None:
        self.buf = bytearray()

    def feed(self, data: bytes) -> list[tuple[str, bytes]]:
        self.buf += data
        out: list[tuple[str, bytes]] = []
        buf = self.buf
        while buf:
            b = buf[0]
            if b != 0x02:
                out.append(({0x06: "ACK", 0x15: "NAK"}.get(b, "JUNK"), bytes((b,))))
                del buf[0]
                continue
            if len(buf) < 4:
                break
            n = buf[2] | buf[3] << 8
            if not buf[1] & 0x80 or not 1 <= n <= 812:
                out.append(("JUNK", bytes((b,))))
                del buf[0]
                continue
            if len(buf) < n + 6:
                break
            frame = bytes(buf[:n + 6])
            if crc16(frame[:n + 4]) == frame[n + 4] | frame[n + 5] << 8:
                out.append(("FRAME", frame))
                del buf[:n + 6]
            else:
                out.append(("CRC_ERROR", bytes((b,))))
                del buf[0]
        return out


class ArcosClientParser:
    """Hunts FA FB and returns complete robot packets with valid checksums."""

    def __init__(self) -> None:
        self.buf = bytearray()
        self.bad = 0

    def feed(self, data: bytes) -> list[bytes]:
        self.buf += data
        out: list[bytes] = []
        b = self.buf
        while len(b) >= 3:
            if b[0] != 0xFA or b[1] != 0xFB:
                del b[0]
                continue
            n = b[2]
            if len(b) < n + 3:
                break
            pkt = bytes(b[:n + 3])
            if n >= 3 and checksum(pkt[3:-2]) == (pkt[-2] << 8 | pkt[-1]):
                out.append(pkt)
                del b[:n + 3]
            else:
                self.bad += 1
                del b[0]
        return out
