"""The one movement model: leg costs, waypoints and costs to many agree with each other and the field."""

from __future__ import annotations

import math

import numpy as np
import pytest

from uavmap.errors import InputError
from uavmap.field import Field, paper_field
from uavmap.movement import Movement, plot_xy
from uavmap.pddl import EpisodeState, ProblemGenerator
from uavmap.pddl.writer import num


@pytest.fixture(scope="module")
def field() -> Field:
    return paper_field()


def test_leg_costs_are_euclidean_or_manhattan(field):
    a, b = (1.5, 1.5), (10.5, 13.5)
    assert Movement(field, "direct").cost(a, b) == pytest.approx(math.hypot(9.0, 12.0))
    assert Movement(field, "grid").cost(a, b) == pytest.approx(21.0)


@pytest.mark.parametrize("kind", ["direct", "grid"])
def test_plot_costs_agree_with_point_costs_and_costs_to_many(field, kind):
    mv = Movement(field, kind)
    rng = np.random.default_rng(3)
    plots = rng.choice(field.n_plots, size=30, replace=False)
    start = plot_xy(field, int(plots[0]))
    many = mv.costs_from(start, plots)
    for p, c in zip(plots, many):
        assert c == pytest.approx(mv.cost(start, plot_xy(field, int(p))))
        assert c == pytest.approx(mv.plot_cost(int(plots[0]), int(p)))
        assert mv.path_cost(start, int(p)) == pytest.approx(c)


def test_grid_paths_are_an_l_and_direct_paths_one_leg(field):
    a, b = plot_xy(field, 0), 30
    bx, by = plot_xy(field, b)
    assert Movement(field, "direct").path(a, b) == [(bx, by)]
    corner, end = Movement(field, "grid").path(a, b)
    assert end == (bx, by) and corner == (bx, a[1])  # along x first, then y
    assert Movement(field, "grid").path((bx, 0.5), b) == [(bx, by)]  # already aligned: one leg


def test_tour_cost_is_the_sum_of_its_legs(field):
    mv = Movement(field, "direct")
    pts = [plot_xy(field, p) for p in (0, 40, 7, 0)]
    assert mv.tour_cost(pts) == pytest.approx(sum(mv.cost(a, b) for a, b in zip(pts, pts[1:])))
    assert mv.tour_cost(pts[:1]) == 0.0


def test_the_pddl_problem_uses_the_same_distances():
    f = Field.grid(5, 4, 3.0)
    for kind in ("direct", "grid"):
        gen = ProblemGenerator(f, kind, "numeric", 3.6)
        text = gen.text(EpisodeState(position=7, home=0, goals=[19, 3], budget_m=200.0))
        mv = Movement(f, kind)
        for p in gen.objects(EpisodeState(position=7, home=0, goals=[19, 3])):
            assert f"(= (home-dist p{p}) {num(mv.plot_cost(p, 0))})" in text


def test_unknown_movement_is_refused(field):
    with pytest.raises(InputError, match="--movement: unknown movement model 'diagonal'"):
        Movement(field, "diagonal")
