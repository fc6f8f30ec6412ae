"""Models in TOML: the ``[model]`` table of a field file, read with line numbers and written back.

A ``[model]`` table is a preset (``preset = "M2"`` with its parameters) or explicit potentials
(``classes``, ``unary``, ``pairwise`` or ``pairwise_x``/``pairwise_y``); see :func:`model_from_toml`.
Errors name the file, the line of the key and the key (``m.toml:7: model.beta: must be a float``).
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import numpy as np

from uavmap.errors import InputError
from uavmap.field import Field, check_top_level, field_from_dict, read_toml_text, toml_key_line
from uavmap.mrf import PRESETS, PairwiseMRF, check_model_size, preset

_PRESET_KEYS = {"M1": {"beta": float, "classes": int}, "M2": {"beta_t": float, "beta_o": float,
                                                             "classes": int, "tillage": str},
                "M3": {"beta": float, "zero_bonus": float, "classes": int}}


def model_from_dict(d: dict[str, Any], field: Field, source: str | None = None,
                    text: str | None = None) -> PairwiseMRF:
    """Build a model from a ``[model]`` table over ``field`` (see :func:`model_from_toml` for keys)."""

    def err(msg: str, key: str) -> InputError:
        return InputError(msg, source, toml_key_line(text, "model", key), f"model.{key}")

    name = str(d.get("name", d.get("preset", "model")))
    if "preset" in d:
        p = str(d["preset"]).upper()
        if p not in _PRESET_KEYS:
            raise err(f"unknown preset {d['preset']!r} (known: {', '.join(PRESETS)})", "preset")
        params: dict[str, Any] = {}
        for key, value in d.items():
            if key in ("preset", "name"):
                continue
            if key not in _PRESET_KEYS[p]:
                raise err(f"unknown key for preset {p} (known: {', '.join(_PRESET_KEYS[p])})", key)
            want = _PRESET_KEYS[p][key]
            ok = isinstance(value, want) or (want is float and isinstance(value, int))
            if not ok or isinstance(value, bool):
                raise err(f"must be a {want.__name__}, got {value!r}", key)
            params["k" if key == "classes" else key] = value
        try:
            mrf = preset(p, field, **params)
        except InputError as e:
            key = (e.field or "model.x").split(".")[-1]
            raise InputError(e.message, source, toml_key_line(text, "model", key), e.field) from None
        return PairwiseMRF(mrf.unary, mrf.edges, mrf.pairwise, field, name, source)

    known = {"name", "classes", "unary", "pairwise", "pairwise_x", "pairwise_y"}
    for key in d:
        if key not in known:
            raise err(f"unknown key (known: preset, {', '.join(sorted(known))})", key)
    if "classes" not in d:
        raise InputError("give a preset or the number of classes", source, None, "model.classes")
    k = d["classes"]
    if not isinstance(k, int) or isinstance(k, bool) or k < 2:
        raise err(f"classes must be an integer >= 2, got {k!r}", "classes")
    n = field.n_plots
    try:
        check_model_size(n, len(field.edges), k)
    except InputError as e:
        raise err(e.message, "classes") from None
    unary = np.ones((n, k))
    if "unary" in d:
        u = _table(d["unary"], "unary", err)
        if u.shape == (k,):
            unary = np.broadcast_to(u, (n, k)).copy()
        elif u.shape == (n, k):
            unary = u
        else:
            raise err(f"unary must be a list of {k} numbers or {n} lists of {k}, got shape {u.shape}",
                      "unary")
    tables = {}
    for key in ("pairwise", "pairwise_x", "pairwise_y"):
        if key in d:
            t = _table(d[key], key, err)
            if t.shape != (k, k):
                raise err(f"must be a {k} x {k} table, got shape {t.shape}", key)
            tables[key] = t
    if "pairwise" in tables and len(tables) > 1:
        raise err("give pairwise, or pairwise_x and pairwise_y, not both", "pairwise")
    if "pairwise" in tables:
        pairwise = np.broadcast_to(tables["pairwise"], (len(field.edges), k, k)).copy()
    elif len(tables) == 2:
        along_x = (field.edge_axis == 0)[:, None, None]
        pairwise = np.where(along_x, tables["pairwise_x"], tables["pairwise_y"])
    else:
        raise InputError("give pairwise (a K x K table) or both pairwise_x and pairwise_y", source,
                         None, "model.pairwise")
    return PairwiseMRF(unary, field.edges, pairwise, field, name, source)


def _first_not_number(value: Any) -> Any:
    """The first entry of a list (of lists) that is not a number (a bool or a string), else ``None``."""
    stack = [value]
    while stack:
        v = stack.pop()
        if isinstance(v, list):
            stack.extend(reversed(v))
        elif isinstance(v, bool) or not isinstance(v, (int, float)):
            return v
    return None


def _table(value: Any, key: str, err: Any) -> np.ndarray:
    bad = _first_not_number(value)
    if bad is not None:  # numpy would read true as 1 and "1" as 1.0
        raise err(f"must be a list (of lists) of numbers, got {bad!r}", key)
    try:
        arr = np.array(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise err("must be a list (of lists) of numbers", key) from None
    if not np.all(np.isfinite(arr)):
        raise err("contains NaN or infinity", key)
    if np.any(arr < 0):
        raise err("potentials must be non-negative", key)
    if arr.size and not arr.any():
        raise err("potentials are all zero: no class is possible", key)
    if key == "unary" and arr.ndim == 2 and np.any(arr.sum(axis=1) == 0):
        row = int(np.flatnonzero(arr.sum(axis=1) == 0)[0])
        raise err(f"potentials of plot {row} are all zero: no class is possible", key)
    return arr


def model_table_line(path: str | Path) -> int | None:
    """The line of a TOML file's ``[model]`` table, or ``None`` when it has none (a plain field file).

    Raises
    ------
    InputError
        If the file cannot be read or is not TOML.
    """
    data, text = read_toml_text(path)
    if "model" not in data:
        return None
    for n, line in enumerate(text.splitlines(), 1):
        if re.match(r"^\s*\[\s*model\s*[\].]|^\s*model\s*=", line):
            return n
    return 1


def model_from_toml(path: str | Path, field: Field | None = None) -> PairwiseMRF:
    """Read a model from a TOML file with a ``[field]`` and an optional ``[model]`` table.

    ``[field]`` is what :func:`uavmap.field.load_field` reads (it may be omitted if ``field`` is
    given). ``[model]`` is either a preset, ``preset = "M1"`` (keys ``beta``, ``classes``) or
    ``preset = "M2"`` (``beta_t``, ``beta_o``, ``classes``, ``tillage = "x" | "y"``), or your own
    potentials (values, not logs, non-negative): ``classes = K``; ``unary`` a list of K numbers
    (every plot) or N lists of K; ``pairwise`` a K x K table for every edge, or ``pairwise_x`` and
    ``pairwise_y`` for edges along x and along y. Without ``[model]`` the model is M1.
    """
    p = Path(path)
    data, text = read_toml_text(p)
    check_top_level(data, text, p)
    if "field" in data:
        if not isinstance(data["field"], dict):
            raise InputError("[field] must be a table", p, toml_key_line(text, "", "field"), "field")
        own = field_from_dict(data["field"], str(p), text)
        if field is not None and own.fingerprint() != field.fingerprint():
            raise InputError("the model file has its own [field], not the field given beside it (--field): "
                             "drop --field, or remove [field] from the model file", p,
                             toml_key_line(text, "", "field"), "field")
        field = own
    elif field is None:
        raise InputError("no [field] table", p)
    model = data.get("model", {"preset": "M1"})
    if not isinstance(model, dict):
        raise InputError("[model] must be a table", p, toml_key_line(text, "", "model"), "model")
    return model_from_dict(model, field, str(p), text)


def model_to_toml(mrf: PairwiseMRF) -> str:
    """A TOML text (``[field]`` + ``[model]``) that :func:`model_from_toml` reads back.

    Needs a field whose edges carry at most two distinct tables, one per axis, and a shared unary
    (the case of every preset); other models are better written as UAI (:mod:`uavmap.readwrite.uai`).
    """
    if mrf.field is None:
        raise InputError("a model without a field cannot be written as TOML; write UAI instead")
    f = mrf.field
    lines = ["[field]"]
    for key, value in f.to_dict().items():
        if key != "geo":
            lines.append(f"{key} = {_toml_value(value)}")
    if f.geo is not None:
        lines += ["", "[field.geo]", f"lat = {f.geo.lat!r}", f"lon = {f.geo.lon!r}",
                  f"heading = {f.geo.heading_deg!r}", f"alt = {f.geo.alt_m!r}"]
    lines += ["", "[model]", f"name = {_toml_value(mrf.name)}", f"classes = {mrf.n_classes}"]
    if np.allclose(mrf.unary, mrf.unary[0]):
        lines.append(f"unary = {_toml_value(mrf.unary[0].tolist())}")
    else:
        lines.append(f"unary = {_toml_value(mrf.unary.tolist())}")
    axis = f.edge_axis
    tx = mrf.pairwise[axis == 0]
    ty = mrf.pairwise[axis == 1]
    if (len(tx) and not np.allclose(tx, tx[0])) or (len(ty) and not np.allclose(ty, ty[0])):
        raise InputError("edge potentials differ within an axis: write the model as UAI instead")
    if len(tx) and len(ty) and not np.allclose(tx[0], ty[0]):
        lines.append(f"pairwise_x = {_toml_value(tx[0].tolist())}")
        lines.append(f"pairwise_y = {_toml_value(ty[0].tolist())}")
    else:
        lines.append(f"pairwise = {_toml_value((tx if len(tx) else ty)[0].tolist())}")
    return "\n".join(lines) + "\n"


def _toml_value(v: Any) -> str:
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    return str(v)
