# ruff: noqa: E501 - a table of cases, one a line
"""A held-out hostile corpus for ``uavmap`` (issue 24): each case one process, 30 s, classified.

None of these cases is taken from ``tests/cli/test_fuzz.py`` or ``tests/cli/test_hostile.py``; they
are of the same kinds (outputs that cannot be written, ``uavmap plan`` edge cases, depth,
encodings, limits, journals, the environment, values that would run for ever, options accepted
without effect, messages, data loss, the simulator's command line). Every case runs
``python -m uavmap ARGV`` in a fresh folder of its own, with its files, and is classified:

``clean``
    what the case expects (a refusal: exit 2, one ``uavmap: error:`` line naming the file or
    option, nothing changed; an acceptance: exit 0);
``traceback``
    a Python traceback on stderr or stdout;
``hang``
    still running after 30 s (killed);
``accepted-bad``
    a bad input taken with exit 0 (or a check of its output failed);
``changed-files``
    a refusal that still created, changed or removed files in the case's folder;
``unclear-message``
    exit 2 but not one ``uavmap: error:`` line, or a line that does not name what it should, or
    a line over 1,000 characters;
``wrong-exit``
    any other exit code than the case expects;
``data-loss``
    (the kill cases) a mission killed with SIGKILL after its journal holds N events, then
    ``--resume``-d, that does not end with the uninterrupted run's summary and a whole report.

It is slow (about 130 processes) and stays out of the default test run; run it by hand::

    PYTHONPATH=. python tests/helpers/hostile_corpus.py [--only SUBSTRING] [--json OUT.json]

Its findings are pinned, one fast test each, in ``tests/cli/test_hostile_two.py``.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from tests.helpers.fields import SMALL_FIELD

ROOT = Path(__file__).resolve().parents[2]
NUMERIC = str(ROOT / "domain" / "uav-numeric.pddl")
COST = str(ROOT / "domain" / "uav-cost.pddl")
ALTITUDE = str(ROOT / "domain" / "uav-altitude.pddl")
HAND = (ROOT / "tests" / "data" / "hand-problem.pddl").read_text()
LIMIT_S = 30.0
OUTCOMES = ("clean", "traceback", "accepted-bad", "hang", "changed-files", "unclear-message", "wrong-exit",
            "data-loss")

FIELD = SMALL_FIELD.format(w=6, h=5).replace('name = "small"', 'name = "corpus"')
"""A 30-plot geo-referenced field, present in every case's folder as ``f.toml``."""

FIFO = object()
"""A file value: make a FIFO there."""


def symlink(target: str) -> tuple[str, str]:
    """A file value: a symbolic link to ``target``."""
    return ("symlink", target)


def folder() -> tuple[str, str]:
    """A file value: an empty directory."""
    return ("dir", "")


@dataclass
class Run:
    """What a case's process did."""

    code: int | None
    out: str
    err: str
    seconds: float


Check = Callable[[Path, Run], str | None]


@dataclass
class Case:
    """One hostile input.

    ``expect``: ``refuse`` (exit 2, one error line with every needle, no file changed), ``ok``
    (exit 0), ``exit1`` (exit 1, e.g. a planner's timeout), ``exit2`` (exit 2, stderr not
    checked: it may be ``/dev/full``), ``handled`` (exit 0, 1 or 2 and, if 2, a clean refusal: for
    inputs with more than one honest answer). ``{d}`` in the arguments and needles is the folder.
    """

    kind: str
    name: str
    argv: list[str]
    files: dict[str, object] = field(default_factory=dict)
    expect: str = "refuse"
    needles: tuple[str, ...] = ()
    env: dict[str, str] = field(default_factory=dict)
    stdout: str | None = None
    stderr: str | None = None
    check: Check | None = None


def _pddl_edit(old: str, new: str) -> str:
    assert old in HAND, old
    return HAND.replace(old, new, 1)


def _no_inf_in_problem(d: Path, r: Run) -> str | None:
    text = (d / "o" / "problem.pddl").read_text() if (d / "o" / "problem.pddl").exists() else ""
    return "problem.pddl holds a non-finite number" if any(w in text for w in (" inf", "nan")) else None


def _journal(config: dict[str, object]) -> str:
    base = {"model": "M1", "field": "f.toml", "seed": 0, "strategy": "planning", "planner": None,
            "movement": "direct", "budget_m": 150.0, "cost_model": "paper", "obs_cost_m": None,
            "n_goals": None, "horizon": "budget", "plan_time_s": 1.0, "threshold": 0.6, "radius_m": 12.0,
            "stop_at": None, "use_budget": True, "planner_timeout_s": 10.0}
    base.update(config)
    start = {"event": "start", "seq": 0, "t": 0.0, "config": base, "field": "x", "model": "M1",
             "n_plots": 30, "truth": "x", "obs_cost_m": 3.6, "n_goals": 20}
    return json.dumps(start) + "\n"


def _closed_port() -> str:
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return str(port)


UAI_HEAD = "MARKOV\n3\n2 2 2\n"
ODD_CYCLE = UAI_HEAD + "3\n2 0 1\n2 1 2\n2 0 2\n4\n0 1 1 0\n4\n0 1 1 0\n4\n0 1 1 0\n"
"""Three variables in a triangle, two classes, neighbours must differ: no map (an odd cycle)."""


