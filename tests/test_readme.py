"""The README's tour and main command run as written, so the README cannot drift from the CLI.

Every line of the tour is parsed by the real parser; every self-contained line is executed in a
fresh folder (missions cut short with ``--stop-at``, fewer Gibbs maps), in the order the README gives
(``plan`` reads what ``pddl`` wrote). Lines that serve forever, take minutes or need a killed mission
are parsed only, each with the test that covers it.
"""

from __future__ import annotations

import importlib.util
import json
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

from uavmap.cli import build_parser

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()

NOT_RUN = {
    "uavmap mission --vehicle mavlink": "binds MAVLink ports; flown in tests/vehicle/test_mavlink_mission.py",
    "uavmap mission --resume": "needs a killed mission; tests/cli/test_cli_mission.py kills and resumes one",
    "uavmap benchmark": "a campaign takes minutes; tests/campaign/test_campaign.py runs small ones",
    "uavmap sitl": "serves until interrupted; tests/simulator/",
    "uavmap bench": "a benchmark measures speed, it is not a test",
}
"""Tour lines only parsed, by prefix, with where they are covered."""

FASTER = {"uavmap mission": ["--stop-at", "0.05"], "uavmap fields": ["--count", "4"]}
"""Arguments appended to keep executed lines short (argparse: the last value wins)."""

NEEDS = {"--planner symk": "up_symk", "--planner enhsp": "up_enhsp", "--planner lapkt": "lapkt"}
"""Lines that need an optional engine (marked ``[engines]`` in the README) and its module."""


def _block(marker: str) -> str:
    m = re.search(rf"<!-- {marker} -->\s*```sh\n(.*?)```", README, re.S)
    assert m, f"README has no <!-- {marker} --> block"
    return m.group(1)


def tour_lines() -> list[str]:
    lines = []
    for raw in _block("tour").splitlines():
        cmd = raw.split(" #", 1)[0].strip()
        if cmd:
            lines.append(cmd)
    return lines


def _skip_reason(cmd: str) -> str | None:
    return next((why for prefix, why in NOT_RUN.items() if cmd.startswith(prefix)), None)


def test_tour_is_found_and_marks_engine_lines() -> None:
    lines = tour_lines()
    assert len(lines) >= 10 and all(cmd.startswith("uavmap ") for cmd in lines)
    for raw in _block("tour").splitlines():
        if any(flag in raw for flag in NEEDS):
            assert "[engines]" in raw, f"mark the optional engine: {raw}"


@pytest.mark.parametrize("cmd", tour_lines())
def test_every_tour_line_parses(cmd: str) -> None:
    args = build_parser().parse_args(shlex.split(cmd)[1:])
    assert getattr(args, "handler", None) is not None


@pytest.fixture(scope="module")
def tour_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    d = tmp_path_factory.mktemp("tour")
    (d / "examples").symlink_to(ROOT / "examples")
    return d


@pytest.mark.slow
@pytest.mark.parametrize("cmd", [c for c in tour_lines() if _skip_reason(c) is None])
def test_tour_line_runs(cmd: str, tour_dir: Path) -> None:
    for flag, module in NEEDS.items():
        if flag in cmd and importlib.util.find_spec(module) is None:
            pytest.skip(f"needs {module}: pip install -e '.[engines]'")
    argv = shlex.split(cmd)[1:]
    argv += next((extra for prefix, extra in FASTER.items() if cmd.startswith(prefix)), [])
    p = subprocess.run([sys.executable, "-m", "uavmap", *argv], cwd=tour_dir, capture_output=True,
                       text=True, timeout=240)
    assert p.returncode == 0, f"{cmd}\n{p.stderr}"
    assert "Traceback" not in p.stderr and p.stdout.strip()
    if "--json" in argv:
        json.loads(p.stdout)


@pytest.mark.slow
def test_main_command_writes_the_files_the_readme_lists(tmp_path: Path) -> None:
    main = _block("main-command").strip().split(" && ")[-1]
    assert main.startswith(".venv/bin/uavmap mission --out runs/first")
    argv = shlex.split(main)[1:] + ["--stop-at", "0.03", "--quiet"]
    p = subprocess.run([sys.executable, "-m", "uavmap", *argv], cwd=tmp_path, capture_output=True,
                       text=True, timeout=240)
    assert p.returncode == 0, p.stderr
    sentence = README[README.index("`runs/first/` then holds"):]
    sentence = sentence[:sentence.index("\n\n")]
    listed = set(re.findall(r"`([\w.]+\.(?:html|json|png|geojson|jsonl|tif))`", sentence))
    written = {f.name for f in (tmp_path / "runs" / "first").iterdir()}
    assert listed == written
    assert "report.html" in p.stdout


def test_readme_is_a_front_page() -> None:
    """At most 250 lines; the rest lives in docs/ (issue #25), and every page it links to exists."""
    assert len(README.splitlines()) <= 250
    for target in re.findall(r"\]\((docs/[^)#]+)", README):
        assert (ROOT / target).exists(), target
    assert "## Results" in README and "| question" in README


def test_tour_lines_over_two_minutes_say_so_with_a_quick_variant() -> None:
    """A tour line that runs for long says it in capitals and names a quick variant."""
    for raw in _block("tour").splitlines():
        comment = raw.split(" #", 1)[1] if " #" in raw else ""
        assert re.match(r"\s*(\d|about|seconds|until|OVER)", comment), f"say how long it runs: {raw}"
        if "OVER" in comment:
            assert "quick" in comment, raw
    assert "uavmap benchmark --out campaign/" in _block("tour")


def test_bench_belief_targets_match_the_docs() -> None:
    from uavmap.bench.belief import TARGETS_S, target_note

    speed = (ROOT / "docs" / "speed.md").read_text()
    table = speed[speed.index("`uavmap bench belief`"):]
    table = table[:table.index("\n\n", table.index("|"))]
    stated = re.findall(r"\|\s*<= ([\d.]+) (ms|s)\s*\|", table)
    assert sorted(float(v) * (1e-3 if u == "ms" else 1.0) for v, u in stated) == sorted(TARGETS_S.values())
    for name, limit in TARGETS_S.items():
        assert "MISSED" not in target_note(name, limit) and target_note(name, 1.5 * limit).endswith("MISSED")
