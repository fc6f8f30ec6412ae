"""Defer unified-planning's import of ConfigSpace (and scipy.stats) until used; the CLI installs it.

``unified_planning.engines.engine`` does ``from ConfigSpace import ConfigurationSpace`` at import
time, for the default of ``Engine.get_configuration_space()`` (engine tuning, which uavmap never
calls). That import pulls in scipy.stats and costs about 1.1 s of CPU, more than half the time of a
``uavmap plan`` run. :func:`defer_configspace` puts a stand-in module under the name
``ConfigSpace`` until the real one is needed: any attribute other than ``ConfigurationSpace``, or
calling ``ConfigurationSpace(...)``, imports the real package (which then replaces the stand-in in
``sys.modules``) and answers from it, so every use gets the real objects; nothing changes but when
the import happens.

Examples
--------
>>> defer_configspace()
>>> import ConfigSpace
>>> type(ConfigSpace.ConfigurationSpace()).__name__
'ConfigurationSpace'
"""

from __future__ import annotations

import importlib
import importlib.util
import sys
import types
from typing import Any

_NAME = "ConfigSpace"


def _real() -> types.ModuleType:
    """Import the real ConfigSpace (replacing the stand-in) and return it."""
    mod = sys.modules.get(_NAME)
    if isinstance(mod, _Deferred):
        del sys.modules[_NAME]
    return importlib.import_module(_NAME)


def _configuration_space(*args: Any, **kwargs: Any) -> Any:
    """``ConfigSpace.ConfigurationSpace(*args, **kwargs)``, importing ConfigSpace first."""
    return _real().ConfigurationSpace(*args, **kwargs)


class _Deferred(types.ModuleType):
    """The stand-in: ``ConfigurationSpace`` is a constructor that imports on call; other names import now."""

    def __getattr__(self, name: str) -> Any:
        if name == "ConfigurationSpace":
            return _configuration_space
        if name.startswith("__"):
            raise AttributeError(name)
        return getattr(_real(), name)


def defer_configspace() -> None:
    """Install the stand-in, unless ConfigSpace is imported already or not installed."""
    if _NAME in sys.modules:
        return
    try:
        if importlib.util.find_spec(_NAME) is None:
            return
    except (ImportError, ValueError):
        return
    sys.modules[_NAME] = _Deferred(_NAME)
