"""The domain checker: nine realistic mistakes in an edited domain or problem, each named with its
file and line (``FILE:LINE: what is wrong``), before unified-planning sees the files."""

from __future__ import annotations

from pathlib import Path

import pytest

from uavmap.errors import InputError
from uavmap.field import Field
from uavmap.pddl import EpisodeState, ProblemGenerator
from uavmap.pddl.domain import DOMAIN_DIR, check_problem_file, domain_info

DOMAIN = (DOMAIN_DIR / "uav-numeric.pddl").read_text()


def _line_of(text: str, needle: str) -> int:
    return text[: text.index(needle)].count("\n") + 1


# (name, text replaced, replacement, what the message must say)
DOMAIN_MISTAKES = [
    ("missing paren", "(link ?from ?to)", "(link ?from ?to", "')' is missing"),
    ("undeclared predicate", "(not (observed ?p))", "(not (visited ?p))", "visited"),
    ("wrong arity of link", "(link ?from ?to)", "(link ?from)", "'link' takes 2"),
    ("wrong arity of at", "(at ?to)\n", "(at ?to ?from)\n", "'at' takes 1"),
    ("undeclared variable", "(increase (flown) (dist ?from ?to))", "(increase (flown) (dist ?form ?to))",
     "?form"),
    ("unknown type", "(?from ?to - plot)", "(?from ?to - plto)", "plto"),
    ("misspelled requirement", ":numeric-fluents", ":numeric-fluent", ":numeric-fluent"),
    ("undeclared function", "(dist ?from ?to) (home-dist ?to)", "(distance ?from ?to) (home-dist ?to)",
     "distance"),
]


@pytest.mark.parametrize("name,old,new,says", DOMAIN_MISTAKES, ids=[m[0] for m in DOMAIN_MISTAKES])
def test_domain_mistake_named_with_file_and_line(tmp_path, name, old, new, says):
    assert old in DOMAIN
    at = DOMAIN.index(old)
    text = DOMAIN[:at] + new + DOMAIN[at + len(old):]
    path = tmp_path / "edited.pddl"
    path.write_text(text)
    with pytest.raises(InputError) as err:
        domain_info(path)
    e = err.value
    assert Path(str(e.path)) == path
    assert e.line == _line_of(text, new), (name, e.render())
    assert says in str(e), e.render()


def test_problem_missing_paren_reported_where_it_is(tmp_path):
    """A ')' missing at line 7 of a 425-plot problem is reported at line 7, not at its end."""
    gen = ProblemGenerator(Field.grid(25, 17, 3.0), "grid")
    text = gen.text(EpisodeState(position=0, home=0, goals=[5, 300], observed={7}, budget_m=900.0))
    lines = text.splitlines()
    target = next(i for i, ln in enumerate(lines) if ln.strip().startswith("(observed"))
    lines[target] = lines[target].rstrip()[:-1]  # drop its ')'
    path = tmp_path / "problem.pddl"
    path.write_text("\n".join(lines) + "\n")
    info = domain_info(DOMAIN_DIR / "uav-numeric.pddl")
    with pytest.raises(InputError) as err:
        check_problem_file(path, info)
    assert Path(str(err.value.path)) == path
    assert err.value.line == target + 1 < 20, err.value.render()


def test_the_shipped_domains_pass():
    for name in ("uav-numeric.pddl", "uav-cost.pddl"):
        info = domain_info(DOMAIN_DIR / name)
        assert "goto" in info.actions
