"""Models: presets, validation, TOML files, pgmpy in and out."""

import numpy as np
import pytest

from uavmap.belief import Belief
from uavmap.errors import InputError
from uavmap.field import Field, paper_field
from uavmap.mrf import (
    PairwiseMRF,
    distance_potential,
    from_pgmpy,
    load_model,
    m1,
    m2,
    model_from_toml,
    model_to_toml,
    to_pgmpy,
)

DATA = __import__("pathlib").Path(__file__).parents[1] / "uavmap" / "data" / "models"


def test_presets():
    a = m1()
    assert (a.n_vars, a.n_classes, len(a.edges)) == (425, 4, 808)
    assert np.allclose(np.log(a.pairwise[0]), 2.0 * (1 - np.abs(np.subtract.outer(range(4), range(4))) / 4))
    b = m2(tillage="x")
    along = paper_field().edge_axis == 0
    assert np.allclose(b.pairwise[along][0], distance_potential(4.0, 4))
    assert np.allclose(b.pairwise[~along][0], distance_potential(1.0, 4))
    c = m2(tillage="y")
    assert np.allclose(c.pairwise[~along][0], distance_potential(4.0, 4))
    with pytest.raises(InputError):
        m2(tillage="z")


def test_validation():
    e = np.array([[0, 1]])
    with pytest.raises(InputError, match="non-negative"):
        PairwiseMRF(np.ones((2, 2)), e, -np.ones((1, 2, 2)))
    with pytest.raises(InputError, match="NaN"):
        PairwiseMRF(np.full((2, 2), np.nan), e, np.ones((1, 2, 2)))
    with pytest.raises(InputError, match="twice"):
        PairwiseMRF(np.ones((2, 2)), [[0, 1], [1, 0]], np.ones((2, 2, 2)))
    flipped = PairwiseMRF(np.ones((2, 2)), [[1, 0]], np.array([[[1.0, 2.0], [3.0, 4.0]]]))
    assert flipped.edges.tolist() == [[0, 1]] and flipped.pairwise[0, 0, 1] == 3.0


def test_toml_models_equal_presets():
    a, b = load_model(str(DATA / "m1.toml")), m1()
    assert np.allclose(a.pairwise, b.pairwise, rtol=1e-9)
    assert np.allclose(Belief(a).marginals, Belief(b).marginals, atol=1e-7)
    c = load_model(str(DATA / "m2.toml"))
    assert np.allclose(c.pairwise, m2().pairwise)
    d = load_model(str(DATA / "masked.toml"))
    assert d.n_classes == 3 and not d.field.is_rectangle


def test_toml_errors_name_file_and_line(tmp_path):
    p = tmp_path / "m.toml"
    p.write_text("[field]\nwidth = 3\nheight = 2\n[model]\nclasses = 2\npairwise = [[1, -1], [1, 1]]\n")
    with pytest.raises(InputError) as e:
        model_from_toml(p)
    assert e.value.line == 6 and e.value.field == "model.pairwise" and str(p) in e.value.render()
    p.write_text('[field]\nwidth = 3\nheight = 2\n[model]\npreset = "M2"\ntillage = "z"\n')
    with pytest.raises(InputError, match="tillage"):
        model_from_toml(p)
    p.write_text("[field]\nwidth = 3\nheight = 2\n[model]\nclasses = 2\nbogus = 1\n")
    with pytest.raises(InputError, match="unknown key"):
        model_from_toml(p)
    with pytest.raises(InputError, match="unknown model"):
        load_model("nothing.txt")


def test_toml_round_trip(tmp_path):
    mrf = m2(Field.grid(5, 4), tillage="y")
    p = tmp_path / "rt.toml"
    p.write_text(model_to_toml(mrf))
    back = model_from_toml(p)
    assert np.allclose(back.pairwise, mrf.pairwise) and back.field.n_plots == 20


def test_pgmpy_round_trip_equals_toml(tmp_path):
    rng = np.random.default_rng(3)
    field = Field.grid(3, 3)
    tx, ty = rng.uniform(0.5, 3, (2, 3, 3))
    p = tmp_path / "m.toml"
    p.write_text(f"[field]\nwidth = 3\nheight = 3\n[model]\nclasses = 3\nunary = [1.0, 2.0, 0.5]\n"
                 f"pairwise_x = {tx.tolist()}\npairwise_y = {ty.tolist()}\n")
    toml_model = model_from_toml(p)
    net = to_pgmpy(toml_model)
    back = from_pgmpy(net, field)
    assert np.allclose(Belief(back).marginals, Belief(toml_model).marginals, atol=1e-8)
    from pgmpy.inference import VariableElimination
    ve = VariableElimination(net).query(["x4"], show_progress=False)
    exact = ve.values / ve.values.sum()
    assert np.allclose(exact, Belief(toml_model, tol=1e-10).marginals[4], atol=0.05)


def test_m3_gibbs_maps_have_the_stated_class_shares() -> None:
    from uavmap.mrf import M3_CLASS0_SHARE, m1, m3
    from uavmap.sampling import neighbour_agreement, sample_maps

    mrf = m3()
    maps = sample_maps(mrf, 60, seed=11)
    share0 = (maps == 0).mean(axis=1)
    lo, hi = M3_CLASS0_SHARE
    assert lo <= share0.mean() <= hi  # class 0 (weed-free) on about 65 % of the plots
    shares = np.bincount(maps.ravel(), minlength=4) / maps.size
    assert shares[1] > shares[2] > shares[3]  # weedier classes rarer: patches with dense cores
    base = m1()
    assert neighbour_agreement(maps, mrf) > neighbour_agreement(sample_maps(base, 60, seed=11), base) + 0.15
