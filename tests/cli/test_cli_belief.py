"""`uavmap infer`, `gains` and `fields` through the real CLI: formats, exit code 2, one-line errors."""

import json

import numpy as np
import pytest

from uavmap.cli import main

TINY = "MARKOV\n3\n2 2 2\n3\n1 0\n2 0 1\n2 2 1\n\n2\n0.4 0.6\n\n4\n1 2 3 4\n\n4\n2 1 1 2\n"


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_infer_json(capsys, tmp_path):
    ev = tmp_path / "e.evid"
    ev.write_text("2 0 1 3 2\n")
    code, out, _ = run(capsys, "infer", "M1", "--evidence", str(ev), "--json")
    d = json.loads(out)
    assert code == 0 and set(d) == {"marginals", "map", "iterations", "converged", "quality"}
    assert len(d["marginals"]) == 425 and len(d["marginals"][0]) == 4
    assert d["map"][0] == 1 and d["map"][3] == 2 and d["converged"] is True
    assert abs(d["quality"] - np.max(d["marginals"], axis=1).sum()) < 1e-9


def test_infer_uai_and_text(capsys, tmp_path):
    p = tmp_path / "t.uai"
    p.write_text(TINY)
    code, out, _ = run(capsys, "infer", str(p), "--json")
    assert code == 0 and len(json.loads(out)["map"]) == 3
    code, out, _ = run(capsys, "infer", "M2")
    assert code == 0 and "quality U" in out


def test_gains_json(capsys):
    code, out, _ = run(capsys, "gains", "M1", "--n", "5", "--radius", "9", "--json")
    d = json.loads(out)
    assert code == 0 and len(d["best"]) == 5 and len(d["gains"]) == 425 and d["radius_m"] == 9
    code, out, _ = run(capsys, "gains", "M2", "--n", "2")
    assert code == 0 and "gain" in out


def test_fields_writes_maps(capsys, tmp_path):
    out_file = tmp_path / "sub" / "m1.npz"
    code, out, _ = run(capsys, "fields", "--model", "M1", "--count", "3", "--seed", "0",
                       "--out", str(out_file))
    assert code == 0 and "wrote 3 maps" in out
    maps = np.load(out_file)["maps"]
    assert maps.shape == (3, 425)
    code, _, _ = run(capsys, "fields", "--count", "3", "--seed", "0", "--out", str(tmp_path / "b.npz"))
    assert np.array_equal(np.load(tmp_path / "b.npz")["maps"], maps)


BAD = {
    "malformed.toml": ("[field]\nwidth = = 3\n", "malformed TOML"),
    "empty.toml": ('[field]\nmask = ["..."]\n', "no plots"),
    "negative.toml": ("[field]\nwidth = 2\nheight = 2\n[model]\nclasses = 2\npairwise = [[1, -1], [1, 1]]\n",
                      "non-negative"),
    "nan.toml": ("[field]\nwidth = 2\nheight = 2\n[model]\nclasses = 2\npairwise = [[1, nan], [1, 1]]\n",
                 "NaN"),
    "short.uai": (TINY.replace("4\n1 2 3 4", "3\n1 2 3"), "needs 4 entries"),
    "negative.uai": (TINY.replace("1 2 3 4", "1 -2 3 4"), "non-negative"),
}


@pytest.mark.parametrize("name", sorted(BAD))
def test_bad_model_files(capsys, tmp_path, name):
    text, what = BAD[name]
    p = tmp_path / name
    p.write_text(text)
    code, out, err = run(capsys, "infer", str(p))
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and str(p) in err and what in err and "Traceback" not in err


@pytest.mark.parametrize("evid, what", [("1 0 7", "outside 0..3"), ("1 999 0", "unknown variable 999"),
                                        ("3 0 1", "count")])
def test_bad_evidence(capsys, tmp_path, evid, what):
    e = tmp_path / "e.evid"
    e.write_text(evid)
    code, _, err = run(capsys, "gains", "M1", "--evidence", str(e))
    assert code == 2 and err.count("\n") == 1 and f"{e}:1:" in err and what in err


def test_bad_arguments(capsys):
    assert run(capsys, "gains", "M1", "--radius", "-1")[0] == 2
    code, _, err = run(capsys, "infer", "M9")
    assert code == 2 and "unknown model" in err


def test_subprocess_entry_point(tmp_path):
    import subprocess
    import sys

    p = tmp_path / "bad.toml"
    p.write_text("[field]\nwidth = = 3\n")
    r = subprocess.run([sys.executable, "-m", "uavmap", "infer", str(p)], capture_output=True, text=True)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and f"{p}:2:" in r.stderr
