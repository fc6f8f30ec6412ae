"""Paper-fidelity ablations: each knob changes what it says, defaults stay, bad names exit 2."""

import dataclasses
import math

import numpy as np
import pytest

from uavmap.belief import SCHEDULES, Belief, LBPSettings
from uavmap.campaign import CampaignSpec
from uavmap.campaign.ablation import REGISTRY, apply_ablation, normalise, registry_table
from uavmap.cli import main
from uavmap.errors import InputError
from uavmap.field import Field
from uavmap.gains import GainTracker, best_plots, direct_gains, expected_gains, neighbourhoods
from uavmap.mission import MissionConfig
from uavmap.mission.executor import load_mission_model, truth_map
from uavmap.mission.knobs import Knobs
from uavmap.movement import FlightModel
from uavmap.mrf import m1, m2
from uavmap.sampling import neighbour_agreement, sample_maps

SAMPLE = {"radius": "6", "window": "9", "gain-update": "plot", "n": "10", "lbp-schedule": "parall",
          "lbp-tol": "1e-9", "lbp-maxiter": "5", "lbp-damping": "0.2", "gibbs-sweeps": "10",
          "gibbs-start": "constant", "beta": "1.5", "beta-t": "2", "beta-o": "0.5", "tillage": "y",
          "flight-factor": "2", "flight-obs": "30"}
"""A value for every ablation that takes one."""


def _text(name):
    return name + (f"={SAMPLE[name]}" if REGISTRY[name].parse is not None else "")


@pytest.mark.parametrize("name", sorted(REGISTRY))
def test_every_ablation_changes_the_config_but_none(name):
    base = MissionConfig()
    changed = apply_ablation(base, _text(name))
    if name == "none":
        assert changed == base and normalise("none") == ""
    else:
        assert changed != base, name
        assert REGISTRY[name].changes and REGISTRY[name].paper
    assert f"`{name}" in registry_table()


def test_values_reach_their_layer():
    c = apply_ablation(MissionConfig(), "radius=6+n=10+lbp-tol=1e-9+beta-t=2+tillage=y+flight-obs=30")
    assert c.radius_m == 6.0 and c.n_goals == 10 and c.knobs.lbp.tol == 1e-9
    assert c.knobs.model.for_preset("M2") == {"beta_t": 2.0, "tillage": "y"}
    assert c.knobs.model.for_preset("M1") == {} and c.knobs.flight.per_obs_m == 30.0
    lib = apply_ablation(MissionConfig(), "libdai").knobs.lbp
    assert lib == LBPSettings(tol=1e-9, max_iter=10000, damping=0.0, schedule="seqrnd", restart=True)


def test_knobs_round_trip_through_the_journal_form():
    c = apply_ablation(MissionConfig(model="M2"), "eq4-plus+libdai+gibbs-sweeps=10+tillage=y+flight-home")
    back = MissionConfig.from_json(c.to_json())
    assert back == c and "knobs" not in MissionConfig().to_json()


def test_defaults_are_todays_behaviour():
    assert Knobs().to_json() == {} and FlightModel().is_odometer
    mrf = m1(Field.grid(5, 4))
    ours, knobbed = Belief(mrf).observe(3, 2), Belief(mrf, **LBPSettings().kwargs()).observe(3, 2)
    assert np.array_equal(ours.marginals, knobbed.marginals) and ours.iterations == knobbed.iterations
    spec = CampaignSpec(models=("M1",), fields=1, strategies=("greedy",), cost_models=("paper",),
                        budgets=(4500.0,), protocol="paper")
    assert [r.key for r in spec.runs()] == ["M1/paper/inf/greedy/0000"]
    assert "ablation" not in spec.runs()[0].to_dict() and "ablations" not in spec.manifest()


def test_eq4_as_printed_adds_the_current_sum_as_computed_directly():
    mrf = m1(Field.grid(6, 5))
    b = Belief(mrf, {7: 3, 20: 0})
    hoods = neighbourhoods(mrf)
    base = b.marginals.max(axis=1)
    inc, plus = direct_gains(b), direct_gains(b, form="printed")
    free = np.isfinite(inc)
    sums = np.array([base[hoods.score_set(i)].sum() for i in range(mrf.n_vars)])
    assert np.allclose(plus[free], inc[free] + 2 * sums[free])
    fast = expected_gains(b, form="printed")
    assert np.nanmax(np.abs(fast[free] - plus[free])) < 0.02
    assert best_plots(plus, mrf, [7, 20], 5) != best_plots(inc, mrf, [7, 20], 5)
    tr = GainTracker(Belief(mrf), form="printed")
    tr.belief.observe(12, 1)
    tr.update(12)
    again = expected_gains(tr.belief, form="printed")
    ok = np.isfinite(again)
    assert np.nanmax(np.abs(tr.gains[ok] - again[ok])) < 0.1


