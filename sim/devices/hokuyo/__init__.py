"""Hokuyo URG laser (SCIP 2.0) emulation."""
