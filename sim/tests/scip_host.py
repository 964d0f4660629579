"""Host side of SCIP 2.0 for the Hokuyo tests, written independently of the emulator's codec: the
shared vector file (escaped-text format, scip2-protocol.md Appendix A), a message splitter and
checks, so tests do not verify the emulator with its own code."""
from __future__ import annotations

from dataclasses import dataclass

import pytest

from sim.tests.vectors import VECTOR_DIR


def load_scip_vectors() -> dict[str, bytes]:
    """``name -> bytes`` from ``scip2-lines.txt``; skips the test when the file is absent."""
    path = VECTOR_DIR / "scip2-lines.txt"
    if not path.is_file():
        pytest.skip(f"SCIP vectors not available: {path} (expected the shared docs next to the repository)")
    out: dict[str, bytes] = {}
    for line in path.read_text(encoding="latin-1").splitlines():
        if line.strip():
            name, text, _meaning = line.split("\t")
            out[name] = unescape(text)
    return out


def unescape(text: str) -> bytes:
    """Undo the three escapes: backslash-n, backslash-r, double backslash."""
    out = bytearray()
    i = 0
    while i < len(text):
        c = text[i]
        if c == "\\":
            n = text[i + 1]
            out += {"n": b"\n", "r": b"\r", "\\": b"\\"}[n]
            i += 2
        else:
            out += c.encode("latin-1")
            i += 1
    return bytes(out)


def sum_char(content: bytes) -> int:
    total = 0
    for b in content:
        total = (total + b) & 0xFF
    return (total & 0x3F) + 0x30


def value(chars: bytes) -> int:
    v = 0
    for c in chars:
        assert 0x30 <= c <= 0x6F, f"not a SCIP character: {c:#x}"
        v = v * 64 + (c - 0x30)
    return v


@dataclass
class Message:
    """One message as the host splits it: lines without LF, up to the empty line."""

    lines: list[bytes]
    end_time: float = 0.0

    @property
    def echo(self) -> bytes:
        return self.lines[0]

    @property
    def status(self) -> bytes:
        """The status characters (checksum verified), or the single SCIP 1.1 character."""
        s = self.lines[1]
        if len(s) == 1:
            return s
        assert len(s) == 3 and s[2] == sum_char(s[:2]), f"bad status line {s!r}"
        return s[:2]

    @property
    def body(self) -> list[bytes]:
        return self.lines[2:]

    def parameters(self) -> dict[str, str]:
        """VV/PP/II body lines, each checked (the ';' is not summed)."""
        out = {}
        for line in self.body:
            assert line[-2:-1] == b";" and line[-1] == sum_char(line[:-2]), f"bad parameter line {line!r}"
            name, _, v = line[:-2].partition(b":")
            out[name.decode()] = v.decode()
        return out

    def scan(self, width: int) -> tuple[int, list[int]]:
        """Time stamp and values of a scan message; every line's checksum verified."""
        t = self.body[0]
        assert len(t) == 5 and t[4] == sum_char(t[:4]), f"bad time line {t!r}"
        data = b""
        blocks = self.body[1:]
        for i, b in enumerate(blocks):
            assert b[-1] == sum_char(b[:-1]), f"bad checksum in block {i + 1}"
            assert len(b) - 1 == 64 or i == len(blocks) - 1, f"short block {i + 1} is not the last"
            data += b[:-1]
        assert len(data) % width == 0
        return value(t[:4]), [value(data[i:i + width]) for i in range(0, len(data), width)]


class MessageSplitter:
    """Cuts the device's output into messages at the empty line."""

    def __init__(self) -> None:
        self._pending = b""
        self._lines: list[bytes] = []

    def feed(self, data: bytes, t: float = 0.0) -> list[Message]:
        self._pending += data
        out = []
        while b"\n" in self._pending:
            line, self._pending = self._pending.split(b"\n", 1)
            if line:
                self._lines.append(line)
            elif self._lines:
                out.append(Message(self._lines, t))
                self._lines = []
        return out
