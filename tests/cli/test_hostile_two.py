"""Regressions of issue 24's second pass: what the held-out corpus (``tests/helpers/hostile_corpus.py``)
and the last session's leftovers found, one fast test each.

The corpus itself stays out of the default run (about 100 processes); each finding it had is pinned
here, through :func:`uavmap.cli.main` in this process unless it needs a real one (a hard time limit is
a ``SIGALRM``, which pytest-timeout holds in this process).
"""

from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from helpers import DATA, ROOT
from helpers.cli import assert_refused, run, snapshot

pytestmark = pytest.mark.timeout(120)
UAVMAP = [sys.executable, "-m", "uavmap"]
NUMERIC = str(ROOT / "domain" / "uav-numeric.pddl")
HAND = DATA / "hand-problem.pddl"


def _with_objects(path: Path, n: int, ours: bool) -> Path:
    """The hand-written problem plus ``n`` unused plots; with a disjunctive goal unless ``ours``
    (outside our reader's fragment: unified-planning's reader, quadratic in the objects, reads it)."""
    text = HAND.read_text().replace("(:objects a b c d - plot)",
                                    f"(:objects a b c d {' '.join(f'q{i}' for i in range(n))} - plot)", 1)
    if not ours:
        text = text.replace("(:goal (and (covered d)))", "(:goal (or (covered d) (covered c)))", 1)
    path.write_text(text)
    return path


def test_our_reader_adds_objects_in_linear_time(tmp_path: Path) -> None:
    from uavmap.pddl.reader import read_problem

    p = _with_objects(tmp_path / "p.pddl", 20_000, ours=True)
    assert read_problem(NUMERIC, HAND) is not None  # imports and the domain's parse, not timed
    t0 = time.perf_counter()
    pb = read_problem(NUMERIC, p)
    # unified-planning's add_object scans the objects added so far: 2e8 name comparisons here
    assert pb is not None and len(pb.all_objects) == 20_004
    assert time.perf_counter() - t0 < 5.0
    dup = tmp_path / "dup.pddl"
    dup.write_text(HAND.read_text().replace("(:objects a b c d - plot)", "(:objects a b c d a - plot)", 1))
    assert read_problem(NUMERIC, dup) is None  # a name twice: unified-planning's reader says so


def test_plan_timeout_holds_while_unified_planning_reads_10e5_objects(tmp_path: Path) -> None:
    p = _with_objects(tmp_path / "p.pddl", 100_000, ours=False)  # quadratic in unified-planning's reader
    t0 = time.perf_counter()
    out = subprocess.run([*UAVMAP, "plan", NUMERIC, str(p), "--timeout", "1", "--json"], capture_output=True,
                         text=True, timeout=60)
    wall = time.perf_counter() - t0
    res = json.loads(out.stdout)
    assert out.returncode == 1 and res["status"] == "timeout", (out.stdout, out.stderr)
    assert "still reading the problem" in res["message"] and "Traceback" not in out.stderr
    # the limit, its one-second grace and the interpreter's start (imports: about 2 s here)
    assert wall < 1.0 + 1.0 + 8.0, wall


def test_plan_timeout_counts_the_reading(tmp_path: Path) -> None:
    from uavmap.planning.command import hard_limit, solve_pddl

    res = solve_pddl(NUMERIC, HAND, "siw", timeout_s=30.0)
    assert res.status == "solved" and res.timings["parse"] < res.seconds <= 30.0 + 1.0
    with hard_limit(5.0) as armed:  # pytest-timeout holds SIGALRM here: the limit steps aside
        assert armed is False


def test_pddl_with_a_camera_refuses_a_one_plot_domain_and_writes_nothing(tmp_path: Path) -> None:
    out = tmp_path / "out"
    assert_refused(["pddl", "M1", "--camera", "rgb", "--domain", NUMERIC, "--out", str(out)], tmp_path,
                   ("uav-numeric.pddl", "altitude problem generator needs", "type spot", "--camera"))
    assert not out.exists()


