"""Eq. 4: the windowed sweep against full-model LBP, bestPlots' coverage rule, the tracker."""

import numpy as np
import pytest

from uavmap.belief import Belief
from uavmap.field import Field
from uavmap.gains import (
    WINDOW_TOL,
    GainTracker,
    best_plots,
    default_n,
    direct_gains,
    expected_gains,
    neighbourhoods,
)
from uavmap.mrf import PairwiseMRF, m1, m2


def _evidence(mrf, m, seed):
    rng = np.random.default_rng(seed)
    from uavmap.sampling import sample_maps

    truth = sample_maps(mrf, 1, seed=seed, sweeps=30)[0]
    return {int(i): int(truth[i]) for i in rng.choice(mrf.n_vars, m, replace=False)}


@pytest.mark.parametrize("make", [m1, m2])
def test_fast_sweep_equals_direct_eq4(make):
    mrf = make(Field.grid(12, 10, 3.0))
    b = Belief(mrf, _evidence(mrf, 10, 0))
    fast = expected_gains(b)
    plots = [i for i in range(0, mrf.n_vars, 3) if i not in b.evidence]
    ref = direct_gains(b, plots=plots)
    assert np.abs(fast[plots] - ref[plots]).max() < WINDOW_TOL
    assert np.all(np.isneginf(fast[list(b.evidence)]))


def test_gain_is_an_increase_over_the_radius():
    f = Field.grid(9, 9, 3.0)
    b = Belief(m1(f))
    g = expected_gains(b, radius_m=0.0)
    # with r = 0 only the plot itself counts: gain = 1 - max_k P(x_i = k)
    assert np.allclose(g, 1 - b.marginals.max(axis=1), atol=1e-6)
    hoods = neighbourhoods(b.mrf, 12.0)
    assert len(hoods.score_set(40)) == 49 and hoods.score_set(40)[0] == 40


def test_models_without_geometry_use_hops():
    f = Field.grid(8, 8, 3.0)
    src = m2(f)
    mrf = PairwiseMRF(src.unary, src.edges, src.pairwise)  # as read from a UAI file
    b = Belief(mrf, {0: 1, 40: 2})
    hoods = neighbourhoods(mrf, 6.0)
    assert len(hoods.score_set(27)) == 13  # a diamond of two hops
    g = expected_gains(b, radius_m=6.0)
    ref = direct_gains(b, radius_m=6.0, plots=[9, 27, 63])
    assert np.abs(g[[9, 27, 63]] - ref[[9, 27, 63]]).max() < WINDOW_TOL


def test_best_plots_coverage_rule():
    mrf = m1()
    ev = _evidence(mrf, 40, 1)
    b = Belief(mrf, ev)
    g = expected_gains(b)
    best = best_plots(g, mrf, ev)
    assert len(best) == default_n(425) == 21
    banned = set(ev) | {int(j) for i in ev for j in mrf.field.neighbours[i]}
    assert not banned & set(best)
    assert list(g[best]) == sorted(g[best], reverse=True)
    assert best_plots(g, mrf.field, ev, 3) == best[:3]


def test_tracker_recomputes_only_near_plots():
    mrf = m1()
    b = Belief(mrf, _evidence(mrf, 40, 2))
    tracker = GainTracker(b)
    free = next(i for i in range(212, 425) if i not in b.evidence)
    b.observe(free, 2)
    done = tracker.update(free)
    assert 0 < len(done) < 200
    assert np.isneginf(tracker.gains[free])
    full = expected_gains(b)
    ok = np.isfinite(full)
    assert np.abs(full[ok] - tracker.gains[ok]).max() < 0.05


def test_influence_window_follows_the_tillage():
    f = Field.grid(20, 14, 3.0)
    hoods = neighbourhoods(m2(f))  # strong coupling along x, weak across
    c = 7 * 20 + 10
    win = hoods.window(c)
    dc, dr = np.abs(f.cols[win] - f.cols[c]), np.abs(f.rows[win] - f.rows[c])
    assert dc.max() > dr.max() + 2
    assert set(hoods.score_set(c)) <= set(win) and hoods.window(c)[0] == c
    iso = neighbourhoods(m1(f)).window(c)
    assert np.abs(f.cols[iso] - f.cols[c]).max() == np.abs(f.rows[iso] - f.rows[c]).max()


def test_fast_sweep_on_an_anisotropic_field_and_threads_agree():
    mrf = m2(Field.grid(18, 8, 3.0))
    b = Belief(mrf, _evidence(mrf, 12, 4))
    one = expected_gains(b, workers=1)
    assert np.array_equal(np.isfinite(one), np.isfinite(expected_gains(b, workers=2)))
    ok = np.isfinite(one)
    assert np.abs(one[ok] - expected_gains(b, workers=2)[ok]).max() < 1e-12
    plots = [i for i in range(1, mrf.n_vars, 4) if i not in b.evidence]
    ref = direct_gains(b, plots=plots)
    assert np.abs(one[plots] - ref[plots]).max() < WINDOW_TOL


@pytest.mark.parametrize("rule", ["sum", "plot"])
def test_tracker_rules_follow_full_recompute_over_greedy_steps(rule):
    mrf = m1(Field.grid(14, 10, 3.0))
    from uavmap.sampling import sample_maps

    truth = sample_maps(mrf, 1, seed=5, sweeps=30)[0]
    b = Belief(mrf, _evidence(mrf, 6, 5))
    tracker = GainTracker(b, rule=rule)
    for _ in range(8):
        g = tracker.gains
        p = int(np.argmax(np.where(np.isfinite(g), g, -np.inf)))
        b.observe(p, int(truth[p]))
        tracker.update(p)
        assert 0 < tracker.recomputed < mrf.n_vars
    full = expected_gains(b)
    ok = np.isfinite(full)
    assert np.array_equal(ok, np.isfinite(tracker.gains))
    assert np.abs(full[ok] - tracker.gains[ok]).max() < 0.1
    with pytest.raises(Exception, match="rule"):
        GainTracker(b, rule="nope")
