"""LMS200 configuration block (74h/77h) and status block (31h/B1h) contents.

The status template is the 152 status bytes of a real LMS200 (S18063, V02.19) as captured in
lms200-protocol.md's vector ``real_lms_b1_status``; the emulator overwrites the fields that
reflect its state (§14) and leaves the calibration and pollution values as captured.
"""
from __future__ import annotations

from dataclasses import dataclass

CONFIG_LENGTH = 34

# Index (0-based) into the 34-byte configuration block: payload[1..34] of 74h/77h (§15).
CFG_AVAILABILITY = 4          # block C: bit 1 = send real-time indices
CFG_MEASURING_MODE = 5        # block D
CFG_UNIT = 6                  # block E: 0 cm, 1 mm
AVAILABILITY_REALTIME_INDICES = 0x02

# TL Table 6-8: measuring mode 00h, unit mm, stop threshold 70h (the LMS200 defaults).
DEFAULT_CONFIG = bytes.fromhex(
    "0000700000000100000202" + "00" * 21 + "0200")

_REAL_STATUS_HEX = (
    "56 30 32 2E 31 39 20 25 00 30 35 32 37 30 34 39 37 00 92 01 00 00 1A 01 00 00 DF 01 00 00 9B 02 "
    "00 00 77 01 11 01 C1 01 46 01 B0 01 52 02 67 01 EE 01 D8 01 D8 01 94 02 8B 03 65 01 65 01 B2 01 "
    "B2 01 94 00 01 00 01 00 02 00 00 00 01 00 00 00 00 00 A1 00 25 01 0C 0B 26 01 80 0A 99 03 99 03 "
    "99 03 99 03 08 04 00 03 00 02 B4 00 32 00 02 00 00 00 01 19 80 02 00 00 01 01 01 56 30 32 2E 30 "
    "32 20 0B 9E 07 00 E3 C4 1E 00 54 A3 07 00 35 CC 1E 00 52 06 8E 06 58 02")
STATUS_TEMPLATE = bytes.fromhex(_REAL_STATUS_HEX.replace(" ", ""))
assert len(STATUS_TEMPLATE) == 152

# B1h payload[116..117]: active baud rate code.
BAUD_CODES = {9600: 0x8067, 19200: 0x8033, 38400: 0x8019, 500000: 0x8001}


@dataclass(frozen=True)
class StatusFields:
    """The emulator state that the B1h status block reports."""

    firmware_version: str      # 7 characters, e.g. "V02.10 "
    operating_mode: int
    measuring_mode: int
    angle: int
    resolution: int
    baud: int
    permanent_baud: int
    address: int
    unit: int


def status_block(f: StatusFields) -> bytes:
    """The 152 status bytes, i.e. B1h payload[1..152]."""
    s = bytearray(STATUS_TEMPLATE)

    def put(payload_index: int, data: bytes) -> None:
        i = payload_index - 1
        s[i: i + len(data)] = data

    put(1, f.firmware_version.encode("ascii")[:7].ljust(7))
    put(8, bytes((f.operating_mode,)))
    put(102, bytes((f.measuring_mode,)))
    put(107, f.angle.to_bytes(2, "little"))
    put(109, f.resolution.to_bytes(2, "little"))
    put(116, BAUD_CODES[f.baud].to_bytes(2, "little"))
    put(119, bytes((f.permanent_baud,)))
    put(120, bytes((f.address,)))
    put(122, bytes((f.unit,)))
    return bytes(s)


def firmware_version_of(type_string: str) -> str:
    """The version field of a type string such as ``"LMS200;301063;V02.10 "`` -> ``"V02.10 "``."""
    parts = type_string.split(";")
    return (parts[2] if len(parts) >= 3 else type_string)[:7].ljust(7)
