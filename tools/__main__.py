"""``python -m tools <command>``: the recording tools (run from the repository root)."""

from __future__ import annotations

import argparse
import importlib
import sys

# command -> (module, help); modules are imported only when their command runs
COMMANDS = {
    "import-carmen": ("import_carmen", "CARMEN laser logs (FLASER, ROBOTLASER1) to MCAP, poses included"),
    "mission-report": ("mission", "how a simulated IED mission went: landmarks against the ground truth"),
    "plot": ("plot", "PNG of a scan (second derivative, breakpoints) or a top view of a run"),
    "record": ("record", "an LMS200 (serial port, TCP, or the emulator) to MCAP: raw bytes and scans"),
    "replay": ("replay", "MCAP to LMS200 telegrams on a serial port, pty or TCP"),
    "soak": ("soak", "the simulated mission for an hour: heap, RSS, rates and recording size every minute"),
}


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m tools", description="Tools around MCAP robot recordings.")
    sub = p.add_subparsers(dest="command", required=True)
    for name, (module, help_text) in COMMANDS.items():
        mod = importlib.import_module(f"tools.{module}")
        sp = sub.add_parser(name, help=help_text, description=(mod.__doc__ or help_text).strip(),
                            formatter_class=argparse.RawDescriptionHelpFormatter)
        mod.add_arguments(sp)
        sp.set_defaults(run=mod.main)
    return p


def main(argv=None) -> int:
    args = parser().parse_args(argv)
    return args.run(args)


if __name__ == "__main__":
    sys.exit(main())
