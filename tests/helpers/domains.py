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


def assert_episode_replans(run_dir: Path, folder: Path, index: int = 1) -> None:
    """Episode ``index`` of a mission flown with ``--problems folder``: its file is the problem the
    journal's sha256 names, ``uavmap plan`` on it gives the journaled plan, and the ``pddl`` package
    reads it."""
    import hashlib

    from pddl import parse_problem

    from tests.helpers.cli import run

    ep = events(run_dir / "journal.jsonl", "episode")[index]
    name = ep["info"]["problem_file"]
    assert hashlib.sha256((folder / name).read_bytes()).hexdigest() == ep["info"]["problem_sha256"]
    code, out, err = run(["plan", str(folder / "domain.pddl"), str(folder / name), "--planner", "orienteer",
                          "--json"])
    assert code == 0, err
    assert json.loads(out)["plan"] == ep["info"]["plan"]
    assert parse_problem(folder / name).name == "uav-coverage-episode"
