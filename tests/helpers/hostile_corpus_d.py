# ruff: noqa: E501 - a table of cases, one a line
"""Hostile corpus D (development) for issue 24: about 350 cases, fixed against.

Of the kinds the issue lists, none copied from ``tests/cli/test_fuzz.py`` or
``tests/helpers/hostile_corpus.py``: special files in every slot, unwritable places, depth,
encodings, absurd numbers, wrong types in TOML and journals, the environment, output failures,
options that do not apply, malformed PDDL / UAI / evidence / TOML, kill and resume, two writers and
simulator frames. Pools and the seed (:data:`SEED`) differ from corpus H's (``hostile_corpus_h.py``),
which stays held out. Run::

    PYTHONPATH=. python tests/helpers/hostile_corpus_d.py [--only S] [--json OUT.json] [--list]
"""

from __future__ import annotations

import json
import math
import random
import sys
from typing import Any

from tests.helpers import hostile_runner as hr
from tests.helpers.hostile_corpus import (
    ALTITUDE,
    COST,
    FIELD,
    FIFO,
    HAND,
    NUMERIC,
    Case,
    _journal,
    folder,
    symlink,
)

SEED = 4101
SOCKET = hr.SOCKET

MISSION = ["mission", "--field", "f.toml", "--budget", "40", "--quiet"]
QUICK = [*MISSION, "--strategy", "random"]
BM = ["benchmark", "--fields", "1", "--budgets", "40", "--quiet", "--workers", "1", "--strategies", "random",
      "--no-figures", "--field", "f.toml"]
PLAN = ["plan", NUMERIC, "p.pddl", "--timeout", "10"]


def _hand(old: str, new: str) -> str:
    assert old in HAND, old
    return HAND.replace(old, new, 1)


def _field(old: str, new: str) -> str:
    assert old in FIELD, old
    return FIELD.replace(old, new, 1)


def _nested_or(depth: int) -> str:
    return "(or " * depth + "(covered d)" + ")" * depth


# ------------------------------------------------------------------------------- special files
INPUTS = {  # slot: (argv with {f}, file name)
    "mission --field": ([*QUICK[:1], "--field", "{f}", "--budget", "40", "--quiet", "--out", "o"], "g.toml"),
    "infer model TOML": (["infer", "{f}"], "m.toml"),
    "gains UAI": (["gains", "{f}"], "m.uai"),
    "gains --evidence": (["gains", "M1", "--evidence", "{f}"], "e.evid"),
    "gains --soft-evidence": (["gains", "M1", "--soft-evidence", "{f}"], "s.sevid"),
    "fields --model": (["fields", "--model", "{f}", "--count", "2", "--out", "m.npz"], "m.uai"),
    "pddl --domain": (["pddl", "M1", "--domain", "{f}", "--out", "o"], "d.pddl"),
    "pddl --camera": (["pddl", "M1", "--camera", "{f}", "--out", "o"], "c.toml"),
    "benchmark --field": ([*BM[:-2], "--field", "{f}", "--out", "b"], "g.toml"),
    "sitl --field": (["sitl", "--port", "0", "--field", "{f}"], "g.toml"),
    "mission --domain": ([*MISSION, "--domain", "{f}", "--out", "o"], "d.pddl"),
    "mission MODEL": (["mission", "{f}", "--field", "f.toml", "--budget", "40", "--quiet", "--out", "o"], "m.uai"),
}
SPECIAL_IN: dict[str, object] = {"FIFO": FIFO, "directory": folder(), "symlink to /dev/zero": symlink("/dev/zero"),
                                 "Unix socket": SOCKET, "dangling symlink": symlink("nowhere/at/all"),
                                 "symlink to a FIFO": symlink("pipe0")}

OUTPUTS = {  # slot: (argv with {f}, the path that is special)
    "mission --out": ([*QUICK, "--out", "{f}"], "o"),
    "mission --journal": ([*QUICK, "--out", "o", "--journal", "{f}"], "j.jsonl"),
    "fields --out": (["fields", "--count", "2", "--sweeps", "5", "--out", "{f}"], "m.npz"),
    "pddl --out": (["pddl", "M1", "--out", "{f}"], "o"),
    "benchmark --out": ([*BM, "--out", "{f}"], "b"),
    "sitl --record": (["sitl", "--port", "0", "--record", "{f}"], "r.jsonl"),
    "mission report.html": ([*QUICK, "--out", "o"], "o/report.html"),
    "mission summary.json": ([*QUICK, "--out", "o"], "o/summary.json"),
    "mission maps.png": ([*QUICK, "--out", "o"], "o/maps.png"),
    "pddl problem.pddl": (["pddl", "M1", "--out", "o"], "o/problem.pddl"),
    "benchmark runs.csv": ([*BM, "--out", "b"], "b/runs.csv"),
}
SPECIAL_OUT: dict[str, object] = {"FIFO": FIFO, "symlink to /dev/full": symlink("/dev/full"), "Unix socket": SOCKET,
                                  "symlink to /dev/null": symlink("/dev/null")}


def special_cases() -> list[Case]:
    """Every input and output slot given a file that is not a regular file (or folder)."""
    c: list[Case] = []
    for slot, (argv, name) in INPUTS.items():
        for kind, value in SPECIAL_IN.items():
            files: dict[str, object] = {name: value}
            if kind == "symlink to a FIFO":
                files["pipe0"] = FIFO
            c.append(Case("special-in", f"{slot} is a {kind}", [a.replace("{f}", name) for a in argv], files,
                          needles=(name,)))
    for slot, (argv, name) in OUTPUTS.items():
        for kind, value in SPECIAL_OUT.items():
            c.append(Case("special-out", f"{slot} is a {kind}", [a.replace("{f}", name) for a in argv],
                          {name: value}, needles=(name.split("/")[-1],)))
        if "/" in name:
            c.append(Case("special-out", f"{slot} is a directory", [a.replace("{f}", name) for a in argv],
                          {name: folder()}, needles=(name.split("/")[-1],)))
    # places no one may write, even root
    for argv, needle in (([*QUICK, "--out", "/proc/uavmap-o"], "/proc/uavmap-o"),
                         (["fields", "--count", "2", "--out", "/sys/m.npz"], "/sys/m.npz"),
                         (["pddl", "M1", "--out", "/sys/kernel/uavmap"], "/sys/kernel/uavmap"),
                         ([*QUICK, "--out", "o", "--journal", "/proc/self/j.jsonl"], "/proc/self/j.jsonl"),
                         ([*BM, "--out", "/sys/b"], "/sys/b"),
                         (["sitl", "--port", "0", "--record", "/proc/r.jsonl"], "/proc/r.jsonl"),
                         ([*QUICK, "--out", "o", "--problems", "/sys/pp"], "/sys/pp")):
        c.append(Case("unwritable", f"{argv[0]} writing under {needle}", argv, needles=(needle,)))
    return c