def cases() -> list[Case]:  # noqa: PLR0915 - a table, one case a line
    """The corpus."""
    c: list[Case] = []
    add = c.append
    mission = ["mission", "--field", "f.toml", "--budget", "120", "--quiet"]

    # ------------------------------------------------------------ outputs that cannot be written
    add(Case("outputs", "fields --out under a regular file", ["fields", "--count", "2", "--out", "x.txt/m.npz"],
             {"x.txt": "a file"}, needles=("x.txt",)))
    add(Case("outputs", "mission --out is a regular file", [*mission, "--out", "o.txt"], {"o.txt": "keep"},
             needles=("o.txt",)))
    add(Case("outputs", "mission --journal under a regular file", [*mission, "--out", "o", "--journal",
                                                                   "x.txt/j.jsonl"],
             {"x.txt": "keep"}, needles=("x.txt",)))
    add(Case("outputs", "pddl --out is a regular file", ["pddl", "M1", "--out", "o.txt"], {"o.txt": "keep"},
             needles=("o.txt",)))
    add(Case("outputs", "pddl --out has problem.pddl as a directory", ["pddl", "M1", "--out", "o"],
             {"o/problem.pddl": folder()}, needles=("problem.pddl",)))
    add(Case("outputs", "benchmark --out is a regular file", ["benchmark", "--fields", "1", "--budgets", "50",
                                                              "--strategies", "random", "--out", "b.txt",
                                                              "--quiet", "--workers", "1"],
             {"b.txt": "keep"}, needles=("b.txt",)))
    add(Case("outputs", "fields --out /dev/stdout (a pipe here)", ["fields", "--count", "2", "--out",
                                                                   "/dev/stdout"], needles=("/dev/stdout",)))
    add(Case("outputs", "sitl --record in a missing folder", ["sitl", "--record", "no/such/r.jsonl", "--port",
                                                              "0"], needles=("no/such", "--record")))
    add(Case("outputs", "mission --problems is a regular file", [*mission, "--out", "o", "--problems", "p.txt"],
             {"p.txt": "keep"}, needles=("p.txt",)))
    add(Case("outputs", "mission --problems is a FIFO", [*mission, "--out", "o", "--problems", "pp"],
             {"pp": FIFO}, needles=("pp",)))
    add(Case("outputs", "mission report estimate.tif is a directory", [*mission, "--out", "o"],
             {"o/estimate.tif": folder()}, needles=("estimate.tif",)))
    add(Case("outputs", "mission report estimate.geojson is a FIFO", [*mission, "--out", "o"],
             {"o/estimate.geojson": FIFO}, needles=("estimate.geojson",)))
    for argv in (["fields", "--count", "2", "--json", "--out", "m.npz"], ["pddl", "M1", "--out", "o"],
                 ["plan", NUMERIC, "p.pddl"], ["infer", "M1"], ["--version"], ["mission", "--help"]):
        add(Case("outputs", f"stdout on /dev/full: {' '.join(argv[:2])}", argv, {"p.pddl": HAND},
                 expect="exit2", stdout="/dev/full"))
    for argv in (["plan", NUMERIC, "missing.pddl"], ["mission", "--budget", "-1"], ["fields", "--count", "0"]):
        add(Case("outputs", f"stderr on /dev/full: {' '.join(argv[:2])}", argv, expect="exit2",
                 stderr="/dev/full"))

    # ------------------------------------------------------------------------------- uavmap plan
    plan = ["plan", NUMERIC, "p.pddl", "--timeout", "10"]
    add(Case("plan", "empty problem file", plan, {"p.pddl": ""}, needles=("p.pddl",)))
    add(Case("plan", "comments only", plan, {"p.pddl": "; nothing\n; here\n"}, needles=("p.pddl",)))
    add(Case("plan", "goal (and): the empty plan", plan, {"p.pddl": _pddl_edit("(:goal (and (covered d)))",
                                                                                "(:goal (and))")},
             expect="ok"))
    add(Case("plan", "domain named in upper case", plan, {"p.pddl": _pddl_edit("(:domain uav-mapping)",
                                                                                "(:domain UAV-MAPPING)")},
             expect="ok"))
    add(Case("plan", "keywords in upper case", plan, {"p.pddl": _pddl_edit("(:init", "(:INIT")}, expect="ok"))
    add(Case("plan", "CRLF line ends", plan, {"p.pddl": HAND.replace("\n", "\r\n")}, expect="ok"))
    add(Case("plan", "a UTF-8 BOM", plan, {"p.pddl": "\ufeff" + HAND}, expect="ok"))
    add(Case("plan", "an object of an undeclared type", plan,
             {"p.pddl": _pddl_edit("(:objects a b c d - plot)", "(:objects a b c d - plot e - nosuch)")},
             needles=("p.pddl:", "nosuch")))
    add(Case("plan", "a goal on an undeclared predicate", plan,
             {"p.pddl": _pddl_edit("(covered d)", "(sprayed d)")}, needles=("p.pddl:", "sprayed")))
    add(Case("plan", "a link to an unknown object", plan, {"p.pddl": _pddl_edit("(link c d)", "(link c e)")},
             needles=("p.pddl:",)))
    add(Case("plan", "a number given to a predicate", plan, {"p.pddl": _pddl_edit("(at a)", "(= (at a) 3)")},
             needles=("p.pddl",)))
    add(Case("plan", "budget 1/0", plan, {"p.pddl": _pddl_edit("(= (budget) 100)", "(= (budget) 1/0)")},
             expect="handled"))
    add(Case("plan", "budget 1e999999", plan, {"p.pddl": _pddl_edit("(= (budget) 100)",
                                                                     "(= (budget) 1e999999)")},
             expect="handled"))
    add(Case("plan", "budget -inf", plan, {"p.pddl": _pddl_edit("(= (budget) 100)", "(= (budget) -inf)")},
             needles=("p.pddl",)))
    add(Case("plan", "metric of an undeclared function", plan,
             {"p.pddl": _pddl_edit("(:metric minimize (flown))", "(:metric minimize (total-cost))")},
             needles=("p.pddl",)))
    add(Case("plan", "maximise flown", plan, {"p.pddl": _pddl_edit("minimize (flown)", "maximize (flown)")},
             expect="handled"))
    add(Case("plan", "10^4 copies of the goal", plan,
             {"p.pddl": _pddl_edit("(:goal (and (covered d)))", "(:goal (and " + "(covered d) " * 10_000 + "))")},
             expect="ok"))
    add(Case("plan", "an object name of 10^5 characters", plan,
             {"p.pddl": _pddl_edit("(:objects a b c d - plot)", "(:objects a b c d " + "z" * 100_000 + " - plot)")},
             expect="ok"))
    add(Case("plan", "a non-ASCII object name", plan,
             {"p.pddl": _pddl_edit("(:objects a b c d - plot)", "(:objects a b c d é - plot)")}, expect="ok"))
    add(Case("plan", "planner name misspelt", [*plan, "--planner", "sivw"], {"p.pddl": HAND},
             needles=("--planner", "sivw")))
    add(Case("plan", "timeout 0.001 s", ["plan", NUMERIC, "p.pddl", "--timeout", "0.001"], {"p.pddl": HAND},
             expect="handled"))
    add(Case("plan", "timeout nan", ["plan", NUMERIC, "p.pddl", "--timeout", "nan"], {"p.pddl": HAND},
             needles=("--timeout",)))
    add(Case("plan", "a durative-action domain", ["plan", "d.pddl", "p.pddl"],
             {"d.pddl": "(define (domain t) (:requirements :durative-actions)\n (:predicates (done))\n"
                        " (:durative-action go :parameters () :duration (= ?duration 1)\n"
                        "  :condition (and) :effect (at end (done))))\n",
              "p.pddl": "(define (problem q) (:domain t) (:init) (:goal (done)))\n"}, expect="handled"))
    add(Case("plan", "10^5 untyped objects in a typed domain", ["plan", NUMERIC, "p.pddl", "--timeout", "2"],
             {"p.pddl": _pddl_edit("(:objects a b c d - plot)", "(:objects a b c d - plot "
                                   + " ".join(f"u{i}" for i in range(100_000)) + ")")},
             needles=("p.pddl:4:", "u0")))
    add(Case("plan", "10^5 unused objects and a disjunctive goal (unified-planning's reader), --timeout 2",
             ["plan", NUMERIC, "p.pddl", "--timeout", "2"],
             {"p.pddl": _pddl_edit("(:objects a b c d - plot)", "(:objects a b c d "
                                   + " ".join(f"u{i}" for i in range(100_000)) + " - plot)").replace(
                 "(:goal (and (covered d)))", "(:goal (or (covered d) (covered c)))")},
             expect="exit1", check=lambda d, r: None if r.seconds < 2 + 1 + 10 else f"took {r.seconds:.0f} s"))
    add(Case("plan", "domain in UTF-16", ["plan", "d.pddl", "p.pddl"],
             {"d.pddl": Path(NUMERIC).read_text().encode("utf-16"), "p.pddl": HAND}, needles=("d.pddl",)))
    add(Case("plan", "a 'not' in the init", plan, {"p.pddl": _pddl_edit("(at a)", "(not (at b)) (at a)")},
             expect="handled"))

    # ------------------------------------------------------------------------------- uavmap pddl
    add(Case("pddl", "an extra fact on an undeclared predicate", ["pddl", "M1", "--out", "o", "--fact",
                                                                  "(no-such p1)"], needles=("--fact",)))
    add(Case("pddl", "an unbalanced extra fact", ["pddl", "M1", "--out", "o", "--fact", "(at"],
             needles=("--fact",)))
    add(Case("pddl", "an extra fact on a plot the field lacks", ["pddl", "M1", "--out", "o", "--fact",
                                                                 "(at p99999)"], needles=("--fact",)))
    add(Case("pddl", "budget inf", ["pddl", "M1", "--out", "o", "--budget", "inf"], expect="handled",
             check=_no_inf_in_problem))
    add(Case("pddl", "observation cost 1e308", ["pddl", "M1", "--out", "o", "--obs-cost", "1e308"],
             expect="handled", check=_no_inf_in_problem))
    add(Case("pddl", "camera goals 10^5", ["pddl", "M1", "--camera", "rgb", "--goals", "100000", "--out", "o"],
             needles=("--goals",)))
    add(Case("pddl", "a camera file that is missing", ["pddl", "M1", "--camera", "nosuch.toml", "--out", "o"],
             needles=("nosuch.toml",)))
    add(Case("pddl", "cost domain with --variant numeric", ["pddl", "M1", "--domain", COST, "--variant",
                                                            "numeric", "--out", "o"], needles=("--variant",)))
    add(Case("pddl", "orienteering with an extra fact", ["pddl", "M1", "--variant", "orienteering", "--fact",
                                                         "(at p1)", "--out", "o"], needles=("--fact",)))
    add(Case("pddl", "altitude domain with --camera plot", ["pddl", "M1", "--camera", "plot", "--domain",
                                                            ALTITUDE, "--out", "o"], needles=("--camera",)))

    # --------------------------------------------------------------------------------- field TOML
    def fld(name: str, text: str, needles: tuple[str, ...] = ("f2.toml",), expect: str = "refuse") -> None:
        add(Case("field", name, ["infer", "f2.toml"], {"f2.toml": text}, expect=expect, needles=needles))

    fld("width 3.5", FIELD.replace("width = 6", "width = 3.5"), ("f2.toml:4", "width"))
    fld("plot size 1e-300", FIELD.replace("plot_size = 3.0", "plot_size = 1e-300"), ("plot_size",))
    fld("plot size 1e300", FIELD.replace("plot_size = 3.0", "plot_size = 1e300"), ("plot_size",))
    fld("empty mask", FIELD.replace("width = 6\nheight = 5", "mask = []"), ("mask",))
    fld("mask of empty rows", FIELD.replace("width = 6\nheight = 5", 'mask = ["", ""]'), ("mask",))
    fld("ragged mask", FIELD.replace("width = 6\nheight = 5", 'mask = ["##.", "#"]'), ("mask",))
    fld("mask with no plot", FIELD.replace("width = 6\nheight = 5", 'mask = ["...", "..."]'), ("mask",))
    fld("home outside", FIELD.replace("home = [0, 0]", "home = [99, 99]"), ("home",))
    fld("home on a masked cell", FIELD.replace("width = 6\nheight = 5", 'mask = ["###", ".##"]'), ("home",))
    fld("home a string", FIELD.replace("home = [0, 0]", 'home = "a"'), ("home",))
    fld("latitude 95", FIELD.replace("lat = 43.5296", "lat = 95.0"), ("lat",))
    fld("longitude nan", FIELD.replace("lon = 1.4990", "lon = nan"), ("lon",))
    fld("heading inf", FIELD.replace("heading = 0.0", "heading = inf"), ("heading",))
    fld("altitude -5", FIELD.replace("alt = 10.0", "alt = -5.0"), ("alt",))
    fld("width twice", FIELD.replace("width = 6", "width = 6\nwidth = 7"), ("f2.toml:5",))
    fld("model only", "[model]\npreset = \"M1\"\n", ("field",))
    fld("a polygon of two points", FIELD.replace("width = 6\nheight = 5", "polygon = [[0, 0], [10, 0]]"),
        ("polygon",))
    fld("a polygon of 1e12 m", FIELD.replace("width = 6\nheight = 5",
                                             "polygon = [[0, 0], [1e12, 0], [1e12, 1e12], [0, 1e12]]"),
        ("f2.toml",))
    fld("100000 x 100000 plots", FIELD.replace("width = 6\nheight = 5", "width = 100000\nheight = 100000"),
        ("f2.toml",))
    fld("name a number", FIELD.replace('name = "corpus"', "name = 5"), ("name",))
    fld("[pddl.facts] a string", FIELD + '\n[pddl]\nfacts = "no-fly"\n', ("pddl.facts",))
    fld("a key of 10^5 characters", FIELD.replace("home = [0, 0]", "home = [0, 0]\n" + "k" * 100_000 + " = 1"),
        ("f2.toml:7",))
    fld("Latin-1 name", FIELD.replace('"corpus"', '"champ é"').encode("latin-1"), ("f2.toml:2",))  # type: ignore
    fld("[wind] of a string", FIELD + '\n[wind]\nspeed = "fast"\n', ("wind",))

    # ------------------------------------------------------------------------------- camera TOML
    def cam(name: str, text: str, needles: tuple[str, ...] = ("c.toml",), expect: str = "refuse") -> None:
        add(Case("camera", name, ["pddl", "M1", "--camera", "c.toml", "--out", "o"], {"c.toml": text},
                 expect=expect, needles=needles))

    lv = "[[camera.level]]\naltitude = {a}\nfootprint = [3, 3]\ncorrect = 0.9\n"
    head = '[camera]\nname = "c"\n'
    cam("no [camera] table", "[cam]\nname = 1\n")
    cam("levels not increasing", head + lv.format(a=20) + lv.format(a=10), ("c.toml",))
    cam("an even footprint", head + lv.format(a=10).replace("[3, 3]", "[2, 3]"), ("footprint",))
    cam("correct nan", head + lv.format(a=10).replace("0.9", "nan"), ("correct",))
    cam("confusion rows that do not sum to 1", head + "[[camera.level]]\naltitude = 10\nfootprint = [1, 1]\n"
        "confusion = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 0.5]]\n", ("confusion",))
    cam("a field of view of 180 degrees", head + "fov_deg = [180, 60]\npixels = [100, 100]\n"
        + "[[camera.level]]\naltitude = 10\ncorrect = 0.9\n", ("fov_deg",))
    cam("an accuracy above 1", head + "fov_deg = [60, 60]\npixels = [100, 100]\naccuracy = [[1, 1.5]]\n"
        + "[[camera.level]]\naltitude = 10\n", ("accuracy",))
    cam("an altitude of -10 m", head + lv.format(a=-10), ("altitude",))
    cam("1000 levels", head + "".join(lv.format(a=10 + i) for i in range(1000)), expect="handled")
    cam("a climb cost of -1", head + "climb_cost = -1.0\n" + lv.format(a=10), ("climb_cost",))

    # --------------------------------------------------------------------------------- model TOML
    def mdl(name: str, model: str, needles: tuple[str, ...] = ("f2.toml",), expect: str = "refuse") -> None:
        fld(name, FIELD + "\n[model]\n" + model, needles, expect)

    mdl("preset in lower case", 'preset = "m1"\n', expect="ok")
    mdl("beta 1e308", 'preset = "M1"\nbeta = 1e308\n', ("model.beta",))
    mdl("one class", 'preset = "M1"\nclasses = 1\n', ("model.classes",))
    mdl("1000 classes", 'preset = "M1"\nclasses = 1000\n', expect="handled")
    mdl("tillage a number", 'preset = "M2"\ntillage = 1\n', ("model.tillage",))
    mdl("unary of the wrong shape", "classes = 2\nunary = [[1, 2, 3]]\npairwise = [[1, 0.5], [0.5, 1]]\n",
        ("model.unary",))
    mdl("negative pairwise", "classes = 2\nunary = [1, 1]\npairwise = [[1, -1], [-1, 1]]\n", ("model.pairwise",))
    mdl("unary a string", 'classes = 2\nunary = ["a", 1]\npairwise = [[1, 0.5], [0.5, 1]]\n', ("model.unary",))
    mdl("infeasible: unary 0 forces class 0, pairwise forbids equal",
        "classes = 2\nunary = [1, 0]\npairwise = [[0, 1], [1, 0]]\n", ("infeasible",))
    mdl("preset and unary", 'preset = "M1"\nunary = [1, 1]\n', ("model.unary",))

    # ----------------------------------------------------------------------------------------- UAI
    def uai(name: str, text: str, needles: tuple[str, ...] = ("m.uai",), expect: str = "refuse") -> None:
        add(Case("uai", name, ["infer", "m.uai"], {"m.uai": text}, expect=expect, needles=needles))

    uai("a BAYES network", "BAYES\n1\n2\n0\n")
    uai("no factors", "MARKOV\n2\n2 2\n0\n", expect="ok")
    uai("cardinality 0", "MARKOV\n2\n2 0\n0\n", ("m.uai:3",))
    uai("a scope naming variable n", "MARKOV\n2\n2 2\n1\n1 2\n2\n1 1\n", ("m.uai:5",))
    uai("an entry 1e309", "MARKOV\n1\n2\n1\n1 0\n2\n1 1e309\n", ("m.uai:7",))
    uai("an entry -0", "MARKOV\n1\n2\n1\n1 0\n2\n1 -0\n", expect="ok")
    uai("cardinality 10^9", "MARKOV\n1\n1000000000\n0\n", ("m.uai",))
    uai("10^9 variables", "MARKOV\n1000000000\n2\n0\n", ("m.uai",))
    uai("an odd cycle that must alternate", ODD_CYCLE, ("infeasible",))
    uai("a token of 10^6 characters", "MARKOV\n1\n" + "9" * 1_000_000 + "\n0\n", ("m.uai:3",))
    add(Case("uai", "evidence against a zero unary", ["infer", "m.uai", "--evidence", "e.evid"],
             {"m.uai": "MARKOV\n1\n2\n1\n1 0\n2\n1 0\n", "e.evid": "1 0 1\n"}, needles=("e.evid",)))

    # -------------------------------------------------------------------------- evidence files
    def ev(name: str, text: str | bytes, needles: tuple[str, ...] = ("e.evid",), flag: str = "--evidence",
           fname: str = "e.evid", expect: str = "refuse") -> None:
        add(Case("evidence", name, ["infer", "M1", flag, fname], {fname: text}, expect=expect, needles=needles))

    ev("a negative count", "-1\n", ("e.evid:1",))
    ev("variable -1", "1 -1 0\n", ("e.evid:1",))
    ev("two samples", "2\n1 0 1\n1 0 2\n", ("e.evid",))
    ev("a count of 10^18", "999999999999999999 0 1\n", ("e.evid:1",))
    ev("in UTF-16", "1 0 1\n".encode("utf-16"), ("e.evid",))
    sev = dict(flag="--soft-evidence", fname="s.sevid")
    ev("soft: K+1 likelihoods", "3 0.1 0.2 0.3 0.3 0.1\n", ("s.sevid:1",), **sev)  # type: ignore[arg-type]
    ev("soft: a nan likelihood", "3 nan 1 1 1\n", ("s.sevid:1",), **sev)  # type: ignore[arg-type]
    ev("soft: a float variable", "3.0 1 1 1 1\n", ("s.sevid:1",), **sev)  # type: ignore[arg-type]
    ev("soft: 10^5 halvings of one plot", "3 0.5 1 1 1\n" * 100_000, **sev, expect="ok")  # type: ignore
    ev("soft: a line of 10^5 numbers", "3 " + "1 " * 100_000 + "\n", ("s.sevid:1",), **sev)  # type: ignore
    ev("soft: variable 425", "425 1 1 1 1\n", ("s.sevid:1",), **sev)  # type: ignore[arg-type]

    # ----------------------------------------------------------------------------------- journals
    def jr(name: str, text: str, needles: tuple[str, ...] = ("j.jsonl",), expect: str = "refuse") -> None:
        add(Case("journal", name, ["mission", "--resume", "j.jsonl", "--quiet", "--out", "o"],
                 {"j.jsonl": text}, expect=expect, needles=needles))

    jr("an empty journal", "")
    jr("a negative budget", _journal({"budget_m": -5.0}), ("budget",))
    jr("an unknown strategy", _journal({"strategy": "nosuch"}), ("strategy",))
    jr("a missing field file", _journal({"field": "gone.toml"}), ("gone.toml",))
    jr("model M9", _journal({"model": "M9"}), ("M9",))
    jr("seed 1e30", _journal({"seed": 1e30}), ("seed",))
    jr("radius a list", _journal({"radius_m": [1]}), ("radius",))
    jr("use_budget a string", _journal({"use_budget": "yes"}), ("use_budget",))
    jr("nested 10^5 deep", '{"event": "start", "config": ' + "[" * 100_000 + "]" * 100_000 + "}\n",
       ("j.jsonl",))
    jr("a start line that is a list", "[1, 2, 3]\n", ("j.jsonl:1",))
    add(Case("journal", "--resume with --force", ["mission", "--resume", "j.jsonl", "--force", "--quiet"],
             {"j.jsonl": _journal({})}, needles=("--force",)))

    # ----------------------------------------------------------------------------- mission options
    def ms(name: str, extra: list[str], needles: tuple[str, ...], expect: str = "refuse",
           env: dict[str, str] | None = None) -> None:
        add(Case("mission", name, [*mission, *extra, "--out", "o"], expect=expect, needles=needles,
                 env=env or {}))

    ms("budget 1e-300", ["--budget", "1e-300"], ("--budget",), expect="handled")
    ms("stop-at 1.5", ["--stop-at", "1.5"], ("--stop-at",))
    ms("threshold -1", ["--threshold", "-1"], ("--threshold",))
    ms("radius inf", ["--radius", "inf"], ("--radius",), expect="handled")
    ms("wind 5 m/s from 400 degrees", ["--wind", "5@400"], ("--wind",))
    ms("wind 'abc'", ["--wind", "abc"], ("--wind",))
    ms("wind 1e308 m/s", ["--wind", "1e308@0"], ("--wind",))
    ms("wind-replan -1", ["--wind-replan", "-1"], ("--wind-replan",))
    ms("camera level 99", ["--strategy", "lawnmower", "--camera", "rgb", "--level", "99"], ("--level",))
    ms("mavlink to a closed port", ["--vehicle", "mavlink", "--connect", f"tcp:127.0.0.1:{_closed_port()}"],
       ("127.0.0.1",), expect="handled")
    ms("connect to garbage://x", ["--vehicle", "mavlink", "--connect", "garbage://x"], ("--connect",))
    ms("realtime -1", ["--realtime", "-1"], ("--realtime",))
    ms("speedup 0", ["--vehicle", "mavlink", "--start-sitl", "--speedup", "0"], ("--speedup",))
    ms("battery nan", ["--vehicle", "mavlink", "--start-sitl", "--battery-m", "nan"], ("--battery-m",))
    ms("problems with random", ["--strategy", "random", "--problems", "pp"], ("--problems",))
    ms("a positional model that is none", ["M9"], ("M9",))
    ms("n goals 10^9", ["--n", "1000000000"], ("--n",))
    ms("plan-time -1", ["--plan-time", "-1"], ("--plan-time",))
    ms("cost-model nosuch", ["--cost-model", "nosuch"], ("--cost-model",))
    ms("energy-threshold nan", ["--energy-threshold", "nan"], ("--energy-threshold",))
    ms("a domain of the cost variant", ["--domain", COST], ("--domain",), expect="handled")
    ms("signing key without mavlink", ["--signing-key", "k"], ("--signing-key",))

    # ---------------------------------------------------------------------------------- fields
    add(Case("fields", "a missing UAI model", ["fields", "--model", "nosuch.uai", "--count", "2", "--out",
                                               "m.npz"], needles=("nosuch.uai",)))
    add(Case("fields", "seed -1", ["fields", "--count", "2", "--seed", "-1", "--out", "m.npz"],
             needles=("--seed",)))
    add(Case("fields", "seed 2^64", ["fields", "--count", "2", "--seed", str(2**64), "--out", "m.npz"],
             needles=("--seed",)))
    add(Case("fields", "sweeps 0", ["fields", "--count", "2", "--sweeps", "0", "--out", "m.npz"],
             needles=("--sweeps",)))
    add(Case("fields", "an .npz name without the suffix", ["fields", "--count", "2", "--out", "maps.bin"],
             expect="ok", check=lambda d, r: None if (d / "maps.bin").is_file() else "maps.bin not written"))

    # ------------------------------------------------------------------------------- benchmark
    bm = ["benchmark", "--fields", "1", "--budgets", "50", "--quiet", "--out", "b", "--workers", "1", "--strategies",
          "random"]
    add(Case("benchmark", "models M9", [*bm, "--models", "M9"], needles=("M9",)))
    add(Case("benchmark", "fields 0", ["benchmark", "--fields", "0", "--out", "b"], needles=("--fields",)))
    add(Case("benchmark", "workers 0", [*bm, "--workers", "0"], needles=("--workers",)))
    add(Case("benchmark", "workers 10^6", [*bm, "--workers", "1000000"], needles=("--workers",)))
    add(Case("benchmark", "a closed scheduler port", [*bm, "--scheduler", f"tcp://127.0.0.1:{_closed_port()}"],
             needles=("--scheduler",)))
    add(Case("benchmark", "budget -5", ["benchmark", "--budgets", "-5", "--out", "b"], needles=("--budgets",)))
    add(Case("benchmark", "an unknown ablation", [*bm, "--ablation", "nosuch"], needles=("--ablation",)))
    add(Case("benchmark", "an unknown strategy", [*bm, "--strategies", "nosuch"], needles=("nosuch",)))
    add(Case("benchmark", "threshold nan", [*bm, "--thresholds", "nan"], needles=("--thresholds",)))
    add(Case("benchmark", "a field that is missing", [*bm, "--field", "gone.toml"], needles=("gone.toml",)))

    # ------------------------------------------------------------------------------------ sitl
    def sl(name: str, extra: list[str], needles: tuple[str, ...]) -> None:
        add(Case("sitl", name, ["sitl", "--port", "0", *extra], needles=needles))

    add(Case("sitl", "port 70000", ["sitl", "--port", "70000"], needles=("--port",)))
    sl("a host not of this machine", ["--host", "192.0.2.1"], ("--host",))
    sl("loss 2", ["--loss", "2"], ("--loss",))
    sl("udpout nonsense", ["--udpout", "nonsense"], ("--udpout",))
    sl("speedup 0", ["--speedup", "0"], ("--speedup",))
    sl("home latitude 91", ["--home", "91,0"], ("--home",))
    sl("prearm nan", ["--prearm-seconds", "nan"], ("--prearm-seconds",))
    sl("battery -1", ["--battery-m", "-1"], ("--battery-m",))
    sl("a field and a home", ["--field", "f.toml", "--home", "43.5,1.5"], ("--home",))
    sl("wind of 1e9 m/s", ["--wind", "1e9@0"], ("--wind",))

    # ------------------------------------------------------------------------------------- bench
    add(Case("bench", "an unknown benchmark", ["bench", "nosuch"], needles=("nosuch",)))
    add(Case("bench", "scale 0x5", ["bench", "scale", "--fields", "0x5"], needles=("--fields",)))
    add(Case("bench", "scale 10^5 x 10^5", ["bench", "scale", "--fields", "100000x100000"], needles=("--fields",)))
    add(Case("bench", "scale plot size 0", ["bench", "scale", "--plot-size", "0"], needles=("--plot-size",)))
    add(Case("bench", "engines on a missing folder", ["bench", "engines", "--folder", "nope"], needles=("nope",)))

    # ------------------------------------------------------------------------------ environment
    def envc(name: str, env: dict[str, str], argv: list[str] | None = None, expect: str = "ok",
             needles: tuple[str, ...] = ()) -> None:
        add(Case("environment", name, argv or ["infer", "M1", "--json"], env=env, expect=expect, needles=needles))

    envc("OMP_NUM_THREADS=-1", {"OMP_NUM_THREADS": "-1"})
    envc("NUMBA_CACHE_DIR under /dev/null", {"NUMBA_CACHE_DIR": "/dev/null/cache"})
    envc("HOME missing", {"HOME": "/nonexistent/home"}, [*mission, "--out", "o"])
    envc("MPLCONFIGDIR=/dev/null", {"MPLCONFIGDIR": "/dev/null"}, [*mission, "--out", "o"])
    envc("TMPDIR missing", {"TMPDIR": "/nonexistent/tmp"}, ["plan", NUMERIC, "p.pddl"])
    envc("COLUMNS=abc", {"COLUMNS": "abc"}, ["mission", "--help"])
    envc("COLUMNS=0", {"COLUMNS": "0"}, ["plan", "--help"])
    envc("LC_ALL=C and a non-ASCII file name", {"LC_ALL": "C", "LANG": "C"}, ["infer", "champ-é.toml"],
         expect="ok")
    envc("NUMBA_NUM_THREADS=10^6", {"NUMBA_NUM_THREADS": "1000000"}, [*mission, "--out", "o"])
    envc("PYTHONWARNINGS=error::DeprecationWarning", {"PYTHONWARNINGS": "error::DeprecationWarning"},
         ["plan", NUMERIC, "p.pddl"])

    # -------------------------------------------------------------------------- accepted, no effect
    add(Case("accepted", "--budget with --budgets", ["benchmark", "--budget", "60", "--budgets", "70",
                                                     "--out", "b"], needles=("--budget",)))
    add(Case("accepted", "a MODEL TOML with its own field and --field", [*bm, "--models", "f2.toml", "--field",
                                                                          "f.toml"],
             {"f2.toml": FIELD.replace("width = 6", "width = 7") + '\n[model]\npreset = "M2"\n'},
             needles=("--field",)))
    add(Case("accepted", "soft evidence of two likelihoods beside empty evidence",
             ["infer", "M1", "--soft-evidence", "s.sevid", "--evidence", "e.evid"],
             {"s.sevid": "0 1 0\n", "e.evid": "0\n"}, needles=("s.sevid:1",)))
    add(Case("accepted", "plan --planner ' '", ["plan", NUMERIC, "p.pddl", "--planner", " "], {"p.pddl": HAND},
             needles=("--planner",)))
    add(Case("accepted", "sitl --speed 1e308", ["sitl", "--port", "0", "--speed", "1e308"], needles=("--speed",)))
    add(Case("accepted", "mission --realtime 1e-300", [*mission, "--realtime", "1e-300", "--out", "o"],
             needles=("--realtime",)))
    add(Case("accepted", "fields --count 10^7", ["fields", "--count", "10000000", "--out", "m.npz"],
             needles=("--count",)))
    add(Case("accepted", "gains --radius nan", ["gains", "M1", "--radius", "nan"], needles=("--radius",)))
    add(Case("accepted", "infer with an empty evidence file", ["infer", "M1", "--evidence", "e.evid", "--json"],
             {"e.evid": ""}, expect="ok"))

    # --------------------------------------------------------------------------------- data loss
    add(Case("data-loss", "a second mission into a finished --out", [*mission, "--out", "o"],
             {"o/journal.jsonl": _journal({}) + json.dumps({"event": "end", "seq": 1, "t": 1.0}) + "\n",
              "o/summary.json": "{}", "o/report.html": "<html>old</html>"},
             needles=("o",)))
    return c


