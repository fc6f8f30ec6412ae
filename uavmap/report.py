"""What a mission leaves behind for people: a summary, pictures, a GIS layer and a one-page report.

``write_report(result, out_dir)`` writes

- ``summary.json``: the ``--json`` summary (metrics, checkpoints, timings, trace);
- ``maps.png``: true map, estimated (MPM) map and its uncertainty, side by side, with one colour step
  per abundance class and the observed plots marked;
- ``flight.png``: the flight over the estimated map (the paper's Fig. 5): the path coloured by flight
  order, where each planning episode began (and which ones a surprise triggered), the way home;
- ``quality.png``: CES and eps_A/N against the energy spent, each on its own axis, the budget shaded
  as in the campaign figure and the end of the mission marked;
- ``estimate.tif``: the estimate, its uncertainty and the observed plots as a Cloud-Optimized GeoTIFF
  (:mod:`uavmap.readwrite.geotiff`; EPSG:4326 when the field is geo-referenced, local metres
  otherwise), when rasterio is installed;
- ``estimate.geojson``: one polygon per plot with its class, probability, uncertainty and whether it
  was observed (RFC 7946), when the field is geo-referenced and has at most
  :data:`GEOJSON_MAX_PLOTS` plots, or on request (``geojson=True``);
- ``report.html``: one page with the figures, the summary, the time split and the journal's events;
  it references the PNGs beside it and needs no server.
"""

from __future__ import annotations

import html
import json
import math
from collections import Counter
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from uavmap.glossary import UNCERTAINTY_FORMULA, UNCERTAINTY_LABEL, glossary_html

if TYPE_CHECKING:
    from uavmap.mission import MissionResult

CLASS_CMAP = "YlGn"
"""Colour map of the abundance classes (light = few weeds, dark green = many)."""

UNCERTAINTY_CMAP = "magma_r"
FLIGHT_CMAP = "plasma"
FLIGHT_CMAP_RANGE = (0.0, 0.82)
"""Part of :data:`FLIGHT_CMAP` used for the flight order (its last yellows vanish on light plots)."""
BUDGET_SHADE = "0.88"
"""Grey of the ``[0, budget]`` band, the same as the campaign's quality-vs-distance figure."""

GEOJSON_DECIMALS = 7
"""Decimals of the GeoJSON coordinates: 1e-7 degree is about 1 cm, well below a 3 m plot."""

DPI = 110

GEOJSON_MAX_PLOTS = 40_000
"""Fields of more plots get no GeoJSON unless asked (a polygon per plot: about 300 MB on a million
plots); the GeoTIFF holds the same map."""

FIGURE_CELLS = 400
"""Map figures show at most this many cells per side: a larger field is drawn downsampled (the
majority class or the mean uncertainty of each block of plots), the observed plots marked on top."""


def _pyplot() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def counts_replans(strategy: str) -> bool:
    """Whether a strategy's episodes are the paper's "replans" (greedy ones decide step by step)."""
    from uavmap.mission.strategies import strategy_class

    return bool(strategy_class(strategy).counts_replans)


def uses_planner(strategy: str) -> bool:
    """Whether a strategy hands its episodes to a planning engine (so naming the engine means something)."""
    from uavmap.mission.strategies import strategy_class

    return bool(strategy_class(strategy).uses_planner)


def replans_text(result: MissionResult, replans: int | None = None) -> str:
    """The replan count as the tables print it: ``-`` for strategies that do not plan episodes."""
    if not counts_replans(result.config.strategy):
        return "-"
    return str(result.replans if replans is None else replans)


def budget_text(budget_m: float) -> str:
    """``4500 m``, or ``no budget`` for an infinite one."""
    return f"{budget_m:g} m" if math.isfinite(budget_m) else "no budget"


def _of_budget(budget_m: float) -> str:
    """`` of 4500 m`` after a distance, or `` (no budget)``."""
    return f" of {budget_m:g} m" if math.isfinite(budget_m) else " (no budget)"


def mission_title(result: MissionResult) -> str:
    """One line naming the mission and its outcome, for figure titles and the report page."""
    r = result
    on = f" on {r.planning['domain']} {str(r.planning.get('domain_sha256'))[:8]}" if r.planning else ""
    planner = f" ({r.engine}{on})" if r.engine else ""
    return (f"{r.model_name}, seed {r.config.seed}, {r.config.strategy}{planner}: "
            f"{len(r.observed)} of {r.field.n_plots} plots sampled ({100 * r.sampled:.1f} %), "
            f"CES {r.ces:.3f}")


def plural(n: int, noun: str) -> str:
    """``1 episode``, ``2 episodes``: a count with its noun in the right number.

    Examples
    --------
    >>> plural(1, "episode"), plural(0, "episode"), plural(3, "episode")
    ('1 episode', '0 episodes', '3 episodes')
    """
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"


