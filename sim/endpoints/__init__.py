"""Endpoints: where a device's bytes go. TCP servers, pseudo-terminals and real serial ports."""
