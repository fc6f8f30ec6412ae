"""Fields of more than ``WINDOWED_ABOVE`` plots fly the same road through PDDL, each episode's problem a
bounded window around the UAV (issues "One road through PDDL" and "A 100-hectare field at 1 m")."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from scipy.sparse import identity

from tests.helpers.cli import run
from tests.helpers.domains import assert_episode_replans, events
from uavmap.field import Field
from uavmap.mission.coverage import WINDOWED_ABOVE
from uavmap.movement import Movement
from uavmap.pddl.coverage import CoverageEpisode, CoverageGenerator, replay, window_stride

SIDE = 50  # 2500 plots: above WINDOWED_ABOVE, a mission of a few seconds


def field_toml(tmp: Path, extra: str = "") -> Path:
    path = tmp / "field.toml"
    path.write_text(f'[field]\nname = "grid-{SIDE}"\nplot_size = 3\nwidth = {SIDE}\nheight = {SIDE}\n{extra}')
    return path


@pytest.fixture(scope="module")
def windowed_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    tmp = tmp_path_factory.mktemp("windows")
    out = tmp / "run"
    # paper cost, 300 m: places on every 2nd column and row (625), so a window of 400 is not the field
    code, _, err = run(["mission", "--field", str(field_toml(tmp)), "--cost-model", "paper",
                        "--budget", "300", "--quiet", "--out", str(out), "--problems", str(tmp / "problems")])
    assert code == 0, err
    return out


def test_a_large_field_flies_the_default_road_in_windows(windowed_run: Path) -> None:
    assert SIDE * SIDE > WINDOWED_ABOVE
    eps = events(windowed_run / "journal.jsonl", "episode")
    assert len(eps) >= 2  # the budget is shared out over windows
    for e in eps:
        info = e["info"]
        assert info["engine"] == "orienteer" and info["replay"] == "ok" and info["plan"]
        win = info["window"]
        assert win["plots"] <= 400 and win["budget_m"] <= 300 and win["stride"] == 2
    summary = json.loads((windowed_run / "summary.json").read_text())
    assert summary["fallbacks"] == 0 and summary["planner"] == "orienteer"
    assert summary["distance_m"] <= 300 + 1e-6 and summary["observed"] >= 10


def test_a_window_episode_file_replans_to_the_journaled_plan(windowed_run: Path) -> None:
    assert_episode_replans(windowed_run, windowed_run.parent / "problems")


def generator(stride: int = 1) -> tuple[Field, CoverageGenerator]:
    f = Field.grid(40, 40, 3.0)
    share = identity(f.n_plots, format="csr").tolil()
    for p in range(f.n_plots - 1):  # each plot informs its right-hand neighbour a little
        share[p, p + 1] = 0.25
    return f, CoverageGenerator(f, Movement(f), 20.0, share.tocsr(), window_plots=40, window_stride=stride)


@pytest.mark.parametrize("stride", [1, 3])
def test_a_window_is_bounded_and_read_back_as_the_same_problem(tmp_path: Path, stride: int) -> None:
    f, gen = generator(stride)
    ep = CoverageEpisode(position=820, home=0, observed={821}, uncertainty=np.full(f.n_plots, 0.5),
                         budget_m=5000.0)
    win = gen.window(ep)
    assert win is not None and len(win.plots) == 40 and 820 in win.plots
    cr = np.floor(f.centers[win.plots] / 3.0).astype(int)
    off = win.plots != 820
    assert ((cr[off] % stride) == 0).all()  # every place but the UAV's on the stride's columns and rows
    if stride == 1:  # the halo: plots the window informs and does not hold, with no link
        assert win.value is None
        assert set(win.halo.tolist()) == {q + 1 for q in win.plots.tolist()} - set(win.plots.tolist())
        assert not set(win.link_rows.tolist()) & set(win.halo.tolist())
    else:  # no plot informed twice: each place carries what observing it removes, no halo
        assert win.value is not None and len(win.halo) == 0
        assert win.value[list(win.plots).index(820)] == 0.5  # 0.5 + 0.25 x its observed neighbour's 0
        assert np.allclose(win.value[win.plots != 820], 0.5 + 0.25 * 0.5)
    # the window's share: at most the budget, at least the way home from the UAV
    here = float(gen.home_m(820))
    assert here < win.budget_m < 5000.0
    pb = gen.problem(ep)
    assert len(pb.all_objects) == len(win.objects) and not [g for g in pb.goals]  # no home goal
    folder = tmp_path / "w"
    folder.mkdir()
    (folder / "p.pddl").write_text(gen.text(ep))
    from unified_planning.io import PDDLReader

    back = PDDLReader().parse_problem(str(gen.domain_path), str(folder / "p.pddl"))
    assert {o.name for o in back.all_objects} == {o.name for o in pb.all_objects}
    assert len(back.explicit_initial_values) == len(pb.explicit_initial_values)


def test_a_goto_off_the_window_links_fails_the_replay() -> None:
    f, gen = generator(3)
    ep = CoverageEpisode(position=0, home=0, observed=set(), uncertainty=np.full(f.n_plots, 0.5),
                         budget_m=500.0)
    ok, _, _ = replay(gen, ep, [("goto", 3), ("observe", 3)])
    assert ok  # three columns: one stride
    ok, why, _ = replay(gen, ep, [("goto", 13), ("observe", 13)])
    assert not ok and "not a link" in why


def test_the_stride_is_half_the_spacing_the_budget_affords() -> None:
    assert window_stride(425, 20.0, 4500.0) == 1
    assert window_stride(40_000, 20.0, 20_000.0) == 3  # sqrt(40) / 2
    assert window_stride(1_000_000, 20.0, 20_000.0) == 15
    assert window_stride(10_000, 20.0, 0.0) == 1


def test_hard_goals_on_a_windowed_field_are_refused_in_one_line(tmp_path: Path) -> None:
    toml = field_toml(tmp_path, "\n[pddl.goals]\nobserved = [[3, 4]]\n")
    code, _, err = run(["mission", "--field", str(toml), "--budget", "300", "--quiet",
                        "--out", str(tmp_path / "out")])
    assert code == 2 and "windows" in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "out").exists()


def test_a_windowed_mission_cut_mid_flight_resumes_into_the_same_mission(windowed_run: Path,
                                                                         tmp_path: Path) -> None:
    """The windows are a function of the episode's state (and the stride of the mission's budget), so a
    journal cut inside the second episode resumes into the uninterrupted mission."""
    from uavmap.mission import resume_mission

    lines = (windowed_run / "journal.jsonl").read_text().splitlines(keepends=True)
    second = [i for i, ln in enumerate(lines) if '"event":"episode"' in ln.replace(" ", "")][1]
    journal = tmp_path / "j.jsonl"
    journal.write_text("".join(lines[: second + 3]))
    result = resume_mission(journal)
    ref = json.loads((windowed_run / "summary.json").read_text())
    assert result.to_json()["observed_plots"] == ref["observed_plots"]
    assert round(result.distance_m, 2) == ref["distance_m"]  # the summary keeps 2 decimals


def test_an_engine_needing_the_whole_field_is_refused_before_take_off(tmp_path: Path) -> None:
    code, _, err = run(["mission", "--field", str(field_toml(tmp_path)), "--budget", "300", "--quiet",
                        "--planner", "fast-downward", "--out", str(tmp_path / "out")])
    assert code == 2 and "windows" in err and "--planner" in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "out").exists()
