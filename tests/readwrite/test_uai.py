"""UAI and .evid files: round trip and one-line errors with file and line."""

import numpy as np
import pytest

from uavmap.belief import Belief
from uavmap.errors import InputError
from uavmap.field import Field
from uavmap.mrf import m2
from uavmap.readwrite import load_model
from uavmap.readwrite.uai import read_evid, read_uai, write_evid, write_uai

TINY = "MARKOV\n3\n2 2 2\n3\n1 0\n2 0 1\n2 2 1\n\n2\n0.4 0.6\n\n4\n1 2 3 4\n\n4\n2 1 1 2\n"


def test_round_trip_same_marginals(tmp_path):
    mrf = m2(Field.grid(5, 4))
    p = tmp_path / "m.uai"
    write_uai(mrf, p)
    back = read_uai(p)
    assert back.n_vars == 20 and back.field is None
    ev = {0: 1, 7: 3}
    write_evid(ev, tmp_path / "m.evid")
    assert read_evid(tmp_path / "m.evid", back) == ev
    assert np.allclose(Belief(back, ev).marginals, Belief(mrf, ev).marginals, atol=1e-9)
    assert load_model(str(p)).n_vars == 20


def test_reads_scopes_in_any_order(tmp_path):
    p = tmp_path / "t.uai"
    p.write_text(TINY)
    mrf = read_uai(p)
    assert mrf.edges.tolist() == [[0, 1], [1, 2]]
    assert mrf.pairwise[1].tolist() == [[2.0, 1.0], [1.0, 2.0]]
    assert mrf.unary[0].tolist() == [0.4, 0.6]


@pytest.mark.parametrize("text, line, what", [
    (TINY.replace("4\n1 2 3 4", "3\n1 2 3"), 12, "needs 4 entries"),
    (TINY.replace("1 2 3 4", "1 -2 3 4"), 13, "non-negative"),
    (TINY.replace("1 2 3 4", "1 nan 3 4"), 13, "finite"),
    (TINY.replace("MARKOV", "BAYES"), 1, "MARKOV"),
    (TINY.replace("2 2 1\n", "3 0 1 2\n"), 7, "pairwise"),
    (TINY + "7\n", 17, "after the last"),
    (TINY.replace("2 0 1\n", "2 0 5\n"), 6, "0..2"),
])
def test_bad_uai(tmp_path, text, line, what):
    p = tmp_path / "bad.uai"
    p.write_text(text)
    with pytest.raises(InputError, match=what) as e:
        read_uai(p)
    assert e.value.line == line and str(p) in e.value.render() and "\n" not in e.value.render()


def test_bad_evid(tmp_path):
    p = tmp_path / "t.uai"
    p.write_text(TINY)
    mrf = read_uai(p)
    e = tmp_path / "e.evid"
    for text, what in [("1 0 2", "outside 0..1"), ("1 9 0", "unknown variable 9"), ("2 0 1", "count"),
                       ("1 0 x", "integers")]:
        e.write_text(text)
        with pytest.raises(InputError, match=what) as err:
            read_evid(e, mrf)
        assert err.value.line == 1 and str(e) in err.value.render()
    e.write_text("1 2 0 1 2 1")  # legacy form: one sample of two pairs
    assert read_evid(e, mrf) == {0: 1, 2: 1}


# ---------------------------------------------------------------- mixed cardinalities (padded to K)
def _mixed_network(seed: int = 3):
    """A pgmpy Markov network over 7 variables of 2, 3 and 4 states: a tree (LBP is exact on it)."""
    from pgmpy.factors.discrete import DiscreteFactor
    from pgmpy.models import DiscreteMarkovNetwork

    rng = np.random.default_rng(seed)
    cards = [2, 3, 4, 2, 3, 4, 3]
    edges = [(0, 1), (1, 2), (1, 3), (2, 4), (4, 5), (4, 6)]
    net = DiscreteMarkovNetwork()
    names = [f"x{i}" for i in range(len(cards))]
    net.add_nodes_from(names)
    net.add_edges_from([(names[i], names[j]) for i, j in edges])
    net.add_factors(*[DiscreteFactor([names[i]], [c], rng.uniform(0.2, 2.0, c)) for i, c in enumerate(cards)])
    net.add_factors(*[DiscreteFactor([names[i], names[j]], [cards[i], cards[j]],
                                     rng.uniform(0.1, 3.0, (cards[i], cards[j]))) for i, j in edges])
    return net, names, cards


