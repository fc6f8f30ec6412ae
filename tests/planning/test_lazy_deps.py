"""The deferred ConfigSpace import: unified-planning gets the real objects, only later."""

from __future__ import annotations

import sys

from uavmap import _lazy_deps


def test_deferred_configspace_gives_the_real_objects(monkeypatch):
    real = sys.modules.get("ConfigSpace")
    monkeypatch.delitem(sys.modules, "ConfigSpace", raising=False)
    _lazy_deps.defer_configspace()
    stand_in = sys.modules["ConfigSpace"]
    assert isinstance(stand_in, _lazy_deps._Deferred)
    from ConfigSpace import ConfigurationSpace  # what unified-planning's engine.py does

    assert sys.modules["ConfigSpace"] is stand_in  # nothing imported yet
    space = ConfigurationSpace()
    assert sys.modules["ConfigSpace"] is not stand_in  # the real package replaced the stand-in
    assert isinstance(space, sys.modules["ConfigSpace"].ConfigurationSpace)
    assert stand_in.Categorical is sys.modules["ConfigSpace"].Categorical  # any other name: the real one
    if real is not None:
        monkeypatch.setitem(sys.modules, "ConfigSpace", real)


def test_not_installed_twice_over_a_real_import(monkeypatch):
    import ConfigSpace  # noqa: F401 - the real package (or the stand-in, resolved below)

    _lazy_deps._real()
    before = sys.modules["ConfigSpace"]
    _lazy_deps.defer_configspace()
    assert sys.modules["ConfigSpace"] is before