def test_pddl_with_a_camera_names_an_edited_domain_and_the_pair_plans(tmp_path: Path) -> None:
    d = tmp_path / "alt.pddl"
    d.write_text((ROOT / "domain" / "uav-altitude.pddl").read_text().replace(
        "(domain uav-mapping-altitude)", "(domain my-altitude)", 1))
    code, _, err = run(["pddl", "M1", "--camera", "rgb", "--domain", str(d), "--out", str(tmp_path / "o")])
    assert code == 0, err
    assert "(:domain my-altitude)" in (tmp_path / "o" / "problem.pddl").read_text()
    code, out, err = run(["plan", str(tmp_path / "o" / "domain.pddl"), str(tmp_path / "o" / "problem.pddl"),
                          "--timeout", "20"])
    assert code == 0 and out.startswith("solved"), (out, err)


def test_pddl_without_a_camera_hints_at_it_for_an_altitude_domain(tmp_path: Path) -> None:
    assert_refused(["pddl", "M1", "--domain", str(ROOT / "domain" / "uav-altitude.pddl"), "--out",
                    str(tmp_path / "o")], tmp_path, ("numeric problem generator", "--camera rgb"))


INFEASIBLE = """MARKOV
3
2 2 2
5
1 0
1 1
1 2
2 0 1
2 1 2
2
1 0
2
1 0
2
1 0
4
0 1 1 0
4
0 1 1 0
"""


def test_an_infeasible_uai_is_refused_not_converged(tmp_path: Path) -> None:
    p = tmp_path / "inf.uai"
    p.write_text(INFEASIBLE)
    line = assert_refused(["infer", str(p)], tmp_path,
                          ("inf.uai", "infeasible", "partition function is zero"))
    assert "variable" in line
    # feasible: 010 and 101
    p.write_text(INFEASIBLE.replace("1 0\n2\n1 0\n2\n1 0\n", "1 1\n2\n1 1\n2\n1 1\n", 1))
    code, out, _ = run(["infer", str(p), "--json"])
    assert code == 0 and json.loads(out)["map"] in ([0, 0, 0], [0, 1, 0], [1, 0, 1])
    e = tmp_path / "e.evid"
    e.write_text("2 0 0 1 0\n")  # two neighbours in the forbidden equal pair
    assert_refused(["infer", str(p), "--evidence", str(e)], tmp_path, ("e.evid", "impossible"))


def test_zero_partition_is_exact_on_random_small_models() -> None:
    from itertools import product

    from uavmap.mrf import zero_partition

    rng = np.random.default_rng(3)
    refused = 0
    for _ in range(200):
        n, k = 3, 2
        edges = np.array([[0, 1], [1, 2], [0, 2]])
        unary = rng.integers(0, 2, (n, k)).astype(float)
        unary[unary.sum(axis=1) == 0, 0] = 1.0
        pair = rng.integers(0, 2, (3, k, k)).astype(float)
        pair[pair.reshape(3, -1).sum(axis=1) == 0] = 1.0
        z = sum(np.prod([unary[i, x[i]] for i in range(n)]) * np.prod(
            [pair[e, x[i], x[j]] for e, (i, j) in enumerate(edges)]) for x in product(range(k), repeat=n))
        why = zero_partition(unary, edges, pair)
        assert (why is not None) == (z == 0), (unary, pair, why)  # arc consistency, then the search
        refused += why is not None
    assert refused > 10
    triangle = np.array([[[0.0, 1.0], [1.0, 0.0]]] * 3)  # an odd cycle that must alternate
    why = zero_partition(np.ones((3, 2)), edges, triangle)
    assert why is not None and "exhaustive search" in why
    square = np.array([[0, 1], [1, 2], [2, 3], [0, 3]])
    assert zero_partition(np.ones((4, 2)), square, np.array([[[0.0, 1.0], [1.0, 0.0]]] * 4)) is None