TITLE_WIDTH = 88
"""Characters per line of a figure title; longer titles (long strategy names) wrap, never cut."""


def flight_title(result: MissionResult, n_episodes: int) -> str:
    """The title of ``flight.png``: the mission, then how the budget was spent, wrapped to fit."""
    import textwrap

    spent = (f"flight {result.flown_m:.0f} m + {len(result.observed)} x {result.obs_cost_m:.3g} m "
             f"observations = {result.distance_m:.0f} m{_of_budget(result.config.budget_m)}"
             + (f", {plural(n_episodes, 'episode')}"
                if n_episodes and counts_replans(result.config.strategy) else ""))
    return "\n".join(textwrap.fill(line, TITLE_WIDTH) for line in (mission_title(result), spent))


def class_labels(k: int) -> list[str]:
    """Colour-bar labels of ``k`` abundance classes, the ends named."""
    if k == 1:
        return ["0"]
    return [f"{c} (fewest)" if c == 0 else f"{c} (most)" if c == k - 1 else str(c) for c in range(k)]


def _class_style(plt: Any, k: int) -> tuple[Any, Any]:
    """A ``k``-step colour map and the norm that puts class ``c`` in the middle of step ``c``."""
    from matplotlib.colors import BoundaryNorm

    cmap = plt.get_cmap(CLASS_CMAP, k)
    return cmap, BoundaryNorm(np.arange(k + 1) - 0.5, k)


def _class_colorbar(fig: Any, image: Any, ax: Any, k: int, label: str) -> Any:
    """A discrete colour bar, one labelled step per class."""
    cb = fig.colorbar(image, ax=ax, ticks=range(k), shrink=0.9, pad=0.02)
    cb.ax.set_yticklabels(class_labels(k))
    cb.ax.set_title(label, fontsize=9, loc="left")
    cb.ax.tick_params(length=0)
    return cb