def _mixed_file(path):
    """The network written by pgmpy's UAI writer and read back by pgmpy's reader: the reference."""
    from pgmpy.readwrite import UAIReader, UAIWriter

    UAIWriter(_mixed_network()[0]).write(str(path))  # written by pgmpy, not by us
    ref = UAIReader(str(path)).get_model()
    names = sorted(ref.nodes(), key=lambda v: int(v.split("_")[-1]))
    cards = [int(ref.get_cardinality(v)) for v in names]
    edges = sorted(tuple(sorted((names.index(u), names.index(v)))) for u, v in ref.edges())
    return ref, names, cards, edges


def _exact(net, names, evidence):
    from pgmpy.inference import VariableElimination

    ve = VariableElimination(net)
    ev = {names[v]: x for v, x in evidence.items()}
    out = []
    for i, n in enumerate(names):
        v = None if i in evidence else ve.query([n], evidence=ev, show_progress=False).values
        out.append(None if v is None else v / v.sum())  # a Markov network's factor is unnormalised
    return out


def test_mixed_cardinalities_are_padded_and_match_pgmpy(tmp_path):
    p = tmp_path / "mixed.uai"
    net, names, cards, _ = _mixed_file(p)
    assert sorted(set(cards)) == [2, 3, 4]
    mrf = read_uai(p)
    assert mrf.n_classes == 4 and mrf.cardinalities.tolist() == cards
    assert "padded to 4" in mrf.describe()
    evidence = {cards.index(2): 1, cards.index(4): 3}
    b = Belief(mrf, evidence, tol=1e-12)
    exact = _exact(net, names, evidence)
    trimmed = mrf.own_states(b.marginals)
    for i, c in enumerate(cards):
        assert len(trimmed[i]) == c
        assert np.all(b.marginals[i, c:] == 0.0)  # padding states are impossible
        if exact[i] is not None:
            assert np.allclose(trimmed[i], exact[i], atol=1e-8), i
    # written back with each variable's own cardinality, it reads the same
    write_uai(mrf, tmp_path / "back.uai")
    back = read_uai(tmp_path / "back.uai")
    assert back.cardinalities.tolist() == cards
    assert np.allclose(Belief(back, evidence).marginals, b.marginals, atol=1e-9)
    # evidence outside a variable's own states is refused with the line, even below K
    two = cards.index(2)
    (tmp_path / "bad.evid").write_text(f"1 {two} 2\n")
    with pytest.raises(InputError, match="outside 0..1"):
        read_evid(tmp_path / "bad.evid", mrf)


def test_padding_state_with_potential_is_refused():
    from uavmap.mrf import PairwiseMRF

    with pytest.raises(InputError, match="padding state"):
        PairwiseMRF(np.array([[1.0, 1.0, 0.5], [1.0, 1.0, 1.0]]), [[0, 1]], np.ones((1, 3, 3)), cards=(2, 3))


def test_mixed_model_through_infer_and_gains(tmp_path, capsys):
    """`uavmap infer` reports each variable's own states; `gains` is Eq. 4 over the states that exist."""
    import json

    from uavmap.cli import main
    from uavmap.gains import WINDOW_TOL

    p = tmp_path / "mixed.uai"
    net, names, cards, edges = _mixed_file(p)
    ev = tmp_path / "m.evid"
    ev.write_text("1 3 1\n")
    assert main(["infer", str(p), "--evidence", str(ev), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert [len(m) for m in d["marginals"]] == cards
    exact = _exact(net, names, {3: 1})
    for i in range(len(cards)):
        if exact[i] is not None:
            assert np.allclose(d["marginals"][i], exact[i], atol=1e-6)
            assert d["map"][i] == int(np.argmax(exact[i]))
    assert main(["gains", str(p), "--evidence", str(ev), "--radius", "3", "--json"]) == 0
    g = json.loads(capsys.readouterr().out)["gains"]
    # Eq. 4 by pgmpy's exact inference: radius 3 m = one graph hop (uavmap.mrf.HOP_M)
    nbrs = {i: {i} for i in range(len(cards))}
    for i, j in edges:
        nbrs[i].add(j)
        nbrs[j].add(i)
    for i in range(len(cards)):
        if i == 3:
            assert g[i] is None
            continue
        base = sum(np.max(exact[j]) if exact[j] is not None else 1.0 for j in nbrs[i])
        best = max(sum(np.max(e) if e is not None else 1.0 for e in (
            [v for j, v in enumerate(_exact(net, names, {3: 1, i: k})) if j in nbrs[i]]))
            for k in range(cards[i]))
        assert abs(g[i] - (best - base)) < WINDOW_TOL, i
