"""Shared fixtures, the ``sitl`` marker of the MAVLink tests, the kernel warm-up and the xdist groups.

The tests mirror the packages (``tests/<package>/test_*.py``); what they share is in
``tests/helpers/`` (this folder is on ``sys.path`` because this file is here).

The README's command runs the tests on two pytest-xdist workers (``-n 2``) with ``--dist loadgroup``:
every test is in the group of its file (so a module's fixtures are built once and its tests run in
order, as without xdist), and the files that fly ArduPilot's real SITL share one group, so no two
ArduPilot instances race for the cores. Before the workers start, numba's kernel cache is filled
once (``tests/helpers/warm_kernels.py``), not by every process that happens to need a kernel first.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest
from helpers.fields import SMALL_FIELD, write_field

__all__ = ["SMALL_FIELD", "small_field", "write_field"]

@pytest.fixture
def small_field(tmp_path: Path) -> Path:
    """An 8 x 6 field (48 plots) TOML."""
    return write_field(tmp_path)


ARDUPILOT_FILES = ("test_ardupilot.py", "test_wind_ardupilot.py")
"""The files whose tests fly ArduPilot's real SITL (one xdist group: one instance at a time)."""


LONGEST_FIRST = ("ardupilot", "tests/campaign/test_campaign.py", "tests/test_readme.py",
                 "tests/mission/test_one_road.py", "tests/planners/test_siw.py", "tests/test_docs.py",
                 "tests/campaign/test_campaign_robust.py", "tests/vehicle/test_mavlink_mission.py",
                 "tests/mission/test_journal_robust.py", "tests/mission/test_horizon.py",
                 "tests/planners/test_peers.py", "tests/mission/test_mission.py",
                 "tests/cli/test_cli_mission.py")
"""The groups that take longest (1-2 min each, measured 2026-12-24), handed to the xdist workers first
so that no long one starts last while the other worker idles; the rest follow in collection order."""


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Mark every test of a ``test_mavlink_*`` file ``sitl`` (real MAVLink over sockets, a simulator),
    put every test in its file's xdist group (the ArduPilot files in one group) and, in an xdist
    worker, the longest groups first (a test's order within its file is kept)."""
    for item in items:
        if item.path.name.startswith("test_mavlink_"):
            item.add_marker(pytest.mark.sitl)
    if not hasattr(config, "workerinput"):  # the groups matter to xdist's workers only
        return
    groups: dict[pytest.Item, str] = {}
    for item in items:
        marks = [m for m in item.iter_markers() if m.name == "xdist_group"]
        if marks:
            groups[item] = str(marks[0].args[0] if marks[0].args else marks[0].kwargs.get("name", ""))
        else:
            groups[item] = "ardupilot" if item.path.name in ARDUPILOT_FILES else item.nodeid.split("::")[0]
            item.add_marker(pytest.mark.xdist_group(groups[item]))
    rank = {g: i for i, g in enumerate(LONGEST_FIRST)}
    items.sort(key=lambda it: rank.get(groups[it], len(rank)))


KERNEL_MODULES = ("uavmap/belief.py", "uavmap/gains.py", "uavmap/sampling.py", "uavmap/goal_choice.py",
                  "planners/fast.py", "planners/orienteer.py")
"""The modules whose numba kernels the warm-up compiles."""


def _cache_is_warm() -> bool:
    """Whether numba's cache beside the sources holds kernels newer than each of :data:`KERNEL_MODULES`."""
    if os.environ.get("NUMBA_CACHE_DIR"):
        return False
    root = Path(__file__).resolve().parents[1]
    for name in KERNEL_MODULES:
        src = root / name
        index = list((src.parent / "__pycache__").glob(f"{src.stem}.*.nbi"))
        if not src.exists() or not index or max(p.stat().st_mtime for p in index) < src.stat().st_mtime:
            return False
    return True


@pytest.hookimpl(tryfirst=True)
def pytest_sessionstart(session: pytest.Session) -> None:
    """Fill numba's kernel cache before any test (and before xdist starts its workers).

    Two processes, one per core (``tests/helpers/warm_kernels.py``). Not in xdist workers, not with
    ``--collect-only`` or without numba, nor when the cache beside the sources is already newer than
    every module with kernels (a warm checkout: nothing to gain).
    """
    config = session.config
    if hasattr(config, "workerinput") or config.option.collectonly or os.environ.get(
            "UAVMAP_ENGINE", "").lower() == "numpy" or _cache_is_warm():
        return
    script = Path(__file__).parent / "helpers" / "warm_kernels.py"
    t0 = time.monotonic()
    procs = [subprocess.Popen([sys.executable, str(script), part], stdout=subprocess.DEVNULL,
                              stderr=subprocess.PIPE, text=True) for part in ("planners", "uavmap")]
    errors = []
    for p in procs:
        try:
            err = p.communicate(timeout=900)[1].strip()
        except subprocess.TimeoutExpired:
            p.kill()
            err = p.communicate()[1].strip() + "\ntimed out after 900 s"
        if p.returncode != 0:
            errors.append(err.splitlines()[-1] if err else f"exit code {p.returncode}")
    reporter = config.pluginmanager.get_plugin("terminalreporter")
    if reporter is not None:
        took = f"numba kernels warmed in {time.monotonic() - t0:.0f} s"
        reporter.write_line(took + (f" (warm-up failed, not a test: {errors[0]})" if errors else ""))


# Property-based tests (tests/test_fuzz.py): a fixed, small run for CI, a long one to soak.
# `pytest --hypothesis-profile soak tests/test_fuzz.py` runs 50 times more examples per test.
from hypothesis import HealthCheck, settings  # noqa: E402

settings.register_profile("ci", max_examples=12, derandomize=True, deadline=None, print_blob=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("soak", max_examples=600, derandomize=False, deadline=None, print_blob=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("ci")
