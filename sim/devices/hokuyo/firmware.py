"""Hokuyo URG-04LX firmware emulation, SCIP 2.0 (scip2-protocol.md; device checklist §16), with a
UTM-30LX profile.

Timeline model. The motor turns from power-on whether the laser is on or not: scan ``k`` starts
at ``power_on + k * period`` (100 ms at 600 rpm; ``CR`` levels 01-10 slow the motor by 1 % each,
from the next scan on), carries the 24-bit millisecond timer at its step 0, and step ``s`` is
measured ``s * period / ARES`` after the start. A scan's data are complete once its last requested
step has been measured; MD/MS data messages go out then (plus ``send_delay``), GD/GS answer with
the latest complete scan. Ranges come from the world through a ``LaserRangeSource``, cast in
groups of 32 steps, each group at its own measuring time, so a turning robot bends the scan as it
would a real one.

Output. Every reply and data message is queued whole on the UART model (paced at the RS-232C rate,
or at USB full speed), so a reply to a command received during a stream goes out between two data
messages, never inside one. A data message that would start while the previous one is still on
the wire is dropped (at 19200 bit/s a full scan takes 1.1 s), without counting towards a finite
stream's remaining scans.

Choices where the protocol document leaves the answer open (also in sim/README.md):
- power-up protocol SCIP 1.1 for the URG-04LX (its usual default), 2.0 for the UTM-30LX; in 1.1
  every line but ``SCIP2.0`` is answered with its echo and a one-line ``E``;
- ``SCIP2.0`` while in 2.0, unknown commands, and anything but TM in time-adjust mode: ``0E``;
- GS/MS distances above 4095 mm: 4095; a group of only error codes: its first value; an
  incomplete last group: emitted (``uneven_groups="floor"`` drops it);
- a second MD/MS while streaming replaces the stream; RT stops the stream and switches the laser
  off, keeping bit rate and motor speed (``rt_supported=False`` answers it with 0E);
- no echo, or beyond ``max_range``: the model's no-echo code (URG-04LX 0, UTM-30LX 1); nearer than
  DMIN: its too-close code (URG-04LX 19 "non-measurable", UTM-30LX 4).
"""
from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field
from typing import Any, Callable

from sim.devices.base import DeviceFirmware
from sim.devices.hokuyo.scip import (HostLineReader, body_reply, encode, group_values, parameter_line,
                                     scan_message, split_tag, status_reply, tag_status, with_sum)
from sim.sensors import LaserRangeSource

#: USB full speed as a UART rate for pacing (about 1.2 MB/s): a full URG scan leaves in under 2 ms
USB_PACING_BAUD = 12_000_000
#: SS rates (SCIP p.16)
SERIAL_RATES = (19200, 38400, 57600, 115200, 250000, 500000, 750000)
#: steps measured per world query (each at its own time)
CAST_GROUP = 32


@dataclass(frozen=True)
class HokuyoModel:
    """What distinguishes one URG model from another (spec §10)."""

    name: str
    modl: str
    prod: str
    firmware: str
    serial: str
    dmin: int
    dmax: int
    ares: int
    amin: int
    amax: int
    afrt: int
    rpm: int
    last_step: int            # the last step a request may name ("last measurement point")
    scip11: bool              # powers up in SCIP 1.1 unless told otherwise (URG-04LX)
    motor_speed_control: bool  # CR
    high_sensitivity: bool    # HS (URG-04LX firmware 3.2.00 and later only)
    no_echo_code: int
    too_close_code: int
    sbps_usb: str | None      # II SBPS text on USB, None: the bit rate is reported


URG_04LX = HokuyoModel("URG-04LX", "URG-04LX(Hokuyo Automatic Co.,Ltd.)", "SOKUIKI Sensor URG-04LX",
                       "3.1.04(02/Aug./2007)", "H0706400", 20, 5600, 1024, 44, 725, 384, 600, 768,
                       scip11=True, motor_speed_control=True, high_sensitivity=False, no_echo_code=0,
                       too_close_code=19, sbps_usb=None)
