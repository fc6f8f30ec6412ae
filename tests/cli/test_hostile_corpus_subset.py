"""A fast subset of hostile corpus D (``tests/helpers/hostile_corpus_d.py``), in this process.

The corpus runs one process per case (about 12 minutes for D's 369); here a few of its cases of each
kind that need no process of their own (no environment, no redirected stream, no resource limit, no
simulator, kill or second writer) run through :func:`uavmap.cli.main` in a fresh folder each, and
are judged by the corpus's own classification. Corpus H stays out of the test suite: it is the
held-out check.
"""

from __future__ import annotations

import os
import shutil
import tempfile
import time
from pathlib import Path

import pytest
from helpers.cli import run

from tests.helpers import hostile_corpus as hc
from tests.helpers import hostile_corpus_d as corpus_d
from tests.helpers import hostile_runner as hr

pytestmark = pytest.mark.timeout(120)
PER_KIND = 3
SLOW = ("benchmark", "mission", "plan", "sitl", "fields")
"""Commands left to the corpus: they fly, plan, sample or serve when a check lets them through."""


def _subset() -> list[hc.Case]:
    chosen: list[hc.Case] = []
    counts: dict[str, int] = {}
    for case in corpus_d.cases():
        if not isinstance(case, hc.Case) or case.env or case.stdout or case.stderr or case.expect != "refuse":
            continue
        if not case.argv or case.argv[0] in SLOW or counts.get(case.kind, 0) >= PER_KIND:
            continue
        counts[case.kind] = counts.get(case.kind, 0) + 1
        chosen.append(case)
    return chosen


SUBSET = _subset()


@pytest.mark.parametrize("case", SUBSET, ids=[f"{c.kind}: {c.name}"[:80] for c in SUBSET])
def test_corpus_d_case_is_clean(case: hc.Case, monkeypatch: pytest.MonkeyPatch) -> None:
    d = Path(tempfile.mkdtemp(prefix="corpus-subset-"))
    try:
        hr.materialise(d, case.files)
        before = hc._snapshot(d)
        monkeypatch.chdir(d)
        t0 = time.perf_counter()
        code, out, err = run([a.replace("{d}", str(d)) for a in case.argv])
        outcome, why = hc.classify(case, hc.Run(code, out, err, time.perf_counter() - t0), d, before)
        assert outcome == "clean", (case.name, outcome, why)
    finally:
        os.chdir(tempfile.gettempdir())
        shutil.rmtree(d, ignore_errors=True)


def test_the_subset_covers_several_kinds() -> None:
    assert len({c.kind for c in SUBSET}) >= 8 and len(SUBSET) >= 24