def _materialise(d: Path, files: dict[str, object]) -> None:
    (d / "f.toml").write_text(FIELD)
    (d / "champ-é.toml").write_text(FIELD)
    (d / "p.pddl").write_text(HAND)
    for name, value in files.items():
        p = d / name
        p.parent.mkdir(parents=True, exist_ok=True)
        if p.is_dir() and not p.is_symlink():
            shutil.rmtree(p)
        elif p.exists() or p.is_symlink():
            p.unlink()
        if value is FIFO:
            os.mkfifo(p)
        elif isinstance(value, tuple) and value[0] == "symlink":
            os.symlink(value[1], p)
        elif isinstance(value, tuple) and value[0] == "dir":
            p.mkdir()
        elif isinstance(value, bytes):
            p.write_bytes(value)
        else:
            p.write_text(str(value), encoding="utf-8")


def _snapshot(d: Path) -> dict[str, object]:
    out: dict[str, object] = {}
    for p in sorted(d.rglob("*")):
        rel = str(p.relative_to(d))
        if p.is_symlink():
            out[rel] = ("link", os.readlink(p))
        elif p.is_fifo():
            out[rel] = "fifo"
        elif p.is_dir():
            out[rel] = "dir"
        elif p.is_file():
            out[rel] = p.read_bytes()
    return out