UTM_30LX = HokuyoModel("UTM-30LX", "UTM-30LX(Hokuyo Automatic Co.,Ltd.)", "SOKUIKI Sensor TOP-URG UTM-30LX",
                       "P.1.05(17/Apr./2009)", "00903971", 23, 60000, 1440, 0, 1080, 540, 2400, 1080,
                       scip11=False, motor_speed_control=False, high_sensitivity=False, no_echo_code=1,
                       too_close_code=4, sbps_usb="USB Full Speed")
MODELS = {"urg-04lx": URG_04LX, "utm-30lx": UTM_30LX}


@dataclass
class HokuyoFaults:
    """Fault injection for driver tests (checklist §16)."""

    corrupt_every: int = 0          # every Nth data message gets a wrong checksum in its first data block
    hardware_error_every: int = 0   # every Nth stream scan is sent as status 52 (hardware trouble), no data
    stream_at_start: bool = False   # power up streaming MD over the usable range, as if a host had died
    time_adjust_at_start: bool = False  # power up in time-adjust mode (a host died between TM0 and TM2)
    comment_checksum_quirk: bool = False  # leave "<-" comments out of II checksums (UTM-30LX firmware)
    stat: str = "Sensor works well."     # II STAT text
    bm_malfunction: bool = False    # BM answers 01 (laser cannot be controlled)


@dataclass
class HokuyoSettings:
    """Identity, link and choices of the emulated sensor (times in seconds, ranges in metres)."""

    model: HokuyoModel = URG_04LX
    serial: str | None = None       # None: the model's
    link: str = "usb"               # "usb" (bit rates ignored, full-speed pacing) or "rs232"
    baud: int = 19200               # RS-232C power-up rate
    protocol: str | None = None     # "1.1" or "2.0" at power-up; None: 1.1 if the model has it
    max_range: float | None = None  # no echo beyond this; None: DMAX
    timer_start_ms: int = 0         # timer value at power-up (to test the 24-bit wrap)
    send_delay: float = 0.0         # from the last requested step to the data message
    uneven_groups: str = "ceil"     # or "floor"
    rt_supported: bool = True
    faults: HokuyoFaults = field(default_factory=HokuyoFaults)

    def __post_init__(self) -> None:
        if self.link not in ("usb", "rs232"):
            raise ValueError("link must be usb or rs232")
        if self.baud not in SERIAL_RATES:
            raise ValueError(f"RS-232C rate must be one of {SERIAL_RATES}")
        if self.protocol not in (None, "1.1", "2.0"):
            raise ValueError("protocol must be 1.1 or 2.0")
        if self.protocol == "1.1" and not self.model.scip11:
            raise ValueError(f"the {self.model.name} has no SCIP 1.1")
        if self.uneven_groups not in ("ceil", "floor"):
            raise ValueError("uneven_groups must be ceil or floor")


@dataclass
class _ScanParams:
    """The fields of a GD/GS/MD/MS request."""

    command: str
    start: int
    end: int
    cluster: int
    interval: int = 0
    count: int = 0

    @property
    def width(self) -> int:
        return 3 if self.command in ("GD", "MD") else 2


@dataclass
class _Stream:
    """A running MD/MS request."""

    params: _ScanParams
    echo: bytes                 # the request line as received (tag included)
    since: float                # only scans starting at or after this are delivered
    generation: int
    eligible: int = 0           # scans started since the command
    delivered: int = 0          # data messages sent


@dataclass(frozen=True)
class _ScanSlot:
    """One revolution: its index, start time and period."""

    index: int
    start: float
    period: float


