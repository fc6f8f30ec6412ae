"""The fidelity knobs of a mission: one typed value per layer, all at today's behaviour by default.

Each knob lives in the layer it changes (:class:`uavmap.belief.LBPSettings`,
:class:`uavmap.gains.GainSettings`, :class:`uavmap.sampling.GibbsSettings`,
:class:`uavmap.mrf.PresetParams`, :class:`uavmap.movement.FlightModel`); :class:`Knobs` only carries
them to the mission. ``uavmap benchmark --ablation NAME[=VALUE]`` sets them by name
(:mod:`uavmap.campaign.ablation`). A journal stores only the knobs that differ from their default,
so missions flown without knobs journal exactly as before.

Examples
--------
>>> Knobs().to_json()
{}
>>> k = Knobs.from_json({"gains": {"form": "printed"}})
>>> k.gains.form, k.to_json()
('printed', {'gains': {'form': 'printed'}})
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

from uavmap.belief import LBPSettings
from uavmap.errors import InputError
from uavmap.gains import GainSettings
from uavmap.movement import FlightModel
from uavmap.mrf import PresetParams
from uavmap.sampling import GibbsSettings

PARTS: dict[str, type] = {"lbp": LBPSettings, "gains": GainSettings, "gibbs": GibbsSettings,
                          "model": PresetParams, "flight": FlightModel}
"""The knob groups, by the name they carry in a journal."""


@dataclass(frozen=True)
class Knobs:
    """Every fidelity knob of a mission (the default: uavmap as it is)."""

    lbp: LBPSettings = field(default_factory=LBPSettings)
    gains: GainSettings = field(default_factory=GainSettings)
    gibbs: GibbsSettings = field(default_factory=GibbsSettings)
    model: PresetParams = field(default_factory=PresetParams)
    flight: FlightModel = field(default_factory=FlightModel)

    def to_json(self) -> dict[str, dict[str, Any]]:
        """The knobs that differ from their default, per group (``{}`` for the default)."""
        out: dict[str, dict[str, Any]] = {}
        for name, cls in PARTS.items():
            value, default = getattr(self, name), cls()
            diff = {f.name: getattr(value, f.name) for f in dataclasses.fields(value)
                    if getattr(value, f.name) != getattr(default, f.name)}
            if diff:
                out[name] = diff
        return out

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> Knobs:
        """Inverse of :meth:`to_json`; an unknown group or knob is refused."""
        kw: dict[str, Any] = {}
        for name, values in d.items():
            if name not in PARTS:
                raise InputError(f"unknown knob group {name!r} (known: {', '.join(PARTS)})", field="knobs")
            if not isinstance(values, dict):
                raise InputError(f"knob group {name} must be an object, got {values!r}", field="knobs")
            known = {f.name for f in dataclasses.fields(PARTS[name])}
            bad = sorted(set(values) - known)
            if bad:
                raise InputError(f"unknown knob {name}.{bad[0]} (known: {', '.join(sorted(known))})",
                                 field="knobs")
            default = PARTS[name]()
            for key, value in values.items():
                want = getattr(default, key)
                if not _same_type(value, want):
                    raise InputError(f"knob {name}.{key} must be {type(want).__name__}, got {value!r}",
                                     field="knobs")
            kw[name] = PARTS[name](**values)
        return cls(**kw)


def _same_type(value: Any, default: Any) -> bool:
    """Whether a journaled knob value has its default's JSON type (an int is a float too; a knob
    whose default is ``None`` takes any value its class accepts)."""
    if default is None:
        return True
    if isinstance(default, bool) or isinstance(value, bool):
        return type(value) is type(default)
    if isinstance(default, float):
        return isinstance(value, (int, float))
    if isinstance(default, (tuple, list)):
        return isinstance(value, (tuple, list))
    return isinstance(value, type(default))
