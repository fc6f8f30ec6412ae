"""Soft evidence in the belief: a noisy observation multiplies a likelihood into a plot's potential."""

from __future__ import annotations

import itertools
import json
from pathlib import Path

import numpy as np
import pytest

from uavmap.belief import Belief
from uavmap.camera import adjacent_confusion
from uavmap.cli import main
from uavmap.errors import InputError
from uavmap.field import Field
from uavmap.mrf import m1, m2
from uavmap.readwrite.soft_evidence import read_soft_evidence, write_soft_evidence


def test_identity_confusion_is_exactly_clamping() -> None:
    mrf = m2()
    rng = np.random.default_rng(3)
    eye = np.eye(mrf.n_classes)
    hard, soft = Belief(mrf), Belief(mrf)
    for i, k in zip(rng.choice(mrf.n_vars, 30, replace=False), rng.integers(0, 4, 30)):
        hard.observe(int(i), int(k))
        soft.observe_likelihood(int(i), eye[:, int(k)])  # column k: P(read k | class)
        assert np.array_equal(hard.marginals, soft.marginals)
    assert hard.evidence == soft.evidence and not soft.soft_evidence
    assert np.array_equal(hard.messages, soft.messages)


def test_soft_evidence_matches_exact_inference_on_a_tree() -> None:
    # LBP is exact on a tree: a 1 x 5 chain with noisy readings must give the brute-force marginals.
    mrf = m1(Field.grid(5, 1))
    conf = adjacent_confusion(0.7, 4)
    obs = [(0, 2), (2, 1), (2, 2), (4, 3)]
    b = Belief(mrf, tol=1e-12)
    b.observe_likelihoods((i, conf[:, o]) for i, o in obs)
    joint = np.zeros((4,) * 5)
    for x in itertools.product(range(4), repeat=5):
        w = np.prod([mrf.unary[i, x[i]] for i in range(5)])
        w *= np.prod([mrf.pairwise[e, x[a], x[c]] for e, (a, c) in enumerate(mrf.edges)])
        w *= np.prod([conf[x[i], o] for i, o in obs])
        joint[x] = w
    joint /= joint.sum()
    exact = np.array([joint.sum(axis=tuple(a for a in range(5) if a != i)) for i in range(5)])
    assert np.abs(b.marginals - exact).max() < 1e-8


@pytest.mark.parametrize("truth", [0, 1, 2, 3])
def test_repeated_noisy_observations_of_one_plot_converge_to_the_truth(truth: int) -> None:
    mrf = m1()
    conf = 0.9 * adjacent_confusion(0.6, 4) + 0.1 / 4  # every reading possible: never a clamp
    rng = np.random.default_rng(truth)
    b = Belief(mrf)
    p_true = []
    for _ in range(80):
        reading = int(rng.choice(4, p=conf[truth]))
        b.observe_likelihood(212, conf[:, reading])
        p_true.append(float(b.marginals[212, truth]))
    assert p_true[-1] > 0.999
    assert int(b.mpm()[212]) == truth and 212 not in b.evidence and 212 in b.soft_evidence
    assert np.mean(p_true[-10:]) > np.mean(p_true[:10])


def test_warm_start_gives_the_cold_answer() -> None:
    mrf = m1()
    conf = adjacent_confusion(0.8, 4)
    b = Belief(mrf)
    for i in (10, 11, 12, 200, 201):
        b.observe_likelihood(i, conf[:, i % 4])
    cold = b.copy().run(warm=False)
    assert np.abs(b.marginals - cold.marginals).max() < 1e-4  # LBP tol 1e-6 per message entry
    assert b.soft_evidence.keys() == cold.soft_evidence.keys()


def test_a_certain_product_becomes_a_clamp_and_contradictions_are_refused() -> None:
    mrf = m1(Field.grid(3, 3))
    b = Belief(mrf)
    b.observe_likelihood(4, [0.0, 0.5, 0.5, 0.0])
    assert 4 in b.soft_evidence and 4 not in b.evidence
    b.observe_likelihood(4, [0.0, 0.0, 1.0, 1.0])
    assert b.evidence == {4: 2} and 4 not in b.soft_evidence
    with pytest.raises(InputError, match="contradicts"):
        b.observe_likelihood(4, [1.0, 1.0, 0.0, 0.0])
    with pytest.raises(InputError, match="needs 4 numbers"):
        b.observe_likelihood(0, [1.0, 1.0])
    with pytest.raises(InputError, match="not all 0"):
        b.observe_likelihood(0, [0.0, 0.0, 0.0, 0.0])
    with pytest.raises(InputError, match="unknown variable"):
        b.observe_likelihood(9, [1.0, 1.0, 1.0, 1.0])


def test_soft_evidence_file_round_trip_and_cli(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    mrf = m1()
    items = [(3, np.array([0.8, 0.2, 0.0, 0.0])), (3, np.array([0.1, 0.8, 0.1, 0.0])), (50, np.eye(4)[2])]
    path = tmp_path / "obs.sevid"
    write_soft_evidence(items, path)
    back = read_soft_evidence(path, mrf)
    assert [v for v, _ in back] == [3, 3, 50] and all(np.array_equal(a[1], b[1]) for a, b in zip(back, items))
    assert main(["infer", "M1", "--soft-evidence", str(path), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    ref = Belief(mrf).observe_likelihoods(items)
    assert np.allclose(d["marginals"], ref.marginals) and d["map"][50] == 2


@pytest.mark.parametrize("text, line, what", [
    ("1 0.5 0.5 0 0\n2 0.5 0.5\n", 2, "expected a variable and 4 likelihoods"),
    ("# c\n\nx 1 1 1 1\n", 3, "expected a variable index"),
    ("1 0.5 0.5 0 zero\n", 1, "expected a likelihood"),
    ("1 0 0 0 0\n", 1, "are all 0"),
    ("1 -1 1 1 1\n", 1, "finite and non-negative"),
    ("1 1 1 1 inf\n", 1, "finite and non-negative"),
    ("425 1 1 1 1\n", 1, "unknown variable 425"),
    ("7 1 1 0 0\n7 0 0 1 1\n", 2, "no possible class"),
    ("0 0 0 1 0\n", 1, "no possible class"),  # x0 = 1 is the hard evidence below
])
def test_bad_soft_evidence_files_get_one_line_errors(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                     text: str, line: int, what: str) -> None:
    path = tmp_path / "bad.sevid"
    path.write_text(text)
    ev = tmp_path / "e.evid"
    ev.write_text("1 0 1\n")
    assert main(["infer", "M1", "--evidence", str(ev), "--soft-evidence", str(path)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and f"{path}:{line}: " in err and what in err, err
