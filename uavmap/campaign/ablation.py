"""Paper-fidelity ablations: the choices the paper leaves open or states differently, one knob each.

``uavmap benchmark --ablation NAME[=VALUE] ...`` flies one arm per ablation on the same fields
(``none`` is the arm without one); ``A+B`` combines knobs into one arm, and a few named
combinations (``libdai``, ``closest``) stand for several. Each :class:`Ablation` says what it
changes, in which layer, and which words of the paper it reads differently; it only sets the typed
knobs of that layer (:mod:`uavmap.mission.knobs`) or a mission setting (``radius_m``, ``n_goals``),
so every default is today's behaviour.

:func:`uavmap.campaign.tables.ablation_table` puts the arms beside the paper's Tables 1-2.

Examples
--------
>>> normalise("lbp-tol=1e-9+eq4-plus")
'lbp-tol=1e-09+eq4-plus'
>>> from uavmap.mission import MissionConfig
>>> apply_ablation(MissionConfig(), "eq4-plus").knobs.gains.form
'printed'
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from uavmap.errors import InputError
from uavmap.mission.config import MissionConfig
from uavmap.mission.knobs import Knobs

Apply = Callable[[MissionConfig, Any], MissionConfig]


@dataclass(frozen=True)
class Ablation:
    """One registered ablation.

    Attributes
    ----------
    name : str
        What ``--ablation`` calls it.
    layer : str
        The module whose knob it sets.
    changes : str
        What it changes, against today's behaviour.
    paper : str
        The paper's words it reads differently (quoted), or what the paper leaves open.
    apply : callable
        ``apply(config, value) -> config``.
    parse : callable, optional
        Turns the text after ``=`` into the value; ``None``: the ablation takes no value.
    """

    name: str
    layer: str
    changes: str
    paper: str
    apply: Apply
    parse: Callable[[str], Any] | None = None


def _knob(group: str, **values: Any) -> Apply:
    """An apply function setting fixed ``values`` of knob group ``group``."""
    def apply(config: MissionConfig, _: Any) -> MissionConfig:
        return _set(config, group, **values)
    return apply


def _knob_value(group: str, key: str) -> Apply:
    """An apply function setting knob ``group.key`` to the ablation's value."""
    def apply(config: MissionConfig, value: Any) -> MissionConfig:
        return _set(config, group, **{key: value})
    return apply


def _set(config: MissionConfig, group: str, **values: Any) -> MissionConfig:
    knobs: Knobs = config.knobs
    part = dataclasses.replace(getattr(knobs, group), **values)
    return dataclasses.replace(config, knobs=dataclasses.replace(knobs, **{group: part}))


