"""Run ``uavmap`` in this process and check how it refuses bad input (shared by the fuzz tests)."""

from __future__ import annotations

import io
import re
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path

from uavmap.cli import main


def run(argv: list[str]) -> tuple[int, str, str]:
    """``uavmap ARGV`` in this process: exit code, stdout, stderr."""
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        try:
            code = main(argv)
        except SystemExit as e:
            code = e.code if isinstance(e.code, int) else 2
    return int(code), out.getvalue(), err.getvalue()


def snapshot(folder: Path) -> dict[str, bytes]:
    """Every file under ``folder`` and its bytes."""
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def assert_refused(argv: list[str], folder: Path | None = None, needles: tuple[str, ...] = (),
                   pattern: str | None = None) -> str:
    """Run and check: exit 2, exactly one stderr line naming ``needles``, no traceback, nothing changed."""
    before = snapshot(folder) if folder is not None else None
    code, _, err = run(argv)
    lines = err.strip().splitlines()
    assert code == 2, (argv, code, err)
    assert len(lines) == 1, (argv, err)
    assert lines[0].startswith("uavmap: error: ") and "Traceback" not in err, err
    for n in needles:
        assert n in lines[0], (n, lines[0])
    if pattern is not None:
        assert re.search(pattern, lines[0]), (pattern, lines[0])
    if folder is not None:
        assert snapshot(folder) == before, "a refused command changed files"
    return lines[0]
