"""Paired final-CES differences of the PDDL road (``planning``) against the former default
(``planning-choice``) and the best static design, from campaigns' ``runs.csv`` (docs/one-road.md).

Mean difference over the fields both flew, its standard error (ddof 1), wins/losses/fields; bold
beyond 2 SE; mission seconds (mean) of both roads.

    python docs/results/one-road/paired.py docs/results/one-road/runs_*.csv
"""

from __future__ import annotations

import csv
import math
import sys
from collections import defaultdict

import numpy as np

NEW, OLD, STATIC = "planning", "planning-choice", "static"


def cell(a: dict[int, float], b: dict[int, float]) -> str:
    """``mean +- SE (wins/losses/fields)`` of ``a - b`` over the fields both flew (bold beyond 2 SE)."""
    common = sorted(set(a) & set(b))
    d = np.array([a[i] - b[i] for i in common])
    if len(d) < 2:
        return "-"
    m, se = float(d.mean()), float(d.std(ddof=1) / math.sqrt(len(d)))
    text = f"{m:+.3f} +- {se:.3f}"
    if se > 0 and abs(m) > 2 * se:
        text = f"**{text}**"
    return f"{text} ({int((d > 1e-9).sum())}/{int((d < -1e-9).sum())}/{len(d)})"


def _records(path: str) -> list[tuple[tuple[str, str, float, str], int, float, float]]:
    """``(model, cost, budget, strategy)``, field index, CES, seconds of every run of a ``runs.csv``
    or of a campaign's ``runs.jsonl`` (a campaign stopped before its report)."""
    out = []
    if path.endswith(".jsonl"):
        import json

        for line in open(path):
            r = json.loads(line)
            m, c, b, label, i = r["key"].split("/")
            strategy = label.split("@")[0].split("~")[0]
            res = r["result"]
            out.append(((m, c, float(b), strategy), int(i), float(res["ces"]),
                        float(res.get("timings", {}).get("total", 0.0))))
        return out
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            out.append(((r["model"], r["cost_model"], float(r["budget_m"]), r["strategy"]),
                        int(r["field_index"]), float(r["ces"]), float(r["t_total"])))
    return out


def main(paths: list[str]) -> None:
    ces: dict[tuple[str, str, float, str], dict[int, float]] = defaultdict(dict)
    secs: dict[tuple[str, str, float, str], list[float]] = defaultdict(list)
    for path in paths:
        for key, seed, value, seconds in _records(path):
            ces[key][seed] = value
            secs[key].append(seconds)
    print(f"| model | cost | budget (m) | fields | {NEW} | {OLD} | {STATIC} | {NEW} - {OLD} "
          f"| {NEW} - {STATIC} | s per mission ({NEW} / {OLD}) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for m, c, b in sorted({k[:3] for k in ces}):
        means = [f"{np.mean(list(ces[(m, c, b, s)].values())):.3f}" if ces.get((m, c, b, s)) else "-"
                 for s in (NEW, OLD, STATIC)]
        pairs = [cell(ces[(m, c, b, NEW)], ces[(m, c, b, y)]) for y in (OLD, STATIC)]
        t = [f"{np.mean(secs[(m, c, b, s)]):.1f}" if secs.get((m, c, b, s)) else "-" for s in (NEW, OLD)]
        n = len(ces[(m, c, b, NEW)])
        print(f"| {m} | {c} | {b:g} | {n} | " + " | ".join(means + pairs) + f" | {t[0]} / {t[1]} |")


if __name__ == "__main__":
    main(sys.argv[1:])
