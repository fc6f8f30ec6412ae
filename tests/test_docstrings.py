"""Every public module, class, function and method of uavmap, planners and sims has a docstring.

The API reference (docs/api/, autodoc) shows only what has one, so a name without one is a hole in
the documentation. Public: not starting with ``_``, defined in the module (not imported), and, for
methods, defined in the class itself (not added by another package's metaclass). A method that
overrides a documented one of a base class inherits its docstring (``inspect.getdoc``), as autodoc
shows it.
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil

import pytest

PACKAGES = ("uavmap", "planners", "sims")


def public_modules() -> list[str]:
    """Every importable module of the three packages whose name has no ``_`` part."""
    names = []
    for pkg in PACKAGES:
        names.append(pkg)
        module = importlib.import_module(pkg)
        for info in pkgutil.walk_packages(module.__path__, pkg + "."):
            if not any(part.startswith("_") for part in info.name.split(".")):
                names.append(info.name)
    return names


def undocumented(module_name: str) -> list[str]:
    """Qualified names of the public objects of a module that have no docstring."""
    module = importlib.import_module(module_name)
    missing = [] if (module.__doc__ or "").strip() else [module_name]
    for name, obj in vars(module).items():
        if name.startswith("_") or getattr(obj, "__module__", None) != module_name:
            continue
        if inspect.isclass(obj) or inspect.isfunction(obj):
            if not (inspect.getdoc(obj) or "").strip():
                missing.append(f"{module_name}.{name}")
        if inspect.isclass(obj):
            for attr, member in vars(obj).items():
                if attr.startswith("_"):
                    continue
                func = member.__func__ if isinstance(member, (classmethod, staticmethod)) else member
                if isinstance(func, property):
                    func = func.fget
                if inspect.isfunction(func) and func.__module__ == module_name \
                        and not (inspect.getdoc(getattr(obj, attr)) or "").strip():
                    missing.append(f"{module_name}.{name}.{attr}")
    return missing


def test_public_modules_are_found() -> None:
    mods = public_modules()
    assert "uavmap.mission.strategies" in mods and "planners.siw" in mods and "sims.copter" in mods


@pytest.mark.parametrize("package", PACKAGES)
def test_every_public_name_has_a_docstring(package: str) -> None:
    missing = [n for m in public_modules() if m.split(".")[0] == package for n in undocumented(m)]
    assert not missing, f"{len(missing)} public names without a docstring:\n" + "\n".join(missing)
