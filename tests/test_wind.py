"""Wind: leg costs by the wind triangle, calm air unchanged, impossible legs refused, the [wind] table."""

from __future__ import annotations

import hashlib
import json
import math
from pathlib import Path

import numpy as np
import pytest
from helpers.cli import assert_refused
from helpers.fields import SMALL_FIELD

from uavmap.errors import InputError
from uavmap.field import Field, GeoReference, paper_field
from uavmap.mission import MissionConfig, run_mission
from uavmap.mission.executor import Executor
from uavmap.mission.state import MissionState
from uavmap.mission.strategies import Step
from uavmap.movement import Movement, Wind, plot_xy, wind_from_vector
from uavmap.mrf import preset
from uavmap.pddl import ProblemGenerator
from uavmap.vehicle import KinematicVehicle

DATA = Path(__file__).parent / "data"


@pytest.fixture(scope="module")
def field() -> Field:
    return paper_field()


@pytest.mark.parametrize("kind", ["direct", "grid"])
def test_zero_wind_costs_are_todays_bit_for_bit(field, kind):
    calm, still = Movement(field, kind), Movement(field, kind, Wind(0.0, 123.0), 7.0)
    rng = np.random.default_rng(1)
    plots = rng.choice(field.n_plots, 40, replace=False)
    a = plot_xy(field, int(plots[0]))
    assert still.calm
    assert np.array_equal(calm.costs_from(a, plots), still.costs_from(a, plots))
    assert np.array_equal(calm.costs_from(a, plots), still.costs_to(plots, a))
    pts = field.centers[plots]
    assert np.array_equal(calm.between(pts[:-1], pts[1:]), still.between(pts[:-1], pts[1:]))
    for p in plots[1:8]:
        b = plot_xy(field, int(p))
        assert calm.cost(a, b) == still.cost(a, b) == still.cost(b, a)
        assert calm.plot_cost(int(plots[0]), int(p)) == still.plot_cost(int(p), int(plots[0]))
        assert calm.path_cost(a, int(p)) == still.path_cost(a, int(p))


def test_upwind_costs_more_than_downwind_by_the_wind_triangle():
    # a 4 m/s westerly (from 270 deg) on a field heading north blows towards +x; airspeed 12 m/s
    f = Field.grid(40, 40, 3.0)
    mv = Movement(f, "direct", Wind(4.0, 270.0), 12.0)
    a, b, c = (1.5, 1.5), (91.5, 1.5), (1.5, 91.5)
    assert mv.cost(a, b) == pytest.approx(90 * 12 / (12 + 4))  # downwind: ground speed 16 m/s
    assert mv.cost(b, a) == pytest.approx(90 * 12 / (12 - 4))  # upwind: 8 m/s
    assert mv.cost(a, c) == pytest.approx(90 * 12 / math.sqrt(12**2 - 4**2))  # crosswind: crab
    # a diagonal: ground speed g = w.u + sqrt(V^2 - |w x u|^2) along u = (1, 1) / sqrt 2
    d = 90 * math.sqrt(2)
    g = 4 / math.sqrt(2) + math.sqrt(144 - 8)
    assert mv.cost(a, (91.5, 91.5)) == pytest.approx(d * 12 / g)
    grid = Movement(f, "grid", Wind(4.0, 270.0), 12.0)  # an L: along x downwind, then y across
    assert grid.cost(a, (91.5, 91.5)) == pytest.approx(67.5 + 90 * 12 / math.sqrt(128))
    # the field's heading turns the wind: heading 90 (its +y points east) puts the westerly along +y
    turned = Field.grid(40, 40, 3.0, geo=GeoReference(43.5, 1.5, heading_deg=90.0))
    tv = Movement(turned, "direct", Wind(4.0, 270.0), 12.0)
    assert tv.cost(a, c) == pytest.approx(67.5) and tv.cost(c, a) == pytest.approx(135.0)
    w = Wind(6.0, 200.0)
    assert wind_from_vector(w.vector(30.0), 30.0) == w


def test_a_leg_impossible_in_the_wind_is_refused_by_planner_and_executor(tmp_path):
    f = Field.grid(6, 1, 3.0)
    mv = Movement(f, "direct", Wind(12.0, 90.0), 12.0)  # from the east at the airspeed
    assert math.isinf(mv.plot_cost(0, 5)) and math.isfinite(mv.plot_cost(5, 0))
    assert np.isinf(mv.costs_from(plot_xy(f, 0), np.arange(1, 6))).all()
    # the planner: no (link) and no (dist) for a leg the wind forbids
    gen = ProblemGenerator(f, mv, obs_cost_m=3.6)
    facts = gen.static([0, 3, 5])
    assert ((0, 5), True) not in facts["link"] and ((5, 0), True) in facts["link"]
    assert all(math.isfinite(d) for _, d in facts["dist"])
    # the executor: a goto into it is refused and journaled
    cfg = MissionConfig(strategy="greedy", wind="12@90", budget_m=1000.0)
    mrf = preset("M1", f)
    state = MissionState(cfg, f, mrf, KinematicVehicle(f), 3.6, None)
    logged: list[tuple[str, dict]] = []
    state.log = lambda event, **data: logged.append((event, data))  # type: ignore[method-assign]
    ex = Executor(state, None, None, np.zeros(f.n_plots, dtype=np.int64))  # type: ignore[arg-type]
    state.vehicle.start()
    assert not ex.goto(Step("goto", 5), 0)
    assert logged[-1][0] == "refused" and "cannot be flown in the wind" in logged[-1][1]["reason"]
    assert state.vehicle.distance_m == 0.0


