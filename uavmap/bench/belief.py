"""``uavmap bench belief``: speed of the belief layer, side by side in one run.

Prints one LBP run on the paper's 425-plot field (M1 and M2, 40 observed plots) with the numba
kernel, the numpy kernel and a straightforward reference (per-message Python loop over numpy
vectors, the way pgmpy-style message passing is written) with the ratio; a warm-started update after
one more observation; the full gain sweep (all unobserved plots x K clampings, threaded and on
one thread) and the :class:`~uavmap.gains.GainTracker` update per step of a greedy mission (one
thread); one LBP run on a 300 x 300 field; 150 Gibbs maps; and the
LBP cost per plot from 50 x 50 to 300 x 300 to show it grows linearly.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from collections.abc import Callable
from functools import partial

import numpy as np

from uavmap.belief import Belief, warm_up
from uavmap.field import Field, paper_field
from uavmap.gains import GainTracker, expected_gains
from uavmap.mrf import PairwiseMRF, m1, m2
from uavmap.sampling import sample_maps

TARGETS_S = {"lbp_425": 0.002, "gain_sweep": 0.1, "tracker_update_M1": 0.003, "tracker_update_M2": 0.008,
             "lbp_300x300": 0.5, "gibbs_150": 3.0}


def reference_lbp(mrf: PairwiseMRF, evidence: dict[int, int], tol: float = 1e-6,
                  max_iter: int = 300) -> tuple[np.ndarray, int]:
    """Plain loopy BP: a dict of messages, one Python-level update per message, numpy for vectors.

    Same sequential schedule and stopping rule as :class:`~uavmap.belief.Belief`; the reference the
    benchmark compares against (and a cross-check in the tests).
    """
    k = mrf.n_classes
    unary = mrf.unary / mrf.unary.sum(axis=1, keepdims=True)
    for i, x in evidence.items():
        unary[i] = np.eye(k)[x]
    table: dict[tuple[int, int], np.ndarray] = {}
    for e, (i, j) in enumerate(mrf.edges.tolist()):
        table[(i, j)] = mrf.pairwise[e]
        table[(j, i)] = mrf.pairwise[e].T
    nbrs = [list(map(int, a)) for a in mrf.neighbours]
    msg = {key: np.full(k, 1.0 / k) for key in table}
    it = 0
    while it < max_iter:
        it += 1
        delta = 0.0
        for i in range(mrf.n_vars):
            for j in nbrs[i]:
                cav = unary[i].copy()
                for u in nbrs[i]:
                    if u != j:
                        cav = cav * msg[(u, i)]
                new = cav @ table[(i, j)]
                new = new / new.sum()
                delta = max(delta, float(np.abs(new - msg[(i, j)]).max()))
                msg[(i, j)] = new
        if delta < tol:
            break
    marg = np.array([unary[i] * np.prod([msg[(u, i)] for u in nbrs[i]] or [np.ones(k)], axis=0)
                     for i in range(mrf.n_vars)])
    return marg / marg.sum(axis=1, keepdims=True), it


def _tracker_steps(model: PairwiseMRF, ev: dict[int, int], steps: int) -> dict[str, float]:
    """Greedy steps from ``ev`` (observe the plot of highest gain, then update the tracker), timed.

    Observations take the class of one Gibbs map; one thread, as in a campaign worker.
    """
    truth = sample_maps(model, 1, seed=7, sweeps=50)[0]
    b = Belief(model, ev)
    tracker = GainTracker(b, workers=1)
    t_obs, t_upd, rec = [], [], []
    for _ in range(steps):
        g = tracker.gains
        p = int(np.argmax(np.where(np.isfinite(g), g, -np.inf)))
        t0 = time.perf_counter()
        b.observe(p, int(truth[p]))
        t1 = time.perf_counter()
        tracker.update(p)
        t2 = time.perf_counter()
        t_obs.append(t1 - t0)
        t_upd.append(t2 - t1)
        rec.append(tracker.recomputed)
    return {"steps": steps, "median_s": statistics.median(t_upd), "mean_s": statistics.fmean(t_upd),
            "recomputed": statistics.fmean(rec), "observe_s": statistics.median(t_obs)}


def _observe_copy(b: Belief, plot: int) -> None:
    """Observe class 1 at ``plot`` on a copy of ``b`` (a warm-started update)."""
    b.copy().observe(plot, 1)


def _time(fn: Callable[[], object], reps: int) -> float:
    """Median wall time of ``reps`` calls, seconds."""
    times = []
    for _ in range(max(1, reps)):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def _evidence(mrf: PairwiseMRF, n_obs: int, seed: int) -> dict[int, int]:
    """``n_obs`` random plots observed with their classes in one Gibbs map of ``mrf``."""
    rng = np.random.default_rng(seed)
    truth = sample_maps(mrf, 1, seed=seed, sweeps=50)[0]
    plots = rng.choice(mrf.n_vars, size=n_obs, replace=False)
    return {int(i): int(truth[i]) for i in plots}


def run(args: argparse.Namespace) -> int:
    """Run the benchmark and print its figures (a table, or JSON with ``--json``)."""
    quick = bool(getattr(args, "quick", False))
    reps = 5 if quick else 30
    out: dict[str, object] = {}
    t = time.perf_counter()
    warm_up()
    out["numba_load_s"] = time.perf_counter() - t
    rows: list[tuple[str, str, str]] = []

    field = paper_field()
    for name, model in (("M1", m1(field)), ("M2", m2(field))):
        ev = _evidence(model, 40, seed=1)
        Belief(model, ev, engine="numpy")
        t_nb = _time(partial(Belief, model, ev), reps)
        t_np = _time(partial(Belief, model, ev, engine="numpy"), max(1, reps // 5))
        t0 = time.perf_counter()
        ref, ref_it = reference_lbp(model, ev)
        t_ref = time.perf_counter() - t0
        b = Belief(model, ev)
        err = float(np.abs(ref - b.marginals).max())
        free = next(i for i in range(model.n_vars) if i not in ev)
        t_warm = _time(partial(_observe_copy, b, free), reps)
        out[f"lbp_425_{name}"] = {"numba_s": t_nb, "numpy_s": t_np, "reference_s": t_ref,
                                  "ratio_reference_over_numba": t_ref / t_nb, "sweeps": b.iterations,
                                  "reference_sweeps": ref_it, "max_diff_vs_reference": err,
                                  "warm_update_s": t_warm}
        rows.append((f"LBP 425 plots {name}, 40 observed (numba)", _fmt(t_nb),
                     f"{b.iterations} sweeps, {target_note('lbp_425', t_nb)}"))
        rows.append(("  same, numpy kernel", _fmt(t_np), f"{t_np / t_nb:.1f}x numba"))
        rows.append(("  same, reference per-message loop", _fmt(t_ref),
                     f"{t_ref / t_nb:.0f}x numba; max |diff| {err:.1e}"))
        rows.append(("  warm update after 1 more observation", _fmt(t_warm), ""))

        expected_gains(b)
        t_g = _time(partial(expected_gains, b), max(1, reps // 5))
        t_g1 = _time(partial(expected_gains, b, workers=1), max(1, reps // 5))
        n_c = model.n_vars - len(ev)
        out[f"gain_sweep_{name}"] = {"seconds": t_g, "seconds_one_thread": t_g1, "candidates": n_c,
                                     "clampings": n_c * model.n_classes}
        rows.append((f"gain sweep {name}: {n_c} plots x {model.n_classes} classes", _fmt(t_g),
                     target_note("gain_sweep", t_g)))
        rows.append(("  same, one thread", _fmt(t_g1), ""))
        tr = _tracker_steps(model, ev, 10 if quick else 40)
        out[f"gain_tracker_update_{name}"] = tr
        rows.append((f"  GainTracker.update per greedy step ({tr['steps']} steps, one thread)",
                     _fmt(tr["median_s"]), f"mean {_fmt(tr['mean_s'])}, {tr['recomputed']:.0f} plots "
                     f"recomputed; observe {_fmt(tr['observe_s'])}"))

    sizes = [50, 100, 200, 300] if not quick else [50, 150, 300]
    scaling = []
    for side in sizes:
        model = m1(Field.grid(side, side, 3.0))
        ev = _evidence(model, model.n_vars // 100, seed=side)
        r = 1 if side >= 200 else 3
        bb = Belief(model, ev)
        t_s = _time(partial(Belief, model, ev), r)
        scaling.append({"side": side, "plots": model.n_vars, "seconds": t_s,
                        "us_per_plot": 1e6 * t_s / model.n_vars, "sweeps": bb.iterations})
    big = scaling[-1]
    out["lbp_300x300"] = big
    rows.append(("LBP 300 x 300 = 90000 plots M1, 1% observed", _fmt(big["seconds"]),
                 f"{big['sweeps']} sweeps, {target_note('lbp_300x300', big['seconds'])}"))
    out["scaling"] = scaling
    for s in scaling:
        rows.append((f"  scaling: {s['side']} x {s['side']}", _fmt(s["seconds"]),
                     f"{s['us_per_plot']:.2f} us/plot, {s['sweeps']} sweeps"))

    for name, model in (("M1", m1(field)), ("M2", m2(field))):
        sample_maps(model, 1, seed=0)
        t_m = _time(partial(sample_maps, model, 150, seed=0), 1)
        out[f"gibbs_150_{name}"] = {"seconds": t_m, "sweeps": 200}
        rows.append((f"150 Gibbs maps {name} (200 sweeps each)", _fmt(t_m), target_note("gibbs_150", t_m)))

    out["targets_s"] = dict(TARGETS_S)
    if getattr(args, "json", False):
        print(json.dumps(out, indent=2))
        return 0
    print(f"uavmap bench belief  (numba kernels loaded in {out['numba_load_s']:.2f} s)")
    width = max(len(r[0]) for r in rows)
    for label, value, note in rows:
        print(f"{label:<{width}}  {value:>10}  {note}")
    return 0


TARGETS_S = {"lbp_425": 2e-3, "gain_sweep": 0.2, "lbp_300x300": 0.5, "gibbs_150": 3.0}
"""The speed targets, seconds (the "target" column of docs/speed.md): one LBP run on the paper's field, a full
gain sweep, one LBP run on 90,000 plots, 150 Gibbs maps."""


def target_note(name: str, seconds: float) -> str:
    """``target <= 0.2 s``, with ``MISSED`` appended when ``seconds`` is over it.

    Examples
    --------
    >>> target_note("gain_sweep", 0.08)
    'target <= 0.2 s'
    >>> target_note("gain_sweep", 0.25)
    'target <= 0.2 s: MISSED'
    """
    limit = TARGETS_S[name]
    text = f"target <= {limit:g} s" if limit >= 0.1 else f"target <= {limit * 1e3:g} ms"
    return text if seconds <= limit else f"{text}: MISSED"


def _fmt(seconds: float) -> str:
    if seconds < 1e-3:
        return f"{seconds * 1e6:.0f} us"
    if seconds < 1.0:
        return f"{seconds * 1e3:.2f} ms"
    return f"{seconds:.2f} s"