class HokuyoFirmware(DeviceFirmware):
    """A Hokuyo URG as seen from its USB or RS-232C port."""

    device_name = "hokuyo"
    default_tcp_port = None

    def __init__(self, source: LaserRangeSource, settings: HokuyoSettings | None = None) -> None:
        self.settings = settings or HokuyoSettings()
        s = self.settings
        super().__init__(s.baud if s.link == "rs232" else USB_PACING_BAUD)
        self.model = s.model
        self.source = source
        self.reader = HostLineReader()
        self.max_range = s.max_range if s.max_range is not None else self.model.dmax / 1000.0
        self._handlers: dict[str, Callable[[bytes, bytes, float], None]] = {
            "VV": self._cmd_version, "PP": self._cmd_parameters, "II": self._cmd_state, "BM": self._cmd_laser_on,
            "QT": self._cmd_laser_off, "RS": self._cmd_reset, "RT": self._cmd_partial_reset, "TM": self._cmd_time,
            "SS": self._cmd_bit_rate, "CR": self._cmd_motor_speed, "HS": self._cmd_sensitivity,
            "GD": self._cmd_single, "GS": self._cmd_single, "MD": self._cmd_continuous, "MS": self._cmd_continuous,
            "SCIP2.0": self._cmd_protocol_switch,
        }
        self.commands = 0
        self.errors_sent = 0
        self.scans_sent = 0
        self.scans_dropped = 0
        self._generation = 0
        self._reset_volatile(0.0)

    # ------------------------------------------------------------------ state

    @property
    def checks_line_baud(self) -> bool:
        """On USB the host's port speed means nothing (the ACM port ignores it)."""
        return self.settings.link == "rs232"

    @property
    def streaming(self) -> bool:
        return self.stream is not None

    @property
    def motor_period(self) -> float:
        """Seconds per revolution at the current motor level."""
        return 60.0 / (self.model.rpm * (1.0 - 0.01 * self.motor_level))

    def timer_ms(self, t: float) -> int:
        """The sensor's 24-bit millisecond timer at time ``t``."""
        return (self.timer_base_ms + math.floor((t - self.timer_t0) * 1000.0 + 1e-6)) & 0xFFFFFF

    def _reset_volatile(self, now: float) -> None:
        s = self.settings
        self.scip2 = (s.protocol or ("1.1" if self.model.scip11 else "2.0")) == "2.0"
        self.laser = False
        self.time_adjust = False
        self.high_sensitivity = False
        self.motor_level = 0
        self.bit_rate = s.baud
        self.stream: _Stream | None = None
        self._generation += 1
        self.timer_t0 = now
        self.timer_base_ms = s.timer_start_ms
        self.scans: deque[_ScanSlot] = deque(maxlen=8)
        self._next_index = 0
        self._data_busy_until = -math.inf
        self._waiting_singles: list[tuple[bytes, _ScanParams]] = []

    def power_on(self, now: float) -> None:
        """Power-on: laser off, no stream, timer restarted, SCIP 1.1 (URG-04LX default) or 2.0, the
        RS-232C power-up rate; the motor starts turning at once."""
        self.tx.cut_power(now)
        self.timers.clear()
        self.reader.reset()
        self._reset_volatile(now)
        if self.settings.link == "rs232":
            self.tx.change_baud(self.settings.baud, now)
        self.timers.schedule(now, self._scan_starts, "motor")
        f = self.settings.faults
        if f.time_adjust_at_start:
            self.scip2 = True
            self.time_adjust = True
        if f.stream_at_start:
            self.scip2 = True
            line = f"MD{self.model.amin:04d}{self.model.amax:04d}01000".encode("ascii")
            self._start_stream(line, _ScanParams("MD", self.model.amin, self.model.amax, 1, 0, 0), now)
        self.log.info("power on: %s, SCIP %s, %s%s", self.model.name, "2.0" if self.scip2 else "1.1",
                      "USB" if self.settings.link == "usb" else f"RS-232C at {self.settings.baud} bit/s",
                      ", streaming (fault injection)" if f.stream_at_start else "")

    # ------------------------------------------------------------------ input

    def _on_bytes(self, data: bytes, now: float) -> None:
        for line in self.reader.feed(data):
            if line:
                self._handle(line, now)

    def _handle(self, line: bytes, now: float) -> None:
        self.commands += 1
        if not self.scip2:
            if line == b"SCIP2.0":
                self.scip2 = True
                self._send(now, line + b"\n0\n\n")
                self.log.info("switched to SCIP 2.0")
            else:
                self._send(now, line + b"\nE\n\n")   # SCIP 1.1 does not know this (UL expects the one-line E)
            return
        body, tag = split_tag(line)
        code = "SCIP2.0" if body.startswith(b"SCIP2.0") else body[:2].decode("ascii", "replace")
        refused = tag_status(tag)
        if refused is not None:
            return self._status(now, line, refused)
        if self.time_adjust and code != "TM":
            return self._status(now, line, "0E")
        handler = self._handlers.get(code)
        if handler is None:
            self.log.info("undefined command %r: 0E", line)
            return self._status(now, line, "0E")
        handler(line, body[len(code):], now)

    # ------------------------------------------------------------------ output helpers

    def _send(self, now: float, data: bytes) -> float:
        return self.tx.send(data, now)

    def _status(self, now: float, echo: bytes, status: str) -> None:
        if status not in ("00", "99"):
            self.errors_sent += 1
        self._send(now, status_reply(echo, status))

    def _fixed(self, now: float, echo: bytes, params: bytes, n: int) -> bool:
        """Checks the parameter length: missing characters 0C, surplus without ';' 0D."""
        if len(params) < n:
            self._status(now, echo, "0C")
            return False
        if len(params) > n:
            self._status(now, echo, "0D")
            return False
        return True

    def _parameters_reply(self, now: float, echo: bytes, fields: list[tuple[str, str]]) -> None:
        quirk = self.settings.faults.comment_checksum_quirk
        self._send(now, body_reply(echo, "00", [parameter_line(n, v, quirk) for n, v in fields]))

    # ------------------------------------------------------------------ commands

    def _cmd_protocol_switch(self, echo: bytes, params: bytes, now: float) -> None:
        self._status(now, echo, "0E")          # already in SCIP 2.0 (§18 question 6)

    def _cmd_version(self, echo: bytes, params: bytes, now: float) -> None:
        if self._fixed(now, echo, params, 0):
            m = self.model
            self._parameters_reply(now, echo, [
                ("VEND", "Hokuyo Automatic Co.,Ltd."), ("PROD", m.prod), ("FIRM", m.firmware),
                ("PROT", "SCIP 2.0"), ("SERI", self.settings.serial or m.serial)])

    def _cmd_parameters(self, echo: bytes, params: bytes, now: float) -> None:
        if self._fixed(now, echo, params, 0):
            m = self.model
            self._parameters_reply(now, echo, [
                ("MODL", m.modl), ("DMIN", str(m.dmin)), ("DMAX", str(m.dmax)), ("ARES", str(m.ares)),
                ("AMIN", str(m.amin)), ("AMAX", str(m.amax)), ("AFRT", str(m.afrt)), ("SCAN", str(m.rpm))])

    def _cmd_state(self, echo: bytes, params: bytes, now: float) -> None:
        if not self._fixed(now, echo, params, 0):
            return
        m = self.model
        if self.motor_level == 0:
            speed = f"Initial({m.rpm}[rpm])<-Default setting by user"
        else:
            speed = f"Changed({round(60.0 / self.motor_period)}[rpm])"
        if self.settings.link == "usb" and m.sbps_usb:
            rate = m.sbps_usb
        elif self.bit_rate == self.settings.baud:
            rate = f"{self.bit_rate}[bps]<-Default setting by user"
        else:
            rate = f"{self.bit_rate}[bps]"
        self._parameters_reply(now, echo, [
            ("MODL", m.modl), ("LASR", "ON" if self.laser else "OFF"), ("SCSP", speed), ("MESM", "CLASSIC"),
            ("SBPS", rate), ("TIME", f"{self.timer_ms(now):06X}"), ("STAT", self.settings.faults.stat)])

    def _cmd_laser_on(self, echo: bytes, params: bytes, now: float) -> None:
        if not self._fixed(now, echo, params, 0):
            return
        if self.settings.faults.bm_malfunction:
            return self._status(now, echo, "01")
        self._status(now, echo, "02" if self.laser else "00")
        self.laser = True

    def _cmd_laser_off(self, echo: bytes, params: bytes, now: float) -> None:
        if self._fixed(now, echo, params, 0):
            self._stop_stream("QT")
            self.laser = False
            self._status(now, echo, "00")

    def _cmd_reset(self, echo: bytes, params: bytes, now: float) -> None:
        if not self._fixed(now, echo, params, 0):
            return
        self._stop_stream("RS")
        self.laser = False
        self.motor_level = 0
        self.timer_t0, self.timer_base_ms = now, 0
        self._status(now, echo, "00")
        if self.bit_rate != self.settings.baud:
            self._change_rate(self.settings.baud, now)
        self.log.info("RS: laser off, motor, bit rate and timer reset")

    def _cmd_partial_reset(self, echo: bytes, params: bytes, now: float) -> None:
        if not self.settings.rt_supported:
            return self._status(now, echo, "0E")
        if self._fixed(now, echo, params, 0):
            self._stop_stream("RT")
            self.laser = False
            self._status(now, echo, "00")

    def _cmd_time(self, echo: bytes, params: bytes, now: float) -> None:
        if not self._fixed(now, echo, params, 1):
            return
        control = params[:1]
        if control == b"0":
            if self.time_adjust:
                return self._status(now, echo, "02")
            self.time_adjust = True
            self._stop_stream("TM0")
            self.laser = False
            self._status(now, echo, "00")
        elif control == b"1":
            if not self.time_adjust:
                return self._status(now, echo, "04")
            self._send(now, body_reply(echo, "00", [with_sum(encode(self.timer_ms(now), 4))]))
        elif control == b"2":
            if not self.time_adjust:
                return self._status(now, echo, "03")
            self.time_adjust = False
            self._status(now, echo, "00")
        else:
            self._status(now, echo, "01")

    def _cmd_bit_rate(self, echo: bytes, params: bytes, now: float) -> None:
        if not self._fixed(now, echo, params, 6):
            return
        if not params.isdigit():
            return self._status(now, echo, "01")
        rate = int(params)
        if rate not in SERIAL_RATES:
            return self._status(now, echo, "02")
        if rate == self.bit_rate:
            return self._status(now, echo, "03")
        self._status(now, echo, "00")
        self._change_rate(rate, now)

    def _change_rate(self, rate: int, now: float) -> None:
        """The new rate applies after the reply (SCIP p.16); on USB it is only stored (note 3)."""
        self.bit_rate = rate
        if self.settings.link == "rs232":
            self.tx.change_baud(rate, now)
            self.log.info("bit rate %d bit/s (after the reply)", rate)
        else:
            self.log.info("bit rate %d bit/s stored (no effect on USB)", rate)

    def _cmd_motor_speed(self, echo: bytes, params: bytes, now: float) -> None:
        if not self.model.motor_speed_control:
            return self._status(now, echo, "04")
        if not self._fixed(now, echo, params, 2):
            return
        if not params.isdigit():
            return self._status(now, echo, "01")
        n = int(params)
        if not (0 <= n <= 10 or n == 99):
            return self._status(now, echo, "02")
        level = 0 if n == 99 else n
        if level == self.motor_level:
            return self._status(now, echo, "03")
        self.motor_level = level
        self._status(now, echo, "00")
        self.log.info("motor level %02d: %.2f ms per scan from the next scan on", level, self.motor_period * 1000)

    def _cmd_sensitivity(self, echo: bytes, params: bytes, now: float) -> None:
        if not self._fixed(now, echo, params, 1):
            return
        if not self.model.high_sensitivity:
            return self._status(now, echo, "03")
        if params not in (b"0", b"1"):
            return self._status(now, echo, "01")
        on = params == b"1"
        if on == self.high_sensitivity:
            return self._status(now, echo, "02")
        self.high_sensitivity = on
        self._status(now, echo, "00")

    def _scan_fields(self, echo: bytes, params: bytes, command: str, now: float) -> _ScanParams | None:
        """Checks and reads start (4), end (4), cluster (2) [, interval (1), count (2)]."""
        continuous = command in ("MD", "MS")
        if not self._fixed(now, echo, params, 13 if continuous else 10):
            return None
        fields = [(params[0:4], "01"), (params[4:8], "02"), (params[8:10], "03")]
        if continuous:
            fields += [(params[10:11], "06"), (params[11:13], "07")]
        for text, status in fields:
            if not text.isdigit():
                self._status(now, echo, status)
                return None
        p = _ScanParams(command, int(params[0:4]), int(params[4:8]), int(params[8:10]),
                        int(params[10:11]) if continuous else 0, int(params[11:13]) if continuous else 0)
        if p.end > self.model.last_step:
            self._status(now, echo, "04")
            return None
        if p.end < p.start:
            self._status(now, echo, "05")
            return None
        return p

    def _cmd_single(self, echo: bytes, params: bytes, now: float) -> None:
        p = self._scan_fields(echo, params, echo[:2].decode(), now)
        if p is None:
            return
        if not self.laser:
            return self._status(now, echo, "10")
        slot = self._latest_complete(p, now)
        if slot is None:
            self._waiting_singles.append((echo, p))   # just powered on: answer when the first scan is in
            return
        self._send(now, scan_message(echo, "00", self.timer_ms(slot.start), self._values(slot, p), p.width))
        self.scans_sent += 1

    def _cmd_continuous(self, echo: bytes, params: bytes, now: float) -> None:
        p = self._scan_fields(echo, params, echo[:2].decode(), now)
        if p is None:
            return
        if self.stream is not None:
            self.log.info("%s replaces the running %s", echo.decode(), self.stream.echo.decode())
        self._status(now, echo, "00")
        self._start_stream(echo, p, now)

    # ------------------------------------------------------------------ streams

    def _start_stream(self, echo: bytes, p: _ScanParams, now: float) -> None:
        self._generation += 1
        self.stream = _Stream(p, echo, since=now, generation=self._generation)
        self.laser = True

    def _stop_stream(self, why: str) -> None:
        if self.stream is not None:
            self.log.info("%s stops %s after %d scans", why, self.stream.echo.decode(), self.stream.delivered)
        self.stream = None
        self._generation += 1

    def _data_echo(self, s: _Stream, remaining: int) -> bytes:
        """The request with the remaining-scans field in place of the count (§8.13)."""
        return s.echo[:13] + f"{remaining:02d}".encode("ascii") + s.echo[15:]

    # ------------------------------------------------------------------ the motor

    def _scan_starts(self, t: float) -> None:
        period = self.motor_period
        slot = _ScanSlot(self._next_index, t, period)
        self._next_index += 1
        self.scans.append(slot)
        self.timers.schedule(t + period, self._scan_starts, "motor")
        for echo, p in self._waiting_singles:
            self.timers.schedule(self._complete_at(slot, p), lambda tt, e=echo, q=p: self._answer_waiting(e, q, tt),
                                 "single")
        self._waiting_singles = []
        s = self.stream
        if s is None or t < s.since - 1e-12:
            return
        s.eligible += 1
        if (s.eligible - 1) % (s.params.interval + 1) != 0:
            return
        gen = s.generation
        self.timers.schedule(self._complete_at(slot, s.params) + self.settings.send_delay,
                             lambda tt: self._send_stream_scan(tt, slot, gen), "stream")

    def _complete_at(self, slot: _ScanSlot, p: _ScanParams) -> float:
        return slot.start + (p.end + 1) * slot.period / self.model.ares

    def _latest_complete(self, p: _ScanParams, now: float) -> _ScanSlot | None:
        for slot in reversed(self.scans):
            if self._complete_at(slot, p) <= now + 1e-12:
                return slot
        return None

    def _answer_waiting(self, echo: bytes, p: _ScanParams, t: float) -> None:
        if not self.laser or self.time_adjust:
            return self._status(t, echo, "10")
        slot = self._latest_complete(p, t)
        self._send(t, scan_message(echo, "00", self.timer_ms(slot.start), self._values(slot, p), p.width))
        self.scans_sent += 1

    def _send_stream_scan(self, t: float, slot: _ScanSlot, generation: int) -> None:
        s = self.stream
        if s is None or s.generation != generation:
            return
        if t < self._data_busy_until - 1e-9:
            self.scans_dropped += 1           # the previous data message is still on the wire
            return
        f = self.settings.faults
        p = s.params
        finite = p.count > 0
        remaining = p.count - s.delivered - 1 if finite else 0
        nth = self.scans_sent + 1
        if f.hardware_error_every and nth % f.hardware_error_every == 0:
            self.scans_sent += 1
            self._data_busy_until = self._send(t, status_reply(self._data_echo(s, max(remaining, 0)), "52"))
            return
        message = scan_message(self._data_echo(s, remaining), "99", self.timer_ms(slot.start),
                               self._values(slot, p), p.width)
        if f.corrupt_every and nth % f.corrupt_every == 0:
            message = _corrupt_first_block(message)
        self._data_busy_until = self._send(t, message)
        self.scans_sent += 1
        s.delivered += 1
        if finite and remaining == 0:
            self.stream = None
            self.laser = False               # SCIP p.10: off again after the last requested scan

    # ------------------------------------------------------------------ ranges

    def _values(self, slot: _ScanSlot, p: _ScanParams) -> list[int]:
        """The raw values of steps ``p.start..p.end`` of one revolution, grouped as requested."""
        m = self.model
        step_deg = 360.0 / m.ares
        step_time = slot.period / m.ares
        raw: list[int] = []
        for first in range(p.start, p.end + 1, CAST_GROUP):
            count = min(CAST_GROUP, p.end + 1 - first)
            t = slot.start + (first + (count - 1) / 2.0) * step_time
            # sensor frame of the range source: 0 deg right, 90 deg ahead, counter-clockwise
            first_deg = 90.0 + (first - m.afrt) * step_deg
            raw += [self._value(r, p.width) for r in self.source.measure_raster(first_deg, step_deg, count, t)]
        return group_values(raw, p.cluster, m.dmin, self.settings.uneven_groups)

    def _value(self, r: float, width: int) -> int:
        m = self.model
        if r == math.inf or r > self.max_range:
            return m.no_echo_code
        mm = round(r * 1000.0)
        if mm < m.dmin:
            return m.too_close_code
        return min(mm, 4095 if width == 2 else 262143)

    # ------------------------------------------------------------------ reporting

    def snapshot(self) -> dict[str, Any]:
        """State for the ground-truth stream."""
        mount = getattr(self.source, "mount", None)
        return {"baud": self.tx.baud if self.settings.link == "rs232" else None, "link": self.settings.link,
                "model": self.model.name, "protocol": "2.0" if self.scip2 else "1.1", "laser": self.laser,
                "streaming": self.stream.echo.decode() if self.stream else None, "time_adjust": self.time_adjust,
                "motor_level": self.motor_level, "bit_rate": self.bit_rate, "timer_ms": self.timer_ms(self.now)
                if math.isfinite(self.now) else None, "commands": self.commands, "errors_sent": self.errors_sent,
                "scans_sent": self.scans_sent, "scans_dropped": self.scans_dropped,
                "mount": ({"x": mount.x, "y": mount.y, "theta": mount.heading} if mount is not None else None)}


def _corrupt_first_block(message: bytes) -> bytes:
    """Changes the checksum character of the first data block (line 4) to another valid one."""
    lines = message.split(b"\n")
    block = bytearray(lines[3])
    block[-1] = ((block[-1] - 0x30 + 1) % 64) + 0x30
    lines[3] = bytes(block)
    return b"\n".join(lines)
