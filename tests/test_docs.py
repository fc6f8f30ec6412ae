"""The documentation site builds with zero warnings, offline, and the docstring examples run.

``sphinx-build -W -b html docs OUT`` is what a reader (or Read the Docs) runs; ``-W`` makes any
warning (a broken link, a bad docstring, a page outside the table of contents) fail the test. The
examples in the docstrings (numpydoc ``Examples`` sections) are run with :mod:`doctest`, module by
module, so the API reference shows only examples that work.
"""

from __future__ import annotations

import doctest
import importlib
import os
import subprocess
import sys
from pathlib import Path

import pytest
from test_docstrings import public_modules

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"


def _with_examples() -> list[str]:
    finder = doctest.DocTestFinder(exclude_empty=True)
    out = []
    for name in public_modules():
        module = importlib.import_module(name)
        if any(t.examples for t in finder.find(module, name, module=module)):
            out.append(name)
    return out


@pytest.mark.parametrize("name", _with_examples())
def test_docstring_examples_run(name: str) -> None:
    module = importlib.import_module(name)
    finder = doctest.DocTestFinder(exclude_empty=True)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    cwd = os.getcwd()
    try:
        for test in finder.find(module, name, module=module):
            runner.run(test)
    finally:
        os.chdir(cwd)
    result = runner.summarize(verbose=False)
    assert result.failed == 0, f"{result.failed} of {result.attempted} examples failed in {name}"


def test_every_public_module_is_in_the_api_reference() -> None:
    pages = "".join(p.read_text() for p in (DOCS / "api").glob("*.rst"))
    missing = [m for m in public_modules() if f".. automodule:: {m}\n" not in pages]
    assert not missing, f"add to docs/api/: {missing}"


def test_every_page_is_in_a_table_of_contents() -> None:
    index = (DOCS / "index.md").read_text()
    pages = {p.stem for p in DOCS.glob("*.md")} - {"index"}
    assert {p for p in pages if f"\n{p}\n" not in index} == set()


@pytest.mark.slow
def test_docs_build_without_warnings(tmp_path: Path) -> None:
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    p = subprocess.run([sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html",
                        "-d", str(tmp_path / "doctrees"), str(DOCS), str(tmp_path / "html")],
                       capture_output=True, text=True, timeout=300, env=env, cwd=ROOT)
    assert p.returncode == 0, p.stderr[-4000:]
    assert not p.stderr.strip(), p.stderr[-4000:]
    html = (tmp_path / "html")
    for page in ("index", "glossary", "pddl", "results", "api/core"):
        assert (html / f"{page}.html").is_file(), page
    assert 'id="term-CES"' in (html / "glossary.html").read_text()
