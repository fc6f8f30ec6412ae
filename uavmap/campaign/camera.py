"""The camera benchmark: strategies with altitude choice against static and two-stage baselines.

``uavmap benchmark --camera NAME|FILE --budgets 1000 2000 3000 4500`` flies, on every field (field
``i``: seed ``S + i``) of every model, at every budget (each budget a mission of its own, the same
budget and home reserve for all):

- ``planning``: goals by expected picture gain, planned with their climbs (altitude choice);
- ``lawnmower@L`` for every level ``L`` of the camera (static coverage from one altitude);
- ``two-stage``: a high survey, then low pictures where uncertain;
- ``plot``: the paper's planning strategy (``planning-paper``, with ``use_budget``) and the perfect
  one-plot camera (a reference column);
- optionally ``camera-greedy`` and ``planning-adaptive`` (the planner without its covering pass)
  (``--strategies``).

It writes ``runs.jsonl`` (one line per run, flushed at once; a re-run skips the runs it holds) and
``table_camera.md``: per model and budget, CES and eps_A/N (mean +- standard error over fields) of
every strategy, and the paired difference in CES of ``planning`` against the best single-altitude
lawnmower (best by mean at that budget), against ``two-stage`` and, when flown, against
``planning-adaptive``. Each strategy's cells are over the fields it was flown on; a paired difference
is over the fields both were flown on (its count is printed).
"""

from __future__ import annotations

import json
import math
import os
import time
from collections.abc import Iterable
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from uavmap.errors import InputError

CAMERA_STRATEGIES = ("planning", "lawnmower", "two-stage", "plot", "camera-greedy", "planning-adaptive")
"""Strategy names the camera benchmark knows (``lawnmower`` stands for one run per level)."""

DEFAULT_STRATEGIES = ("planning", "lawnmower", "two-stage", "plot")


@dataclass(frozen=True)
class CameraRun:
    """One mission of the camera benchmark."""

    model: str
    seed: int
    budget_m: float
    label: str
    strategy: str
    camera: str
    level: int | None
    cost_model: str

    @property
    def key(self) -> str:
        """A unique key (the runs file is keyed on it)."""
        return f"{self.model}|{self.seed}|{self.budget_m:g}|{self.label}|{self.cost_model}|{self.camera}"


def camera_runs(models: Iterable[str], fields: int, seed: int, budgets: Iterable[float], camera: str,
                strategies: Iterable[str], cost_model: str) -> list[CameraRun]:
    """Every run of a camera benchmark, in a fixed order."""
    from uavmap.camera import load_camera

    cam = load_camera(camera)
    runs = []
    strategies = list(strategies)
    for s in strategies:
        if s not in CAMERA_STRATEGIES:
            raise InputError(f"unknown strategy {s!r} for the camera benchmark (known: "
                             f"{', '.join(CAMERA_STRATEGIES)})", field="--strategies")
    for i in range(fields):  # field-major: any prefix of the runs is a paired, balanced set
        for model in models:
            for b in budgets:
                for s in strategies:
                    if s == "lawnmower":
                        runs += [CameraRun(model, seed + i, float(b), _mower(cam, lv), "lawnmower", camera,
                                           lv, cost_model) for lv in range(cam.n_levels)]
                    elif s == "plot":
                        runs.append(CameraRun(model, seed + i, float(b), "plot", "planning-paper", "plot",
                                              None, cost_model))
                    else:
                        runs.append(CameraRun(model, seed + i, float(b), s, s, camera, None, cost_model))
    return runs


def _mower(cam: Any, level: int) -> str:
    return f"lawnmower@{cam.levels[level].altitude_m:g}m"


def run_camera(run: CameraRun) -> dict[str, Any]:
    """Fly one run and return its record."""
    from uavmap.mission import MissionConfig, run_mission

    t = time.perf_counter()
    cfg = MissionConfig(model=run.model, seed=run.seed, strategy=run.strategy, budget_m=run.budget_m,
                        cost_model=run.cost_model, camera=run.camera, level=run.level,
                        use_budget=run.camera == "plot")
    r = run_mission(cfg)
    episodes = max(r.replans, 1)
    return {**asdict(run), "key": run.key, "ces": r.ces, "eps_per_plot": r.eps_per_plot,
            "distance_m": r.distance_m, "pictures": r.pictures, "observed": len(r.observed),
            "replans": r.replans, "seconds": time.perf_counter() - t,
            "planning_s_per_episode": r.timings.get("planning", 0.0) / episodes,
            "gains_s_per_episode": r.timings.get("gains", 0.0) / episodes}


def read_runs(out: str | Path) -> dict[str, dict[str, Any]]:
    """The records of ``out/runs.jsonl`` by key (a line cut short by a crash is skipped)."""
    path = Path(out) / "runs.jsonl"
    done: dict[str, dict[str, Any]] = {}
    if path.exists():
        for line in path.read_text().splitlines():
            try:
                rec = json.loads(line)
            except json.JSONDecodeError:
                continue
            done[rec["key"]] = rec
    return done


