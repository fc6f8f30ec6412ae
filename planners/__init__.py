"""In-house planners registered with unified-planning.

``import planners`` registers ``"siw"``, ``"iw"``, ``"net-benefit"``, ``"orienteer"``, ``"lapkt-siw"`` and
``"lapkt-bfws"`` on the default unified-planning environment (cheap: the factory
imports an engine module only when that engine is asked for).

Examples
--------
>>> import planners
>>> from unified_planning.shortcuts import OneshotPlanner
>>> planner = OneshotPlanner(name="siw")  # doctest: +SKIP
"""

from __future__ import annotations

from typing import Any

ENGINES = {
    "siw": ("planners.siw", "SIWEngine"),
    "iw": ("planners.siw", "IWEngine"),
    "net-benefit": ("planners.net_benefit", "NetBenefitEngine"),
    "orienteer": ("planners.orienteer", "OrienteerEngine"),
    "lapkt-siw": ("planners.lapkt", "LapktSIWEngine"),
    "lapkt-bfws": ("planners.lapkt", "LapktBFWSEngine"),
}


def register(env: Any = None) -> list[str]:
    """Add our engines to the factory of ``env`` (default environment when ``None``).

    Parameters
    ----------
    env : unified_planning.environment.Environment or None
        Environment whose factory gets the engines.

    Returns
    -------
    list of str
        Names registered now (already-known names are skipped).
    """
    import unified_planning.environment as upenv

    env = env if env is not None else upenv.get_environment()
    added = []
    for name, (module, cls) in ENGINES.items():
        if name in env.factory.engines:
            continue
        if name.startswith("lapkt"):
            try:
                import importlib.util

                if importlib.util.find_spec("lapkt") is None:
                    continue
            except (ImportError, ValueError):
                continue
        env.factory.add_engine(name, module, cls)
        added.append(name)
    return added


register()
