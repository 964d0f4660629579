"""Access to the shared protocol vectors (``../shared/docs/vectors`` from the repository root)."""
from __future__ import annotations

from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parents[2]
VECTOR_DIR = REPO_ROOT / ".." / "shared" / "docs" / "vectors"


def load_vectors(filename: str) -> dict[str, tuple[bytes, str]]:
    """``name -> (bytes, meaning)`` from a vector file; skips the test when the file is absent."""
    path = VECTOR_DIR / filename
    if not path.is_file():
        pytest.skip(f"protocol vectors not available: {path} (expected the shared docs next to the repository)")
    out: dict[str, tuple[bytes, str]] = {}
    for line in path.read_text(encoding="utf-8").splitlines():
        if not line.strip():
            continue
        name, hexbytes, meaning = line.split("\t")
        out[name] = (bytes.fromhex(hexbytes), meaning)
    return out
