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
