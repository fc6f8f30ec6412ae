"""Shared fixtures, and the ``sitl`` marker of the MAVLink tests.

The tests mirror the packages (``tests/<package>/test_*.py``); what they share is in
``tests/helpers/`` (this folder is on ``sys.path`` because this file is here).
"""

from __future__ import annotations

from pathlib import Path

import pytest
from helpers.fields import SMALL_FIELD, write_field

__all__ = ["SMALL_FIELD", "small_field", "write_field"]

@pytest.fixture
def small_field(tmp_path: Path) -> Path:
    """An 8 x 6 field (48 plots) TOML."""
    return write_field(tmp_path)


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Mark every test of a ``test_mavlink_*`` file ``sitl`` (real MAVLink over sockets, a simulator)."""
    for item in items:
        if item.path.name.startswith("test_mavlink_"):
            item.add_marker(pytest.mark.sitl)