def test_uai_tables_of_zeros_are_blamed_on_their_line(tmp_path: Path) -> None:
    p = tmp_path / "z.uai"
    p.write_text("MARKOV\n2\n2 2\n1\n1 0\n2\n0 0\n")
    assert_refused(["infer", str(p)], tmp_path, ("z.uai:6:", "factor 0", "all zero"))
    p.write_text("MARKOV\n2\n2 2\n2\n1 0\n1 0\n2\n0 1\n2\n1 0\n")
    assert_refused(["infer", str(p)], tmp_path, ("z.uai:5:", "multiply to all zero"))


rasterio = pytest.importorskip("rasterio")


def test_estimate_tif_is_replaced_in_one_rename(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import rasterio.shutil

    from uavmap.field import Field
    from uavmap.readwrite.geotiff import write_map_cog

    f = Field.grid(5, 4, 2.0)
    target = tmp_path / "estimate.tif"
    target.write_bytes(b"the old map")
    real = rasterio.shutil.copy
    seen: list[bytes] = []

    def copy(src, dst, **kw):  # the real GDAL copy; the target is checked while it writes
        seen.append(target.read_bytes())
        assert Path(dst).parent == tmp_path and Path(dst) != target
        return real(src, dst, **kw)

    monkeypatch.setattr(rasterio.shutil, "copy", copy)
    write_map_cog(f, np.zeros(20, int), np.zeros(20), {}, target)
    assert seen == [b"the old map"]
    with rasterio.open(target) as src:
        assert src.count == 3
    assert sorted(p.name for p in tmp_path.iterdir()) == ["estimate.tif"]  # no temporary left
    (tmp_path / "d.tif").mkdir()
    before = snapshot(tmp_path)
    from uavmap.errors import InputError

    with pytest.raises(InputError, match="d.tif"):
        write_map_cog(f, np.zeros(20, int), np.zeros(20), {}, tmp_path / "d.tif")
    assert snapshot(tmp_path) == before


# ------------------------------------------------------------------ what the corpus found (run 1)
TINY = ["--budget", "120", "--quiet"]


@pytest.fixture
def field(tmp_path: Path) -> Path:
    from helpers.fields import write_field

    return write_field(tmp_path, 6, 5, "f.toml")


def test_output_folders_under_a_file_are_refused_before_anything_is_made(field: Path, tmp_path: Path) -> None:
    (tmp_path / "x.txt").write_text("keep")
    mission = ["mission", "--field", str(field), *TINY, "--out", str(tmp_path / "o")]
    assert_refused([*mission, "--journal", str(tmp_path / "x.txt" / "j.jsonl")], tmp_path,
                   ("x.txt", "--journal", "not a folder"))
    assert_refused([*mission, "--problems", str(tmp_path / "x.txt")], tmp_path, ("x.txt", "--problems"))
    assert_refused(["fields", "--count", "2", "--out", str(tmp_path / "x.txt" / "m.npz")], tmp_path,
                   ("x.txt", "--out"))
    assert_refused(["sitl", "--port", "0", "--record", str(tmp_path / "no" / "r.jsonl")], tmp_path,
                   ("--record", "no such folder"))
    assert not (tmp_path / "o").exists()


def test_estimate_tif_that_is_a_directory_is_refused_before_flying(field: Path, tmp_path: Path) -> None:
    (tmp_path / "o" / "estimate.tif").mkdir(parents=True)
    assert_refused(["mission", "--field", str(field), *TINY, "--out", str(tmp_path / "o")], tmp_path,
                   ("estimate.tif", "--out"))


@pytest.mark.parametrize("fact, needle", [("(at", "one atom"), ("(no-such p1)", "no predicate"),
                                          ("(at p99999)", "not a plot"), ("(at p1) (at p2)", "one atom")])
def test_a_bad_extra_fact_writes_neither_file(fact: str, needle: str, tmp_path: Path) -> None:
    assert_refused(["pddl", "M1", "--out", str(tmp_path / "o"), "--fact", fact], tmp_path, ("--fact", needle))
    assert not (tmp_path / "o").exists()


def test_help_and_version_on_a_full_stdout_are_an_error() -> None:
    for argv in (["--version"], ["plan", "--help"]):
        for env in ({}, {"PYTHONUNBUFFERED": "1"}):  # argparse dropped the failed write silently
            with open("/dev/full", "w") as full:
                out = subprocess.run([*UAVMAP, *argv], stdout=full, stderr=subprocess.PIPE, text=True,
                                     timeout=60, env={**__import__("os").environ, **env})
            assert out.returncode == 2 and out.stderr.startswith("uavmap: error: cannot write the output")


def test_evidence_of_one_number(tmp_path: Path) -> None:
    e = tmp_path / "e.evid"
    e.write_text("0\n")  # no observation: an IndexError before
    code, out, err = run(["infer", "M1", "--evidence", str(e), "--json"])
    assert code == 0 and "Traceback" not in err
    e.write_text("-1\n")
    assert_refused(["infer", "M1", "--evidence", str(e)], tmp_path, ("e.evid:1:", ">= 0"))


def test_absurd_winds_and_worker_counts_are_refused(field: Path, tmp_path: Path) -> None:
    assert_refused(["mission", "--field", str(field), *TINY, "--wind", "1e308@0"], tmp_path,
                   ("--wind", "100"))
    assert_refused(["sitl", "--port", "0", "--wind", "1e9@0"], tmp_path, ("--wind",))
    assert_refused(["benchmark", "--fields", "1", "--budgets", "50", "--strategies", "random", "--workers",
                    "1000000", "--out", str(tmp_path / "b"), "--quiet"], tmp_path, ("--workers", "1024"))


def _start(path: Path, config: dict) -> Path:
    from helpers.hostile_corpus import _journal

    path.write_text(_journal(config))
    return path


def test_resume_with_force_and_a_journal_whose_field_is_gone(tmp_path: Path) -> None:
    j = _start(tmp_path / "j.jsonl", {})
    assert_refused(["mission", "--resume", str(j), "--force", "--quiet"], tmp_path, ("--force",))
    j = _start(tmp_path / "k.jsonl", {"field": str(tmp_path / "gone.toml")})
    assert_refused(["mission", "--resume", str(j), "--quiet", "--out", str(tmp_path / "o")], tmp_path,
                   ("k.jsonl:1:", "gone.toml"))


def test_messages_that_name_what_is_wrong(tmp_path: Path) -> None:
    assert_refused(["bench", "engines", "--folder", str(tmp_path / "nope")], tmp_path,
                   ("nope", "no such folder"))
    p = tmp_path / "p.pddl"
    p.write_text(HAND.read_text().replace("(:objects a b c d - plot)", "(:objects a b c d - plot e)", 1))
    assert_refused(["plan", NUMERIC, str(p)], tmp_path, ("p.pddl:4:", "'e' has no type"))
    f = tmp_path / "k.toml"
    f.write_text("[field]\nwidth = 3\nheight = 3\n" + "k" * 100_000 + " = 1\n")
    line = assert_refused(["infer", str(f)], tmp_path, ("k.toml:4:", "100006 characters", "unknown key"))
    assert len(line) < 300


@pytest.mark.parametrize("table", ['[wind]\nspeed = "fast"\n', '[pddl]\nfacts = "no-fly"\n'])
def test_infer_checks_the_tables_a_mission_would_read(table: str, field: Path, tmp_path: Path) -> None:
    f = tmp_path / "w.toml"
    f.write_text(field.read_text() + "\n" + table)
    assert_refused(["infer", str(f)], tmp_path, ("w.toml",))
    assert_refused(["gains", str(f)], tmp_path, ("w.toml",))
