"""Paired final CES on seeds 7000-7004: ``planning`` flying each plan whole (``whole``) against
re-planning every 5 observations (``planning`` of the ``h5`` files), ``planning-choice`` and
``static`` (the ``h5`` files); mean +- SE (wins/losses/fields), ``**`` beyond 2 SE.

    python docs/results/one-road/fresh-7000/compare.py
"""

from __future__ import annotations

import csv
import math
import statistics as st
from pathlib import Path

HERE = Path(__file__).resolve().parent
SEEDS = range(7000, 7005)


def load() -> dict[tuple, float]:
    """Final CES by (model, cost, budget, arm, seed)."""
    rows = {}
    for tag in ("h5", "whole"):
        for f in sorted(HERE.glob(f"runs_{tag}_*.csv")):
            for r in csv.DictReader(open(f)):
                arm = "whole" if tag == "whole" else r["strategy"]
                key = (r["model"], r["cost_model"], float(r["budget_m"]), arm, int(r["seed"]))
                rows[key] = float(r["ces"])
    return rows


def diff(rows: dict[tuple, float], a: str, b: str, cell: tuple) -> str:
    """``a - b`` paired over the seeds both flew."""
    both = [s for s in SEEDS if cell + (a, s) in rows and cell + (b, s) in rows]
    xs = [rows[cell + (a, s)] - rows[cell + (b, s)] for s in both]
    if len(xs) < 2:
        return "-"
    m, se = st.mean(xs), st.stdev(xs) / math.sqrt(len(xs))
    wins, losses = sum(x > 0 for x in xs), sum(x < 0 for x in xs)
    return f"{m:+.3f} +- {se:.3f} ({wins}/{losses}/{len(xs)})" + (" **" if se > 0 and abs(m) > 2 * se else "")


def main() -> None:
    rows = load()
    pairs = [("whole", "planning"), ("whole", "planning-choice"), ("whole", "static"),
             ("planning", "planning-choice"), ("planning", "static")]
    print("| model | cost | budget (m) | whole - every 5 | whole - planning-choice | whole - static "
          "| every 5 - planning-choice | every 5 - static |")
    print("|---|---|---|---|---|---|---|---|")
    for cell in sorted({k[:3] for k in rows}):
        cols = " | ".join(diff(rows, a, b, cell) for a, b in pairs)
        print(f"| {cell[0]} | {cell[1]} | {cell[2]:g} | {cols} |")


if __name__ == "__main__":
    main()
