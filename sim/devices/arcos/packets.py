"""Robot-to-client ARCOS packets: SYNC replies, SIP, CONFIGpac, ENCODERpac, IOpac (§6.2, §13, §14)."""
from __future__ import annotations

from dataclasses import dataclass, field, fields

from sim.devices.arcos.packet import build_packet

SIP_STOPPED = 0x32
SIP_MOVING = 0x33
CONFIG_PAC = 0x20
ENCODER_PAC = 0x90
IO_PAC = 0xF0

IDENTIFIER_MAX = 19          # ROBOT_IDENTIFIER_LEN 20 including the NUL


def _u8(v: int) -> bytes:
    return bytes((v & 0xFF,))


def _u16(v: int) -> bytes:
    return (v & 0xFFFF).to_bytes(2, "little")


def _i32(v: int) -> bytes:
    return (v & 0xFFFFFFFF).to_bytes(4, "little")


def _cstr(s: str) -> bytes:
    return s.encode("ascii") + b"\x00"


def sync_reply(n: int) -> bytes:
    """Echo of SYNC0 / SYNC1."""
    return build_packet(n)


def sync2_reply(name: str, robot_class: str, subclass: str) -> bytes:
    """SYNC2 reply: three NUL-terminated identifiers, at most 19 characters each."""
    for label, s in (("name", name), ("class", robot_class), ("subclass", subclass)):
        if len(s) > IDENTIFIER_MAX:
            raise ValueError(f"robot {label} '{s}' is longer than {IDENTIFIER_MAX} characters")
    return build_packet(2, _cstr(name) + _cstr(robot_class) + _cstr(subclass))


@dataclass
class SipFields:
    """Standard SIP fields, raw units as on the wire (§13)."""

    x: int = 0                      # 15-bit position units
    y: int = 0
    th: int = 0                     # 4096 per revolution, signed
    left_vel: int = 0               # mm/s
    right_vel: int = 0
    battery: int = 130              # 0.1 V (one byte)
    stall_bumpers: int = 0
    control: int = 0
    flags: int = 0
    compass: int = 0
    sonar: list[tuple[int, int]] = field(default_factory=list)     # (disc, range)
    grip_state: int = 0
    anport: int = 0
    analog: int = 0
    digin: int = 0xFF
    digout: int = 0xFF
    battery_x10: int = 130
    charge_state: int = 0
    rot_vel: int = 0                # 0.1 deg/s
    fault_flags: int = 0
    moving: bool = False


def sip_packet(f: SipFields, optional_fields: bool = True) -> bytes:
    """A standard SIP; with ``optional_fields`` False it ends after DIGOUT (an older ARCOS)."""
    p = bytearray()
    p += _u16(f.x & 0x7FFF) + _u16(f.y & 0x7FFF) + _u16(f.th) + _u16(f.left_vel) + _u16(f.right_vel)
    p += _u8(f.battery) + _u16(f.stall_bumpers) + _u16(f.control) + _u16(f.flags) + _u8(f.compass)
    p += _u8(len(f.sonar))
    for disc, rng in f.sonar:
        p += _u8(disc) + _u16(rng)
    p += _u8(f.grip_state) + _u8(f.anport) + _u8(f.analog) + _u8(f.digin) + _u8(f.digout)
    if optional_fields:
        p += _u16(f.battery_x10) + _u8(f.charge_state) + _u16(f.rot_vel) + _u16(f.fault_flags)
    return build_packet(SIP_MOVING if f.moving else SIP_STOPPED, bytes(p))


@dataclass
class ConfigFields:
    """CONFIGpac fields 1-51 in wire order (§14.1); the type of each is in ``CONFIG_LAYOUT``."""

    robot_type: str = "Pioneer"
    subtype: str = "p3at"
    serial: str = "EMU0001"
    four_mots: int = 1
    rot_vel_top: int = 300
    trans_vel_top: int = 1200
    rot_acc_top: int = 300
    trans_acc_top: int = 1000
    pwm_max: int = 1000
    name: str = "P3AT"
    sip_cycle: int = 100
    host_baud: int = 0
    aux1_baud: int = 0
    has_gripper: int = 0
    front_sonar: int = 1
    rear_sonar: int = 1
    low_battery: int = 110
    rev_count: int = 0
    watchdog: int = 2000
    p2mpacs: int = 0
    stall_val: int = 0
    stall_count: int = 0
    joy_vel: int = 0
    joy_rvel: int = 0
    rot_vel_max: int = 100
    trans_vel_max: int = 400
    rot_acc: int = 100
    rot_decel: int = 100
    rot_kp: int = 0
    rot_kv: int = 0
    rot_ki: int = 0
    trans_acc: int = 300
    trans_decel: int = 300
    trans_kp: int = 0
    trans_kv: int = 0
    trans_ki: int = 0
    front_bumps: int = 0
    rear_bumps: int = 0
    charger: int = 0
    sonar_cycle: int = 40
    auto_baud: int = 0
    has_gyro: int = 0
    drift_factor: int = 0
    aux2_baud: int = 0
    aux3_baud: int = 0
    ticks_mm: int = 0
    shutdown_volts: int = 0
    version: str = "EMU.1"
    gyro_cw: int = 0
    gyro_ccw: int = 0
    kinematics_delay: int = 0


# Wire type of each ConfigFields field: "s" NUL-terminated string, "b" u8, "w" u16 (i16 for drift).
CONFIG_LAYOUT = ("s", "s", "s", "b", "w", "w", "w", "w", "w", "s", "b", "b", "b", "w", "w", "b", "w", "w",
                 "w", "b", "w", "w", "w", "w", "w", "w", "w", "w", "w", "w", "w", "w", "w", "w", "w", "w",
                 "b", "b", "b", "b", "b", "b", "w", "b", "b", "w", "w", "s", "w", "w", "b")


def config_packet(c: ConfigFields) -> bytes:
    """CONFIGpac 0x20 with fields 1-51."""
    p = bytearray()
    for kind, f in zip(CONFIG_LAYOUT, fields(c), strict=True):
        v = getattr(c, f.name)
        p += _cstr(v) if kind == "s" else _u8(v) if kind == "b" else _u16(v)
    return build_packet(CONFIG_PAC, bytes(p))


def encoder_packet(left: int, right: int) -> bytes:
    """ENCODERpac 0x90: left and right encoder counts, int32 LE."""
    return build_packet(ENCODER_PAC, _i32(left) + _i32(right))


def io_packet(digin: list[int], digout: list[int], analog: list[int]) -> bytes:
    """IOpac 0xF0: counts and values of digital inputs, digital outputs and analog inputs (u16)."""
    p = _u8(len(digin)) + bytes(v & 0xFF for v in digin)
    p += _u8(len(digout)) + bytes(v & 0xFF for v in digout)
    p += _u8(len(analog)) + b"".join(_u16(v) for v in analog)
    return build_packet(IO_PAC, p)
