"""The ablation arms of a campaign beside the paper's Tables 1-2 (``DIR/ablations.md``).

:func:`ablation_table` gives, per model and arm, CES and eps_A/N at 10-50 %, the largest gap to the
paper's column over every 5 % step, the mean signed gap, where the missions end and how far they flew
to 40 % (:mod:`uavmap.campaign.ablation` holds the arms themselves).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from uavmap.campaign.paper_results import paper_value
from uavmap.campaign.tables import Group, checkpoint_means, observed_count


def _group_key(g: Group) -> tuple[str, str, str]:
    return g.model, g.cost_model, g.ablation


def ablation_rows(groups: Sequence[Group], levels: Sequence[int] = tuple(range(5, 55, 5))
                  ) -> list[dict[str, Any]]:
    """Per model x arm: greedy and planning means at each level, and gaps to the paper's columns.

    Parameters
    ----------
    groups : sequence of Group
        The groups of a campaign with ablation arms.
    levels : sequence of int
        Sampling levels, percent.

    Returns
    -------
    list of dict
        ``{"model", "ablation", "greedy": {level: means}, "planning": {...}, "greedy_gap",
        "greedy_bias", "planning_end", "n"}``; ``greedy_gap`` is the largest |ours - paper| CES of the
        greedy column over ``levels`` (where both have a value), ``greedy_bias`` the mean signed gap.
    """
    rows: dict[tuple[str, str, str], dict[str, Any]] = {}
    for g in groups:
        row = rows.setdefault(_group_key(g), {"model": g.model, "cost_model": g.cost_model,
                                              "ablation": g.ablation or "none"})
        column = g.strategy.replace("planning-paper", "planning")
        if column not in ("greedy", "planning", "greedy-constrained"):
            continue
        row[column] = {lv: checkpoint_means(g, lv) for lv in levels}
        row[f"{column}_n"] = len(g.records)
        sampled = [observed_count(r["result"]) / int(r["result"]["n_plots"]) for r in g.records]
        row[f"{column}_end"] = float(np.mean(sampled))
        gaps = []
        for lv in levels:
            ours, paper = row[column][lv], paper_value(g.model, column, lv, "ces")
            if ours is not None and paper is not None:
                gaps.append(ours["ces"] - paper)
        row[f"{column}_gap"] = max((abs(x) for x in gaps), default=math.nan)
        row[f"{column}_bias"] = float(np.mean(gaps)) if gaps else math.nan
    return list(rows.values())


def _cell(means: dict[str, float] | None, key: str, digits: int) -> str:
    return "-" if means is None else f"{means[key]:.{digits}f}"


def ablation_table(rows: Sequence[dict[str, Any]], column: str = "greedy",
                   levels: Sequence[int] = (10, 20, 30, 40, 50)) -> str:
    """Markdown: one line per model x arm, CES (eps_A/N) of ``column`` at ``levels``, paper first.

    The ``max gap`` is over every 5 % step from 5 to 50 %; ``bias`` the mean signed gap; ``dist 40 %``
    the mean distance counted at 40 % (paper greedy: 17784 m on M1, 18774 m on M2).
    """
    head = (["model", "ablation"] + [f"{lv} %" for lv in levels]
            + ["max gap", "bias", "end %", "dist 40 %", "n"])
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    models = sorted({r["model"] for r in rows})
    for model in models:
        cells = [model, f"**paper** ({column})"]
        for lv in levels:
            c, e = paper_value(model, column, lv, "ces"), paper_value(model, column, lv, "eps_per_plot")
            cells.append("-" if c is None else f"{c:.2f} ({e:.2f})")
        d40 = paper_value(model, column, 40, "distance_m")
        cells += ["", "", "", "-" if d40 is None else f"{d40:.0f}", "150"]
        lines.append("| " + " | ".join(cells) + " |")
        for r in rows:
            if r["model"] != model or column not in r:
                continue
            cells = [model, r["ablation"] + ("" if r["cost_model"] == "paper" else f" ({r['cost_model']})")]
            for lv in levels:
                m = r[column][lv]
                cells.append("-" if m is None else f"{m['ces']:.3f} ({m['eps_per_plot']:.3f})")
            m40 = r[column].get(40)
            cells += [f"{r[column + '_gap']:.3f}", f"{r[column + '_bias']:+.3f}",
                      f"{100 * r[column + '_end']:.1f}", "-" if m40 is None else f"{m40['distance_m']:.0f}",
                      str(r[column + "_n"])]
            lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"