def test_kinematic_sim_spends_what_was_planned_in_a_steady_wind():
    cfg = MissionConfig(strategy="greedy", wind="8@300", stop_at=0.05, budget_m=1500.0)
    r = run_mission(cfg)
    w = r.to_json()["wind"]
    assert w["forecast"] == w["met"] == "8@300"
    assert len(w["episodes"]) > 5
    for planned, flown in w["episodes"]:
        assert flown == pytest.approx(planned, rel=1e-6, abs=1e-3)
    assert r.distance_m <= cfg.budget_m


def test_a_wind_estimate_change_replans_and_is_journaled(tmp_path):
    j = tmp_path / "j.jsonl"
    r = run_mission(MissionConfig(strategy="planning-tour", wind="2@270", wind_met="7@0:0.5", stop_at=0.15,
                                  cost_model="hover", budget_m=2000.0), journal=j)
    events = [json.loads(line) for line in j.read_text().splitlines()]
    wind_replans = [e for e in events if e["event"] == "replan" and "wind estimate" in e["reason"]]
    assert wind_replans, ("the met wind differs from the forecast by ~7 m/s: the first waypoint after the "
                          "vehicle's estimate has converged (20 s in the air) replans")
    assert r.to_json()["wind"]["estimate"] != "2@270"


def test_zero_wind_missions_are_bit_identical_to_before_wind():
    """Journals and summaries of calm missions hash as main's did before the wind (tests/data)."""
    stored = json.loads((DATA / "zero_wind_fingerprints.json").read_text())
    wall = {"t", "seconds", "timings"}

    def clean(d):
        if isinstance(d, dict):
            return {k: clean(v) for k, v in d.items() if k not in wall}
        return [clean(v) for v in d] if isinstance(d, list) else d

    for kw in (dict(strategy="greedy", stop_at=0.05),
               dict(strategy="static", cost_model="hover", budget_m=2000.0)):
        import tempfile

        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / "j.jsonl"
            r = run_mission(MissionConfig(**kw), journal=path)  # type: ignore[arg-type]
            ev = [clean(json.loads(line)) for line in path.read_text().splitlines()]
        digest = hashlib.sha256(json.dumps([ev, clean(r.to_json())], sort_keys=True).encode()).hexdigest()
        assert digest == stored[json.dumps(kw, sort_keys=True)], kw


@pytest.mark.parametrize("table, needles", [
    ("speed = -1.0\ndirection = 90.0", ("wind.speed", ">= 0")),
    ("speed = 5.0\ndirection = 361.0", ("wind.direction", "0 and 360")),
    ("speed = nan\ndirection = 90.0", ("wind.speed", "finite")),
    ("speed = 5.0\ndirection = 90.0\ngusts = 2.0", ("wind.gusts", "unknown key")),
    ("speed = 5.0", ("wind", "needs direction")),
    ("speed = 5.0\ndirection = -10.0", ("wind.direction",)),
])
def test_bad_wind_table_is_refused_in_one_line_naming_the_key(tmp_path, table, needles):
    path = tmp_path / "windy.toml"
    path.write_text(SMALL_FIELD.format(w=4, h=3) + "\n[wind]\n" + table + "\n")
    line = assert_refused(["mission", "--field", str(path), "--out", str(tmp_path / "out")], tmp_path,
                          needles=(str(path), *needles))
    if "direction = -10" not in table and "needs" not in table:
        assert ":1" in line or f"{path}:" in line  # the key's line


@pytest.mark.parametrize("value, needle", [("5", "SPEED@DIRECTION"), ("-3@90", ">= 0"),
                                           ("5@400", "0 and 360"), ("nan@90", "finite"),
                                           ("5@90:x", "numbers")])
def test_bad_wind_option_is_refused(tmp_path, value, needle):
    assert_refused(["mission", f"--wind={value}", "--out", str(tmp_path / "o")], needles=("--wind", needle))


def test_wind_table_is_the_forecast_and_the_option_overrides_it(tmp_path):
    path = tmp_path / "windy.toml"
    path.write_text(SMALL_FIELD.format(w=4, h=3) + "\n[wind]\nspeed = 5\ndirection = 90\nairspeed = 10\n")
    cfg = MissionConfig(field=str(path))
    assert cfg.forecast() == (Wind(5.0, 90.0), 10.0)
    cfg.wind = "3@180"
    assert cfg.forecast() == (Wind(3.0, 180.0), 10.0)
    assert cfg.met_wind() == Wind(3.0, 180.0)
    with pytest.raises(InputError, match="wind.speed"):
        Wind(-1.0, 0.0)