def _positive_float(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise InputError(f"needs a number, got {text!r}", field="--ablation") from None
    if not (v > 0 and math.isfinite(v)):
        raise InputError(f"needs a positive number, got {text!r}", field="--ablation")
    return v


def _non_negative_float(text: str) -> float:
    if text.strip() in ("0", "0.0"):
        return 0.0
    return _positive_float(text)


def _fraction(text: str) -> float:
    v = _non_negative_float(text)
    if v >= 1:
        raise InputError(f"needs a number in [0, 1), got {text!r}", field="--ablation")
    return v


def _positive_int(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise InputError(f"needs a whole number, got {text!r}", field="--ablation") from None
    if v < 1:
        raise InputError(f"needs a positive whole number, got {text!r}", field="--ablation")
    return v


def _choice(*options: str) -> Callable[[str], str]:
    def parse(text: str) -> str:
        if text not in options:
            raise InputError(f"needs one of {', '.join(options)}, got {text!r}", field="--ablation")
        return text
    return parse


def _radius(config: MissionConfig, value: float) -> MissionConfig:
    return dataclasses.replace(config, radius_m=value)


def _n(config: MissionConfig, value: int) -> MissionConfig:
    return dataclasses.replace(config, n_goals=value)


def _none(config: MissionConfig, _: Any) -> MissionConfig:
    return config


def _combination(*parts: str) -> Apply:
    def apply(config: MissionConfig, _: Any) -> MissionConfig:
        for p in parts:
            config = apply_ablation(config, p)
        return config
    return apply


LIBDAI = ("lbp-schedule=seqrnd", "lbp-tol=1e-9", "lbp-maxiter=10000", "lbp-damping=0", "lbp-restart")
"""LBP as libDAI's example program runs its BP (libDAI's BP has no defaults for these: it refuses
to run without tol, maxiter, updates and logdomain; damping defaults to 0)."""

CLOSEST: tuple[str, ...] = ("eq4-plus",)
"""The reading closest to the paper's greedy column (docs/paper.md, "Paper fidelity"); it does not reach
it within 0.02 CES at every 5 % step, so there is no ``--protocol paper-exact``."""

REGISTRY: dict[str, Ablation] = {a.name: a for a in (
    Ablation("none", "-", "nothing: the arm of today's uavmap", "-", _none),
    # gains.py: Eq. 4 and the goal choice
    Ablation("eq4-plus", "gains", "Eq. 4 as printed: the current sum is added, not subtracted",
             '"max_k (sum ...) + sum_{dist(i,j) <= r} max P(x_j | x_A)" (Eq. 4) against "an optimistic '
             'approximation of the increase"', _knob("gains", form="printed")),
    Ablation("radius", "gains", "the radius r of Eq. 4 and of the update rule, metres (ours 12)",
             '"sites in a radius of 12 m"; Eq. 4\'s "dist(i,j) <= r" (distance between centres or '
             'plots counted, unsaid)', _radius, _positive_float),
    Ablation("window", "gains", "a metric LBP window for the gain sweep, metres (ours: influence window)",
             '"we update only those sites that have their maximum marginal probability affected by '
             'more than 1%"', _knob_value("gains", "window_m"), _positive_float),
    Ablation("gain-update", "gains", "which gains are recomputed after an observation: plot = the "
             "paper's 1 % rule, sum = ours", '"sites that have their maximum marginal probability '
             'affected by more than 1% by the observation"', _knob_value("gains", "rule"),
             _choice("plot", "sum")),
    Ablation("no-cover", "gains", "planning goals may be neighbours of observed plots",
             '"the close neighbours of sites already visited were ruled out"',
             _knob("gains", cover=False)),
    Ablation("n", "mission", "goals per planning episode (ours: 5 % of the plots, 21)",
             '"n = 21 of sampling sites; this value corresponds to 5%"', _n, _positive_int),
    # belief.py: LBP as libDAI runs it
    Ablation("lbp-schedule", "belief", "LBP update order (libDAI's SEQFIX, SEQRND or PARALL, with its "
             "belief-change stop and no damped rerun) against our symmetric sweeps",
             '"taking advantage of the libDAI implementation of the LBP algorithm" (settings unsaid)',
             _knob_value("lbp", "schedule"), _choice("seqfix", "seqrnd", "parall", "sym")),
    Ablation("lbp-tol", "belief", "LBP tolerance (ours 1e-6 on messages)", "unsaid",
             _knob_value("lbp", "tol"), _positive_float),
    Ablation("lbp-maxiter", "belief", "LBP pass cap (ours 300)", "unsaid",
             _knob_value("lbp", "max_iter"), _positive_int),
    Ablation("lbp-damping", "belief", "LBP damping (ours 0.5 only on a rerun that did not converge; "
             "with a libDAI schedule on every update)", "unsaid (libDAI's default: 0)",
             _knob_value("lbp", "damping"), _fraction),
    Ablation("lbp-restart", "belief", "LBP restarts from uniform messages after every observation "
             "(libDAI's init()) instead of warm", "unsaid", _knob("lbp", restart=True)),
    Ablation("libdai", "belief", "all of libDAI's example settings: " + " ".join(LIBDAI),
             "libDAI (Mooij 2010)", _combination(*LIBDAI)),
    # sampling.py: the ground truth
    Ablation("gibbs-sweeps", "sampling", "Gibbs sweeps per field (= burn-in; ours 200)",
             '"using the Gibbs sampling algorithm ... we generated 150 abundance maps" (sweeps unsaid)',
             _knob_value("gibbs", "sweeps"), _positive_int),
    Ablation("gibbs-start", "sampling", "the chains' start: random (ours) or one class everywhere",
             "unsaid", _knob_value("gibbs", "start"), _choice("random", "constant")),
    # mrf.py: the models
    Ablation("beta", "mrf", "M1's coupling beta (paper 2)", '"beta = 2"', _knob_value("model", "beta"),
             _positive_float),
    Ablation("beta-t", "mrf", "M2's coupling along the tillage (paper 4)", '"{beta_t, beta_o} to {4, 1}"',
             _knob_value("model", "beta_t"), _positive_float),
    Ablation("beta-o", "mrf", "M2's coupling across the tillage (paper 1)", '"{beta_t, beta_o} to {4, 1}"',
             _knob_value("model", "beta_o"), _positive_float),
    Ablation("tillage", "mrf", "M2's tillage axis: x (the field's 25-plot side, ours) or y",
             '"E_t denotes the set of neighbours sites in the direction of tillage" (axis unsaid)',
             _knob_value("model", "tillage"), _choice("x", "y")),
    # movement.py: how distances are counted
    Ablation("flight-factor", "movement", "metres counted per metre of leg (waypoint overshoot)",
             '"dist is the travelled distance in meters" in MORSE (flight model unsaid)',
             _knob_value("flight", "leg_factor"), _non_negative_float),
    Ablation("flight-obs", "movement", "metres counted per observation (approach, climb)",
             '"stabilising the UAV to take a picture consumes more resource"',
             _knob_value("flight", "per_obs_m"), _non_negative_float),
    Ablation("flight-home", "movement", "count home -> plot -> home for every observation",
             "the greedy's distance per observation (about 100 m, more than the 91 m diagonal)",
             _knob("flight", home_between=True)),
    Ablation("closest", "all", "the reading closest to the paper's greedy column: " + " ".join(CLOSEST),
             "Tables 1-2", _combination(*CLOSEST)),
)}
"""Every ablation, by name."""


def _split(text: str) -> list[tuple[Ablation, str | None]]:
    """The parts of an ablation text, each with its registry entry and raw value."""
    if not isinstance(text, str) or not text.strip():
        raise InputError("empty ablation name", field="--ablation")
    out = []
    for part in text.split("+"):
        name, eq, raw = part.strip().partition("=")
        entry = REGISTRY.get(name)
        if entry is None:
            raise InputError(f"unknown ablation {name!r} (known: {', '.join(REGISTRY)})", field="--ablation")
        if entry.parse is None and eq:
            raise InputError(f"ablation {name} takes no value, got {part!r}", field="--ablation")
        if entry.parse is not None and not eq:
            raise InputError(f"ablation {name} needs a value: {name}=VALUE", field="--ablation")
        out.append((entry, raw if eq else None))
    return out


def normalise(text: str) -> str:
    """The canonical form of an ablation text (values re-printed; ``none`` is ``""``).

    Raises
    ------
    InputError
        An unknown name, a missing or unwanted value, a bad value.
    """
    parts = []
    for entry, raw in _split(text):
        if entry.name == "none":
            continue
        if raw is None:
            parts.append(entry.name)
        else:
            value = entry.parse(raw) if entry.parse else raw
            parts.append(f"{entry.name}={value:g}" if isinstance(value, float) else f"{entry.name}={value}")
    return "+".join(parts)


def apply_ablation(config: MissionConfig, text: str) -> MissionConfig:
    """``config`` with the knobs of ablation ``text`` set (the text as :func:`normalise` takes it)."""
    for entry, raw in _split(text):
        value = entry.parse(raw) if entry.parse is not None and raw is not None else None
        config = entry.apply(config, value)
    return config


def registry_table() -> str:
    """Markdown: every registered ablation, its layer, what it changes and the paper's words."""
    lines = ["| ablation | layer | changes | the paper says |", "|---|---|---|---|"]
    for a in REGISTRY.values():
        name = a.name + ("=VALUE" if a.parse is not None else "")
        cells = [f"`{name}`", a.layer, a.changes, a.paper]
        lines.append("| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |")
    return "\n".join(lines) + "\n"
