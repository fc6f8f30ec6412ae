"""Campaign reports: the paper's tables side by side, raw CSV, Fig. 4 curves and the summary.

Everything here is computed from the per-run records of :mod:`uavmap.campaign.campaign` (``runs.jsonl``), so a
report can be rebuilt at any time from a campaign folder.

Aggregation rules
-----------------
- A table row (``5%``, ``10%``, ...) is the mean over the runs whose mission reached that share of
  plots observed; the ``n`` column says how many did (a planning mission ends near 40-45%).
- A quality-vs-distance curve is the mean over runs of each run's step function (the quality after its
  last observation at or before that distance, the prior's at 0 m, the final map's after the mission
  ended), on a common grid of ``step_m`` metres.
- "At budget" reads the mean curve at the campaign budget; the area under the curve (AUC) is its mean
  value over ``[0, budget]`` (so an AUC of CES is a share, like CES).
"""

from __future__ import annotations

import csv
import io
import json
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from uavmap.campaign.campaign import CampaignSpec, Record, model_name, strategy_label
from uavmap.campaign.paper_results import paper_value

STYLES = {"planning": "-", "planning-tour": (0, (1, 1)), "planning-sweep": (0, (3, 1)),
          "planning-paper": (0, (5, 1, 1, 1)), "greedy": ":", "greedy-constrained": "--", "static": "-.",
          "random": (0, (1, 4))}
"""Line styles as in the paper's Fig. 4 (planning plain, greedy dotted, greedy-constrained dashed)."""


@dataclass(frozen=True)
class Group:
    """The runs of one table column: one model, cost model, budget and strategy label.

    Attributes
    ----------
    model, cost_model, label : str
        What the runs share.
    records : tuple of dict
        Finished runs, in field order.
    budget_m : float
        Their budget (``inf``: flown with no distance limit).
    """

    model: str
    cost_model: str
    label: str
    records: tuple[Record, ...]
    budget_m: float = math.inf

    @property
    def strategy(self) -> str:
        """Base strategy of the label (``"planning"`` for ``"planning@0.6"``, ``"planning@0.6~eq4-plus"``)."""
        return self.label.split("~", 1)[0].split("@", 1)[0]

    @property
    def ablation(self) -> str:
        """The ablation arm of the label (``""`` for none)."""
        return self.label.partition("~")[2]


def group_records(spec: CampaignSpec, records: Sequence[Record]) -> list[Group]:
    """Split records by (model, cost model, budget, label), in the campaign's table order."""
    by: dict[tuple[str, str, float, str], list[Record]] = {}
    for r in records:
        run = r["run"]
        label = strategy_label(run["strategy"], run["threshold"], run.get("use_budget", False),
                               run.get("ablation", ""))
        key = (model_name(run["model"]), run["cost_model"], float(run["budget_m"]), label)
        by.setdefault(key, []).append(r)
    budgets = sorted({k[2] for k in by})
    out = []
    for m in spec.models:
        for c in spec.cost_models:
            for b in budgets:
                for lab in spec.labels():
                    recs = by.get((model_name(m), c, b, lab))
                    if recs:
                        out.append(Group(model_name(m), c, lab, tuple(recs), b))
    return out


def display_label(spec: CampaignSpec, label: str) -> str:
    """Label shown in tables: a threshold-taking strategy without its threshold when there is one."""
    label, tilde, arm = label.partition("~")
    base, sep, rest = label.partition("@")
    if sep and len(spec.thresholds) == 1:
        label = base + ("+budget" if rest.endswith("+budget") and spec.protocol == "paper" else "")
    return label + tilde + arm


def top_groups(groups: Sequence[Group]) -> list[Group]:
    """Per model and cost model, the groups at the largest finite budget and those with none."""
    top: dict[tuple[str, str], float] = {}
    for g in groups:
        if math.isfinite(g.budget_m):
            key = (g.model, g.cost_model)
            top[key] = max(top.get(key, 0.0), g.budget_m)
    return [g for g in groups
            if not math.isfinite(g.budget_m) or g.budget_m == top.get((g.model, g.cost_model))]


