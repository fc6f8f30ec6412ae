"""The comments of domain/*.pddl point to files that exist (the code moved into packages once)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("domain", sorted((ROOT / "domain").glob("*.pddl")), ids=lambda p: p.name)
def test_every_path_a_domain_header_names_exists(domain: Path) -> None:
    comments = "\n".join(line for line in domain.read_text().splitlines() if line.lstrip().startswith(";"))
    paths = re.findall(r"\b((?:uavmap|planners|docs|domain)/[\w./-]*\w)", comments)
    assert paths or "uav-" in domain.name
    for path in paths:
        assert (ROOT / path).exists(), f"{domain.name} names {path}, which does not exist"
