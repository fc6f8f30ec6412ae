"""The camera benchmark's runs and tables (the missions themselves are tested in tests/mission)."""

from __future__ import annotations

import pytest

from uavmap.campaign.camera import camera_runs, camera_table
from uavmap.errors import InputError


def test_runs_cover_every_field_budget_and_level_field_major() -> None:
    runs = camera_runs(["M1", "M2"], 3, 10, [1000, 2000], "rgb",
                       ["planning", "lawnmower", "two-stage", "plot"], "hover")
    assert len(runs) == 3 * 2 * 2 * (1 + 4 + 1 + 1)
    assert len({r.key for r in runs}) == len(runs)
    assert [r.seed for r in runs[:14]] == [10] * 14  # field-major: a prefix is a balanced set
    plot = [r for r in runs if r.label == "plot"]
    assert all(r.camera == "plot" and r.strategy == "planning-paper" for r in plot)
    assert {r.label for r in runs if r.strategy == "lawnmower"} == {"lawnmower@4m", "lawnmower@12m",
                                                                    "lawnmower@24m", "lawnmower@40m"}
    with pytest.raises(InputError, match="--strategies"):
        camera_runs(["M1"], 1, 0, [1000], "rgb", ["static"], "hover")


def _rec(seed: int, label: str, ces: float) -> dict:
    return {"model": "M1", "seed": seed, "budget_m": 1000.0, "label": label, "ces": ces,
            "eps_per_plot": 1 - ces, "camera": "rgb", "cost_model": "hover", "seconds": 1.0,
            "planning_s_per_episode": 0.1, "gains_s_per_episode": 0.1}


def test_table_pairs_planning_with_the_best_lawnmower_and_two_stage() -> None:
    recs = []
    for seed, (p, a, b, t) in enumerate([(0.90, 0.80, 0.85, 0.86), (0.92, 0.81, 0.84, 0.90),
                                         (0.88, 0.79, 0.86, 0.85)]):
        recs += [_rec(seed, "planning", p), _rec(seed, "lawnmower@12m", a), _rec(seed, "lawnmower@24m", b),
                 _rec(seed, "two-stage", t)]
    text = camera_table(recs)
    assert "| 1000 | lawnmower@24m | +0.050 +- 0.017" in text  # differences 0.05, 0.08, 0.02
    assert "+0.030 +- 0.006" in text  # planning - two-stage: (0.04, 0.02, 0.03)


def test_table_pairs_over_the_fields_both_flew_and_reads_every_run_of_the_folder(tmp_path) -> None:
    import json

    from uavmap.campaign.camera import folder_records

    recs = [_rec(s, "planning", 0.90 + 0.01 * s) for s in range(4)]
    recs += [_rec(s, "lawnmower@12m", 0.85) for s in range(4)]
    recs += [_rec(s, "two-stage", 0.80) for s in range(4)]
    recs += [_rec(s, "planning-adaptive", 0.89) for s in range(2)]  # a later command flew two fields
    recs.append(dict(_rec(0, "planning", 0.1), cost_model="paper"))  # another cost model: not read
    (tmp_path / "runs.jsonl").write_text("".join(json.dumps(dict(r, key=str(i))) + "\n"
                                                 for i, r in enumerate(recs)) + '{"cut sho')
    text = camera_table(folder_records(tmp_path, "rgb", "hover"))
    assert "0.890 +- 0.000 / 0.110 (2 fields)" in text  # planning-adaptive's cell
    assert "+0.065 +- 0.006 (4 fields" in text  # planning - lawnmower@12m: 0.05 .. 0.08
    assert "+0.015 +- 0.005 (2 fields" in text  # planning - planning-adaptive: 0.01, 0.02