@pytest.mark.parametrize("schedule", [s for s in SCHEDULES if s != "sym"])
def test_libdai_schedules_reach_our_fixed_point_by_other_paths(schedule):
    mrf = m2(Field.grid(6, 5))
    ours = Belief(mrf, {4: 3})
    theirs = Belief(mrf, {4: 3}, schedule=schedule, tol=1e-9, max_iter=2000, damping=0.0)
    assert theirs.converged and np.abs(theirs.marginals - ours.marginals).max() < 1e-4
    one_pass = Belief(mrf, {4: 3}, schedule=schedule, max_iter=1, damping=0.0)
    assert np.abs(one_pass.marginals - ours.marginals).max() > 1e-3  # it stops where it is told
    cold = Belief(mrf, {20: 0}, schedule=schedule, restart=True, tol=1e-9, max_iter=2000, damping=0.0)
    warm = Belief(mrf, {20: 0}, schedule=schedule, tol=1e-9, max_iter=2000, damping=0.0)
    assert np.abs(cold.observe(4, 3).marginals - warm.observe(4, 3).marginals).max() < 1e-6
    cold.max_iter = warm.max_iter = 1  # one pass after a new observation: warm starts from the fixed point
    assert np.abs(cold.observe(11, 0).marginals - warm.observe(11, 0).marginals).max() > 1e-3


def test_parallel_and_sequential_passes_differ_after_one_pass():
    mrf = m1(Field.grid(5, 5))
    runs = {s: Belief(mrf, {0: 3}, schedule=s, max_iter=1, damping=0.0).messages.copy()
            for s in ("seqfix", "parall")}
    assert np.abs(runs["seqfix"] - runs["parall"]).max() > 1e-3


def test_gibbs_constant_start_gives_smoother_unmixed_maps():
    mrf = m1(Field.grid(12, 10))
    rough = sample_maps(mrf, 20, seed=1, sweeps=1)
    smooth = sample_maps(mrf, 20, seed=1, sweeps=1, start="constant")
    assert neighbour_agreement(smooth, mrf) > neighbour_agreement(rough, mrf) + 0.1
    c = apply_ablation(MissionConfig(), "gibbs-sweeps=1+gibbs-start=constant")
    _, model = load_mission_model(c)
    assert not np.array_equal(truth_map(model, 0, c.knobs.gibbs), truth_map(model, 0))


def test_model_knobs_change_the_mission_model():
    _, ours = load_mission_model(MissionConfig(model="M2"))
    _, ydir = load_mission_model(apply_ablation(MissionConfig(model="M2"), "tillage=y"))
    axis = ours.field.edge_axis
    assert np.allclose(ours.pairwise[axis == 0], ydir.pairwise[axis == 1][0])
    _, same = load_mission_model(apply_ablation(MissionConfig(model="M1"), "tillage=y"))
    assert np.array_equal(same.pairwise, load_mission_model(MissionConfig())[1].pairwise)


def test_flight_model_counts_distances_not_choices(tmp_path):
    from uavmap.mission import run_mission

    small = tmp_path / "small.toml"
    small.write_text("[field]\nplot_size = 3.0\nwidth = 8\nheight = 5\n")
    base = MissionConfig(strategy="greedy", field=str(small), budget_m=math.inf, stop_at=0.1)
    plain = run_mission(base)
    home = run_mission(apply_ablation(base, "flight-home+flight-obs=10"))
    assert plain.observed == home.observed and plain.checkpoints[-1].observed == len(plain.observed)
    field = plain.field
    hx, hy = field.centers[field.home]
    legs = sum(2 * math.hypot(*(field.centers[p] - (hx, hy))) for p in plain.observed)
    n = len(plain.observed)
    assert home.checkpoints[-1].distance_m == pytest.approx(n * plain.obs_cost_m + legs + 10 * n, abs=0.01)
    assert plain.checkpoints[-1].distance_m < home.checkpoints[-1].distance_m


@pytest.mark.parametrize("bad, what", [("nope", "unknown ablation 'nope'"), ("radius", "needs a value"),
                                       ("eq4-plus=1", "takes no value"), ("radius=-3", "positive"),
                                       ("lbp-schedule=fast", "one of")])
def test_bad_ablations_exit_2_in_one_line(capsys, tmp_path, bad, what):
    code = main(["benchmark", "--protocol", "paper", "--models", "M1", "--fields", "1", "--strategies",
                 "greedy", "--cost-model", "paper", "--ablation", bad, "--out", str(tmp_path / "c")])
    out, err = capsys.readouterr()
    assert code == 2 and err.count("\n") == 1 and "--ablation" in err and what in err
    assert "Traceback" not in err and not (tmp_path / "c" / "runs.jsonl").exists()


def test_settings_refuse_bad_values():
    with pytest.raises(InputError):
        LBPSettings(schedule="fast")
    with pytest.raises(InputError):
        FlightModel(leg_factor=-1.0)
    with pytest.raises(InputError):
        Knobs.from_json({"lbp": {"speed": 1}})
    assert dataclasses.replace(Knobs(), lbp=LBPSettings(tol=1e-3)).to_json() == {"lbp": {"tol": 1e-3}}


def test_docs_list_the_registry_as_it_is():
    from pathlib import Path

    page = (Path(__file__).resolve().parents[1] / "docs" / "paper.md").read_text()
    assert "<!-- ablation-registry -->\n" + registry_table() in page
