"""Where the tests find the repository, their data and their pins, wherever a test file sits in ``tests/``."""

from __future__ import annotations

from pathlib import Path

TESTS = Path(__file__).resolve().parent
"""The tests root (``tests/``): its helpers are importable (pyproject's ``pythonpath``)."""
ROOT = TESTS.parent
"""The repository (``src/``, ``tools/``)."""
DATA = TESTS / "data"
"""Test data shipped with the repository (each folder says its source and licence)."""
GOLDEN = TESTS / "golden"
"""Pinned outputs (see ``_golden``)."""
ARTIFACTS = TESTS / "artifacts"
"""Screenshots and reports the tests leave for a reader (gitignored)."""
