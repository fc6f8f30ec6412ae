"""Fill numba's on-disk kernel cache before the tests start (``python tests/helpers/warm_kernels.py PART``).

A fresh checkout (CI) has an empty cache, and every process that needs a kernel before some process
has written it compiles it again: the campaigns' spawned workers and the CLI subprocesses each paid
tens of seconds, several at once. ``tests/conftest.py`` runs the two parts of this script in two
processes at the start of the session (one per core); afterwards every process loads the kernels
from the cache. Kernels not reached here are compiled on first use, as before. Nothing here is a
test: it asserts nothing and the tests do not rely on it (a failure only costs time).
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path


def planners() -> None:
    """The search kernels of planners/fast.py (SIW, the portfolio's greedy searches)."""
    from planners.search import warm_up

    warm_up()


def uavmap() -> None:
    """Belief, Gibbs, gain and goal-choice kernels and the orienteer engine's, through short missions."""
    # this folder is sys.path[0] (tests/ is not: its planners/ would hide the planners package)
    from cli import run  # type: ignore[import-not-found]
    from fields import write_field  # type: ignore[import-not-found]

    from uavmap.belief import warm_up

    warm_up()
    runs = []
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp)
        field = write_field(d)
        # not planning-paper: its SIW compiles planners/fast.py, which the other part is compiling
        for i, extra in enumerate((["--strategy", "planning"], ["--strategy", "greedy"])):
            runs.append(run(["mission", "--field", str(field), "--budget", "300", "--quiet", "--out",
                             str(d / f"m{i}"), *extra]))
    failed = [err for code, _, err in runs if code != 0]
    if failed:
        sys.exit(f"warm-up mission failed: {failed[0]}")


if __name__ == "__main__":
    {"planners": planners, "uavmap": uavmap}[sys.argv[1]]()
