"""Expected quality gain of a picture: the star approximation against exact enumeration."""

from __future__ import annotations

import numpy as np
import pytest

from uavmap.belief import Belief
from uavmap.camera import CameraModel, Level, adjacent_confusion, rgb
from uavmap.field import Field, paper_field
from uavmap.mrf import m1, m2
from uavmap.pictures import STAR_TOL, exact_picture_gain, picture_gains, score_set, star_expectation


def _camera(p: float) -> CameraModel:
    return CameraModel("t", (Level(1.0, footprint=(1, 1), correct=p), Level(2.0, footprint=(3, 1), correct=p),
                             Level(3.0, footprint=(3, 3), correct=p)))


CASES = [((3, 2), 4, "M1"), ((3, 2), 4, "M2"), ((3, 3), 3, "M1"), ((4, 3), 2, "M2")]


@pytest.mark.slow
@pytest.mark.parametrize("shape, k, model", CASES)
@pytest.mark.parametrize("p", [1.0, 0.7])
def test_star_gain_is_within_its_tolerance_of_exact_enumeration(shape: tuple[int, int], k: int, model: str,
                                                                 p: float) -> None:
    f = Field.grid(*shape)
    mrf = (m1 if model == "M1" else m2)(f, k=k)
    cam = _camera(p)
    errors = []
    for evidence in ({}, {0: 1}):
        b = Belief(mrf, evidence, tol=1e-10)
        g = picture_gains(b, cam)
        for lv in range(cam.n_levels):
            for c in range(f.n_plots):
                fp = cam.footprint(f, c, lv)
                if k ** (len(fp) + f.n_plots) > 5e6:
                    continue  # too many (reading, state) pairs to enumerate here
                exact = exact_picture_gain(b, cam, c, lv)
                errors.append(abs(g[lv, c] - exact) / len(score_set(f, fp)[0]))
                assert g[lv, c] >= -1e-9
    assert len(errors) >= 2 * f.n_plots
    assert max(errors) <= STAR_TOL
    assert np.mean(errors) <= STAR_TOL / 2


def test_a_perfect_one_plot_picture_gains_its_uncertainty_plus_its_neighbours() -> None:
    b = Belief(m1(Field.grid(5, 4)))
    cam = _camera(1.0)
    g = picture_gains(b, cam, levels=[0])
    marg = b.marginals
    # the covered plot becomes certain: 1 - max P; each neighbour gains from knowing its class
    for c in (0, 7, 12):
        assert g[0, c] > 1 - marg[c].max()
    assert np.isnan(g[1]).all() and np.isnan(g[2]).all()


def test_observed_plots_gain_nothing_more_from_a_perfect_camera() -> None:
    f = Field.grid(3, 1)
    b = Belief(m1(f), {0: 1, 1: 2, 2: 0})
    assert np.allclose(picture_gains(b, _camera(1.0)), 0.0)


def test_gain_grows_with_accuracy_and_vanishes_for_a_blind_camera() -> None:
    b = Belief(m2())
    gains = [picture_gains(b, _camera(p), levels=[1])[1, 212] for p in (0.5, 0.7, 0.9, 1.0)]
    assert all(b2 > b1 > 0 for b1, b2 in zip(gains, gains[1:]))
    blind = CameraModel("blind", (Level(1.0, footprint=(3, 3), confusion=np.full((4, 4), 0.25)),))
    assert np.abs(picture_gains(b, blind)).max() < 1e-9


def test_star_expectation_enumerates_every_reading() -> None:
    rng = np.random.default_rng(0)
    prior = rng.dirichlet(np.ones(3), size=2)
    views = [adjacent_confusion(0.6, 3)[None].repeat(2, axis=0), rng.dirichlet(np.ones(3), size=(2, 3))]
    by_hand = np.zeros(2)
    for j in range(2):
        for o1 in range(3):
            for o2 in range(3):
                by_hand[j] += max(prior[j, k] * views[0][j, k, o1] * views[1][j, k, o2] for k in range(3))
    assert np.allclose(star_expectation(prior, views), by_hand)


def test_paper_field_rgb_gains_grow_with_footprint() -> None:
    g = picture_gains(Belief(m1(paper_field())), rgb())
    best = np.nanmax(g, axis=1)
    assert np.all(np.diff(best) > 0) and np.all(g > 0)


def test_readings_already_taken_from_a_level_are_no_news() -> None:
    b = Belief(m1(paper_field()))
    cam = rgb()
    seen = np.zeros((cam.n_levels, 425), dtype=bool)
    fresh = picture_gains(b, cam, seen=seen)
    assert np.array_equal(fresh, picture_gains(b, cam))
    seen[1] = True  # every plot read from level 1 already: a level-1 picture tells nothing
    g = picture_gains(b, cam, seen=seen)
    assert np.allclose(g[1], 0.0) and np.array_equal(g[[0, 2, 3]], fresh[[0, 2, 3]])
    seen[1] = False
    seen[2, cam.footprint(paper_field(), 212, 2)] = True
    g = picture_gains(b, cam, seen=seen)
    assert g[2, 212] < fresh[2, 212] and g[2, 0] == fresh[2, 0]
