"""Extra facts an edited domain needs, from a field TOML's ``[pddl.facts]`` table.

A user who adds, say, ``(no-fly ?p - plot)`` to a copy of ``domain/uav-numeric.pddl`` lists the
plots in the field TOML, each plot as ``[col, row]`` like ``home``::

    [pddl.facts]
    no-fly = [[3, 4], [7, 2]]            # (no-fly p<3,4>) and (no-fly p<7,2>)
    corridor = [[[0, 0], [1, 0]]]         # a two-plot fact: (corridor p<0,0> p<1,0>)

and ``uavmap pddl TOML --domain EDITED`` writes them into the problem (checked against the domain's
predicates and arities first).

Examples
--------
>>> from uavmap.field import Field
>>> facts_from_table({"no-fly": [[1, 0]]}, Field.grid(3, 3, 3.0))
[('no-fly', (1,))]
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from uavmap.errors import InputError
from uavmap.field import Field, read_toml


def _plot(field: Field, value: Any, where: str, source: str | Path | None) -> int:
    if not (isinstance(value, list) and len(value) == 2
            and all(isinstance(v, int) and not isinstance(v, bool) for v in value)):  # true is no column
        raise InputError(f"{value!r} is not a [col, row] plot", source, field=where)
    idx = field.index(value[0], value[1])
    if idx is None:
        raise InputError(f"[{value[0]}, {value[1]}] is not a plot of the field", source, field=where)
    return int(idx)


def facts_from_table(table: dict[str, Any], field: Field, source: str | Path | None = None,
                     key: str = "facts") -> list[tuple[str, tuple[int, ...]]]:
    """The facts of a ``[pddl.facts]`` table (or ``[pddl.KEY]``, named so in errors): predicate -> list
    of plots or of plot tuples."""
    out: list[tuple[str, tuple[int, ...]]] = []
    for name, entries in table.items():
        where = f"pddl.{key}.{name}"
        if not isinstance(entries, list):
            raise InputError("expected a list of [col, row] plots", source, field=where)
        for e in entries:
            if isinstance(e, list) and e and all(isinstance(x, list) for x in e):
                out.append((name, tuple(_plot(field, x, where, source) for x in e)))
            else:
                out.append((name, (_plot(field, e, where, source),)))
    return out


def extra_facts(path: str | Path | None, field: Field) -> list[tuple[str, tuple[int, ...]]]:
    """The ``[pddl.facts]`` of a field TOML (none for presets, UAI models or a TOML without it)."""
    if path is None or Path(path).suffix.lower() != ".toml":
        return []
    pddl = read_toml(path).get("pddl", {})
    if not isinstance(pddl, dict):
        raise InputError("[pddl] must be a table", path, field="pddl")
    unknown = sorted(set(pddl) - {"facts"})
    if unknown:  # unknown keys are refused everywhere else
        raise InputError(f"unknown key {unknown[0]!r} ([pddl] holds only [pddl.facts])", path,
                         field=f"pddl.{unknown[0]}")
    table = pddl.get("facts", {})
    if not isinstance(table, dict):
        raise InputError("[pddl.facts] must be a table", path, field="pddl.facts")
    return facts_from_table(table, field, path)