# ---------------------------------------------------------------------------------------- checkpoints


def levels(spec: CampaignSpec, groups: Sequence[Group]) -> list[int]:
    """Sampling levels (percent) of the table rows: 0, 5, ... up to stop-at or the highest reached."""
    top = 0
    for g in groups:
        for r in g.records:
            for cp in r["result"]["checkpoints"]:
                top = max(top, _pct(cp["sampled"]))
    if spec.stop_at is not None:
        top = min(top, _pct(spec.stop_at))
    return list(range(0, top + 1, 5))


def _pct(sampled: float) -> int:
    return int(round(float(sampled) * 100))


def checkpoint_means(group: Group, level: int) -> dict[str, float] | None:
    """Mean metrics over the runs that reached ``level`` percent, with ``n`` (None if none did)."""
    rows = [cp for r in group.records for cp in r["result"]["checkpoints"] if _pct(cp["sampled"]) == level]
    if not rows:
        return None
    out = {k: float(np.mean([float(cp[k]) for cp in rows]))
           for k in ("eps_per_plot", "ces", "distance_m", "replans")}
    out["n"] = float(len(rows))
    return out


def final_means(group: Group, n_plots: int) -> dict[str, float]:
    """Mean end-of-mission metrics: sampled share, eps_A/N, CES, distance, replans."""
    res = [r["result"] for r in group.records]
    return {
        "sampled": float(np.mean([observed_count(x) / int(x.get("n_plots", n_plots)) for x in res])),
        "eps_per_plot": float(np.mean([x["eps_per_plot"] for x in res])),
        "ces": float(np.mean([x["ces"] for x in res])),
        "distance_m": float(np.mean([x["distance_m"] for x in res])),
        "replans": float(np.mean([x["replans"] for x in res])),
        "n": float(len(res)),
        "mission_s": float(np.mean([x.get("timings", {}).get("total", math.nan) for x in res])),
    }


def observed_count(result: dict[str, Any]) -> int:
    """Plots observed by a mission (its JSON gives a count or the list of plots)."""
    obs = result["observed"]
    return len(obs) if isinstance(obs, (list, tuple)) else int(obs)


# -------------------------------------------------------------------------------------------- curves


