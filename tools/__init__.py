"""Command-line tools around MCAP recordings: record, replay, import-carmen, plot.

Run from the repository root as ``python -m tools <command> --help``. The recording format (topics,
schemas, the ``laser_range_scan`` extension of ``foxglove.LaserScan``) is described in
docs/recordings.md; the Java side (``edu.robotics.recording.FlightRecorder``,
``edu.robotics.ScanReplay``) reads and writes the same files.
"""