# ----------------------------------------------------------------------------------------- depth
def depth_cases() -> list[Case]:
    """Nesting beyond any reader's recursion: TOML inline tables, PDDL, JSON journals, long paths."""
    c: list[Case] = []
    for n in (3_000, 40_000):
        c.append(Case("depth", f"field TOML inline tables {n} deep", ["infer", "g.toml"],
                      {"g.toml": FIELD + "\n[wind]\nspeed = " + "{a = " * n + "1" + "}" * n + "\n"}, needles=("g.toml",)))
        c.append(Case("depth", f"camera TOML array of tables {n} deep", ["pddl", "M1", "--camera", "c.toml", "--out", "o"],
                      {"c.toml": '[camera]\nname = "x"\nfov_deg = ' + "[" * n + "]" * n + "\n"}, needles=("c.toml",)))
        c.append(Case("depth", f"model TOML unary {n} deep", ["infer", "g.toml"],
                      {"g.toml": FIELD + "\n[model]\nclasses = 2\nunary = " + "[" * n + "1" + "]" * n + "\n"},
                      needles=("g.toml",)))
    for n in (1_500, 6_000, 30_000):
        c.append(Case("depth", f"problem goal (or) {n} deep", PLAN,
                      {"p.pddl": _hand("(:goal (and (covered d)))", "(:goal " + _nested_or(n) + ")")}, needles=("p.pddl",)))
        c.append(Case("depth", f"problem metric (+) {n} deep", PLAN,
                      {"p.pddl": _hand("(:metric minimize (flown))", "(:metric minimize " + "(+ 1 " * n + "(flown)" + ")" * n + ")")},
                      needles=("p.pddl",), expect="refuse"))
        dom = open(NUMERIC).read()
        c.append(Case("depth", f"domain precondition (imply) {n} deep", ["plan", "d.pddl", "p.pddl", "--timeout", "10"],
                      {"d.pddl": dom.replace(":precondition (and", ":precondition (and " + "(imply (at ?from) " * n + "(at ?from)" + ")" * n, 1)},
                      needles=("d.pddl",), expect="refuse" if n > 2_000 else "handled"))
    for n in (5_000, 200_000):
        start = json.loads(_journal({}))
        start["config"]["knobs"] = "@@"
        text = json.dumps(start).replace('"@@"', '{"a": ' * n + "1" + "}" * n)
        c.append(Case("depth", f"journal config knobs {n} deep", ["mission", "--resume", "j.jsonl", "--quiet"],
                      {"j.jsonl": text + "\n"}, needles=("j.jsonl",)))
    deep = "/".join(["d" * 40] * 120)
    c.append(Case("depth", "mission --out 4900 characters deep", [*QUICK, "--out", deep], needles=("--out",)))
    c.append(Case("depth", "fields --out 4900 characters deep", ["fields", "--count", "2", "--out", deep + "/m.npz"],
                  needles=("--out",)))
    c.append(Case("depth", "pddl --out 4900 characters deep", ["pddl", "M1", "--out", deep], needles=("--out",)))
    long = "é" * 200 + ".toml"
    c.append(Case("depth", "a field name of 405 bytes", ["infer", long], needles=("éé",)))
    c.append(Case("depth", "a --journal name of 300 bytes", [*QUICK, "--out", "o", "--journal", "j" * 300],
                  needles=("--journal",)))
    c.append(Case("depth", "an evidence name of 256 bytes", ["infer", "M1", "--evidence", "e" * 256], needles=("--evidence",)))
    c.append(Case("depth", "a camera name of 1000 bytes", ["pddl", "M1", "--camera", "c" * 1000, "--out", "o"],
                  needles=("--camera",)))
    return c


# ------------------------------------------------------------------------------------- encodings
READERS = {  # reader: (argv, file name, a valid text)
    "field TOML": (["infer", "g.toml"], "g.toml", FIELD),
    "camera TOML": (["pddl", "M1", "--camera", "c.toml", "--out", "o"], "c.toml",
                    '[camera]\nname = "c"\n[[camera.level]]\naltitude = 10\nfootprint = [3, 3]\ncorrect = 0.9\n'),
    "UAI": (["infer", "m.uai"], "m.uai", "MARKOV\n2\n2 2\n1\n2 0 1\n4\n1 2 2 1\n"),
    "evidence": (["infer", "M1", "--evidence", "e.evid"], "e.evid", "1 3 2\n"),
    "soft evidence": (["infer", "M1", "--soft-evidence", "s.sevid"], "s.sevid", "3 1 2 1 1\n"),
    "problem": (PLAN, "p.pddl", HAND),
    "domain": (["plan", "d.pddl", "p.pddl", "--timeout", "10"], "d.pddl", open(NUMERIC).read()),
    "journal": (["mission", "--resume", "j.jsonl", "--quiet", "--out", "o"], "j.jsonl", _journal({})),
}


