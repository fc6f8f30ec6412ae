"""A fake mission runner for campaign tests: deterministic, instant, importable by worker processes."""

from __future__ import annotations

import hashlib
import time

import numpy as np

from uavmap.campaign import Record, RunSpec


def fake_runner(spec: RunSpec) -> Record:
    """A record shaped like :func:`uavmap.campaign.run_one`'s, a pure function of the spec."""
    seed = int(hashlib.sha256(spec.key.encode()).hexdigest()[:8], 16)
    rng = np.random.default_rng(seed)
    n = 40
    stop = int(round((spec.stop_at or 1.0) * n))
    if spec.strategy == "planning":
        stop = min(stop, 15 + int(rng.integers(0, 5)))
    eps, ces, dist = 0.8, 0.35, 0.0
    trace, cps = [], [{"sampled": 0.0, "observed": 0, "eps_per_plot": eps, "ces": ces, "distance_m": 0.0,
                       "replans": 0}]
    for k in range(1, stop + 1):
        dist += float(rng.uniform(5, 60))
        eps -= float(rng.uniform(0, 0.02))
        ces += float(rng.uniform(0, 0.015))
        trace.append([round(dist, 2), round(eps, 4), round(ces, 4)])
        if k % 2 == 0:
            cps.append({"sampled": round(k / n, 4), "observed": k, "eps_per_plot": round(eps, 4),
                        "ces": round(ces, 4), "distance_m": round(dist, 2), "replans": k // 6})
    time.sleep(0.002)
    result = {"strategy": spec.strategy, "model": spec.model, "seed": spec.seed, "n_plots": n,
              "observed": stop, "distance_m": round(dist, 2), "budget_m": spec.budget_m,
              "replans": stop // 6, "eps_per_plot": round(eps, 4), "ces": round(ces, 4),
              "checkpoints": cps, "trace": trace, "stop_reason": "stop-at",
              "timings": {"belief": 0.0, "gains": 0.0, "planning": 0.0, "flight": 0.0,
                          "total": time.perf_counter() % 1}}
    return {"key": spec.key, "run": spec.to_dict(), "result": result, "wall_s": 0.01}


def failing_runner(spec: RunSpec) -> Record:
    """Fails every greedy run (as a crashing mission would), flies the others."""
    if spec.strategy == "greedy":
        return {"key": spec.key, "run": spec.to_dict(), "error": "RuntimeError: boom"}
    return fake_runner(spec)
