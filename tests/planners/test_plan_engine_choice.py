"""``uavmap plan`` without ``--planner``: the next engine when the first errs (B2), and what siw
refuses to maximise (B3). Real engines: siw in process, ENHSP through its jar."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from tests.helpers.cli import assert_refused, run
from uavmap.field import paper_field
from uavmap.pddl.orienteering import OrienteeringEpisode, OrienteeringGenerator
from uavmap.planning import available_engines
from uavmap.planning.command import candidate_engines, load_pddl
from uavmap.planning.engines import effective_kind

SQUARE_DOMAIN = """(define (domain square)
  (:requirements :numeric-fluents)
  (:functions (x))
  (:action inc :parameters () :precondition (< (x) 10) :effect (increase (x) 1)))
"""
SQUARE_PROBLEM = """(define (problem nine) (:domain square)
  (:init (= (x) 0))
  (:goal (>= (* (x) (x)) 9)))
"""


@pytest.mark.skipif("enhsp" not in available_engines(), reason="needs up-enhsp (and Java)")
def test_plan_hands_over_to_the_next_engine_when_siw_errs(tmp_path: Path) -> None:
    """B2: siw refuses the non-linear goal ``x * x >= 9`` after reading it; ENHSP takes the kind."""
    (tmp_path / "d.pddl").write_text(SQUARE_DOMAIN)
    (tmp_path / "p.pddl").write_text(SQUARE_PROBLEM)
    argv = ["plan", str(tmp_path / "d.pddl"), str(tmp_path / "p.pddl"), "--json", "--timeout", "30"]
    code, out, err = run(argv)
    res = json.loads(out)
    assert code == 0 and res["status"] == "solved" and res["engine"] == "enhsp", (out, err)
    assert res["plan"] == ["(inc)", "(inc)", "(inc)"]
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("uavmap plan: siw: ") and "trying enhsp" in lines[0], err
    assert "non-linear" in res["message"]
    # named, siw is not replaced: its error is the answer
    code, out, _ = run(argv + ["--planner", "siw"])
    assert code == 1 and json.loads(out)["status"] == "error" and json.loads(out)["engine"] == "siw"


def test_plan_refuses_to_maximise_with_siw(tmp_path: Path) -> None:
    """B3: on the orienteering variant (maximise the collected reward) siw and iw are unsupported,
    never "solved" with nothing collected nor "unsolvable"; the automatic choice skips them."""
    field = paper_field()
    rng = np.random.default_rng(3)
    plots = [int(p) for p in rng.choice(np.arange(1, field.n_plots), 5, replace=False)]
    episode = OrienteeringEpisode(0, field.home, {p: int(rng.integers(1, 500)) for p in plots}, set(), 300.0)
    dom, prob = OrienteeringGenerator(field, obs_cost_m=20.0).write(episode, tmp_path, {"model": "M1"})
    for name in ("siw", "iw"):
        assert_refused(["plan", str(dom), str(prob), "--planner", name], None,
                       ("does not support", "FINAL_VALUE (maximised)"))
    auto = candidate_engines(effective_kind(load_pddl(dom, prob)), maximise=True)
    assert auto[0] == "net-benefit" and "siw" not in auto and "iw" not in auto
