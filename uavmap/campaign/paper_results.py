"""The paper's published figures (Tables 1 and 2 of Albore et al., ICAPS 2015) as data.

The numbers live in ``uavmap/data/paper_tables.json``, transcribed verbatim from the paper's text with
their source; this module only reads them. Sampling levels are integer percentages of plots observed
(``0, 5, ..., 50``); a cell the paper prints as ``-`` is ``None``.

Examples
--------
>>> paper_value("M1", "greedy", 50, "ces")
0.72
>>> paper_value("M1", "planning", 50, "ces") is None
True
>>> paper_value("M1", "static", 10, "ces") is None
True
"""

from __future__ import annotations

import json
from functools import lru_cache
from pathlib import Path
from typing import Any

METRICS = ("eps_per_plot", "ces", "distance_m", "replans")
"""The paper's columns, named as in :class:`uavmap.mission.MissionResult`'s JSON."""


@lru_cache(maxsize=1)
def paper_tables() -> dict[str, Any]:
    """The whole data file: ``source``, ``protocol``, ``columns``, ``notes`` and ``tables``.

    Returns
    -------
    dict
        ``tables[model][strategy][str(percent)]`` is a dict of metrics, or ``None``.
    """
    text = (Path(__file__).resolve().parents[1] / "data" / "paper_tables.json").read_text()
    return json.loads(text)


def paper_models() -> tuple[str, ...]:
    """Models the paper reports (``("M1", "M2")``)."""
    return tuple(paper_tables()["tables"])


def paper_strategies(model: str) -> tuple[str, ...]:
    """Strategies with a column in the paper's table for ``model`` (empty if the model is not there)."""
    return tuple(paper_tables()["tables"].get(model, {}))


def paper_levels(model: str, strategy: str) -> tuple[int, ...]:
    """Sampling percentages the paper prints a row for, with a value for ``strategy``."""
    column = paper_tables()["tables"].get(model, {}).get(strategy, {})
    return tuple(int(k) for k, v in column.items() if v is not None)


def paper_value(model: str, strategy: str, percent: int, metric: str) -> float | None:
    """One published cell.

    Parameters
    ----------
    model : str
        ``"M1"`` (Table 1) or ``"M2"`` (Table 2).
    strategy : str
        ``"planning"``, ``"greedy"`` or ``"greedy-constrained"``; other names have no column.
        A threshold suffix (``"planning@0.4"``) is read as the base strategy.
    percent : int
        Share of plots observed, in percent (a multiple of 5 from 0 to 50).
    metric : str
        One of :data:`METRICS`.

    Returns
    -------
    float or None
        The paper's number, or ``None`` where it prints none.
    """
    base = strategy.split("~", 1)[0].split("@", 1)[0]
    row = paper_tables()["tables"].get(model, {}).get(base, {}).get(str(int(percent)))
    if row is None:
        return None
    value = row.get(metric)
    return None if value is None else float(value)


def paper_source() -> str:
    """The citation the figures come from."""
    return str(paper_tables()["source"]["citation"])
