"""SICK LMS200 firmware emulation (lms200-protocol.md)."""
