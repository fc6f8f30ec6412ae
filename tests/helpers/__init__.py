"""Helpers shared by the tests: paths, small fields written as TOML, fake campaign runners, SIW instances."""

from __future__ import annotations

from pathlib import Path

TESTS = Path(__file__).resolve().parents[1]
"""The ``tests/`` folder."""
ROOT = TESTS.parent
"""The repository (``domain/``, ``uavmap/``, ``README.md``)."""
DATA = TESTS / "data"
"""Test data files (hand-written PDDL, SIW instances)."""