def run_case(case: Case, limit_s: float = LIMIT_S) -> tuple[str, Run, str]:
    """Run one case in a fresh folder; its outcome, what the process did and why."""
    d = Path(tempfile.mkdtemp(prefix="corpus-"))
    try:
        _materialise(d, case.files)
        before = _snapshot(d)
        env = {**os.environ, "PYTHONPATH": str(ROOT), **case.env}
        outf = open(case.stdout, "w") if case.stdout else subprocess.PIPE  # noqa: SIM115
        errf = open(case.stderr, "w") if case.stderr else subprocess.PIPE  # noqa: SIM115
        t0 = time.perf_counter()
        proc = subprocess.Popen([sys.executable, "-m", "uavmap", *[a.replace("{d}", str(d)) for a in case.argv]],
                                cwd=d, env=env, stdout=outf, stderr=errf, stdin=subprocess.DEVNULL, text=True,
                                start_new_session=True)
        try:
            out, err = proc.communicate(timeout=limit_s)
            code: int | None = proc.returncode
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            out, err = proc.communicate()
            code = None
        r = Run(code, out or "", err or "", time.perf_counter() - t0)
        for f in (outf, errf):
            if not isinstance(f, int):
                f.close()
        outcome, why = classify(case, r, d, before)
        return outcome, r, why
    finally:
        shutil.rmtree(d, ignore_errors=True)


