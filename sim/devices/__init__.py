"""Sans-IO device firmware emulations (no sockets, no sleeps: bytes and times in, timed bytes out)."""
