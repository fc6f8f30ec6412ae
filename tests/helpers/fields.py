"""Small fields written as real TOML files, the way users bring their own."""

from __future__ import annotations

from pathlib import Path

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
