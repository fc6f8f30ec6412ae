"""What a mission leaves behind for people: a summary, pictures and a GIS layer.

``write_report(result, out_dir)`` writes

- ``summary.json``: the ``--json`` summary (metrics, checkpoints, timings, trace);
- ``maps.png``: true map, estimated (MPM) map and its uncertainty, side by side;
- ``flight.png``: the flight path with observation sites over the estimated map (the paper's Fig. 5:
  the square is take-off, circles are observations, the stroke darkens as the mission advances);
- ``quality.png``: CES and eps_A/N against distance flown, budget marked;
- ``estimate.geojson``: one polygon per plot with its class and probability, when the field is
  geo-referenced.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from uavmap.mission import MissionResult

CLASS_CMAP = "YlGn"


def _pyplot() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _show_map(ax: Any, field: Any, values: np.ndarray, title: str, cmap: str, vmin: float,
              vmax: float) -> Any:
    """Draw per-plot values on their lattice cells, gaps blank."""
    grid = field.to_grid(np.asarray(values, dtype=float))
    s = field.plot_size
    im = ax.imshow(np.ma.masked_invalid(grid), origin="lower", cmap=cmap, vmin=vmin, vmax=vmax,
                   extent=(0, field.width * s, 0, field.height * s), interpolation="nearest")
    ax.set_title(title, fontsize=10)
    ax.set_xlabel("x (m)")
    ax.set_aspect("equal")
    return im


def plot_maps(result: MissionResult, path: Path) -> Path:
    """True map, estimated map and uncertainty (1 - max marginal) side by side."""
    plt = _pyplot()
    k = result.marginals.shape[1]
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2), constrained_layout=True)
    _show_map(axes[0], result.field, result.truth, "true map", CLASS_CMAP, 0, k - 1)
    im = _show_map(axes[1], result.field, result.estimate,
                   f"estimated map (MPM), CES {result.ces:.2f}", CLASS_CMAP, 0, k - 1)
    fig.colorbar(im, ax=axes[:2], shrink=0.8, label="abundance class", ticks=range(k))
    unc = 1.0 - result.marginals.max(axis=1)
    im2 = _show_map(axes[2], result.field, unc, "uncertainty (1 - max P)", "magma_r", 0,
                    1 - 1 / k)
    fig.colorbar(im2, ax=axes[2], shrink=0.8)
    axes[0].set_ylabel("y (m)")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_flight(result: MissionResult, path: Path) -> Path:
    """The flight path and observation sites over the estimated map (the paper's Fig. 5)."""
    plt = _pyplot()
    from matplotlib.collections import LineCollection

    k = result.marginals.shape[1]
    fig, ax = plt.subplots(figsize=(7.5, 5.6), constrained_layout=True)
    _show_map(ax, result.field, result.estimate,
              f"{result.config.strategy}: {len(result.observed)} observations, "
              f"{result.distance_m:.0f} m", CLASS_CMAP, 0, k - 1)
    pts = np.array(result.path, dtype=float)
    if len(pts) > 1:
        segs = np.stack([pts[:-1], pts[1:]], axis=1)
        shade = np.linspace(0.25, 1.0, len(segs))
        lc = LineCollection(list(segs), colors=[(0.1, 0.1, 0.5, a) for a in shade], linewidths=1.4)
        ax.add_collection(lc)
    obs = result.field.centers[np.array(result.observed, dtype=np.int64)] if result.observed else \
        np.zeros((0, 2))
    if len(obs):
        ax.scatter(obs[:, 0], obs[:, 1], s=28, facecolors="none",
                   edgecolors=[(0.6, 0.0, 0.0, a) for a in np.linspace(0.3, 1.0, len(obs))],
                   linewidths=1.3, label="observation")
    hx, hy = result.field.centers[result.field.home]
    ax.scatter([hx], [hy], marker="s", s=90, c="black", label="take-off")
    ax.set_ylabel("y (m)")
    ax.legend(loc="upper right", fontsize=8, framealpha=0.8)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_quality(result: MissionResult, path: Path) -> Path:
    """CES and eps_A/N against distance flown; the budget marked."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(7, 4), constrained_layout=True)
    trace = np.array(result.trace, dtype=float).reshape(-1, 3)
    if len(trace):
        ax.plot(trace[:, 0], trace[:, 2], label="CES", color="tab:green")
        ax.plot(trace[:, 0], trace[:, 1], label="eps_A / N", color="tab:red")
    if math.isfinite(result.config.budget_m):
        ax.axvspan(result.config.budget_m, max(result.config.budget_m * 1.05,
                                               trace[:, 0].max() if len(trace) else 0),
                   color="0.85", label="beyond budget")
    ax.set_xlabel("distance (m, flight + observations)")
    ax.set_ylabel("map quality")
    ax.set_ylim(0, 1)
    ax.legend()
    ax.grid(alpha=0.3)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def estimate_geojson(result: MissionResult) -> dict[str, Any] | None:
    """The estimated map as a GeoJSON FeatureCollection, or ``None`` without a geo-reference."""
    field = result.field
    if field.geo is None:
        return None
    s = field.plot_size
    observed = set(result.observed)
    features = []
    for i in range(field.n_plots):
        x0, y0 = field.cols[i] * s, field.rows[i] * s
        ring = [field.geo.to_wgs84(x, y) for x, y in
                ((x0, y0), (x0 + s, y0), (x0 + s, y0 + s), (x0, y0 + s), (x0, y0))]
        features.append({
            "type": "Feature",
            "geometry": {"type": "Polygon", "coordinates": [[[lon, lat] for lat, lon in ring]]},
            "properties": {"plot": i, "col": int(field.cols[i]), "row": int(field.rows[i]),
                           "class": int(result.estimate[i]),
                           "probability": round(float(result.marginals[i].max()), 4),
                           "observed": i in observed},
        })
    return {"type": "FeatureCollection", "features": features}


def write_report(result: MissionResult, out_dir: str | Path) -> dict[str, Path]:
    """Write the summary, figures and GeoJSON of a mission into ``out_dir``; returns the paths."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = {"summary": out / "summary.json"}
    paths["summary"].write_text(json.dumps(result.to_json(), indent=1) + "\n")
    paths["maps"] = plot_maps(result, out / "maps.png")
    paths["flight"] = plot_flight(result, out / "flight.png")
    paths["quality"] = plot_quality(result, out / "quality.png")
    gj = estimate_geojson(result)
    if gj is not None:
        paths["geojson"] = out / "estimate.geojson"
        paths["geojson"].write_text(json.dumps(gj))
    return paths


def summary_table(result: MissionResult) -> str:
    """A human-readable summary: final metrics, checkpoints and the time split."""
    r = result
    lines = [
        f"mission: {r.config.strategy} on {r.field.describe()}, model {r.model_name}, seed {r.config.seed}",
        f"  observed {len(r.observed)} plots ({100 * r.sampled:.1f} %), distance {r.distance_m:.1f} m "
        f"of {r.config.budget_m:g} m (flight {r.flown_m:.1f} m + {len(r.observed)} x "
        f"{r.obs_cost_m:g} m observations), replans {r.replans}, fallbacks {r.fallbacks}",
        f"  map: eps_A/N {r.eps_per_plot:.3f} (prior {r.prior_eps_per_plot:.3f}), "
        f"CES {r.ces:.3f} (prior {r.prior_ces:.3f})",
        *([f"  camera: {r.config.camera}, {r.pictures} pictures (observations above = plots seen)"]
          if r.config.camera != "plot" else []),
        f"  stopped: {r.stop_reason}",
        "",
        f"  {'sampling':>8} {'eps_A/N':>8} {'CES':>6} {'dist (m)':>9} {'replans':>7}",
    ]
    for c in r.checkpoints:
        lines.append(f"  {100 * c.sampled:>7.0f}% {c.eps_per_plot:>8.3f} {c.ces:>6.3f} "
                     f"{c.distance_m:>9.1f} {c.replans:>7d}")
    t = r.timings
    split = ", ".join(f"{k} {t.get(k, 0.0):.2f} s" for k in ("belief", "gains", "planning", "flight"))
    lines += ["", f"  time: {t.get('total', 0.0):.2f} s ({split})"]
    return "\n".join(lines)