def _error_lines(err: str) -> list[str]:
    return [ln for ln in err.strip().splitlines() if ln and not ln.startswith("uavmap: compiling kernels")]


def classify(case: Case, r: Run, d: Path, before: dict[str, object]) -> tuple[str, str]:
    """The outcome of a run of ``case`` and a few words why."""
    if r.code is None:
        return "hang", f"still running after {LIMIT_S:g} s"
    if "Traceback (most recent call last)" in r.err or "Traceback (most recent call last)" in r.out:
        last = [ln for ln in r.err.strip().splitlines() if ln.strip()][-1:] or [""]
        return "traceback", last[0][:200]
    lines = _error_lines(r.err)
    refusal_ok = True
    why = ""
    if r.code == 2 and case.stderr is None:
        if len(lines) != 1 or not lines[0].startswith("uavmap: error: "):
            refusal_ok, why = False, f"{len(lines)} stderr lines: {' | '.join(lines)[:200]}"
        elif len(lines[0]) > 1000:
            refusal_ok, why = False, f"a line of {len(lines[0])} characters"
        else:
            missing = [n for n in case.needles if n.replace("{d}", str(d)) not in lines[0]]
            if missing and case.expect == "refuse":
                refusal_ok, why = False, f"does not name {missing}: {lines[0][:200]}"
    if case.expect in ("refuse", "exit2"):
        if r.code == 0:
            return "accepted-bad", "exit 0"
        if r.code != 2:
            return "wrong-exit", f"exit {r.code}: {' | '.join(lines)[:200]}"
        if case.expect == "refuse" and _snapshot(d) != before:
            return "changed-files", "a refusal changed the folder"
        if not refusal_ok:
            return "unclear-message", why
        return "clean", lines[0][:200] if lines else ""
    if case.expect == "ok" and r.code != 0:
        return "wrong-exit", f"exit {r.code}: {' | '.join(lines)[:200]}"
    if case.expect == "exit1" and r.code != 1:
        return "wrong-exit", f"exit {r.code}: {' | '.join(lines)[:200]}"
    if case.expect == "handled":
        if r.code not in (0, 1, 2):
            return "wrong-exit", f"exit {r.code}: {' | '.join(lines)[:200]}"
        if r.code == 2 and not refusal_ok:
            return "unclear-message", why
    if case.check is not None and r.code == 0:
        bad = case.check(d, r)
        if bad:
            return "accepted-bad", bad
    elif case.check is not None and case.expect == "exit1":
        bad = case.check(d, r)
        if bad:
            return "hang", bad
    return "clean", (lines[0][:200] if lines else f"exit {r.code}")


