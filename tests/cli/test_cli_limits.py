"""Values that used to be accepted silently or to hang: a huge gain radius, ``fields --out``."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
from helpers.cli import run
from helpers.fields import write_field


def test_a_huge_gain_radius_is_the_field_and_does_not_hang(tmp_path: Path) -> None:
    from uavmap.belief import Belief
    from uavmap.field import load_field
    from uavmap.gains import expected_gains, span_m
    from uavmap.readwrite import load_model

    mrf = load_model("M1", field=load_field(write_field(tmp_path, 8, 6)))
    b = Belief(mrf, {0: 2, 10: 1})
    t0 = time.perf_counter()
    huge = expected_gains(b, 1e9)
    assert time.perf_counter() - t0 < 60
    np.testing.assert_allclose(huge, expected_gains(b, span_m(mrf)))


def test_fields_out_is_the_file_written(tmp_path: Path) -> None:
    target = tmp_path / "maps"  # no .npz suffix: numpy would add one, we must not
    code, out, err = run(["fields", "--count", "2", "--out", str(target)])
    assert code == 0, err
    assert target.exists() and not (tmp_path / "maps.npz").exists() and str(target) in out
    assert np.load(target)["maps"].shape[0] == 2