def encoding_cases() -> list[Case]:
    """Each reader given its valid text in another encoding, with stray bytes or odd line ends."""
    c: list[Case] = []
    for reader, (argv, name, text) in READERS.items():
        variants: list[tuple[str, bytes, str]] = [
            ("UTF-16-LE without a BOM", text.encode("utf-16-le"), "refuse"),
            ("UTF-32", text.encode("utf-32"), "refuse"),
            ("a NUL byte in the middle", text.encode()[: len(text) // 2] + b"\x00" + text.encode()[len(text) // 2:], "refuse"),
            ("a CP1252 curly quote first", b"\x93" + text.encode(), "refuse"),
            ("old-Mac CR line ends", text.replace("\n", "\r").encode(), "handled"),
        ]
        for what, data, expect in variants:
            c.append(Case("encoding", f"{reader} in {what}", argv, {name: data}, needles=(name,), expect=expect))
    # non-ASCII that is valid UTF-8, and names a message must quote on one line
    c.append(Case("encoding", "field name of emoji", ["infer", "g.toml", "--json"],
                  {"g.toml": _field('name = "corpus"', 'name = "champ 🌾🚁"')}, expect="ok"))
    c.append(Case("encoding", "a missing file whose name holds a newline", ["infer", "bad\nname.toml"], needles=("bad",)))
    c.append(Case("encoding", "a missing evidence file whose name holds a tab and a CR", ["infer", "M1", "--evidence", "e\t\r.evid"],
                  needles=("--evidence",)))
    c.append(Case("encoding", "a PDDL object name in Greek", PLAN,
                  {"p.pddl": _hand("(:objects a b c d - plot)", "(:objects a b c d αβγ - plot)")}, expect="ok"))
    c.append(Case("encoding", "a journal line with a lone surrogate escape", ["mission", "--resume", "j.jsonl", "--quiet", "--out", "o"],
                  {"j.jsonl": _journal({"planner": "\\ud800"}).replace('"\\\\ud800"', '"\\ud800"')}, needles=("j.jsonl",)))
    c.append(Case("encoding", "a field file name that is not UTF-8", ["infer", "g\udcff.toml"], needles=("g",)))
    return c


# --------------------------------------------------------------------------------- absurd numbers
def number_cases(rng: random.Random) -> list[Case]:
    """Options and file values far outside any sane range."""
    c: list[Case] = []
    opt = [  # (argv, flag)
        ([*QUICK, "--out", "o", "--budget", "1e309"], "--budget", "handled"),
        ([*QUICK, "--out", "o", "--seed", "1e3"], "--seed", "refuse"),
        ([*QUICK, "--out", "o", "--seed", "0x10"], "--seed", "refuse"),
        ([*QUICK, "--out", "o", "--radius", "5e-324"], "--radius", "handled"),
        ([*MISSION, "--out", "o", "--n", "-0"], "--n", "refuse"),
        ([*MISSION, "--out", "o", "--threshold", "1e-400"], "--threshold", "handled"),
        ([*MISSION, "--out", "o", "--plan-time", "1e-300"], "--plan-time", "handled"),
        ([*MISSION, "--out", "o", "--timeout", "1e300"], "--timeout", "handled"),
        ([*MISSION, "--out", "o", "--obs-cost", "-0.0"], "--obs-cost", "refuse"),
        ([*MISSION, "--out", "o", "--obs-cost", "1e308"], "--obs-cost", "handled"),
        ([*MISSION, "--out", "o", "--stop-at", "-0"], "--stop-at", "refuse"),
        ([*MISSION, "--out", "o", "--replan-every", "1e9"], "--replan-every", "refuse"),
        ([*MISSION, "--out", "o", "--replan-every", "-3"], "--replan-every", "refuse"),
        ([*MISSION, "--out", "o", "--energy-threshold", "1e308"], "--energy-threshold", "handled"),  # "never replan": a share, not bounded by 1 (corrected after the first run)
        ([*MISSION, "--out", "o", "--vehicle", "mavlink", "--start-sitl", "--speedup", "1e308"], "--speedup", "refuse"),
        ([*MISSION, "--out", "o", "--vehicle", "mavlink", "--start-sitl", "--arm-timeout", "-inf"], "--arm-timeout", "refuse"),
        ([*MISSION, "--out", "o", "--wind", "3@0:1e308"], "--wind", "refuse"),
        ([*MISSION, "--out", "o", "--wind", "nan@90"], "--wind", "refuse"),
        ([*MISSION, "--out", "o", "--wind-met", "4@-1e308"], "--wind-met", "refuse"),
        ([*MISSION, "--out", "o", "--wind", "2@0", "--wind-seed", str(2**70)], "--wind-seed", "refuse"),
        ([*QUICK, "--out", "o", "--realtime", "5e-324"], "--realtime", "refuse"),
        (["fields", "--count", "1e2", "--out", "m.npz"], "--count", "refuse"),
        (["fields", "--count", str(2**63), "--out", "m.npz"], "--count", "refuse"),
        (["fields", "--count", "2", "--sweeps", "-1", "--out", "m.npz"], "--sweeps", "refuse"),
        (["fields", "--count", "2", "--sweeps", str(10**12), "--out", "m.npz"], "--sweeps", "refuse"),
        (["gains", "M1", "--n", "0"], "--n", "refuse"),
        (["gains", "M1", "--n", str(10**15)], "--n", "refuse"),
        (["gains", "M1", "--radius", "-inf"], "--radius", "refuse"),
        (["pddl", "M1", "--out", "o", "--goals", "-1"], "--goals", "refuse"),
        (["pddl", "M1", "--out", "o", "--goals", "0"], "--goals", "refuse"),
        (["pddl", "M1", "--out", "o", "--budget", "-1e308"], "--budget", "refuse"),
        (["pddl", "M1", "--out", "o", "--obs-cost", "nan"], "--obs-cost", "refuse"),
        (["pddl", "M1", "--out", "o", "--seed", "-5"], "--seed", "refuse"),
        ([*PLAN, "--timeout", "-0.0"], "--timeout", "refuse"),
        ([*PLAN, "--timeout", "inf"], "--timeout", "handled"),
        ([*BM, "--out", "b", "--seed", "1e400"], "--seed", "refuse"),
        ([*BM, "--out", "b", "--budgets", "40", "1e999"], "--budgets", "refuse"),
        ([*BM, "--out", "b", "--stop-at", "2"], "--stop-at", "refuse"),
        ([*BM, "--out", "b", "--n", "0"], "--n", "refuse"),
        (["sitl", "--port", "-1"], "--port", "refuse"),
        (["sitl", "--port", "0", "--speedup", "1e308"], "--speedup", "refuse"),
        (["sitl", "--port", "0", "--home", "43.5,1.5,1e308"], "--home", "refuse"),
        (["sitl", "--port", "0", "--home", "-inf,1.5"], "--home", "refuse"),
        (["sitl", "--port", "0", "--battery-m", "1e309"], "--battery-m", "refuse"),
        (["sitl", "--port", "0", "--seed", "-1"], "--seed", "refuse"),
        (["sitl", "--port", "0", "--prearm-seconds", "1e308"], "--prearm-seconds", "refuse"),
        (["sitl", "--port", "0", "--loss", "-0.5"], "--loss", "refuse"),
        (["bench", "scale", "--fields", "-3x4"], "--fields", "refuse"),
    ]
    for argv, flag, expect in opt:
        c.append(Case("numbers", f"{argv[0]} {flag} {argv[argv.index(flag) + 1] if flag in argv else ''}", argv,
                      needles=(flag,), expect=expect))
    fvals = [("plot_size = 3.0", "plot_size = 5e-324", "plot_size"), ("width = 6", f"width = {2**62}", "width"),
             ("height = 5", "height = -0", "height"), ("home = [0, 0]", "home = [1e20, 0]", "home"),
             ("alt = 10.0", "alt = 1e308", "alt"), ("heading = 0.0", "heading = -1e308", "heading"),
             ("lat = 43.5296", "lat = -90.0000001", "lat"), ("lon = 1.4990", "lon = 180.5", "lon"),
             ("width = 6", "width = 0x7fffffffffffffff", "width")]
    for old, new, key in fvals:
        c.append(Case("numbers", f"field {new}", ["infer", "g.toml"], {"g.toml": _field(old, new)}, needles=("g.toml", key)))
    mvals = [('classes = 2\nunary = [1, 1]\npairwise = [[1e308, 1e308], [1e308, 1e308]]\n', "handled"),
             ('classes = 2\nunary = [5e-324, 5e-324]\npairwise = [[1, 1], [1, 1]]\n', "handled"),
             ('preset = "M1"\nbeta = -1e308\n', "refuse"), ('preset = "M2"\nbeta_t = inf\n', "refuse"),
             (f'preset = "M1"\nclasses = {2**40}\n', "refuse")]
    for text, expect in mvals:
        c.append(Case("numbers", f"model {text.splitlines()[-1][:40]}", ["infer", "g.toml"],
                      {"g.toml": FIELD + "\n[model]\n" + text}, needles=("g.toml",), expect=expect))
    uvals = [("MARKOV\n1\n2\n1\n1 0\n2\n5e-324 5e-324\n", "handled"), ("MARKOV\n1\n2147483648\n0\n", "refuse"),
             ("MARKOV\n2\n2 2\n1\n4294967298 0 1\n4\n1 1 1 1\n", "refuse"), ("MARKOV\n1\n2\n1\n1 0\n2\n1e308 1e308\n", "handled"),
             ("MARKOV\n-2\n2 2\n0\n", "refuse"), ("MARKOV\n1\n2\n18446744073709551617\n", "refuse")]
    for text, expect in uvals:
        c.append(Case("numbers", f"UAI {text.replace(chr(10), ' ')[:40]}", ["infer", "m.uai"], {"m.uai": text},
                      needles=("m.uai",), expect=expect))
    evals = [("e.evid", "--evidence", "1 " + str(2**64) + " 0\n"), ("e.evid", "--evidence", "1 0 " + "9" * 400 + "\n"),
             ("e.evid", "--evidence", "1 0 1e3\n"), ("s.sevid", "--soft-evidence", "0 1e309 1 1 1\n"),
             ("s.sevid", "--soft-evidence", "0 0 0 0 0\n"), ("s.sevid", "--soft-evidence", "0 -1e-300 1 1 1\n"),
             ("s.sevid", "--soft-evidence", f"{2**64} 1 1 1 1\n")]
    for name, flag, text in evals:
        c.append(Case("numbers", f"{flag} {text.strip()[:40]}", ["infer", "M1", flag, name], {name: text}, needles=(name,)))
    cams = ['[camera]\nname = "c"\n[[camera.level]]\naltitude = 1e308\nfootprint = [3, 3]\ncorrect = 0.9\n',
            '[camera]\nname = "c"\n[[camera.level]]\naltitude = 10\nfootprint = [100001, 100001]\ncorrect = 0.9\n',
            '[camera]\nname = "c"\nfov_deg = [60, 45]\npixels = [1e12, 1e12]\n[[camera.level]]\naltitude = 10\n',
            '[camera]\nname = "c"\ndescend_cost = inf\n[[camera.level]]\naltitude = 10\nfootprint = [1, 1]\ncorrect = 0.9\n']
    for text in cams:
        c.append(Case("numbers", f"camera {text.splitlines()[-3 if 'descend' not in text else 2][:40]}",
                      ["pddl", "M1", "--camera", "c.toml", "--out", "o"], {"c.toml": text}, needles=("c.toml",)))
    rng.shuffle(c)
    return c


# -------------------------------------------------------------------------------- wrong types
def type_cases() -> list[Case]:
    """Values of the wrong TOML or JSON type where a number, string, list or table is due."""
    c: list[Case] = []
    f = [("width = 6", 'width = "6"', "width"), ("height = 5", "height = true", "height"),
         ("plot_size = 3.0", 'plot_size = "3"', "plot_size"), ("home = [0, 0]", "home = [0.5, 0]", "home"),
         ("home = [0, 0]", "home = [[0, 0]]", "home"), ("lat = 43.5296", 'lat = "43.5"', "lat"),
         ("alt = 10.0", "alt = []", "alt"), ('name = "corpus"', "name = 1.5", "name"),
         ("width = 6\nheight = 5", "mask = 7", "mask"), ("width = 6", "width = 1979-05-27", "width"),
         ("heading = 0.0", "heading = {deg = 0}", "heading"), ("[field.geo]", "[[field.geo]]", "geo")]
    for old, new, key in f:
        c.append(Case("types", f"field {new.splitlines()[0]}", ["infer", "g.toml"], {"g.toml": _field(old, new)},
                      needles=("g.toml", key)))
    m = [('classes = "3"\nunary = [1, 1, 1]\npairwise = [[1, 1, 1], [1, 1, 1], [1, 1, 1]]\n', "classes"),
         ('preset = "M1"\nbeta = true\n', "beta"), ('classes = 2\nunary = "1 1"\npairwise = [[1, 1], [1, 1]]\n', "unary"),
         ('classes = 2\nunary = [1, 1]\npairwise = [1, 2]\n', "pairwise"), ('preset = ["M1"]\n', "preset"),
         ('classes = 2\nunary = [true, false]\npairwise = [[1, 1], [1, 1]]\n', "unary"),
         ('classes = 2\nunary = [1, 1]\npairwise = [[1, "1"], [1, 1]]\n', "pairwise"),
         ('preset = "M2"\ntillage = [1, 2]\n', "tillage")]
    for text, key in m:
        c.append(Case("types", f"model {text.splitlines()[-1][:40]}", ["infer", "g.toml"],
                      {"g.toml": FIELD + "\n[model]\n" + text}, needles=("g.toml", key)))
    cam = [('name = 5\n', "name"), ('name = "c"\nclimb_cost = "1"\n', "climb_cost"), ('name = "c"\nlevel = 3\n', "level"),
           ('name = "c"\nfov_deg = "wide"\n', "fov_deg")]
    for text, key in cam:
        body = "[camera]\n" + text + ("" if "level = 3" in text else "[[camera.level]]\naltitude = 10\nfootprint = [3, 3]\ncorrect = 0.9\n")
        c.append(Case("types", f"camera {text.splitlines()[-1]}", ["pddl", "M1", "--camera", "c.toml", "--out", "o"],
                      {"c.toml": body}, needles=("c.toml", key)))
    c.append(Case("types", "camera level footprint a string", ["pddl", "M1", "--camera", "c.toml", "--out", "o"],
                  {"c.toml": '[camera]\nname = "c"\n[[camera.level]]\naltitude = 10\nfootprint = "3x3"\ncorrect = 0.9\n'},
                  needles=("c.toml", "footprint")))
    c.append(Case("types", "camera level correct true", ["pddl", "M1", "--camera", "c.toml", "--out", "o"],
                  {"c.toml": '[camera]\nname = "c"\n[[camera.level]]\naltitude = 10\nfootprint = [3, 3]\ncorrect = true\n'},
                  needles=("c.toml", "correct")))
    c.append(Case("types", "[pddl] facts a list of numbers", ["pddl", "g.toml", "--out", "o"],
                  {"g.toml": FIELD + "\n[pddl]\nfacts = [1, 2]\n"}, needles=("g.toml", "facts")))
    c.append(Case("types", "[wind] direction a list", ["mission", "--field", "g.toml", "--budget", "40", "--quiet", "--out", "o"],
                  {"g.toml": FIELD + "\n[wind]\nspeed = 2.0\ndirection = [90]\n"}, needles=("g.toml", "direction")))
    jc: list[tuple[dict[str, Any], str]] = [
        ({"budget_m": "150"}, "budget"), ({"seed": True}, "seed"), ({"strategy": 5}, "strategy"), ({"planner": 3}, "planner"),
        ({"movement": None}, "movement"), ({"cost_model": []}, "cost_model"), ({"obs_cost_m": "x"}, "obs_cost"),
        ({"n_goals": 2.5}, "n_goals"), ({"horizon": 7}, "horizon"), ({"threshold": None}, "threshold"),
        ({"radius_m": True}, "radius"), ({"stop_at": "half"}, "stop_at"), ({"planner_timeout_s": -1.0}, "planner_timeout"),
        ({"model": ["M1"]}, "model"), ({"field": 17}, "field"), ({"seed": -4}, "seed"), ({"plan_time_s": "1"}, "plan_time"),
        ({"knobs": [1, 2]}, "knobs"), ({"camera": {"name": 3}}, "camera"), ({"level": "low"}, "level"),
        ({"wind": "strong"}, "wind"), ({"budget_m": 1e400}, ""),  # inf is a valid budget: the field check refuses (corrected)
    ]
    for config, key in jc:
        text = _journal(config).replace("1e+400", "1e400").replace("Infinity", "1e400")
        c.append(Case("types", f"journal config {json.dumps(config)}", ["mission", "--resume", "j.jsonl", "--quiet", "--out", "o"],
                      {"j.jsonl": text}, needles=("j.jsonl", key) if key else ("j.jsonl",)))
    return c


# ----------------------------------------------------------------------------------- environment
def environment_cases() -> list[Case]:
    """Environment variables set to values the libraries underneath cannot take."""
    c: list[Case] = []
    infer = ["infer", "M1", "--json"]
    env = [  # (name, env, argv, expect, needles)
        ("NUMBA_NUM_THREADS=-1", {"NUMBA_NUM_THREADS": "-1"}, infer, "refuse", ("NUMBA_NUM_THREADS",)),
        ("NUMBA_NUM_THREADS=1.5", {"NUMBA_NUM_THREADS": "1.5"}, infer, "refuse", ("NUMBA_NUM_THREADS",)),
        ("NUMBA_NUM_THREADS empty", {"NUMBA_NUM_THREADS": ""}, infer, "handled", ()),
        ("NUMBA_OPT=9", {"NUMBA_OPT": "9"}, infer, "handled", ("NUMBA_OPT",)),
        ("NUMBA_CACHE_DIR a regular file", {"NUMBA_CACHE_DIR": "{d}/f.toml"}, infer, "ok", ()),
        ("NUMBA_CACHE_DIR=/dev/full/x", {"NUMBA_CACHE_DIR": "/dev/full/x"}, [*QUICK, "--out", "o"], "ok", ()),
        ("MPLBACKEND=module://nosuch", {"MPLBACKEND": "module://nosuch"}, [*QUICK, "--out", "o"], "ok", ()),
        ("MPLBACKEND=svg", {"MPLBACKEND": "svg"}, [*QUICK, "--out", "o"], "ok", ()),
        ("PYTHONIOENCODING=latin-1 and an emoji name", {"PYTHONIOENCODING": "latin-1"}, ["infer", "g.toml", "--json"], "ok", ()),
        ("PYTHONIOENCODING=ascii and a missing é file", {"PYTHONIOENCODING": "ascii"}, ["infer", "nié.toml"], "refuse", ("ni",)),
        ("LC_ALL=tr_TR.UTF-8", {"LC_ALL": "tr_TR.UTF-8"}, ["infer", "m1", "--json"], "handled", ()),
        ("LC_ALL=bogus", {"LC_ALL": "bogus_BOGUS.xyz"}, infer, "ok", ()),
        ("TZ=bogus", {"TZ": "Nowhere/Bogus"}, [*QUICK, "--out", "o"], "ok", ()),
        ("HOME empty", {"HOME": ""}, [*QUICK, "--out", "o"], "ok", ()),
        ("TMPDIR a regular file", {"TMPDIR": "{d}/f.toml"}, ["plan", NUMERIC, "p.pddl"], "ok", ()),
        ("TMPDIR=/dev/full", {"TMPDIR": "/dev/full"}, ["pddl", "M1", "--out", "o"], "ok", ()),
        ("OMP_NUM_THREADS=abc", {"OMP_NUM_THREADS": "abc"}, infer, "ok", ()),
        ("MKL_NUM_THREADS=0", {"MKL_NUM_THREADS": "0"}, infer, "ok", ()),
        ("XDG_CACHE_HOME=/dev/null", {"XDG_CACHE_HOME": "/dev/null"}, [*QUICK, "--out", "o"], "ok", ()),
        ("PYTHONWARNINGS=error", {"PYTHONWARNINGS": "error"}, infer, "ok", ()),
        ("PYTHONWARNINGS=error and a plan", {"PYTHONWARNINGS": "error"}, ["plan", NUMERIC, "p.pddl"], "ok", ()),
        ("PYTHONDEVMODE=1", {"PYTHONDEVMODE": "1"}, ["gains", "M1", "--json"], "ok", ()),
        ("COLUMNS=-5", {"COLUMNS": "-5"}, ["benchmark", "--help"], "ok", ()),
        ("COLUMNS=99999999", {"COLUMNS": "99999999"}, ["pddl", "--help"], "ok", ()),
        ("UAVMAP_GAIN_THREADS=abc", {"UAVMAP_GAIN_THREADS": "abc"}, ["gains", "M1"], "handled", ("UAVMAP_GAIN_THREADS",)),
        ("UAVMAP_GAIN_THREADS=-2", {"UAVMAP_GAIN_THREADS": "-2"}, ["gains", "M1"], "handled", ("UAVMAP_GAIN_THREADS",)),
        ("UAVMAP_ENGINE=numpy", {"UAVMAP_ENGINE": "numpy"}, infer, "ok", ()),
        ("UAVMAP_ENGINE=bogus", {"UAVMAP_ENGINE": "bogus"}, infer, "handled", ("UAVMAP_ENGINE",)),
        ("PATH empty", {"PATH": ""}, ["plan", NUMERIC, "p.pddl"], "ok", ()),
        ("ARDUPILOT_HOME bogus", {"ARDUPILOT_HOME": "/nonexistent"}, ["planners"], "ok", ()),
    ]
    for name, e, argv, expect, needles in env:
        files = {"g.toml": _field('name = "corpus"', 'name = "champ 🌾"')} if "emoji" in name else {}
        c.append(Case("environment", name, argv, files, env=e, expect=expect, needles=needles))
    return c


# ------------------------------------------------------------------------------ output failures
def output_cases() -> list[Case]:
    """stdout or stderr that cannot be written, a broken pipe, a file-size limit."""
    c: list[Case] = []
    for argv in (["gains", "M1", "--json"], ["fields", "--count", "2", "--sweeps", "5", "--json", "--out", "m.npz"],
                 ["planners"], ["infer", "M1"], ["pddl", "M1", "--out", "o"], [*QUICK, "--json", "--out", "o"],
                 ["plan", NUMERIC, "p.pddl", "--json"], ["gains", "M1"], ["bench", "--help"],
                 ["sitl", "--port", "0", "--speedup", "5"]):
        c.append(Case("output", f"stdout on /dev/full: {' '.join(argv[:3])}", argv, expect="exit2", stdout="/dev/full"))
    for argv in (["gains", "M1", "--radius", "-1"], ["pddl", "M1", "--goals", "0"], ["infer", "nosuch.uai"],
                 ["sitl", "--port", "99999"], ["benchmark", "--workers", "0"]):
        c.append(Case("output", f"stderr on /dev/full: {' '.join(argv[:3])}", argv, expect="exit2", stderr="/dev/full"))
    for argv in (["infer", "M1", "--json"], ["gains", "M1", "--json"], ["planners"], ["plan", NUMERIC, "p.pddl"],
                 ["fields", "--count", "2", "--sweeps", "5", "--json", "--out", "m.npz"]):
        c.append(Case("output", f"stdout a pipe closed by its reader: {' '.join(argv[:2])}", argv, expect="handled",
                      env={"__STDOUT": "closed"}))
    for argv, size, needle in (([*QUICK, "--out", "o"], 30_000, "o"), (["fields", "--count", "40", "--sweeps", "5", "--out", "m.npz"], 2_000, "m.npz"),
                               (["pddl", "M1", "--out", "o"], 4_000, "problem.pddl"), ([*BM, "--out", "b"], 3_000, "b"),
                               ([*QUICK, "--out", "o", "--journal", "j.jsonl"], 600, "j.jsonl")):
        c.append(Case("output", f"file-size limit {size} B: {' '.join(argv[:1])} {needle}", argv, expect="fail",
                      needles=(needle,), env={"__FSIZE": str(size)}))
    return c


# -------------------------------------------------------------------- options that do not apply
def option_cases() -> list[Case]:
    """Options that the chosen strategy, vehicle or command never reads."""
    c: list[Case] = []
    ms = [(["--strategy", "random", "--planner", "siw"], "--planner"), (["--strategy", "lawnmower", "--n", "5"], "--n"),
          (["--strategy", "greedy", "--domain", NUMERIC], "--domain"), (["--strategy", "random", "--timeout", "3"], "--timeout"),
          (["--strategy", "lawnmower", "--plan-time", "2"], "--plan-time"), (["--level", "1"], "--level"),
          (["--realtime", "2", "--vehicle", "mavlink", "--start-sitl"], "--realtime"), (["--connect", "tcp:127.0.0.1:5760"], "--connect"),
          (["--speedup", "4"], "--speedup"), (["--battery-m", "900"], "--battery-m"), (["--take-over"], "--take-over"),
          (["--arm-timeout", "5"], "--arm-timeout"), (["--wind-seed", "3"], "--wind-seed"), (["--wind-replan", "1"], "--wind-replan"),
          (["--strategy", "random", "--replan-every", "2"], "--replan-every"), (["--use-budget", "--coverage-stop"], "--coverage-stop"),
          (["--strategy", "random", "--energy-threshold", "0.5"], "--energy-threshold"), (["--n", "4", "--horizon", "budget"], "--n"),
          (["--strategy", "random", "--threshold", "0.7"], "--threshold"), (["--strategy", "lawnmower", "--radius", "5"], "--radius"),
          (["--strategy", "random", "--movement", "grid", "--stop-at", "0.5", "--problems", "pp"], "--problems")]
    for extra, flag in ms:
        c.append(Case("options", f"mission {' '.join(extra)}", [*MISSION, *extra, "--out", "o"], needles=(flag,)))
    c.append(Case("options", "mission --resume with --budget", ["mission", "--resume", "j.jsonl", "--budget", "90", "--quiet"],
                  {"j.jsonl": _journal({})}, needles=("--budget",)))
    c.append(Case("options", "mission --resume with --field", ["mission", "--resume", "j.jsonl", "--field", "f.toml", "--quiet"],
                  {"j.jsonl": _journal({})}, needles=("j.jsonl",)))  # the journal's own field: its field check refuses (corrected)
    c.append(Case("options", "mission --resume with --strategy", ["mission", "--resume", "j.jsonl", "--strategy", "greedy", "--quiet"],
                  {"j.jsonl": _journal({})}, needles=("--strategy",)))
    bms = [(["--stop-at", "0.5", "--protocol", "equal-budget"], "--stop-at"), (["--scheduler", "tcp://127.0.0.1:1", "--workers", "2"], "--workers"),
           (["--replan-every", "3"], "--replan-every"), (["--thresholds", "0.5", "0.7"], "--thresholds"), (["--n", "5"], "--n"),
           (["--horizon", "paper"], "--horizon"), (["--domain", NUMERIC], "--domain")]
    for extra, flag in bms:
        c.append(Case("options", f"benchmark random {' '.join(extra)}", [*BM, *extra, "--out", "b"], needles=(flag,)))
    others = [(["pddl", "M1", "--variant", "orienteering", "--movement", "grid", "--out", "o"], "--movement", "handled"),
              (["pddl", "M1", "--camera", "rgb", "--variant", "cost", "--out", "o"], "--variant", "refuse"),
              (["pddl", "M1", "--planner", "siw", "--variant", "cost", "--out", "o"], "--variant", "handled"),
              (["pddl", "M1", "--domain", ALTITUDE, "--variant", "numeric", "--out", "o"], "--variant", "refuse"),
              (["pddl", "M1", "--domain", COST, "--obs-cost", "5", "--out", "o"], "--obs-cost", "handled"),
              (["infer", "M1", "--evidence", "e.evid", "--soft-evidence", "s.sevid"], "s.sevid", "handled"),
              (["sitl", "--port", "0", "--wind-seed", "4"], "--wind-seed", "refuse"),
              (["sitl", "--port", "0", "--seed", "4"], "--seed", "refuse"),
              (["sitl", "--port", "0", "--signing-key", ""], "--signing-key", "refuse"),
              (["fields", "--model", "M2", "--count", "2", "--sweeps", "5", "--json"], "--out", "handled"),
              (["plan", NUMERIC, "p.pddl", "--planner", "auto", "--timeout", "0"], "--timeout", "refuse"),
              (["mission", "--camera", "", "--field", "f.toml", "--quiet", "--out", "o"], "--camera", "refuse"),
              (["mission", "--planner", "", "--field", "f.toml", "--quiet", "--out", "o"], "--planner", "refuse"),
              (["mission", "--journal", "", "--field", "f.toml", "--quiet", "--out", "o"], "--journal", "refuse"),
              (["benchmark", "--models", "", "--out", "b"], "--models", "refuse"),
              (["pddl", "", "--out", "o"], "MODEL", "refuse")]
    for argv, flag, expect in others:
        c.append(Case("options", " ".join(argv[:6]), argv, {"e.evid": "1 3 2\n", "s.sevid": "3 1 2 1 1\n"},
                      needles=(flag,), expect=expect))
    return c


# ------------------------------------------------------------------------------------- malformed
def malformed_cases(rng: random.Random) -> list[Case]:
    """Malformed PDDL, UAI, evidence and TOML, new mutations of valid files."""
    c: list[Case] = []
    pd = [("(:init", "(:init (:init)", "refuse"), ("(at a)", "(at a b)", "refuse"), ("(at a)", "(at ?x)", "refuse"),
          ("(= (budget) 100)", "(= (budget))", "refuse"), ("(= (budget) 100)", "(= (budget) 1 2)", "refuse"),
          ("(= (budget) 100)", "(= budget 100)", "refuse"), ("(= (budget) 100)", "(= (budget) #x64)", "refuse"),
          ("(:goal (and (covered d)))", "(:goal (covered))", "refuse"), ("(:goal (and (covered d)))", "(:goal)", "refuse"),
          ("(:goal (and (covered d)))", "(:goal (and (covered d)) (covered c))", "refuse"),
          ("(define (problem hand-written)", "(define (domain hand-written)", "refuse"),
          ("(define (problem hand-written)", "(define (problem)", "refuse"), ("(:objects a b c d - plot)", "(:objects a b c d -)", "refuse"),
          ("(:objects a b c d - plot)", "(:objects a b c d - - plot)", "refuse"), ("(:objects a b c d - plot)", "(:objects - plot)", "refuse"),
          ("(:metric minimize (flown))", "(:metric (flown))", "refuse"), ("(:metric minimize (flown))", "(:metric minimize)", "refuse"),
          ("(:metric minimize (flown))", "(:metric minimize (flown)) (:metric maximize (flown))", "refuse"),
          ("(:domain uav-mapping)", "(:domain)", "refuse"), ("(:domain uav-mapping)", "(:domain uav-mapping extra)", "refuse"),
          ("(link c d)", "(link c d))", "refuse"), ("(at a)", "(at a) )(", "refuse"), ("(near a a)", "(near a a) \"str\"", "refuse"),
          ("(= (dist a b) 3)", "(= (dist a b) 3.0.0)", "refuse"), ("(= (dist a b) 3)", "(= (dist a a b) 3)", "refuse"),
          ("(:init", "(:requirements :strips) (:init", "handled"), ("(= (observe-cost) 4)", "(= (observe-cost) -4)", "handled"),
          ("(:goal (and (covered d)))", "(:goal (and (covered d) (not (covered d))))", "handled"),
          ("(:goal (and (covered d)))", "(:goal (exists (?p - plot) (covered ?p)))", "handled"),
          ("(:goal (and (covered d)))", "(:goal (forall (?p - nosuch) (covered ?p)))", "refuse")]
    for old, new, expect in pd:
        c.append(Case("malformed-pddl", f"problem {new[:50]}", PLAN, {"p.pddl": _hand(old, new)}, needles=("p.pddl",), expect=expect))
    dom = open(NUMERIC).read()
    dm = [("(:predicates", "(:predicates (:predicates)"), ("(:requirements", "(:requirements :nosuch-requirement"),
          (":parameters", ":parameters (?x ?x)"), ("(define (domain", "(define (domain)) (define (domain"),
          (":effect", ":effect (and) :effect"), ("(:functions", "(:functions (f) - nosuchtype"),
          ("(:action", "(:action)\n(:action"), ("(:types", "(:types plot - plot")]
    for old, new in dm:
        if old in dom:
            c.append(Case("malformed-pddl", f"domain {new[:50]}", ["plan", "d.pddl", "p.pddl", "--timeout", "10"],
                          {"d.pddl": dom.replace(old, new, 1)}, needles=("d.pddl",), expect="handled" if "nosuch-req" in new else "refuse"))
    ua = ["MARKOV\n2\n2 2\n1\n2 0 1\n3\n1 2 2\n", "MARKOV\n2\n2 2\n1\n2 0 0\n4\n1 2 2 1\n", "MARKOV\n2\n2 2\n1\n2 0 1\n4\n1 2 2 1\n9\n",
          "MARKOV\n2\n2 2\n2\n2 0 1\n4\n1 2 2 1\n", "MARKOV\n2\n2\n0\n", "MARKOV\n2\n2 2\n1\n0\n0\n", "MARKOV\n2.0\n2 2\n0\n",
          "MARKOV\n2\n2 2\n1\n2 0 1\n4\n1 2 2 x\n", "markov\n2\n2 2\n0\n", "MARKOV\n2\n2 2\n1\n2 0 1\n4\n1 inf 2 1\n",
          "MARKOV\n2\n2 2\n1\n2 0 1\n4\n1 -2 2 1\n", "MARKOV\n\n", "MARKOV 2 2 2 1 2 0 1 4 1 2 2\n", "MARKOV\n2\n2 2\n1\n3 0 1 1\n8\n1 1 1 1 1 1 1 1\n"]
    for text in ua:
        c.append(Case("malformed-uai", f"UAI {text.replace(chr(10), ' ')[:50]}", ["gains", "m.uai"], {"m.uai": text}, needles=("m.uai",)))
    evs = [("e.evid", "--evidence", "1 0\n"), ("e.evid", "--evidence", "2 0 1\n"), ("e.evid", "--evidence", "1 0 1 junk\n"),
           ("e.evid", "--evidence", "1 0 4\n"), ("e.evid", "--evidence", "1 0 1\n1 1 1\n"), ("e.evid", "--evidence", "x 0 1\n"),
           ("e.evid", "--evidence", "2 0 1 0 2\n"), ("e.evid", "--evidence", "1 1.5 1\n"),
           ("s.sevid", "--soft-evidence", "0 1 1 1\n"), ("s.sevid", "--soft-evidence", "0\n"), ("s.sevid", "--soft-evidence", "a 1 1 1 1\n"),
           ("s.sevid", "--soft-evidence", "0 1 1 1 1 # note\n"), ("s.sevid", "--soft-evidence", "0 1 1 1 -1\n"),
           ("s.sevid", "--soft-evidence", "0 1,1,1,1\n"), ("s.sevid", "--soft-evidence", "0 1 1 1 0x1\n")]
    for name, flag, text in evs:
        c.append(Case("malformed-evidence", f"gains {flag} {text.strip()[:40]!r}", ["gains", "M1", flag, name], {name: text},
                      needles=(name,), expect="handled" if "# note" in text else "refuse"))
    tm = [(FIELD.replace("[field]", "[field"), "g.toml:1"), (FIELD.replace("width = 6", "width = "), "g.toml:4"),
          (FIELD.replace("width = 6", "width == 6"), "g.toml:4"), (FIELD.replace('name = "corpus"', 'name = "corpus'), "g.toml:2"),
          (FIELD.replace('name = "corpus"', "name = 'a' 'b'"), "g.toml:2"), (FIELD + "\n[field]\n", "g.toml"),
          (FIELD.replace("home = [0, 0]", "home = [0, 0,, 0]"), "g.toml:6"), (FIELD.replace("home = [0, 0]", "home = [0 0]"), "g.toml:6"),
          (FIELD + "\n[field.geo.extra]\nx = 1\n", "g.toml"), (FIELD.replace("[field.geo]", "[field . geo . ]"), "g.toml:8"),
          (FIELD.replace("width = 6", "\"width\" = 6\nwidth = 6"), "g.toml:5"), (FIELD + "\n[model]\npreset = \"M1\"\n[model]\n", "g.toml"),
          (FIELD.replace("alt = 10.0", "alt = 10.0.0"), "g.toml:12"), (FIELD.replace("width = 6", "width = 0b2"), "g.toml:4")]
    for text, needle in tm:
        c.append(Case("malformed-toml", f"field TOML {needle} {rng.randrange(10**6):06d}", ["gains", "g.toml"], {"g.toml": text},
                      needles=(needle,)))
    return c


# --------------------------------------------------------------------------------- kill, writers, simulator
KILL_M = ["mission", "--field", "f.toml", "--budget", "140", "--seed", "3", "--quiet"]


def kill_cases() -> list[hr.Scripted]:
    """Missions killed with SIGKILL at events, times and during the report, then resumed."""
    c: list[hr.Scripted] = []
    for kills in (["events:2"], ["events:4"], ["events:9"], ["events:17"], ["events:28"], ["seconds:2.5"], ["end:0"],
                  ["end:0.03"], ["report:maps.png"], ["report:estimate.tif"], ["events:5", "events:14"],
                  ["events:12", "end:0"], ["end:0.01", "report:quality.png"]):
        for resume_out in ((False, True) if kills == ["events:9"] else (False,)):
            name = f"SIGKILL at {' then '.join(kills)}{' (resume --out o)' if resume_out else ''}, then --resume"
            c.append(hr.Scripted("kill", name, lambda k=kills, r=resume_out: hr.kill_case(KILL_M, k, resume_out=r)))
    return c


def writer_cases() -> list[hr.Scripted]:
    """A second mission into the same --out at several offsets."""
    c: list[hr.Scripted] = []
    a = [*MISSION[:3], "--budget", "60", "--quiet", "--seed", "1"]
    b = [*MISSION[:3], "--budget", "50", "--quiet", "--seed", "2", "--strategy", "random"]
    for offset in ("seconds:0", "seconds:0.7", "seconds:2", "events:3", "events:12", "done"):
        c.append(hr.Scripted("two-writers", f"second writer at {offset}", lambda o=offset: hr.two_writers(a, b, o)))
    return c


def _sim_scripts() -> dict[str, hr.SimScript]:
    from pymavlink import mavutil
    M = mavutil.mavlink
    REF = (M.MAV_RESULT_DENIED, M.MAV_RESULT_FAILED, M.MAV_RESULT_UNSUPPORTED, M.MAV_RESULT_TEMPORARILY_REJECTED)
    nan, inf = math.nan, math.inf

    def refused(command: int, *p: float, airborne: bool = True, as_int: bool = False, frame: int = 6) -> hr.SimScript:
        def go(c: Any, port: int) -> str | None:
            if airborne:
                bad = hr.sim_airborne(c)
                if bad:
                    return bad
            r = hr.sim_cmd(c, command, *p, as_int=as_int, frame=frame)
            return None if r in REF else f"command {command} {p} answered {r}"
        return go

    def target(kind: str, *v: float) -> hr.SimScript:
        def go(c: Any, port: int) -> str | None:
            bad = hr.sim_airborne(c)
            if bad:
                return bad
            import time
            time.sleep(0.5)
            before = hr.sim_position(c)
            if kind == "local":
                c.mav.set_position_target_local_ned_send(0, 1, 1, M.MAV_FRAME_LOCAL_NED, 0x0FF8, *v, 0, 0, 0, 0, 0, 0, 0, 0)
            elif kind == "local-vel":
                c.mav.set_position_target_local_ned_send(0, 1, 1, M.MAV_FRAME_LOCAL_NED, 0x0FC7, 0, 0, 0, *v, 0, 0, 0, 0, 0)
            else:
                lat, lon, alt = v
                c.mav.set_position_target_global_int_send(0, 1, 1, M.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT, 0x0FF8,
                                                          int(max(-2**31, min(2**31 - 1, lat * 1e7))) if math.isfinite(lat) else 0,
                                                          int(max(-2**31, min(2**31 - 1, lon * 1e7))) if math.isfinite(lon) else 0,
                                                          alt, 0, 0, 0, 0, 0, 0, 0, 0)
            time.sleep(1.0)
            after = hr.sim_position(c)
            if before is None or after is None:
                return "no position reports"
            if not all(math.isfinite(x) for x in after):
                return f"position {after}"
            moved = abs(after[2] - before[2]) > 2.0 or abs(after[0] - before[0]) > 1e-4 or abs(after[1] - before[1]) > 1e-4
            return f"flew toward it: {before} -> {after}" if moved else None
        return go

    def crowd(idle: int, beating: int) -> hr.SimScript:
        def go(c: Any, port: int) -> str | None:
            import socket
            import threading
            import time
            socks = []
            for _ in range(idle):
                s = socket.create_connection(("127.0.0.1", port), timeout=2)
                socks.append(s)
            stop = threading.Event()
            clients = [hr.sim_client(port, timeout=5.0) for _ in range(beating)]

            def beat() -> None:
                while not stop.is_set():
                    for k in clients:
                        if k is not None:
                            k.mav.heartbeat_send(6, 8, 0, 0, 0)
                    time.sleep(0.2)
            t = threading.Thread(target=beat, daemon=True)
            t.start()
            t0 = time.monotonic()
            late = hr.sim_client(port, timeout=2.0)
            took = time.monotonic() - t0
            stop.set()
            t.join(2)
            for s in socks:
                s.close()
            for k in clients:
                if k is not None:
                    k.close()
            if late is None:
                return f"with {idle} idle and {beating} beating clients a new one got no heartbeat in 2 s"
            late.close()
            return None if took < 2.0 else f"took {took:.1f} s"
        return go

    def garbage(data: bytes) -> hr.SimScript:
        def go(c: Any, port: int) -> str | None:
            import socket
            s = socket.create_connection(("127.0.0.1", port), timeout=2)
            s.sendall(data)
            s.close()
            return None
        return go

    def param(name: bytes, value: float) -> hr.SimScript:
        def go(c: Any, port: int) -> str | None:
            c.mav.param_set_send(1, 1, name, value, M.MAV_PARAM_TYPE_REAL32)
            m = c.recv_match(type="PARAM_VALUE", blocking=True, timeout=2)
            if m is not None and m.param_id == name.decode() and not math.isfinite(m.param_value):
                return f"{name.decode()} set to {m.param_value}"
            return None
        return go

    s: dict[str, hr.SimScript] = {
        "DO_REPOSITION speed nan lat 1e9 (COMMAND_INT)": refused(M.MAV_CMD_DO_REPOSITION, -1, 0, 0, 0, 1e9, 1.5, 10, as_int=True),
        "DO_REPOSITION alt inf": refused(M.MAV_CMD_DO_REPOSITION, -1, 0, 0, 0, 43.5296, 1.499, inf),
        "DO_REPOSITION lat -91": refused(M.MAV_CMD_DO_REPOSITION, -1, 0, 0, 0, -91, 1.499, 10),
        "DO_REPOSITION 2 degrees away (beyond the fence)": refused(M.MAV_CMD_DO_REPOSITION, -1, 0, 0, 0, 45.53, 1.499, 10),
        "DO_CHANGE_SPEED -inf": refused(M.MAV_CMD_DO_CHANGE_SPEED, 1, -inf, -1),
        "DO_CHANGE_SPEED 1e30": refused(M.MAV_CMD_DO_CHANGE_SPEED, 1, 1e30, -1),
        "DO_CHANGE_SPEED 0": refused(M.MAV_CMD_DO_CHANGE_SPEED, 1, 0, -1),
        "NAV_TAKEOFF inf on the ground": refused(M.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, inf, airborne=False),
        "NAV_TAKEOFF 1e6 m armed": refused(M.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 1e6, airborne=False),
        "ARM_DISARM inf": refused(M.MAV_CMD_COMPONENT_ARM_DISARM, inf, airborne=False),
        "ARM_DISARM force nan while flying": refused(M.MAV_CMD_COMPONENT_ARM_DISARM, 0, nan),
        "DO_SET_MODE custom mode nan": refused(M.MAV_CMD_DO_SET_MODE, 1, nan),
        "DO_SET_MODE custom mode 1e12": refused(M.MAV_CMD_DO_SET_MODE, 1, 1e12),
        "SET_MESSAGE_INTERVAL interval -inf": refused(M.MAV_CMD_SET_MESSAGE_INTERVAL, 33, -inf, airborne=False),
        "SET_MESSAGE_INTERVAL message 1e10": refused(M.MAV_CMD_SET_MESSAGE_INTERVAL, 1e10, 1000, airborne=False),
        "REQUEST_MESSAGE id nan": refused(M.MAV_CMD_REQUEST_MESSAGE, nan, airborne=False),
        "DO_SET_HOME lat nan": refused(M.MAV_CMD_DO_SET_HOME, 0, 0, 0, 0, nan, 1.5, 10, airborne=False),
        "global target alt nan": target("global", 43.5297, 1.4991, nan),
        "global target alt -1e6": target("global", 43.5297, 1.4991, -1e6),
        "global target lon 200": target("global", 43.5297, 200.0, 10),
        "local target x inf": target("local", inf, 0, -10),
        "local target z nan": target("local", 3, 3, nan),
        "local target 1e9 m north": target("local", 1e9, 0, -10),
        "local velocity nan": target("local-vel", nan, 0, 0),
        "local velocity 1e9 m/s": target("local-vel", 1e9, 0, 0),
        "PARAM_SET WPNAV_SPEED nan": param(b"WPNAV_SPEED", nan),
        "PARAM_SET FENCE_RADIUS inf": param(b"FENCE_RADIUS", inf),
        "garbage: 64 KiB of 0xFD": garbage(b"\xfd" * 65536),
        "garbage: a MAVLink2 header claiming 255 bytes then EOF": garbage(b"\xfd\xff\x00\x00\x00\xff\x00\x00\x00\x00"),
        "crowd: 24 idle sockets": crowd(24, 0),
        "crowd: 6 beating clients and 30 idle": crowd(30, 6),
        "crowd: 12 beating clients": crowd(0, 12),
    }
    return s


def sim_cases() -> list[hr.Scripted]:
    """``uavmap sitl`` sent hostile frames and crowds by raw pymavlink clients."""
    return [hr.Scripted("simulator", name, lambda s=script: hr.sim_case(s)) for name, script in _sim_scripts().items()]


CAPS = {"special-in": 36, "special-out": 30, "depth": 22, "encoding": 30, "numbers": 40, "types": 30,
        "environment": 25, "output": 22, "options": 30, "malformed-pddl": 22, "malformed-uai": 10,
        "malformed-evidence": 10, "malformed-toml": 10}
"""How many cases of each kind corpus D draws (with :data:`SEED`) from its generators."""


def cases() -> list[hr.AnyCase]:
    """Corpus D."""
    rng = random.Random(SEED)
    out: list[hr.AnyCase] = []
    every: list[Case] = []
    for part in (special_cases(), depth_cases(), encoding_cases(), number_cases(rng), type_cases(), environment_cases(),
                 output_cases(), option_cases(), malformed_cases(rng)):
        every.extend(part)
    for kind, cap in CAPS.items():
        of_kind = [k for k in every if k.kind == kind]
        keep = set(rng.sample(range(len(of_kind)), min(cap, len(of_kind))))
        out.extend(k for i, k in enumerate(of_kind) if i in keep)
    out.extend(sim_cases())
    out.extend(writer_cases())
    out.extend(kill_cases())
    return out


if __name__ == "__main__":
    sys.exit(hr.main(cases, "hostile corpus D (development)"))