def downsample(grid: np.ndarray, factor: int, classes: int | None = None) -> np.ndarray:
    """``grid`` reduced by ``factor`` per side: each block's majority class (``classes`` given: the
    smallest class among the most frequent) or mean value, NaN where the block holds no plot.

    Examples
    --------
    >>> g = np.array([[0, 0, 1, 1], [0, 1, 1, 1]], dtype=float)
    >>> downsample(g, 2, classes=2).tolist(), downsample(g, 2).tolist()
    ([[0.0, 1.0]], [[0.25, 1.0]])
    """
    if factor <= 1:
        return grid
    h, w = grid.shape
    hb, wb = -(-h // factor), -(-w // factor)
    pad = np.full((hb * factor, wb * factor), np.nan)
    pad[:h, :w] = grid
    blocks = pad.reshape(hb, factor, wb, factor).transpose(0, 2, 1, 3).reshape(hb, wb, -1)
    present = np.isfinite(blocks)
    with np.errstate(invalid="ignore"):
        if classes is None:
            out = np.nanmean(np.where(present, blocks, np.nan), axis=2) if present.any() else \
                np.full((hb, wb), np.nan)
        else:
            counts = np.stack([(blocks == k).sum(axis=2) for k in range(classes)], axis=2)
            out = np.argmax(counts, axis=2).astype(float)
    out[~present.any(axis=2)] = np.nan
    return out


def figure_factor(field: Any) -> int:
    """Plots per side of a figure cell: 1 up to :data:`FIGURE_CELLS` cells per side, more beyond."""
    return max(1, -(-max(field.width, field.height) // FIGURE_CELLS))


def downsampled_note(field: Any) -> str:
    """What a figure title says of a downsampled map (``""`` at full resolution)."""
    f = figure_factor(field)
    return f"\nmaps downsampled: {f} x {f} plots per cell (majority class, mean uncertainty)" if f > 1 else ""


def _show(ax: Any, field: Any, values: np.ndarray, title: str, classes: int | None = None,
          **style: Any) -> Any:
    """Draw per-plot values on their lattice cells (gaps blank), axes in metres; on a field of more
    than :data:`FIGURE_CELLS` plots per side, downsampled (:func:`downsample`; ``classes``: values
    are classes, shown by majority)."""
    f = figure_factor(field)
    grid = downsample(field.to_grid(np.asarray(values, dtype=float)), f, classes)
    s = field.plot_size
    im = ax.imshow(np.ma.masked_invalid(grid), origin="lower",
                   extent=(0, grid.shape[1] * f * s, 0, grid.shape[0] * f * s), interpolation="nearest",
                   **style)
    ax.set_title(title, fontsize=10)
    ax.set_xlabel("x (m)")
    ax.set_aspect("equal")
    return im


def _panel_size(field: Any, width_in: float) -> float:
    """Height in inches of a map panel ``width_in`` wide, from the field's aspect ratio."""
    return width_in * field.height / max(field.width, 1)


def _observed_xy(result: MissionResult) -> np.ndarray:
    if not result.observed:
        return np.zeros((0, 2))
    return result.field.centers[np.array(result.observed, dtype=np.int64)]


def plot_maps(result: MissionResult, path: Path) -> Path:
    """True map, estimated map and uncertainty side by side; observed plots marked."""
    plt = _pyplot()
    field, k = result.field, result.marginals.shape[1]
    cmap, norm = _class_style(plt, k)
    panel_w = 4.0
    fig, axes = plt.subplots(1, 3, figsize=(3 * panel_w + 2.6, _panel_size(field, panel_w) + 1.5),
                             constrained_layout=True, sharey=True)
    im = _show(axes[0], field, result.truth, "true map", k, cmap=cmap, norm=norm)
    _show(axes[1], field, result.estimate, f"estimated map (MPM): CES {result.ces:.3f}, "
          f"eps_A/N {result.eps_per_plot:.3f}", k, cmap=cmap, norm=norm)
    _class_colorbar(fig, im, list(axes[:2]), k, "abundance\nclass")
    unc = 1.0 - result.marginals.max(axis=1)
    im2 = _show(axes[2], field, unc, "uncertainty of the estimate", cmap=UNCERTAINTY_CMAP,
                vmin=0.0, vmax=1.0 - 1.0 / k)
    cb = fig.colorbar(im2, ax=axes[2], shrink=0.9, pad=0.02)
    cb.set_label(UNCERTAINTY_LABEL)
    obs = _observed_xy(result)
    for ax in axes[1:]:
        ax.scatter(obs[:, 0], obs[:, 1], s=7, c="black", marker="o", linewidths=0,
                   label=f"observed plot ({len(obs)})")
    axes[0].set_ylabel("y (m)")
    fig.legend(*axes[1].get_legend_handles_labels(), loc="outside lower center", fontsize=8,
               frameon=False, title_fontsize=8,
               title=f"uncertainty = {UNCERTAINTY_FORMULA}: 0 where the map is sure of a plot's class "
                     "(every observed plot), highest where all classes are equally likely")
    fig.suptitle(mission_title(result) + downsampled_note(field), fontsize=11)
    fig.savefig(path, format="png", dpi=DPI, bbox_inches="tight", pad_inches=0.05)
    plt.close(fig)
    return path


def episode_starts(events: list[dict[str, Any]], home_xy: tuple[float, float]) -> list[dict[str, Any]]:
    """Where each episode of a journal began: ``{"n", "x", "y", "replan", "source"}`` per episode.

    ``replan`` is true when the episode follows a ``replan`` event (the observations of the previous
    plan were off by more than the threshold) rather than the end of the previous plan.
    """
    x, y = home_xy
    starts: list[dict[str, Any]] = []
    surprised = False
    for e in events:
        kind = e.get("event")
        if kind in ("waypoint", "observation") and "x" in e:
            x, y = float(e["x"]), float(e["y"])
        elif kind == "replan":
            surprised = True
        elif kind == "episode":
            starts.append({"n": len(starts) + 1, "x": x, "y": y, "replan": surprised,
                           "source": e.get("source", "")})
            surprised = False
    return starts


def _flight_cmap(plt: Any) -> Any:
    from matplotlib.colors import ListedColormap

    lo, hi = FLIGHT_CMAP_RANGE
    return ListedColormap(plt.get_cmap(FLIGHT_CMAP)(np.linspace(lo, hi, 256)), name="flight")


def plot_flight(result: MissionResult, path: Path, events: list[dict[str, Any]] | None = None) -> Path:
    """The flight over the estimated map (the paper's Fig. 5).

    The path is coloured by flight order (the distance flown when each leg began); the dashed leg is
    the way home. With a journal, numbered triangles mark where each planning episode began, filled
    red when a surprise (accumulated error over the threshold) cut the previous plan short.
    """
    plt = _pyplot()
    from matplotlib.collections import LineCollection
    from matplotlib.lines import Line2D

    field, k = result.field, result.marginals.shape[1]
    cmap, norm = _class_style(plt, k)
    fig, ax = plt.subplots(figsize=(8.6, _panel_size(field, 6.2) + 1.9), constrained_layout=True)
    bg = _show(ax, field, result.estimate, "", k, cmap=cmap, norm=norm, alpha=0.55)
    _class_colorbar(fig, bg, ax, k, "estimated\nclass")
    handles: list[Any] = []
    pts = np.array(result.path, dtype=float).reshape(-1, 2)
    if len(pts) > 2 and np.allclose(pts[-1], pts[0]) and not np.allclose(pts[-2], pts[-1]):
        flight, home = pts[:-1], pts[-2:]
    else:
        flight, home = pts, np.zeros((0, 2))
    if len(flight) > 1:
        segs = np.stack([flight[:-1], flight[1:]], axis=1)
        along = np.concatenate([[0.0], np.cumsum(np.hypot(*(segs[:, 1] - segs[:, 0]).T))])
        ramp = _flight_cmap(plt)
        lc = LineCollection(list(segs), cmap=ramp, linewidths=1.6, zorder=3)
        lc.set_array(along[:-1])
        ax.add_collection(lc)
        cb = fig.colorbar(lc, ax=ax, shrink=0.9, pad=0.02)
        cb.set_label("flight order: distance flown (m)")
        handles.append(Line2D([], [], color=ramp(0.5), lw=1.6,
                              label="flight (colour = order)"))
    if len(home):
        ax.plot(home[:, 0], home[:, 1], ls="--", color="0.25", lw=1.2, zorder=3)
        handles.append(Line2D([], [], ls="--", color="0.25", lw=1.2, label="way home"))
    obs = _observed_xy(result)
    if len(obs):
        ax.scatter(obs[:, 0], obs[:, 1], s=22, facecolors="none", edgecolors="black", linewidths=0.9,
                   zorder=4)
        handles.append(Line2D([], [], ls="", marker="o", mfc="none", mec="black",
                              label=f"observation ({len(obs)})"))
    starts = episode_starts(events or [], (pts[0, 0], pts[0, 1])) if len(pts) else []
    if starts and counts_replans(result.config.strategy):
        for st in starts:
            ax.scatter([st["x"]], [st["y"]], marker="^", s=70, zorder=5, edgecolors="black",
                       linewidths=0.8, c="tab:red" if st["replan"] else "white")
            ax.annotate(str(st["n"]), (st["x"], st["y"]), xytext=(4, 4), textcoords="offset points",
                        fontsize=7, zorder=6, color="black",
                        bbox={"boxstyle": "round,pad=0.1", "fc": "white", "ec": "none", "alpha": 0.7})
        handles.append(Line2D([], [], ls="", marker="^", mfc="white", mec="black", ms=8,
                              label="episode n began (previous plan done)"))
        if any(st["replan"] for st in starts):
            handles.append(Line2D([], [], ls="", marker="^", mfc="tab:red", mec="black", ms=8,
                                  label="episode n began (replanned on surprise)"))
    if len(pts):
        ax.scatter([pts[0, 0]], [pts[0, 1]], marker="s", s=80, c="black", zorder=6)
        handles.append(Line2D([], [], ls="", marker="s", color="black", label="take-off / home"))
    handles += _wind_arrows(ax, result)
    side = field.plot_size
    ax.set_xlim(-0.5 * side, (field.width + 0.5) * side)
    ax.set_ylim(-0.5 * side, (field.height + 0.5) * side)
    ax.set_ylabel("y (m)")
    ax.set_title(flight_title(result, len(starts)) + downsampled_note(field), fontsize=9.5)
    fig.legend(handles=handles, loc="outside lower center", ncols=3, fontsize=8, frameon=False)
    fig.savefig(path, format="png", dpi=DPI, bbox_inches="tight", pad_inches=0.05)
    plt.close(fig)
    return path


def plot_quality(result: MissionResult, path: Path) -> Path:
    """CES (left axis, higher is better) and eps_A/N (right axis, lower is better) against distance."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(7.4, 4.2), constrained_layout=True)
    ax2 = ax.twinx()
    trace = np.array(result.trace, dtype=float).reshape(-1, 3)
    budget = result.config.budget_m
    end = float(result.distance_m)
    top = max(end, budget if math.isfinite(budget) else 0.0, 1.0) * 1.04
    lines = []
    if math.isfinite(budget):  # on the lower axes, so both curves stay above it
        lines.append(ax2.axvspan(0, budget, color=BUDGET_SHADE, zorder=0, label=f"budget {budget:.0f} m"))
    if len(trace):
        lines += ax.plot(trace[:, 0], trace[:, 2], color="tab:green", lw=1.6, label="CES")
        lines += ax2.plot(trace[:, 0], trace[:, 1], color="tab:red", lw=1.6, label="eps_A/N")
    ax.axvline(end, color="black", ls="--", lw=1.0, zorder=1)
    ax.annotate(f"end, home at {end:.0f} m:\n{result.stop_reason}", (end, 0.02), xytext=(-4, 0),
                textcoords="offset points", ha="right", va="bottom", fontsize=8,
                xycoords=("data", "axes fraction"))
    ax.set_xlim(0, top)
    ax.set_ylim(0, 1)
    eps_top = max(1.0, float(trace[:, 1].max()) * 1.05) if len(trace) else 1.0
    ax2.set_ylim(0, eps_top)
    ax.set_xlabel("distance (m: flight + observations)")
    ax.set_ylabel("CES: share of plots correct (higher is better)", color="tab:green")
    ax2.set_ylabel("eps_A/N: mean class error (lower is better)", color="tab:red")
    ax.tick_params(axis="y", colors="tab:green")
    ax2.tick_params(axis="y", colors="tab:red")
    ax.grid(alpha=0.3)
    ax.set_zorder(ax2.get_zorder() + 1)
    ax.patch.set_visible(False)
    ax.legend(handles=lines, loc="upper center", fontsize=8, ncols=3, framealpha=0.9)
    ax.set_title(mission_title(result), fontsize=9.5)
    fig.savefig(path, format="png", dpi=DPI, bbox_inches="tight", pad_inches=0.05)
    plt.close(fig)
    return path


def estimate_geojson(result: MissionResult) -> dict[str, Any] | None:
    """The estimated map as an RFC 7946 FeatureCollection, or ``None`` without a geo-reference.

    One polygon per plot (counter-clockwise ring, ``[lon, lat]`` rounded to
    :data:`GEOJSON_DECIMALS`), with properties ``plot``, ``col``, ``row``, ``class`` (the estimate),
    ``probability`` (of that class), ``uncertainty`` (1 - probability), ``observed`` and
    ``observed_class`` (``null`` where not observed).
    """
    field = result.field
    if field.geo is None:
        return None
    s = field.plot_size
    seen = dict(zip(result.observed, result.classes))
    top = result.marginals.max(axis=1)
    features = []
    for i in range(field.n_plots):
        x0, y0 = field.cols[i] * s, field.rows[i] * s
        ring = [field.geo.to_wgs84(x, y) for x, y in
                ((x0, y0), (x0 + s, y0), (x0 + s, y0 + s), (x0, y0 + s), (x0, y0))]
        coords = [[round(lon, GEOJSON_DECIMALS), round(lat, GEOJSON_DECIMALS)] for lat, lon in ring]
        features.append({
            "type": "Feature",
            "geometry": {"type": "Polygon", "coordinates": [coords]},
            "properties": {"plot": i, "col": int(field.cols[i]), "row": int(field.rows[i]),
                           "class": int(result.estimate[i]),
                           "probability": round(float(top[i]), 4),
                           "uncertainty": round(1.0 - float(top[i]), 4),
                           "observed": i in seen,
                           "observed_class": int(seen[i]) if i in seen else None},
        })
    return {"type": "FeatureCollection", "features": features}


def write_report(result: MissionResult, out_dir: str | Path,
                 journal: str | Path | None = None, geojson: bool | None = None,
                 geotiff: bool | None = None) -> dict[str, Path]:
    """Write the summary, figures, GeoTIFF, GeoJSON and ``report.html`` of a mission into ``out_dir``.

    Parameters
    ----------
    result : MissionResult
        The mission.
    out_dir : str or Path
        Folder to write into (created).
    journal : str or Path, optional
        The mission's journal, for the episodes in ``flight.png`` and the events of the report
        (default ``out_dir/journal.jsonl`` when it exists).
    geojson : bool, optional
        Write ``estimate.geojson`` (needs a geo-reference); default: when the field has at most
        :data:`GEOJSON_MAX_PLOTS` plots.
    geotiff : bool, optional
        Write ``estimate.tif`` (:func:`uavmap.readwrite.geotiff.write_map_cog`); default: when
        rasterio is installed.

    Returns
    -------
    dict
        Name (``summary``, ``maps``, ``flight``, ``quality``, ``geotiff``, ``geojson``, ``html``) to
        path.
    """
    from uavmap.files import atomic_write, write_error, write_text_atomic

    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise write_error(e, out, "--out") from None
    jpath = Path(journal) if journal is not None else out / "journal.jsonl"
    events = _read_events(jpath)
    paths = {name: out / file for name, file in REPORT_FILES.items() if name != "geojson"}
    summary = result.to_json(named_trace=True)
    write_text_atomic(paths["summary"], json.dumps(summary, indent=1) + "\n")
    with atomic_write(paths["maps"]) as tmp:
        plot_maps(result, tmp)
    with atomic_write(paths["flight"]) as tmp:
        plot_flight(result, tmp, events)
    with atomic_write(paths["quality"]) as tmp:
        plot_quality(result, tmp)
    from uavmap.readwrite.geotiff import cog_available, write_map_cog

    if geotiff or (geotiff is None and cog_available()):
        paths["geotiff"] = write_map_cog(result.field, result.estimate, 1.0 - result.marginals.max(axis=1),
                                         dict(zip(result.observed, result.classes)), out / "estimate.tif")
    small = result.field.n_plots <= GEOJSON_MAX_PLOTS
    gj = estimate_geojson(result) if (geojson or (geojson is None and small)) else None
    if gj is not None:
        paths["geojson"] = out / REPORT_FILES["geojson"]
        write_text_atomic(paths["geojson"], json.dumps(gj, separators=(",", ":")) + "\n")
    # the page last: once it is there, every file it links to is whole
    write_text_atomic(paths["html"], report_html(result, summary, paths, events,
                                                 jpath if jpath.exists() else None))
    return paths


REPORT_FILES = {"summary": "summary.json", "maps": "maps.png", "flight": "flight.png",
                "quality": "quality.png", "geojson": "estimate.geojson", "html": "report.html"}
"""The files :func:`write_report` writes, by name (``estimate.geojson`` for geo-referenced fields
only); each is written whole or not at all, ``report.html`` last."""


def missing_report_files(out_dir: str | Path, geo: bool = True) -> list[str]:
    """The report files absent from ``out_dir`` (all of them if it is no folder).

    A report written by :func:`write_report` is whole file by file, so what is missing is what a
    kill interrupted; ``mission --resume`` of an ended journal writes them again.
    """
    out = Path(out_dir)
    return [f for name, f in REPORT_FILES.items()
            if (geo or name != "geojson") and not (out / f).is_file()]


def _read_events(path: Path) -> list[dict[str, Any]]:
    """The journal's events, or none when there is no journal."""
    if not path.exists():
        return []
    from uavmap.mission.journal import read_journal

    return read_journal(path)


SUMMARY_ROWS = (
    ("strategy", "strategy"), ("planner", "planner"), ("domain", "domain"),
    ("domain_sha256", "domain sha256"), ("model", "model"), ("seed", "seed"),
    ("movement", "movement"), ("cost_model", "cost model"), ("obs_cost_m", "observation cost (m)"),
    ("n_plots", "plots"), ("observed", "plots observed"), ("sampled", "share sampled"),
    ("distance_m", "distance (m, flight + observations)"), ("flown_m", "distance flown (m)"),
    ("budget_m", "budget (m)"),
    ("replans", "replans"), ("fallbacks", "fallbacks"), ("eps_per_plot", "eps_A/N"), ("ces", "CES"),
    ("stop_reason", "stopped because"),
)
"""Rows of the report's summary table: ``summary.json`` key and label."""


def _cell(value: Any) -> str:
    return "-" if value is None else html.escape(str(value))


def _wind_arrows(ax: Any, result: MissionResult) -> list[Any]:
    """Arrows (where the air blows to) of the wind met and, if it differs, the forecast, in the
    upper left corner of the flight; their legend entries."""
    if not result.wind:
        return []
    from matplotlib.lines import Line2D

    from uavmap.movement import Wind

    field = result.field
    heading = field.geo.heading_deg if field.geo else 0.0
    span = 0.18 * max(field.width, field.height) * field.plot_size
    x0, y0 = 0.12 * field.width * field.plot_size, 0.85 * field.height * field.plot_size
    out = []
    for key, color, width in (("met", "tab:blue", 3.0), ("forecast", "tab:orange", 1.6)):
        w = Wind.parse(result.wind[key])
        if (key == "forecast" and result.wind["forecast"] == result.wind["met"]) or w.calm:
            continue
        u, v = w.vector(heading)
        top = max(Wind.parse(result.wind["met"]).speed_mps, Wind.parse(result.wind["forecast"]).speed_mps)
        k = span / max(top, 1e-9)
        ax.annotate("", xy=(x0 + k * u, y0 + k * v), xytext=(x0, y0), zorder=7,
                    arrowprops={"arrowstyle": "-|>", "color": color, "lw": width})
        out.append(Line2D([], [], color=color, lw=width,
                          label=f"wind {key}: {w.speed_mps:g} m/s from {w.from_deg:g} deg"
                                + (f", gusts {w.gust_mps:g}" if w.gust_mps else "")))
    return out


def _wind_html(summary: dict[str, Any]) -> str:
    """The report's wind section: an arrow of the wind met, and energy planned against flown per episode."""
    w = summary.get("wind")
    if not w:
        return ""
    from uavmap.movement import Wind

    esc = html.escape
    met, fc = Wind.parse(w["met"]), Wind.parse(w["forecast"])
    to = (met.from_deg + 180.0) % 360.0  # an arrow pointing where the air goes, north up
    rows = "".join(f"<tr><td>{i + 1}</td><td>{p:.1f}</td><td>{f:.1f}</td>"
                   f"<td>{100 * (f - p) / p if p else 0.0:+.1f} %</td></tr>"
                   for i, (p, f) in enumerate(w["episodes"]))
    return (f'<h2>Wind</h2><p><svg width="70" height="70" viewBox="-35 -35 70 70" role="img" '
            f'aria-label="wind arrow"><circle r="33" fill="none" stroke="#999"/><text y="-24" '
            f'text-anchor="middle" font-size="9">N</text><g transform="rotate({to:.1f})">'
            '<line y1="20" y2="-18" stroke="#1f77b4" stroke-width="4"/>'
            '<polygon points="0,-28 -8,-14 8,-14" fill="#1f77b4"/></g></svg> '
            f'met <span data-key="wind.met">{esc(w["met"])}</span> (m/s @ degrees from; '
            f'{met.speed_mps:g} m/s blowing towards {to:g} deg), forecast '
            f'<span data-key="wind.forecast">{esc(w["forecast"])}</span>'
            f'{" (calm)" if fc.calm else ""}, estimate at the end {esc(w["estimate"])}, airspeed '
            f'{w["airspeed_mps"]:g} m/s. Energy planned <span data-key="wind.planned_m">{w["planned_m"]:.1f}'
            f'</span> m, flown <span data-key="wind.flown_m">{w["flown_m"]:.1f}</span> m.</p>'
            "<table><tr><th>episode</th><th>planned (m)</th><th>flown (m)</th><th>flown - planned</th>"
            f"</tr>{rows}</table>")


def report_html(result: MissionResult, summary: dict[str, Any], paths: dict[str, Path],
                events: list[dict[str, Any]], journal: Path | None) -> str:
    """The one-page report: figures, summary, checkpoints, time split and journal events.

    Every cell of the summary table carries ``data-key`` (its ``summary.json`` key) and shows the
    value written there, so the page and the file cannot disagree.
    """
    esc = html.escape
    rows = []
    for key, label in SUMMARY_ROWS:
        value = summary.get(key)
        shown = "-" if key == "replans" and not counts_replans(result.config.strategy) else _cell(value)
        rows.append(f'<tr><th>{esc(label)}</th><td data-key="{key}">{shown}</td></tr>')
    prior = summary.get("prior", {})
    rows.append(f'<tr><th>prior eps_A/N / CES</th><td data-key="prior">{_cell(prior.get("eps_per_plot"))}'
                f' / {_cell(prior.get("ces"))}</td></tr>')
    cps = "".join(
        f"<tr><td>{100 * c['sampled']:.0f} %</td><td>{c['observed']}</td><td>{c['eps_per_plot']:.3f}</td>"
        f"<td>{c['ces']:.3f}</td><td>{c['distance_m']:.1f}</td>"
        f"<td>{esc(replans_text(result, c['replans']))}</td></tr>" for c in summary["checkpoints"])
    timings = summary.get("timings", {})
    total = float(timings.get("total", 0.0)) or 1e-9
    split = "".join(
        f'<tr><th>{esc(k)}</th><td data-key="timings.{k}">{float(timings.get(k, 0.0)):.2f} s</td>'
        f'<td><span class="bar" style="width:{min(100.0, 100 * float(timings.get(k, 0.0)) / total):.1f}%">'
        "</span></td></tr>" for k in ("belief", "gains", "planning", "flight"))
    split += (f'<tr><th>total</th><td data-key="timings.total">{float(timings.get("total", 0.0)):.2f} s'
              "</td><td></td></tr>")
    figures = "".join(
        f'<figure><img src="{esc(paths[name].name)}" alt="{esc(alt)}"><figcaption>{esc(alt)}</figcaption>'
        "</figure>" for name, alt in (
            ("maps", "true map, estimated (MPM) map and uncertainty; uncertainty = "
                     f"{UNCERTAINTY_FORMULA}, 0 = certain"),
            ("flight", "flight path over the estimated map"),
            ("quality", "map quality against distance")) if name in paths)
    files = " · ".join(f'<a href="{esc(p.name)}">{esc(p.name)}</a>' for name, p in paths.items()
                       if name not in ("html", "maps", "flight", "quality"))
    if journal is not None:
        files += f' · <a href="{esc(journal.name)}">{esc(journal.name)}</a>'
    return _PAGE.format(title=esc(mission_title(result)), where=esc(result.field.describe()),
                        summary="".join(rows), checkpoints=cps, split=split, figures=figures,
                        events=_events_html(events, counts_replans(result.config.strategy)),
                        files=files, glossary=glossary_html()).replace("<!-- wind -->", _wind_html(summary))


def _events_html(events: list[dict[str, Any]], episodes: bool = True) -> str:
    """The journal as a count per kind and one row per episode (when ``episodes``: a greedy
    strategy's episodes are single steps), replan, fallback, start, resume and end."""
    esc = html.escape
    if not events:
        return "<p>No journal was written for this mission.</p>"
    counts = Counter(str(e.get("event")) for e in events)
    head = "Events: " + ", ".join(f"{esc(kind)} {n}" for kind, n in counts.items())
    rows = []
    n_ep = 0
    for e in events:
        kind = e.get("event")
        if kind == "episode" and episodes:
            n_ep += 1
            info = e.get("info") or {}
            cost = info.get("cost_m")
            what = (f"episode {n_ep} ({esc(str(e.get('source', '')))}): {len(e.get('goals', []))} goals, "
                    f"{len(e.get('steps', []))} steps" + (f", plan {cost:.0f} m" if cost else ""))
        elif kind == "vehicle" and e.get("phase") != "observe":
            what = f"vehicle {esc(str(e.get('phase', '')))}: {esc(str(e.get('message', '')))}"
        elif kind in ("replan", "fallback"):
            what = f"{kind}: {esc(str(e.get('reason', '')))}"
        elif kind in ("start", "resume", "budget", "end"):
            detail = {"start": f"{e.get('n_plots', '')} plots, model {e.get('model', '')}",
                      "resume": f"after {e.get('observed', '')} observations",
                      "budget": str(e.get("message", "")),
                      "end": str(e.get("stop_reason", ""))}[str(kind)]
            what = f"{kind}: {esc(detail)}"
        else:
            continue
        rows.append(f"<tr><td>{float(e.get('t', 0.0)):.2f}</td><td>{what}</td></tr>")
    return (f"<p>{head}.</p><table class=\"events\"><tr><th>t (s)</th><th>event</th></tr>"
            + "".join(rows) + "</table>")


_PAGE = """<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>uavmap mission: {title}</title>
<style>
body {{ font-family: sans-serif; margin: 1.5em auto; max-width: 1100px; color: #222; }}
h1 {{ font-size: 1.3em; }} h2 {{ font-size: 1.1em; margin-top: 1.4em; }}
table {{ border-collapse: collapse; margin: 0.4em 0; }}
th, td {{ border-bottom: 1px solid #ddd; padding: 2px 10px; text-align: left; font-size: 0.92em; }}
figure {{ margin: 0.8em 0; }} img {{ max-width: 100%; }}
figcaption {{ font-size: 0.85em; color: #555; }}
.bar {{ display: inline-block; height: 0.8em; background: #4a7; }}
.cols {{ display: flex; gap: 2em; flex-wrap: wrap; }}
.events {{ max-height: 30em; overflow-y: auto; display: block; }}
dt {{ font-weight: bold; margin-top: 0.4em; }} dd {{ margin-left: 1.5em; font-size: 0.92em; }}
</style>
</head>
<body>
<h1>{title}</h1>
<p>{where}</p>
<div class="cols">
<div><h2>Summary</h2><table id="summary">{summary}</table></div>
<div><h2>Map quality every 5 % sampled</h2>
<table id="checkpoints"><tr><th>sampled</th><th>observed</th><th>eps_A/N</th><th>CES</th>
<th>dist (m)</th><th>replans</th></tr>{checkpoints}</table>
<h2>Time split</h2><table id="timings">{split}</table></div>
</div>
<h2>Figures</h2>
{figures}
<!-- wind -->
<h2>Journal</h2>
{events}
<p>Files: {files}</p>
<h2>Glossary</h2>
{glossary}
</body>
</html>
"""


def summary_table(result: MissionResult) -> str:
    """A human-readable summary: final metrics, checkpoints and the time split."""
    r = result
    lines = [
        f"mission: {r.config.strategy} on {r.field.describe()}, model {r.model_name}, seed {r.config.seed}",
        f"  observed {len(r.observed)} plots ({100 * r.sampled:.1f} %), "
        f"distance {r.distance_m:.1f} m{_of_budget(r.config.budget_m)} = flight {r.flown_m:.1f} m + "
        + ((f"{len(r.observed)} x {r.obs_cost_m:.3g} m observations"
            if abs(r.distance_m - r.flown_m - len(r.observed) * r.obs_cost_m) < 0.05 else
            f"{r.distance_m - r.flown_m:.1f} m for {len(r.observed)} observations (the domain's costs)")
           if r.config.camera == "plot" else
           f"climbs {r.distance_m - r.flown_m - r.pictures * r.obs_cost_m:.1f} m + {r.pictures} x "
           f"{r.obs_cost_m:.3g} m pictures")
        + f"; replans {replans_text(r)}, fallbacks {r.fallbacks}",
        f"  map: eps_A/N {r.eps_per_plot:.3f} (prior {r.prior_eps_per_plot:.3f}), "
        f"CES {r.ces:.3f} (prior {r.prior_ces:.3f})",
        *([f"  camera: {r.config.camera}, {r.pictures} pictures (observations above = plots seen)"]
          if r.config.camera != "plot" else []),
        *([f"  planned by: {r.engine} on {r.planning['domain']} (sha256 {r.planning['domain_sha256']})"]
          if r.planning else []),
        f"  stopped: {r.stop_reason}",
        "",
        f"  {'sampling':>8} {'eps_A/N':>8} {'CES':>6} {'dist (m)':>9} {'replans':>7}",
    ]
    for c in r.checkpoints:
        lines.append(f"  {100 * c.sampled:>7.0f}% {c.eps_per_plot:>8.3f} {c.ces:>6.3f} "
                     f"{c.distance_m:>9.1f} {replans_text(r, c.replans):>7}")
    t = r.timings
    split = ", ".join(f"{k} {t.get(k, 0.0):.2f} s" for k in ("belief", "gains", "planning", "flight"))
    lines += ["", f"  time: {t.get('total', 0.0):.2f} s ({split})"]
    return "\n".join(lines)
