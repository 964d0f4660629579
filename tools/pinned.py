"""Checks that a Python environment holds every requirement at the version it is pinned to.

``python -m tools.pinned requirements.txt`` reads the file (and the files it includes with ``-r``),
compares every ``name==version`` pin with what is installed (``importlib.metadata``), prints each
missing or different package, and exits 0 when all match, 1 when one does not, 2 when the
interpreter itself is older than the project's Python. ``run-tests`` and ``run-demo`` run it to
decide whether ``.venv`` must be (re)installed: an old environment without, say, ``mcap_ros2`` would
otherwise make the tests that need it skip without anyone noticing. Standard library only, so it
runs in any environment, however broken.
"""

from __future__ import annotations

import re
import sys
from importlib import metadata
from pathlib import Path
from typing import Callable, Iterator, Optional

MIN_PYTHON = (3, 11)
_PIN = re.compile(r"^([A-Za-z0-9][A-Za-z0-9._-]*)\s*==\s*([^\s;#]+)\s*$")


def normalize(name: str) -> str:
    """The comparable form of a distribution name (PEP 503): lower case, runs of -_. as one -."""
    return re.sub(r"[-_.]+", "-", name).lower()


def pins(path: Path) -> Iterator[tuple[str, str, str]]:
    """Every pin of a requirements file and the files it includes: (name, version, where)."""
    for number, raw in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        if line.startswith(("-r ", "--requirement ")):
            yield from pins(path.parent / line.split(None, 1)[1])
            continue
        m = _PIN.match(line)
        if not m:
            raise ValueError(f"{path}:{number}: '{raw.strip()}' is not pinned as name==version")
        yield m.group(1), m.group(2), f"{path}:{number}"


def installed_version(name: str) -> Optional[str]:
    """The installed version of a distribution, or None when it is not installed."""
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return None


def problems(path: Path, version_of: Callable[[str], Optional[str]] = installed_version) -> list[str]:
    """One line per pin that the environment does not meet."""
    out = []
    seen = set()
    for name, wanted, where in pins(path):
        if normalize(name) in seen:
            continue
        seen.add(normalize(name))
        have = version_of(name)
        if have is None:
            out.append(f"{where}: {name}=={wanted} is not installed")
        elif have != wanted:
            out.append(f"{where}: {name}=={wanted} is pinned, {have} is installed")
    return out


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print("usage: python -m tools.pinned REQUIREMENTS_FILE", file=sys.stderr)
        return 2
    if sys.version_info < MIN_PYTHON:
        print(f"Python {sys.version.split()[0]} is older than the project's {'.'.join(map(str, MIN_PYTHON))}",
              file=sys.stderr)
        return 2
    found = problems(Path(argv[0]))
    for p in found:
        print(p)
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
