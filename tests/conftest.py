"""Shared fixtures: small fields written as real TOML files, the way users bring their own."""

from __future__ import annotations

from pathlib import Path

import pytest

SMALL_FIELD = """\
[field]
name = "small"
plot_size = 3.0
width = {w}
height = {h}
home = [0, 0]

[field.geo]
lat = 43.5296
lon = 1.4990
heading = 0.0
alt = 10.0
"""


def write_field(directory: Path, w: int = 8, h: int = 6, name: str = "small.toml") -> Path:
    """A geo-referenced ``w x h`` field of 3 m plots as a TOML file."""
    path = directory / name
    path.write_text(SMALL_FIELD.format(w=w, h=h))
    return path


@pytest.fixture
def small_field(tmp_path: Path) -> Path:
    """An 8 x 6 field (48 plots) TOML."""
    return write_field(tmp_path)


# Property-based tests (tests/test_fuzz.py): a fixed, small run for CI, a long one to soak.
# `pytest --hypothesis-profile soak tests/test_fuzz.py` runs 50 times more examples per test.
from hypothesis import HealthCheck, settings  # noqa: E402

settings.register_profile("ci", max_examples=12, derandomize=True, deadline=None, print_blob=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("soak", max_examples=600, derandomize=False, deadline=None, print_blob=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("ci")