KILL_AFTER = (1, 3, 6, 10, 16, "end")
"""Kill points of the kill cases: after this many journal events, or once the end event is written."""

SUMMARY_KEYS = ("observed", "distance_m", "ces", "eps_per_plot", "stop_reason", "replans")


def _events(journal: Path) -> tuple[int, bool]:
    try:
        data = journal.read_bytes()
    except OSError:
        return 0, False
    return data.count(b"\n"), b'"event":"end"' in data


def run_kill_case(after: int | str, reference: dict[str, object], limit_s: float = 60.0) -> tuple[str, str]:
    """Kill a mission after ``after`` journal events, resume it, compare with ``reference``."""
    d = Path(tempfile.mkdtemp(prefix="corpus-kill-"))
    try:
        (d / "f.toml").write_text(FIELD)
        env = {**os.environ, "PYTHONPATH": str(ROOT)}
        argv = [sys.executable, "-m", "uavmap", *KILL_MISSION, "--out", "o"]
        proc = subprocess.Popen(argv, cwd=d, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                start_new_session=True)
        journal = d / "o" / "journal.jsonl"
        deadline = time.monotonic() + limit_s
        while time.monotonic() < deadline and proc.poll() is None:
            n, ended = _events(journal)
            if (after == "end" and ended) or (after != "end" and n >= int(after)):
                break
            time.sleep(0.002)
        finished = proc.poll() is not None
        if not finished:
            os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=10)
        if not journal.exists():
            return "clean", "killed before the journal existed (nothing to resume)"
        r = subprocess.run([sys.executable, "-m", "uavmap", "mission", "--resume", "o/journal.jsonl", "--quiet"],
                           cwd=d, env=env, capture_output=True, text=True, timeout=limit_s)
        if "Traceback" in r.stderr:
            return "traceback", r.stderr.strip().splitlines()[-1][:200]
        if r.returncode not in (0, 2) or (r.returncode == 2 and "already ended" not in r.stderr):
            return "data-loss", f"resume exit {r.returncode}: {r.stderr.strip()[:200]}"
        if not (d / "o" / "report.html").is_file():
            return "data-loss", "no report.html after resume"
        got = json.loads((d / "o" / "summary.json").read_text())
        diff = [k for k in SUMMARY_KEYS if got.get(k) != reference.get(k)]
        if diff:
            return "data-loss", f"ends otherwise than uninterrupted: {[(k, got.get(k), reference.get(k)) for k in diff]}"
        return "clean", f"{'finished before the kill; ' if finished else ''}resumed to the same end"
    finally:
        shutil.rmtree(d, ignore_errors=True)