def run_curve(result: dict[str, Any], grid: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """One run's (eps_A/N, CES) step functions of distance flown, sampled on ``grid``.

    Before the first observation the prior map's quality (the 0% checkpoint) holds; after the last,
    the final map's.
    """
    cp0 = min(result["checkpoints"], key=lambda c: c["sampled"])
    pts = [(0.0, float(cp0["eps_per_plot"]), float(cp0["ces"]))]
    pts += [(float(d), float(e), float(c)) for d, e, c in result.get("trace", [])]
    pts.sort(key=lambda p: p[0])
    d = np.array([p[0] for p in pts])
    idx = np.searchsorted(d, grid, side="right") - 1
    idx = np.clip(idx, 0, len(pts) - 1)
    return np.array([p[1] for p in pts])[idx], np.array([p[2] for p in pts])[idx]


def distance_grid(groups: Sequence[Group], budget_m: float, step_m: float = 25.0) -> np.ndarray:
    """A common grid from 0 to the longest flight (and at least the budget when finite)."""
    top = max([float(t[0]) for g in groups for r in g.records for t in r["result"].get("trace", [])] or [0.0])
    if math.isfinite(budget_m):
        top = max(top, budget_m)
    return np.arange(0.0, top + step_m, step_m)


def mean_curve(group: Group, grid: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Mean (eps_A/N, CES) curves of a group on ``grid``."""
    curves = [run_curve(r["result"], grid) for r in group.records]
    return np.mean([c[0] for c in curves], axis=0), np.mean([c[1] for c in curves], axis=0)


def at_distance(grid: np.ndarray, values: np.ndarray, d: float) -> float:
    """Value of a step curve at distance ``d`` (the last grid point at or before it)."""
    i = int(np.searchsorted(grid, d, side="right") - 1)
    return float(values[max(0, min(i, len(values) - 1))])


def auc(grid: np.ndarray, values: np.ndarray, horizon: float) -> float:
    """Mean value of a curve over ``[0, horizon]`` (area under it divided by ``horizon``)."""
    mask = grid <= horizon + 1e-9
    g, v = grid[mask], values[mask]
    if len(g) < 2 or g[-1] <= 0:
        return float(v[0]) if len(v) else math.nan
    return float(np.trapezoid(v, g) / g[-1])


# ---------------------------------------------------------------------------------------------- table


def _fmt(value: float | None, digits: int) -> str:
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "-"
    return f"{value:.{digits}f}"


def _cell(ours: float | None, paper: float | None, digits: int, has_paper: bool) -> str:
    text = _fmt(ours, digits)
    return f"{text} ({_fmt(paper, digits)})" if has_paper else text


PAPER_THRESHOLD = 0.6
"""The paper's replanning threshold ("0.6 * N"), as our ``MissionConfig.threshold`` spells it."""

DIGITS = {"eps_per_plot": 2, "ces": 2, "distance_m": 0, "replans": 1}
HEADS = {"eps_per_plot": "eps_A/N", "ces": "CES", "distance_m": "dist (m)", "replans": "replans"}


def _columns(group: Group) -> list[str]:
    cols = ["eps_per_plot", "ces", "distance_m"]
    return cols + ["replans"] if group.strategy in REPLANNING else cols


REPLANNING = ("planning", "planning-paper")
"""Strategies whose tables show replans."""

PAPER_COLUMN = {"planning-paper": "planning", "greedy": "greedy", "greedy-constrained": "greedy-constrained"}
"""Our strategy -> the paper's column it replicates (the paper's planner is ``planning-paper``)."""


def markdown_table(spec: CampaignSpec, groups: Sequence[Group], n_plots: int) -> str:
    """The paper's table layout for one model and cost model, ``ours (paper)`` in each cell.

    Strategies the paper does not report (static, random) show our value alone; ``n`` is the number of
    runs that reached the row's sampling level; the ``end`` row is the mean final state.
    """
    model = groups[0].model
    has_paper = [_has_paper(spec, model, g) for g in groups]
    rows_levels = levels(spec, groups)
    means = [[checkpoint_means(g, lev) for lev in rows_levels] for g in groups]
    show_n = [any(m is None or m["n"] < len(g.records) for m in ms) for g, ms in zip(groups, means)]
    head = ["sampling"]
    for g, sn in zip(groups, show_n):
        name = display_label(spec, g.label)
        head += [f"{name} {HEADS[c]}" for c in _columns(g)] + ([f"{name} n"] if sn else [])
    lines = ["| " + " | ".join(head) + " |", "|" + "|".join(["---"] * len(head)) + "|"]
    for li, lev in enumerate(rows_levels):
        row = [f"{lev}%"]
        for gi, (g, hp) in enumerate(zip(groups, has_paper)):
            m = means[gi][li]
            for c in _columns(g):
                pv = paper_value(model, PAPER_COLUMN[g.strategy], lev, c) if hp else None
                row.append(_cell(None if m is None else m[c], pv, DIGITS[c], hp))
            if show_n[gi]:
                row.append(str(int(m["n"])) if m else "0")
        lines.append("| " + " | ".join(row) + " |")
    row = ["end"]
    for g, sn in zip(groups, show_n):
        f = final_means(g, n_plots)
        row += [_fmt(f[c], DIGITS[c]) for c in _columns(g)] + ([str(int(f["n"]))] if sn else [])
    lines.append("| " + " | ".join(row) + " |")
    ends = ", ".join(f"{display_label(spec, g.label)} {100 * final_means(g, n_plots)['sampled']:.1f}%"
                     for g in groups)
    notes = ("\nCells: ours (paper). Rows: mean over the runs that reached that share of plots observed "
             "(`n` where not every run did); `end`: mean final state. Mean share observed at the end: "
             f"{ends}.\n")
    return "\n".join(lines) + "\n" + notes


def _has_paper(spec: CampaignSpec, model: str, g: Group) -> bool:
    """Whether the paper has a column for this group (planning: the paper's threshold, or the only one)."""
    if model not in ("M1", "M2") or g.strategy not in PAPER_COLUMN:
        return False
    if g.strategy == "planning-paper" and len(spec.thresholds) > 1:
        return g.records[0]["run"]["threshold"] == PAPER_THRESHOLD
    return True


def write_tables(spec: CampaignSpec, groups: Sequence[Group], out: Path, n_plots: int,
                 header: str = "") -> list[Path]:
    """Write ``table_<MODEL>.md`` per model (one section per cost model)."""
    paths = []
    groups = top_groups(groups)
    for model in dict.fromkeys(g.model for g in groups):
        number = {"M1": "Table 1", "M2": "Table 2"}.get(model)
        ref = f" against the paper's {number} (in parentheses)" if number else ""
        text = [f"# {model}: uavmap{ref}\n", header]
        for cost in spec.cost_models:
            gs = [g for g in groups if g.model == model and g.cost_model == cost]
            if not gs:
                continue
            budgets = ", ".join(f"{display_label(spec, g.label)} {_budget_text(g)}" for g in gs)
            text.append(f"\n## cost model `{cost}`\n\nBudgets: {budgets}. Fields per strategy: "
                        f"{max(len(g.records) for g in gs)}.\n\n")
            text.append(markdown_table(spec, gs, n_plots))
        path = out / f"table_{model}.md"
        path.write_text("".join(text))
        paths.append(path)
    return paths


def _budget_text(g: Group) -> str:
    b = float(g.records[0]["run"]["budget_m"])
    stop = g.records[0]["run"]["stop_at"]
    txt = f"{b:.0f} m" if math.isfinite(b) else "unlimited"
    return txt + (f" (stop at {100 * stop:.0f}%)" if stop is not None else "")


# ------------------------------------------------------------------------------------------------ CSV


RUN_COLUMNS = ("key", "model", "cost_model", "strategy", "threshold", "field_index", "seed", "budget_m",
               "stop_at", "observed", "sampled", "distance_m", "eps_per_plot", "ces", "replans",
               "stop_reason", "t_belief", "t_gains", "t_planning", "t_flight", "t_total")
CHECKPOINT_COLUMNS = ("key", "model", "cost_model", "strategy", "threshold", "field_index", "sampled",
                      "observed", "eps_per_plot", "ces", "distance_m", "replans")


def run_rows(records: Sequence[Record], n_plots: int) -> list[dict[str, Any]]:
    """One row per run (final state and timings)."""
    rows = []
    for r in records:
        run, res = r["run"], r["result"]
        t = res.get("timings", {})
        rows.append({
            "key": r["key"], "model": model_name(run["model"]), "cost_model": run["cost_model"],
            "strategy": run["strategy"], "threshold": run["threshold"], "field_index": run["field_index"],
            "seed": run["seed"], "budget_m": run["budget_m"], "stop_at": run["stop_at"],
            "observed": observed_count(res),
            "sampled": round(observed_count(res) / int(res.get("n_plots", n_plots)), 6),
            "distance_m": res["distance_m"], "eps_per_plot": res["eps_per_plot"], "ces": res["ces"],
            "replans": res["replans"], "stop_reason": res.get("stop_reason"),
            **{f"t_{k}": t.get(k) for k in ("belief", "gains", "planning", "flight", "total")},
        })
    return rows


def checkpoint_rows(records: Sequence[Record]) -> list[dict[str, Any]]:
    """One row per run and checkpoint (what the tables average)."""
    rows = []
    for r in records:
        run = r["run"]
        for cp in r["result"]["checkpoints"]:
            rows.append({
                "key": r["key"], "model": model_name(run["model"]), "cost_model": run["cost_model"],
                "strategy": run["strategy"], "threshold": run["threshold"],
                "field_index": run["field_index"], "sampled": cp["sampled"], "observed": cp["observed"],
                "eps_per_plot": cp["eps_per_plot"], "ces": cp["ces"], "distance_m": cp["distance_m"],
                "replans": cp["replans"],
            })
    return rows


def write_csv(path: Path, columns: Sequence[str], rows: Sequence[dict[str, Any]]) -> Path:
    """Write rows as CSV with a header (``None`` as an empty cell)."""
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=list(columns), lineterminator="\n")
    w.writeheader()
    for row in rows:
        w.writerow({k: ("" if row.get(k) is None else row.get(k)) for k in columns})
    path.write_text(buf.getvalue())
    return path


# ---------------------------------------------------------------------------------------------- figure


def curve_band(group: Group, grid: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Mean and standard error over runs of the (eps_A/N, CES) curves: ``eps, eps_se, ces, ces_se``."""
    curves = [run_curve(r["result"], grid) for r in group.records]
    e = np.array([c[0] for c in curves])
    c = np.array([c[1] for c in curves])
    n = len(curves)
    se = (lambda a: a.std(axis=0, ddof=1) / math.sqrt(n)) if n > 1 else (lambda a: np.zeros(a.shape[1]))
    return e.mean(axis=0), se(e), c.mean(axis=0), se(c)


def ended_early(group: Group) -> tuple[float, float, float] | None:
    """``(mean end energy, mean final CES, mean final eps_A/N)`` if missions ended with budget left.

    "Budget left" means more than one hover-cost observation plus 5 % of the budget unspent on average
    (a mission always keeps what one more observation and the way home would cost).
    """
    if not math.isfinite(group.budget_m):
        return None
    res = [r["result"] for r in group.records]
    end = float(np.mean([x["distance_m"] for x in res]))
    if end >= group.budget_m * 0.95 - 20.0:
        return None
    return end, float(np.mean([x["ces"] for x in res])), float(np.mean([x["eps_per_plot"] for x in res]))


def write_figures(spec: CampaignSpec, groups: Sequence[Group], out: Path, step_m: float = 25.0
                  ) -> list[Path]:
    """Write ``quality_vs_distance_<MODEL>.png``: CES and eps_A/N against energy (the paper's Fig. 4).

    One row of two panels per cost model. Lines: the mean curve of each strategy's runs at the largest
    budget (or with no limit), with a band of one standard error; points with error bars: the final
    map of the runs flown at each smaller budget (each budget its own missions); a triangle where a
    strategy's missions ended with budget left; the area beyond the largest budget shaded.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    paths = []
    tops = top_groups(groups)
    for model in dict.fromkeys(g.model for g in groups):
        costs = [c for c in spec.cost_models if any(g.model == model and g.cost_model == c for g in groups)]
        fig, axes = plt.subplots(len(costs), 2, figsize=(11, 3.8 * len(costs)), squeeze=False)
        for row, cost in enumerate(costs):
            gs = [g for g in tops if g.model == model and g.cost_model == cost]
            grid = distance_grid(gs, spec.budget_m, step_m)
            colours = {}
            for g in gs:
                eps, eps_se, ces, ces_se = curve_band(g, grid)
                style = STYLES.get(g.strategy, "-")
                name = f"{display_label(spec, g.label)} ({len(g.records)})"
                for ax, mean, se in ((axes[row, 0], ces, ces_se), (axes[row, 1], eps, eps_se)):
                    (line,) = ax.plot(grid, mean, linestyle=style, label=name)
                    ax.fill_between(grid, mean - se, mean + se, color=line.get_color(), alpha=0.18, lw=0)
                    colours[g.label] = line.get_color()
            for g in groups:
                if g.model != model or g.cost_model != cost or g.label not in colours:
                    continue
                res = [r["result"] for r in g.records]
                if g not in gs and math.isfinite(g.budget_m):
                    for ax, key in ((axes[row, 0], "ces"), (axes[row, 1], "eps_per_plot")):
                        vals = np.array([x[key] for x in res])
                        err = float(vals.std(ddof=1) / math.sqrt(len(vals))) if len(vals) > 1 else 0.0
                        ax.errorbar([g.budget_m], [vals.mean()], yerr=[err], fmt="o", ms=3.5, capsize=2,
                                    color=colours[g.label])
                early = ended_early(g)
                if early is not None:
                    axes[row, 0].plot([early[0]], [early[1]], marker="v", ms=7, color=colours[g.label],
                                      linestyle="none")
                    axes[row, 1].plot([early[0]], [early[2]], marker="v", ms=7, color=colours[g.label],
                                      linestyle="none")
            for ax, what in zip(axes[row], ("CES (share of plots correct)", "eps_A/N (mean class error)")):
                if math.isfinite(spec.budget_m) and grid[-1] > spec.budget_m:
                    ax.axvspan(spec.budget_m, grid[-1], color="0.88", zorder=0, label="beyond the budget")
                ax.set_xlabel("energy spent, flight + observations (m)")
                ax.set_ylabel(what)
                ax.set_title(f"{model}, cost model '{cost}'")
                ax.set_xlim(0, grid[-1])
                ax.grid(alpha=0.3)
            for marker, what in (("v", "ended with budget left"), ("o", "own runs at a budget")):
                axes[row, 0].plot([], [], marker=marker, linestyle="none", color="0.3", label=what)
            axes[row, 0].legend(fontsize=7, loc="lower right")
        fig.tight_layout()
        path = out / f"quality_vs_distance_{model}.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        paths.append(path)
    return paths


# ---------------------------------------------------------------------------------------- paired


BASE_STRATEGY = "planning"
"""The strategy the paired comparisons are about (planning minus each baseline)."""


def paired(a: Group, b: Group, key: str = "ces") -> dict[str, float]:
    """Paired difference ``a - b`` of a final metric over the fields both flew.

    Returns
    -------
    dict
        ``mean``, ``se`` (standard error of the mean difference, ``ddof=1``), ``wins`` (fields where
        ``a`` is strictly better; for ``eps_per_plot`` better is lower), ``n`` (fields paired).
    """
    va = {r["run"]["field_index"]: float(r["result"][key]) for r in a.records}
    vb = {r["run"]["field_index"]: float(r["result"][key]) for r in b.records}
    common = sorted(set(va) & set(vb))
    d = np.array([va[i] - vb[i] for i in common])
    if len(d) == 0:
        return {"mean": math.nan, "se": math.nan, "wins": 0, "n": 0}
    se = float(d.std(ddof=1) / math.sqrt(len(d))) if len(d) > 1 else math.nan
    wins = int((d < 0).sum()) if key == "eps_per_plot" else int((d > 0).sum())
    return {"mean": float(d.mean()), "se": se, "wins": wins, "n": len(d)}


def paired_rows(spec: CampaignSpec, groups: Sequence[Group]) -> list[dict[str, Any]]:
    """Per model x cost model x budget: planning minus every other strategy at that budget (CES)."""
    rows = []
    for g in groups:
        if g.strategy != BASE_STRATEGY:
            continue
        for h in groups:
            if (h.model, h.cost_model, h.budget_m) != (g.model, g.cost_model, g.budget_m) or h is g:
                continue
            p = paired(g, h)
            rows.append({"model": g.model, "cost_model": g.cost_model, "budget_m": g.budget_m,
                         "versus": display_label(spec, h.label), "ces_diff": p["mean"], "se": p["se"],
                         "wins": p["wins"], "fields": p["n"],
                         "ces": float(np.mean([r["result"]["ces"] for r in g.records])),
                         "ces_versus": float(np.mean([r["result"]["ces"] for r in h.records]))})
    return rows


def paired_text(rows: Sequence[dict[str, Any]]) -> str:
    """The paired comparisons as a markdown table."""
    if not rows:
        return ""
    lines = ["| model | cost model | budget (m) | planning minus | CES planning | CES other | "
             "difference +- SE | wins/fields |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        flag = " **" if r["se"] == r["se"] and r["ces_diff"] > 2 * r["se"] else ""
        lines.append(f"| {r['model']} | {r['cost_model']} | {r['budget_m']:.0f} | {r['versus']} | "
                     f"{r['ces']:.3f} | {r['ces_versus']:.3f} | {flag.strip()}{r['ces_diff']:+.3f} +- "
                     f"{r['se']:.3f}{flag.strip()} | {r['wins']}/{r['fields']} |")
    return "\n".join(lines) + "\n\nPaired over the same fields (field i = the same Gibbs map for every " \
        "strategy); SE = standard error of the mean difference; bold: more than 2 SE above zero.\n"


# --------------------------------------------------------------------------------------------- summary


def summary(spec: CampaignSpec, groups: Sequence[Group], n_plots: int, step_m: float = 25.0
            ) -> list[dict[str, Any]]:
    """Per model, cost model and strategy: quality at the budget, AUC, final state, mean mission time."""
    out = []
    for model in dict.fromkeys(g.model for g in groups):
        for cost in spec.cost_models:
            gs = [g for g in groups if g.model == model and g.cost_model == cost]
            if not gs:
                continue
            grid = distance_grid(gs, spec.budget_m, step_m)
            for g in gs:
                horizon = g.budget_m if math.isfinite(g.budget_m) else spec.budget_m
                eps, ces = mean_curve(g, grid)
                f = final_means(g, n_plots)
                out.append({
                    "model": model, "cost_model": cost, "budget_m": g.budget_m,
                    "strategy": display_label(spec, g.label),
                    "threshold": g.records[0]["run"]["threshold"], "runs": len(g.records),
                    "horizon_m": horizon,
                    "ces_at_budget": at_distance(grid, ces, horizon),
                    "eps_at_budget": at_distance(grid, eps, horizon),
                    "auc_ces": auc(grid, ces, horizon), "auc_eps": auc(grid, eps, horizon),
                    "final_sampled": f["sampled"], "final_ces": f["ces"], "final_eps": f["eps_per_plot"],
                    "final_distance_m": f["distance_m"], "replans": f["replans"],
                    "mission_s": f["mission_s"],
                })
    return out


def summary_text(rows: Sequence[dict[str, Any]], wall_s: float | None = None,
                 flown: int | None = None, pairs: Sequence[dict[str, Any]] = ()) -> str:
    """The printed summary: one block per model, cost model and budget, then the paired differences."""
    lines: list[str] = []
    heads = ("strategy", "runs", "CES@B", "eps@B", "AUC CES", "AUC eps", "end %", "end dist", "replans",
             "mission s")
    blocks: dict[tuple[str, str, float], list[dict[str, Any]]] = {}
    for r in rows:
        blocks.setdefault((r["model"], r["cost_model"], r["horizon_m"]), []).append(r)
    for (model, cost, horizon), rs in blocks.items():
        lines.append(f"{model}, cost model '{cost}' (B = {horizon:.0f} m; AUC = mean over 0-B)")
        table = [heads]
        for r in rs:
            table.append((r["strategy"], str(r["runs"]), f"{r['ces_at_budget']:.3f}",
                          f"{r['eps_at_budget']:.3f}", f"{r['auc_ces']:.3f}", f"{r['auc_eps']:.3f}",
                          f"{100 * r['final_sampled']:.1f}", f"{r['final_distance_m']:.0f}",
                          f"{r['replans']:.1f}", _fmt(r["mission_s"], 2)))
        widths = [max(len(row[i]) for row in table) for i in range(len(heads))]
        for row in table:
            lines.append("  " + "  ".join(c.ljust(w) if i == 0 else c.rjust(w)
                                          for i, (c, w) in enumerate(zip(row, widths))))
        lines.append("")
    if pairs:
        lines.append("planning minus each strategy, final CES, paired over fields (mean +- SE, wins/fields):")
        for p in pairs:
            mark = "  > 2 SE" if p["se"] == p["se"] and p["ces_diff"] > 2 * p["se"] else ""
            lines.append(f"  {p['model']} {p['cost_model']:5s} {p['budget_m']:6.0f} m  - {p['versus']:22s} "
                         f"{p['ces_diff']:+.4f} +- {p['se']:.4f}  {p['wins']}/{p['fields']}{mark}")
        lines.append("")
    if wall_s is not None:
        lines.append(f"campaign wall time {wall_s:.1f} s" + (f" ({flown} runs flown now)" if flown is not None
                                                             else ""))
    return "\n".join(lines).rstrip() + "\n"


# ---------------------------------------------------------------------------------------------- report


def field_plots(spec: CampaignSpec) -> int:
    """Number of plots of the campaign's field."""
    from uavmap.field import load_field, paper_field

    return (load_field(spec.field) if spec.field else paper_field()).n_plots


def write_campaign_report(spec: CampaignSpec, records: Sequence[Record], out: str | Path, *,
                          wall_s: float | None = None,
                          flown: int | None = None, command: str | None = None, commit: str | None = None,
                          figures: bool = True) -> dict[str, Any]:
    """Write tables, CSVs, figures and ``summary.json`` from finished runs.

    Parameters
    ----------
    spec : CampaignSpec
        The campaign.
    records : sequence of dict
        Finished runs (key order).
    out : str or Path
        Campaign folder.
    wall_s, flown : optional
        Wall time and runs flown by the invocation, for the summary.
    command, commit : str, optional
        Recorded in the table headers.
    figures : bool
        Also draw the PNGs.

    Returns
    -------
    dict
        ``{"summary": rows, "text": printed summary, "files": [paths]}``.
    """
    out = Path(out)
    n_plots = field_plots(spec)
    groups = group_records(spec, records)
    files: list[Path] = []
    if not groups:
        return {"summary": [], "text": "no finished runs\n", "files": files}
    header = ""
    if command or commit:
        header = f"Command: `{command or 'uavmap benchmark'}`; commit {commit or 'unknown'}.\n"
    files += write_tables(spec, groups, out, n_plots, header)
    files.append(write_csv(out / "runs.csv", RUN_COLUMNS, run_rows(records, n_plots)))
    files.append(write_csv(out / "checkpoints.csv", CHECKPOINT_COLUMNS, checkpoint_rows(records)))
    if figures:
        files += write_figures(spec, groups, out)
    rows = summary(spec, groups, n_plots)
    pairs = paired_rows(spec, groups)
    text = summary_text(rows, wall_s, flown, pairs)
    if pairs:
        (out / "paired.md").write_text(f"# Planning against each strategy at equal budget\n\n{header}\n"
                                       + paired_text(pairs))
        files.append(out / "paired.md")
    body = {"summary": rows, "paired": pairs, "wall_s": wall_s, "flown": flown, "command": command,
            "commit": commit}
    (out / "summary.json").write_text(json.dumps(body, indent=1, default=_nan_none) + "\n")
    (out / "summary.txt").write_text(text)
    files += [out / "summary.json", out / "summary.txt"]
    return {"summary": rows, "paired": pairs, "text": text, "files": files}


def _nan_none(x: Any) -> Any:
    return None if isinstance(x, float) and math.isnan(x) else str(x)


# ------------------------------------------------------------------ ablation arms (--ablation)


def _group_key(g: Any) -> tuple[str, str, str]:
    return g.model, g.cost_model, g.ablation


def ablation_rows(groups: Sequence[Any], levels: Sequence[int] = tuple(range(5, 55, 5))
                  ) -> list[dict[str, Any]]:
    """Per model x arm: greedy and planning means at each level, and gaps to the paper's columns.

    Parameters
    ----------
    groups : sequence of :class:`Group`
        The groups of a campaign with ablation arms.
    levels : sequence of int
        Sampling levels, percent.

    Returns
    -------
    list of dict
        ``{"model", "ablation", "greedy": {level: means}, "planning": {...}, "greedy_gap",
        "greedy_bias", "planning_end", "n"}``; ``greedy_gap`` is the largest ``|ours - paper|`` CES of the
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


def _arm_cell(means: dict[str, float] | None, key: str, digits: int) -> str:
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
