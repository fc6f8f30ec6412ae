"""The example domains' field and journal readers shared by the one-road tests."""

from __future__ import annotations

import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples" / "domains"


def plain_field(tmp_path: Path) -> Path:
    """The examples' 12 x 8 field of 3 m plots without their [pddl] tables (for the shipped domain)."""
    text = (EXAMPLES / "no-fly" / "field.toml").read_text()
    path = tmp_path / "plain.toml"
    path.write_text(text[: text.index("[pddl.facts]")])
    return path


def events(journal: Path, kind: str) -> list[dict]:
    """The journal's events of one kind, in order."""
    return [e for e in map(json.loads, journal.read_text().splitlines()) if e["event"] == kind]
