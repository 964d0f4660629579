"""Parsing ENDPOINT arguments: ``tcp://HOST:PORT``, ``pty:PATH``, or a serial device path."""
from __future__ import annotations

from dataclasses import dataclass


class EndpointSpecError(ValueError):
    """An endpoint argument that cannot be used."""


@dataclass(frozen=True)
class EndpointSpec:
    """A parsed endpoint: ``kind`` is "tcp", "pty" or "serial"."""

    kind: str
    host: str = ""
    port: int = 0
    path: str = ""


def parse_endpoint(text: str, default_port: int | None = None) -> EndpointSpec:
    """Parse an endpoint argument. ``tcp://HOST`` without a port uses ``default_port``;
    ``serial:PATH`` or any other string is a serial device opened with pyserial."""
    t = text.strip()
    if t.startswith("tcp://"):
        rest = t[len("tcp://"):].rstrip("/")
        if rest.startswith("["):                         # [IPv6]:port
            host, sep, port_txt = rest[1:].partition("]")
            if not sep:
                raise EndpointSpecError(f"'{text}': missing ']' in IPv6 address")
            port_txt = port_txt[1:] if port_txt.startswith(":") else port_txt
        elif rest.count(":") == 1:
            host, _, port_txt = rest.partition(":")
        else:
            host, port_txt = rest, ""
        if not host:
            raise EndpointSpecError(f"'{text}': missing host (e.g. tcp://127.0.0.1:8101)")
        if port_txt == "":
            if default_port is None:
                raise EndpointSpecError(f"'{text}': give a port, e.g. tcp://{host}:8102 (0 picks a free one)")
            return EndpointSpec("tcp", host=host, port=default_port)
        try:
            port = int(port_txt)
        except ValueError:
            raise EndpointSpecError(f"'{text}': port '{port_txt}' is not a number") from None
        if not 0 <= port <= 65535:
            raise EndpointSpecError(f"'{text}': port {port} out of range 0..65535")
        return EndpointSpec("tcp", host=host, port=port)
    if t.startswith("pty:"):
        path = t[len("pty:"):]
        if not path:
            raise EndpointSpecError(f"'{text}': pty needs a symlink path, e.g. pty:/tmp/ttyLMS")
        return EndpointSpec("pty", path=path)
    if t.startswith("serial:"):
        t = t[len("serial:"):]
    if not t or "://" in t:
        raise EndpointSpecError(f"'{text}': expected tcp://HOST:PORT, pty:PATH or a serial device path")
    return EndpointSpec("serial", path=t)
