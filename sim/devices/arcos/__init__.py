"""Pioneer P3AT ARCOS firmware emulation (arcos-protocol.md)."""