def folder_records(out: str | Path, camera: str, cost_model: str) -> list[dict[str, Any]]:
    """Every record of the folder flown with ``camera`` (or the plot camera) and ``cost_model``.

    Campaigns into one folder add up: a later command with more fields or other strategies adds
    its runs, and the tables cover them all.
    """
    return [r for r in read_runs(out).values()
            if r["cost_model"] == cost_model and r["camera"] in (camera, "plot")]


def run_camera_benchmark(runs: list[CameraRun], out: str | Path,
                         workers: int | None = None) -> list[dict[str, Any]]:
    """Fly the runs not yet in ``out/runs.jsonl`` (local processes), then return every record."""
    folder = Path(out)
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "runs.jsonl"
    done = read_runs(folder)
    todo = [r for r in runs if r.key not in done]
    workers = workers or min(2, os.cpu_count() or 1)
    os.environ.setdefault("UAVMAP_GAIN_THREADS", "1")
    with path.open("a") as fh:
        if workers <= 1:
            results: Iterable[dict[str, Any]] = map(run_camera, todo)
            for rec in results:
                fh.write(json.dumps(rec) + "\n")
                fh.flush()
                done[rec["key"]] = rec
        else:
            with ProcessPoolExecutor(workers) as pool:
                for rec in pool.map(run_camera, todo, chunksize=1):
                    fh.write(json.dumps(rec) + "\n")
                    fh.flush()
                    done[rec["key"]] = rec
    return [done[r.key] for r in runs]


def _mean_se(values: list[float]) -> tuple[float, float]:
    a = np.asarray(values, dtype=float)
    if len(a) == 0:
        return math.nan, math.nan
    return float(a.mean()), float(a.std(ddof=1) / math.sqrt(len(a))) if len(a) > 1 else math.nan


def paired_cell(by: dict[str, dict[int, float]], a: str, b: str | None) -> str:
    """``mean +- s.e. (t s.e., n fields)`` of ``a - b`` over the fields both were flown on, or ``-``."""
    if b is None or a not in by or b not in by:
        return "-"
    seeds = sorted(set(by[a]) & set(by[b]))
    if not seeds:
        return "-"
    d = _mean_se([by[a][s] - by[b][s] for s in seeds])
    t = f", {d[0] / d[1]:+.1f} s.e." if d[1] > 1e-9 else ""
    return f"{d[0]:+.3f} +- {d[1]:.3f} ({len(seeds)} fields{t})"


def camera_table(records: list[dict[str, Any]]) -> str:
    """The markdown tables: CES and eps_A/N per budget and strategy, and the paired differences."""
    out = []
    models = sorted({r["model"] for r in records})
    for model in models:
        recs = [r for r in records if r["model"] == model]
        budgets = sorted({r["budget_m"] for r in recs})
        labels = list(dict.fromkeys(r["label"] for r in recs))
        n_fields = len({r["seed"] for r in recs})
        camera = next((r["camera"] for r in recs if r["camera"] != "plot"), "plot")
        out += [f"### {model}: CES / eps_A/N (mean +- s.e. over {n_fields} fields), "
                f"cost model {recs[0]['cost_model']}, camera {camera}",
                "", "| budget (m) | " + " | ".join(labels) + " |", "|---|" + "---|" * len(labels)]
        for b in budgets:
            cells = []
            for lab in labels:
                cell = [r for r in recs if r["budget_m"] == b and r["label"] == lab]
                ces = _mean_se([r["ces"] for r in cell])
                eps = _mean_se([r["eps_per_plot"] for r in cell])
                n = f" ({len(cell)} fields)" if len(cell) != n_fields else ""
                cells.append(f"{ces[0]:.3f} +- {ces[1]:.3f} / {eps[0]:.3f}{n}")
            out.append(f"| {b:g} | " + " | ".join(cells) + " |")
        others = ["two-stage"] + [lab for lab in ("planning-adaptive",) if lab in labels]
        out += ["", "| budget (m) | best lawnmower | planning - best lawnmower (CES, paired) | "
                + " | ".join(f"planning - {o} (CES, paired)" for o in others) + " |",
                "|---|---|---|" + "---|" * len(others)]
        for b in budgets:
            at = [r for r in recs if r["budget_m"] == b]
            by = {lab: {r["seed"]: r["ces"] for r in at if r["label"] == lab} for lab in labels}
            mows = [lab for lab in labels if lab.startswith("lawnmower@") and by[lab]]
            best = max(mows, key=lambda lab: np.mean(list(by[lab].values()))) if mows else None
            row = [f"{b:g}", best or "-"] + [paired_cell(by, "planning", o) for o in [best, *others]]
            out.append("| " + " | ".join(row) + " |")
        plan = [r for r in recs if r["label"] == "planning"]
        if plan:
            per_ep = _mean_se([r["planning_s_per_episode"] + r["gains_s_per_episode"] for r in plan])
            out += ["", f"planning seconds (gains + plan) per episode, the covering pass counted as one, "
                    f"mean over missions: {per_ep[0]:.2f} s; "
                    f"mission wall time planning {np.mean([r['seconds'] for r in plan]):.1f} s", ""]
    return "\n".join(out) + "\n"