KILL_MISSION = ["mission", "--field", "f.toml", "--budget", "150", "--seed", "1", "--quiet"]


def kill_reference() -> dict[str, object]:
    """The uninterrupted mission's ``summary.json``."""
    d = Path(tempfile.mkdtemp(prefix="corpus-ref-"))
    try:
        (d / "f.toml").write_text(FIELD)
        subprocess.run([sys.executable, "-m", "uavmap", *KILL_MISSION, "--out", "o"], cwd=d, check=True,
                       env={**os.environ, "PYTHONPATH": str(ROOT)}, capture_output=True, timeout=120)
        return dict(json.loads((d / "o" / "summary.json").read_text()))
    finally:
        shutil.rmtree(d, ignore_errors=True)


def main(argv: list[str] | None = None) -> int:
    """Run the corpus (or the cases whose name holds ``--only``), print one line a case and the counts."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", default=None, help="run the cases whose kind or name holds this")
    ap.add_argument("--json", default=None, help="write every case's outcome to this file")
    args = ap.parse_args(argv)
    chosen = [k for k in cases() if args.only is None or args.only in k.name or args.only == k.kind]
    chosen = [] if args.only == "kill" else chosen
    results = []
    counts: Counter[str] = Counter()
    t0 = time.perf_counter()
    for i, case in enumerate(chosen, 1):
        outcome, r, why = run_case(case)
        counts[outcome] += 1
        results.append({"kind": case.kind, "name": case.name, "outcome": outcome, "exit": r.code,
                        "seconds": round(r.seconds, 2), "why": why})
        print(f"{i:3d} {outcome:15s} {r.seconds:5.1f}s  [{case.kind}] {case.name}: {why}", flush=True)
    if args.only is None or args.only == "kill":
        reference = kill_reference()
        for after in KILL_AFTER:
            t1 = time.perf_counter()
            outcome, why = run_kill_case(after, reference)
            counts[outcome] += 1
            chosen.append(Case("kill", f"SIGKILL after {after} journal events, then --resume", []))
            results.append({"kind": "kill", "name": chosen[-1].name, "outcome": outcome, "exit": None,
                            "seconds": round(time.perf_counter() - t1, 2), "why": why})
            print(f"{len(chosen):3d} {outcome:15s} {time.perf_counter() - t1:5.1f}s  [kill] {chosen[-1].name}: "
                  f"{why}", flush=True)
    total = len(chosen)
    print(f"\n{total} cases in {time.perf_counter() - t0:.0f} s: "
          + ", ".join(f"{k} {counts[k]}" for k in OUTCOMES if counts[k]))
    if args.json:
        Path(args.json).write_text(json.dumps({"counts": {k: counts[k] for k in OUTCOMES}, "cases": results},
                                              indent=1) + "\n")
    return 0 if counts["clean"] == total else 1


if __name__ == "__main__":
    sys.exit(main())
