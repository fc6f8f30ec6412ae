# ruff: noqa: E501 - a table of cases, one a line
"""Hostile corpus J (held out) for issue 24, part two: about 280 cases, written after the fixes of D and H.

The same runner as corpora D and H (``hostile_runner.py``), with generators, pools, file names and a
seed (:data:`SEED`) of its own; no case is one of D's, H's or ``hostile_corpus.py``'s (checked by
:func:`repeats`, run with ``--repeats``). Besides the issue's classes it covers the newest feature:
fields of more than 1000 plots fly the default ``planning`` strategy in windows (a 40 x 40 and a
50 x 50 field, hostile ``[pddl.*]`` tables, ``--problems`` where it cannot write, tiny budgets; every
such mission has a budget of at most 300 m). Written and committed before it was run. Run::

    PYTHONPATH=. python tests/helpers/hostile_corpus_j.py [--only S] [--json OUT.json] [--list] [--repeats]
"""

from __future__ import annotations

import json
import math
import random
import sys
from typing import Any

from tests.helpers import hostile_runner as hr
from tests.helpers.fields import SMALL_FIELD
from tests.helpers.hostile_corpus import (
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

SEED = 60013
ORIENT = str(hr.ROOT / "domain" / "uav-orienteering.pddl")
COVER = str(hr.ROOT / "domain" / "uav-coverage.pddl")
LAND = FIELD.replace('name = "corpus"', 'name = "land-j"')
"""The 30-plot field under J's own name (``land.toml``)."""
WIDE = SMALL_FIELD.format(w=40, h=40).replace('name = "small"', 'name = "wide-j"')
"""A 1600-plot field: flown in windows by the default ``planning``."""
WIDE50 = SMALL_FIELD.format(w=50, h=50).replace('name = "small"', 'name = "wide50-j"')
MODEL = LAND + "\n[model]\nclasses = 3\nunary = [1, 1, 1]\npairwise = [[3, 1, 1], [1, 3, 1], [1, 1, 3]]\n"
CAM = '[camera]\nname = "cj"\n[[camera.level]]\naltitude = 12\nfootprint = [2, 2]\ncorrect = 0.8\n'
NET = "MARKOV\n4\n2 2 2 2\n3\n2 0 1\n2 1 2\n2 2 3\n4\n3 1 1 3\n4\n3 1 1 3\n4\n3 1 1 3\n"

FLY = ["mission", "--field", "land.toml", "--budget", "35", "--quiet"]
RND = [*FLY, "--strategy", "greedy", "--seed", "11"]
WFLY = ["mission", "--field", "wide.toml", "--quiet"]
BENCH = ["benchmark", "--fields", "1", "--budgets", "35", "--quiet", "--workers", "1", "--strategies", "greedy",
         "--no-figures", "--field", "land.toml"]
PLANJ = ["plan", NUMERIC, "prob.pddl", "--timeout", "6"]


def _hand(old: str, new: str) -> str:
    assert old in HAND, old
    return HAND.replace(old, new, 1)


def _sub(old: str, new: str, base: str = LAND) -> str:
    assert old in base, old
    return base.replace(old, new, 1)


def _files(**kw: object) -> dict[str, object]:
    return {"land.toml": LAND, "prob.pddl": HAND, **kw}


def _wide(extra: str = "", base: str = WIDE, **kw: object) -> dict[str, object]:
    return {"wide.toml": base + extra, **kw}


# ------------------------------------------------------------------------------- special files
INPUTS = {  # slot: (argv with {f}, file name)
    "mission --field (greedy)": (["mission", "--field", "{f}", "--budget", "35", "--quiet", "--strategy", "greedy", "--out", "run"], "land.toml"),
    "infer UAI": (["infer", "{f}"], "net.uai"),
    "gains field TOML": (["gains", "{f}"], "land.toml"),
    "infer --evidence": (["infer", "M2", "--evidence", "{f}"], "ob.evid"),
    "gains --soft-evidence": (["gains", "M2", "--soft-evidence", "{f}"], "ob.sevid"),
    "plan problem": (["plan", NUMERIC, "{f}", "--timeout", "6"], "prob.pddl"),
    "plan domain": (["plan", "{f}", "prob.pddl", "--timeout", "6"], "dom.pddl"),
    "mission --resume (with --out)": (["mission", "--resume", "{f}", "--quiet", "--out", "run"], "run.jsonl"),
    "pddl --camera": (["pddl", "land.toml", "--camera", "{f}", "--out", "run"], "cam.toml"),
    "sitl --field": (["sitl", "--port", "0", "--field", "{f}"], "land.toml"),
    "mission --field (windowed)": ([*WFLY[:1], "--field", "{f}", "--budget", "40", "--quiet", "--out", "run"], "wide.toml"),
    "benchmark --domain": ([*BENCH[:-4], "--strategies", "planning", "--field", "land.toml", "--domain", "{f}", "--out", "bench"], "dom.pddl"),
}
SPECIAL_IN: dict[str, object] = {"symlink to /dev/null": symlink("/dev/null"), "symlink to /dev/full": symlink("/dev/full"),
                                 "symlink to /proc/self/mem": symlink("/proc/self/mem"), "symlink to /proc/self/fd/0": symlink("/proc/self/fd/0"),
                                 "symlink to /dev/random": symlink("/dev/random"), "symlink to /proc/self/cwd": symlink("/proc/self/cwd")}

OUTPUTS = {  # slot: (argv with {f}, the path that is special)
    "mission report.html": ([*RND, "--out", "run"], "run/report.html"),
    "mission estimate.tif": ([*RND, "--out", "run"], "run/estimate.tif"),
    "mission summary.json (windowed)": ([*WFLY, "--budget", "30", "--out", "run"], "run/summary.json"),
    "mission --problems (windowed)": ([*WFLY, "--budget", "30", "--out", "run", "--problems", "{f}"], "eps"),
    "pddl problem.pddl in a field's --out": (["pddl", "land.toml", "--out", "run"], "run/problem.pddl"),
    "fields --out": (["fields", "--count", "1", "--sweeps", "2", "--out", "{f}"], "maps.npz"),
    "benchmark --out": ([*BENCH, "--out", "{f}"], "bench"),
    "sitl --record": (["sitl", "--port", "0", "--speedup", "3", "--record", "{f}"], "fly.jsonl"),
    "mission --journal (windowed)": ([*WFLY, "--budget", "30", "--out", "run", "--journal", "{f}"], "run.jsonl"),
}
SPECIAL_OUT: dict[str, object] = {"symlink to /dev/zero": symlink("/dev/zero"), "symlink to /proc/self/mem": symlink("/proc/self/mem"),
                                  "directory holding a file": folder(), "symlink to a directory": symlink("/tmp"),
                                  "symlink to /dev/random": symlink("/dev/random")}


def special_cases() -> list[Case]:
    """Input and output slots given special files of kinds neither D nor H gave them."""
    c: list[Case] = []
    for slot, (argv, name) in INPUTS.items():
        for kind, value in SPECIAL_IN.items():
            files: dict[str, object] = _files(**{name: value})
            c.append(Case("special-in", f"{slot} is a {kind}", [a.replace("{f}", name) for a in argv], files, needles=(name,)))
        c.append(Case("special-in", f"{slot} given with a trailing slash", [a.replace("{f}", name + "/") for a in argv],
                      _files(**{name: LAND if name.endswith(".toml") else HAND}), needles=(name,)))
    for slot, (argv, name) in OUTPUTS.items():
        for kind, value in SPECIAL_OUT.items():
            files = {**_files(), **_wide(), name: value}
            if kind == "directory holding a file":
                files[name + "/keep.txt"] = "keep"
            if kind == "symlink to a directory" and "/" not in name and slot != "benchmark --out":
                continue  # a folder where a folder is due is valid
            # a folder holding a file where a folder is due (benchmark --out, --problems) is valid (corrected
            # after the held-out run: benchmark --out was expected refused)
            folder_due = kind == "directory holding a file" and slot in ("benchmark --out", "mission --problems (windowed)")
            c.append(Case("special-out", f"{slot} is a {kind}", [a.replace("{f}", name) for a in argv], files,
                          needles=(name.split("/")[-1],), expect="handled" if folder_due else "refuse"))
    for argv, needle in (([*WFLY, "--budget", "30", "--out", "run", "--problems", "/proc/self/eps"], "/proc/self/eps"),
                         ([*RND, "--out", "/dev/full/run"], "/dev/full/run"),
                         (["pddl", "land.toml", "--out", "/proc/self/fd/pd"], "/proc/self/fd/pd"),
                         (["fields", "--count", "1", "--out", "/dev/null/maps.npz"], "/dev/null/maps.npz"),
                         ([*BENCH, "--out", "/proc/sys/bench"], "/proc/sys/bench"),
                         ([*WFLY, "--budget", "30", "--out", "/sys/run"], "/sys/run"),
                         ([*RND, "--out", "run", "--journal", "/dev/full/j.jsonl"], "/dev/full/j.jsonl")):
        # under /dev/full the line names /dev/full, the entry at fault, and --journal (corrected after the held-out run)
        c.append(Case("unwritable", f"{argv[0]} writing at {needle}", argv, {**_files(), **_wide()},
                      needles=("/dev/full", "--journal") if needle == "/dev/full/j.jsonl" else (needle,)))
    return c


# ----------------------------------------------------------------------------------------- depth
def depth_cases() -> list[Case]:
    """Depth and size of inputs in shapes neither D nor H used."""
    c: list[Case] = []
    for n in (1_800, 60_000):
        c.append(Case("depth", f"[pddl.facts] plot list {n} deep", ["pddl", "land.toml", "--out", "run"],
                      _files(**{"land.toml": LAND + "\n[pddl.facts]\nno-fly = " + "[" * n + "0" + "]" * n + "\n"}), needles=("land.toml",)))
        c.append(Case("depth", f"windowed [pddl.values] value {n} deep", [*WFLY, "--budget", "40", "--out", "run"],
                      _wide("\n[pddl.values]\nobserve-cost = " + "[" * n + "1" + "]" * n + "\n"), needles=("wide.toml",)))
        c.append(Case("depth", f"camera name inline tables {n} deep", ["pddl", "land.toml", "--camera", "cam.toml", "--out", "run"],
                      _files(**{"cam.toml": CAM.replace('name = "cj"', "name = " + "{n = " * n + '"x"' + "}" * n)}), needles=("cam.toml",)))
    for n in (1_200, 7_500, 80_000):
        c.append(Case("depth", f"goal (forall) {n} deep", PLANJ,
                      _files(**{"prob.pddl": _hand("(:goal (and (covered d)))", "(:goal " + "(forall (?p - plot) " * n + "(covered d)" + ")" * n + ")")}), needles=("prob.pddl",)))
        c.append(Case("depth", f"metric (*) {n} deep", PLANJ,
                      _files(**{"prob.pddl": _hand("(:metric minimize (flown))", "(:metric minimize " + "(* 1 " * n + "(flown)" + ")" * n + ")")}), needles=("prob.pddl",)))
        dom = open(NUMERIC).read()
        c.append(Case("depth", f"domain effect (increase) of (+) {n} deep", ["plan", "dom.pddl", "prob.pddl", "--timeout", "6"],
                      _files(**{"dom.pddl": dom.replace(":effect (and", ":effect (and (increase (flown) " + "(+ 0 " * n + "0" + ")" * n + ")", 1)}),
                      needles=("dom.pddl",)))
    for n in (3_000, 300_000):
        ep = {"event": "observation", "seq": 1, "t": 0.1, "step": 0, "plot": "@@", "cls": 1}
        c.append(Case("depth", f"journal observation plot {n} deep", ["mission", "--resume", "run.jsonl", "--quiet"],
                      _files(**{"run.jsonl": _journal({"field": "land.toml"}) + json.dumps(ep).replace('"@@"', '{"p": ' * n + "0" + "}" * n) + "\n"}),
                      needles=("run.jsonl",)))
    # sizes
    c.append(Case("depth", "an evidence file of 400,000 lines", ["infer", "M1", "--evidence", "ob.evid"],
                  _files(**{"ob.evid": "1 0 1\n" * 400_000}), needles=("ob.evid",), expect="handled"))
    c.append(Case("depth", "a problem of one 3 MB line", PLANJ, _files(**{"prob.pddl": HAND.replace("\n", " ") + " " * 3_000_000}), expect="handled"))
    c.append(Case("depth", "a field mask of 3000 rows of 3000", ["gains", "land.toml"],
                  _files(**{"land.toml": '[field]\nname = "m"\nplot_size = 1.0\nmask = [\n' + ('"' + "#" * 3000 + '",\n') * 3000 + "]\n"}),
                  needles=("land.toml",), expect="handled"))
    c.append(Case("depth", "a journal line of 20 MB", ["mission", "--resume", "run.jsonl", "--quiet"],
                  _files(**{"run.jsonl": _journal({"field": "land.toml"}) + '{"event":"checkpoint","seq":1,"pad":"' + "x" * 20_000_000 + '"}\n'}),
                  needles=("run.jsonl",)))
    c.append(Case("depth", "a windowed [pddl.facts] of 200,000 entries", ["pddl", "wide.toml", "--out", "run"],
                  _wide("\n[pddl.facts]\nno-fly = [" + ", ".join("[1, 1]" for _ in range(200_000)) + "]\n"), needles=("wide.toml",)))
    c.append(Case("depth", "--problems path of 6000 characters", [*WFLY, "--budget", "30", "--out", "run", "--problems", "/".join(["q" * 59] * 100)],
                  _wide(), needles=("--problems",)))
    c.append(Case("depth", "--camera path of 5000 characters", [*RND, "--out", "run", "--camera", "/".join(["c" * 49] * 100) + ".toml"],
                  _files(), needles=("--camera",)))
    c.append(Case("depth", "a --problems name of 256 bytes", [*WFLY, "--budget", "30", "--out", "run", "--problems", "p" * 256], _wide(), needles=("--problems",)))
    c.append(Case("depth", "a domain name of 300 × ß", ["plan", "ß" * 300, "prob.pddl"], _files(), needles=("domain",)))
    c.append(Case("depth", "a UAI of 200,000 variables and no factors", ["gains", "net.uai"],
                  _files(**{"net.uai": "MARKOV\n200000\n" + " ".join(["2"] * 200_000) + "\n0\n"}), needles=("net.uai",), expect="handled"))
    return c


# ------------------------------------------------------------------------------------- encodings
READERS = {  # reader: (argv, file name, a valid text)
    "field TOML with [pddl.facts]": (["pddl", "land.toml", "--out", "run"], "land.toml", LAND + "\n[pddl.facts]\n"),
    "camera TOML": (["pddl", "land.toml", "--camera", "cam.toml", "--out", "run"], "cam.toml", CAM),
    "UAI": (["infer", "net.uai"], "net.uai", NET),
    "evidence": (["infer", "M2", "--evidence", "ob.evid"], "ob.evid", "2 0 1 3 2\n"),
    "soft evidence": (["infer", "M2", "--soft-evidence", "ob.sevid"], "ob.sevid", "5 2 1 1 1\n"),
    "problem": (PLANJ, "prob.pddl", HAND),
    "domain": (["plan", "dom.pddl", "prob.pddl", "--timeout", "6"], "dom.pddl", open(NUMERIC).read()),
    "journal": (["mission", "--resume", "run.jsonl", "--quiet"], "run.jsonl", _journal({"seed": 4, "field": "land.toml"})),
    "windowed field": ([*WFLY, "--budget", "30", "--out", "run"], "wide.toml", WIDE),
}


def encoding_cases() -> list[Case]:
    """Each reader given its text in encodings and with bytes neither D nor H used."""
    c: list[Case] = []
    for reader, (argv, name, text) in READERS.items():
        raw = text.encode()
        nl = raw.index(b"\n") + 1
        variants: list[tuple[str, bytes, str]] = [
            ("UTF-16-LE with its BOM", b"\xff\xfe" + text.encode("utf-16-le"), "refuse"),
            ("a Latin-1 é in its second line", raw[:nl] + b"# caf\xe9\n" + raw[nl:] if reader not in ("UAI", "evidence", "soft evidence", "journal") else raw[:nl] + b"\xe9" + raw[nl:], "refuse"),
            ("a truncated UTF-8 sequence at the end", raw + b"\xe2\x82", "refuse"),
            ("a 5-byte UTF-8 lead byte 0xF8", raw[:nl] + b"\xf8\x88\x80\x80\x80" + raw[nl:], "refuse"),
            ("a BOM in the middle", raw[:nl] + b"\xef\xbb\xbf" + raw[nl:], "handled"),
            ("CRLF line ends", raw.replace(b"\n", b"\r\n"), "handled"),
            ("GB18030 bytes", raw[:nl] + "# 田\n".encode("gb18030") + raw[nl:], "refuse"),
        ]
        for what, data, expect in variants:
            c.append(Case("encoding", f"{reader} with {what}", argv, {**_files(), **_wide(), name: data}, needles=(name,), expect=expect))
    c.append(Case("encoding", "a NEL (U+0085) inside a field name", ["gains", "land.toml", "--json"],
                  _files(**{"land.toml": _sub('name = "land-j"', 'name = "a\u0085b"')}), expect="ok"))
    c.append(Case("encoding", "a windowed field named in Devanagari, as JSON", ["gains", "wide.toml", "--json", "--n", "2"],
                  _wide(base=WIDE.replace('name = "wide-j"', 'name = "खेत"')), expect="ok"))
    c.append(Case("encoding", "a missing journal whose name is an ANSI escape", ["mission", "--resume", "\x1b[31mj.jsonl", "--quiet"], needles=("j.jsonl",)))
    c.append(Case("encoding", "a PDDL object in Cyrillic", PLANJ, _files(**{"prob.pddl": _hand("(:objects a b c d - plot)", "(:objects a b c d поле - plot)")}), expect="ok"))
    c.append(Case("encoding", "a --problems folder name of invalid UTF-8", [*WFLY, "--budget", "30", "--out", "run", "--problems", "e\udcfd/x"],
                  {**_wide(), "e\udcfd": "a file"}, needles=("e",)))
    return c


# --------------------------------------------------------------------------------- option limits
def number_cases() -> list[Case]:
    """Option values at and just beyond their limits, and file values neither D nor H gave."""
    c: list[Case] = []
    opt = [
        ([*RND, "--out", "run", "--plan-time", "86400"], "--plan-time", "handled"), ([*RND, "--out", "run", "--plan-time", "86400.5"], "--plan-time", "refuse"),
        ([*FLY, "--out", "run", "--timeout", "86401"], "--timeout", "refuse"), ([*RND, "--out", "run", "--realtime", "0.0099"], "--realtime", "refuse"),
        ([*RND, "--out", "run", "--realtime", "-0.01"], "--realtime", "refuse"), ([*RND, "--out", "run", "--budget", "5e-324"], "--budget", "refuse"),
        ([*RND, "--out", "run", "--budget", "3.6"], "--budget", "handled"), ([*RND, "--out", "run", "--seed", str(2**32 - 1)], "--seed", "handled"),
        ([*RND, "--out", "run", "--seed", str(2**63)], "--seed", "refuse"), ([*FLY, "--out", "run", "--radius", "1e308"], "--radius", "refuse"),
        ([*FLY, "--out", "run", "--n", "30"], "--n", "handled"), ([*FLY, "--out", "run", "--n", "31"], "--n", "refuse"),
        ([*FLY, "--out", "run", "--threshold", "1"], "--threshold", "handled"), ([*FLY, "--out", "run", "--threshold", "1.0000001"], "--threshold", "refuse"),
        ([*FLY, "--out", "run", "--stop-at", "1"], "--stop-at", "handled"), ([*FLY, "--out", "run", "--stop-at", "1.5"], "--stop-at", "refuse"),
        ([*FLY, "--out", "run", "--obs-cost", "0"], "--obs-cost", "handled"), ([*FLY, "--out", "run", "--replan-every", "1"], "--replan-every", "handled"),
        ([*FLY, "--out", "run", "--wind", "50@0"], "--wind", "handled"), ([*FLY, "--out", "run", "--wind", "1e6@0"], "--wind", "refuse"),
        ([*FLY, "--out", "run", "--wind", "3@360"], "--wind", "handled"), ([*FLY, "--out", "run", "--wind", "3@0:nan"], "--wind", "refuse"),
        ([*FLY, "--out", "run", "--vehicle", "mavlink", "--start-sitl", "--battery-m", "-1"], "--battery-m", "refuse"),
        ([*FLY, "--out", "run", "--vehicle", "mavlink", "--start-sitl", "--speedup", "0"], "--speedup", "refuse"),
        ([*FLY, "--out", "run", "--vehicle", "mavlink", "--start-sitl", "--arm-timeout", "nan"], "--arm-timeout", "refuse"),
        (["fields", "--count", "1", "--sweeps", "0", "--out", "maps.npz"], "--sweeps", "refuse"), (["fields", "--count", "1", "--sweeps", "1", "--out", "maps.npz"], "--sweeps", "handled"),
        (["fields", "--count", "33333334", "--sweeps", "1", "--out", "maps.npz"], "--count", "refuse"),
        (["gains", "M2", "--n", "425"], "--n", "handled"), (["gains", "M2", "--n", "426"], "--n", "refuse"),
        (["gains", "M2", "--radius", "1e308"], "--radius", "refuse"), (["pddl", "land.toml", "--out", "run", "--goals", "30"], "--goals", "handled"),
        (["pddl", "land.toml", "--out", "run", "--goals", "31"], "--goals", "refuse"), (["pddl", "land.toml", "--out", "run", "--budget", "0"], "--budget", "refuse"),
        ([*PLANJ, "--timeout", "86400"], "--timeout", "handled"), ([*PLANJ, "--timeout", "86400.01"], "--timeout", "refuse"),
        ([*BENCH, "--out", "bench", "--fields", "10001"], "--fields", "refuse"), ([*BENCH, "--out", "bench", "--workers", "-1"], "--workers", "refuse"),
        ([*BENCH, "--out", "bench", "--budgets", "0"], "--budgets", "refuse"), (["sitl", "--port", "0", "--speed", "50.000001"], "--speed", "refuse"),
        (["sitl", "--port", "0", "--home", "90.0001,1.5"], "--home", "refuse"), (["sitl", "--port", "0", "--home", "43.5,-180.1"], "--home", "refuse"),
        (["sitl", "--port", "0", "--home", "43.5,1.5,-500.1"], "--home", "refuse"), (["sitl", "--port", "0", "--home", "43.5,1.5,9000.1"], "--home", "refuse"),
        (["sitl", "--port", "0", "--loss", "1.0000001"], "--loss", "refuse"), (["sitl", "--port", "0", "--prearm-seconds", "-0.001"], "--prearm-seconds", "refuse"),
        (["sitl", "--port", "65535.0"], "--port", "refuse"), (["bench", "scale", "--fields", "0x0"], "--fields", "refuse"),
    ]
    for argv, flag, expect in opt:
        c.append(Case("numbers", f"{argv[0]} {flag} {argv[argv.index(flag) + 1]}", argv, _files(), needles=(flag,), expect=expect))
    fv = [("plot_size = 3.0", "plot_size = 1e-300", "plot_size"), ("plot_size = 3.0", "plot_size = 1e300", "plot_size"),
          ("width = 6", "width = 0", "width"), ("heading = 0.0", "heading = 1e300", "heading"), ("lat = 43.5296", "lat = 90.5", "lat"),
          ("alt = 10.0", "alt = -1", "alt"), ("home = [0, 0]", "home = [6, 0]", "home"), ("home = [0, 0]", "home = [0, -1]", "home")]
    for old, new, key in fv:
        c.append(Case("numbers", f"field {new}", ["gains", "land.toml"], _files(**{"land.toml": _sub(old, new)}), needles=("land.toml", key)))
    mv = [('classes = 3', 'classes = 1', "refuse"), ("unary = [1, 1, 1]", "unary = [0, 0, 0]", "refuse"),
          ("pairwise = [[3, 1, 1], [1, 3, 1], [1, 1, 3]]", "pairwise = [[3, 1, 1], [1, 3, 1], [1, 1, -3]]", "refuse"),
          ("classes = 3\nunary = [1, 1, 1]\npairwise = [[3, 1, 1], [1, 3, 1], [1, 1, 3]]", 'preset = "M3"\nzero_bonus = 50', "handled"),
          ("classes = 3\nunary = [1, 1, 1]\npairwise = [[3, 1, 1], [1, 3, 1], [1, 1, 3]]", 'preset = "M3"\nzero_bonus = 50.5', "refuse"),
          ("classes = 3\nunary = [1, 1, 1]\npairwise = [[3, 1, 1], [1, 3, 1], [1, 1, 3]]", 'preset = "M1"\nbeta = -50.01', "refuse")]
    for old, new, expect in mv:
        c.append(Case("numbers", f"model {new.splitlines()[-1]}", ["gains", "land.toml"], _files(**{"land.toml": _sub(old, new, MODEL)}),
                      needles=("land.toml",), expect=expect))
    ev = [("ob.evid", "--evidence", "1 29 2\n", "handled"), ("ob.evid", "--evidence", "1 30 1\n", "refuse"), ("ob.evid", "--evidence", "1 0 2\n", "refuse"),
          ("ob.evid", "--evidence", "0\n", "handled"), ("ob.sevid", "--soft-evidence", "29 1 1 1 1\n", "handled"), ("ob.sevid", "--soft-evidence", "30 1 1 1 1\n", "refuse")]
    for name, flag, text, expect in ev:
        c.append(Case("numbers", f"land.toml {flag} {text.strip()}", ["infer", "land.toml", flag, name], _files(**{name: text}), needles=(name,), expect=expect))
    return c


# -------------------------------------------------------------------------------- wrong types
def type_cases() -> list[Case]:
    """Values of the wrong type in [pddl.*] tables, cameras and journals, other keys than D's and H's."""
    c: list[Case] = []
    pd = [("[pddl.values]\nobserve-cost = \"3\"\n", "observe-cost"), ("[pddl.values]\nobserve-cost = true\n", "observe-cost"),
          ("[pddl.values]\nobserve-cost = [[[0, 0], \"1\"]]\n", "observe-cost"), ("[pddl.values]\nobserve-cost = [[0, 0]]\n", "observe-cost"),
          ("[pddl.facts]\nno-fly = [[true, 0]]\n", "no-fly"), ("[pddl.facts]\nno-fly = [[1.0, 0]]\n", "no-fly"),
          ("[pddl.facts]\nno-fly = {a = [0, 0]}\n", "no-fly"), ("[pddl]\nfacts = 3\n", "facts"), ("[pddl]\nvalues = [1]\n", "values"),
          ("pddl = \"x\"\n", "pddl"), ("[pddl.goals]\nobserved = [[0, 0, 0]]\n", "observed"), ("[[pddl.values]]\nx = 1\n", "values")]
    for extra, key in pd:
        c.append(Case("types", f"mission field {extra.strip().splitlines()[-1][:44]}", [*FLY, "--strategy", "planning", "--out", "run"],
                      _files(**{"land.toml": LAND + "\n" + extra}), needles=("land.toml", key)))
    cam = [("altitude = 12", "altitude = [12]", "altitude"), ("correct = 0.8", "correct = \"high\"", "correct"),
           ("footprint = [2, 2]", "footprint = \"2x2\"", "footprint"), ('name = "cj"', "name = 5", "name"),
           ("[[camera.level]]", "level = 3\n[[camera.levels]]", "level")]
    for old, new, key in cam:
        c.append(Case("types", f"camera {new.splitlines()[0]}", [*FLY, "--camera", "cam.toml", "--strategy", "lawnmower", "--out", "run"],
                      _files(**{"cam.toml": _sub(old, new, CAM)}), needles=("cam.toml", key)))
    jc: list[tuple[dict[str, Any], str]] = [
        ({"replan_every": "2"}, "replan"), ({"domain": 5}, "domain"), ({"energy_threshold": [0.5]}, "energy"),
        ({"budget_m": True}, "budget"), ({"seed": 1e20}, "seed"), ({"threshold": True}, "threshold"), ({"n_goals": 2.5}, "n_goals"),
        ({"movement": ["grid"]}, "movement"), ({"horizon": 5}, "horizon"), ({"radius_m": None}, "radius"),
        ({"use_budget": "yes"}, "use_budget"), ({"planner": 3}, "planner"), ({"strategy": "nosuch"}, "strategy"),
        ({"model": {"preset": "M1"}}, "model"), ({"obs_cost_m": "3.6"}, "obs_cost"), ({"plan_time_s": -1}, "plan_time"),
    ]
    for config, key in jc:
        c.append(Case("types", f"journal config {json.dumps(config)}", ["mission", "--resume", "run.jsonl", "--quiet"],
                      _files(**{"run.jsonl": _journal({"field": "land.toml", **config})}), needles=("run.jsonl", key)))
    start = json.loads(_journal({"field": "land.toml"}))
    for mutate, what in ((lambda s: s.update(t="zero"), "t a string"), (lambda s: s.update(n_goals=-1), "n_goals -1"),
                         (lambda s: s.pop("config"), "no config"), (lambda s: s.update(model=7), "model a number"),
                         (lambda s: s.update(n_plots=10**30), "n_plots 10^30"), (lambda s: s.update(seq=True), "seq true")):
        s = json.loads(json.dumps(start))
        mutate(s)
        c.append(Case("types", f"journal start {what}", ["mission", "--resume", "run.jsonl", "--quiet"],
                      _files(**{"run.jsonl": json.dumps(s) + "\n"}), needles=("run.jsonl",)))
    return c


# ----------------------------------------------------------------------------------- environment
def environment_cases() -> list[Case]:
    """HOME, TMPDIR, locales and odd variables neither D nor H set."""
    c: list[Case] = []
    g = ["gains", "M1", "--n", "2"]
    w = [*RND, "--out", "run"]
    env = [
        ("HOME unset (empty)", {"HOME": ""}, w, "ok"), ("HOME a regular file", {"HOME": "{d}/land.toml"}, w, "ok"),
        ("HOME a missing folder", {"HOME": "{d}/no/such/home"}, ["plan", NUMERIC, "prob.pddl"], "ok"),
        ("HOME under /proc", {"HOME": "/proc/self/nohome"}, w, "ok"), ("TMPDIR a regular file", {"TMPDIR": "{d}/land.toml"}, w, "ok"),
        ("TMPDIR a missing folder", {"TMPDIR": "{d}/no/tmp"}, ["plan", NUMERIC, "prob.pddl"], "ok"),
        ("TMPDIR /proc", {"TMPDIR": "/proc"}, [*WFLY, "--budget", "30", "--out", "run"], "ok"),
        ("TMPDIR /dev/full", {"TMPDIR": "/dev/full"}, ["fields", "--count", "1", "--sweeps", "2", "--out", "maps.npz"], "ok"),
        ("XDG_CACHE_HOME /dev/null", {"XDG_CACHE_HOME": "/dev/null"}, w, "ok"), ("MPLCONFIGDIR /proc/x", {"MPLCONFIGDIR": "/proc/x"}, w, "ok"),
        ("NUMBA_CACHE_DIR a regular file", {"NUMBA_CACHE_DIR": "{d}/land.toml"}, g, "ok"), ("NUMBA_CACHE_DIR /proc", {"NUMBA_CACHE_DIR": "/proc"}, g, "ok"),
        ("LC_ALL=xx_XX.bogus", {"LC_ALL": "xx_XX.bogus"}, w, "ok"), ("LANG=tr_TR.UTF-8", {"LANG": "tr_TR.UTF-8", "LC_ALL": "tr_TR.UTF-8"}, ["plan", NUMERIC, "prob.pddl"], "ok"),
        ("LC_NUMERIC=de_DE.UTF-8", {"LC_NUMERIC": "de_DE.UTF-8"}, ["infer", "M1", "--json"], "ok"),
        ("LC_ALL=C.UTF-8, a Thai field name", {"LC_ALL": "C.UTF-8"}, ["gains", "land.toml"], "ok"),
        ("PYTHONUTF8=1 and LANG=C", {"PYTHONUTF8": "1", "LANG": "C"}, ["gains", "land.toml"], "ok"),
        ("PYTHONOPTIMIZE=2", {"PYTHONOPTIMIZE": "2"}, ["mission", "--help"], "ok"), ("PYTHONOPTIMIZE=2 mission", {"PYTHONOPTIMIZE": "2"}, w, "ok"),
        ("PYTHONOPTIMIZE=2 refusal", {"PYTHONOPTIMIZE": "2"}, ["mission", "--field", "land.toml", "--budget", "-2", "--quiet"], "refuse"),
        ("PYTHONMALLOC=debug", {"PYTHONMALLOC": "debug"}, ["infer", "M1"], "ok"), ("PYTHONFAULTHANDLER=1", {"PYTHONFAULTHANDLER": "1"}, g, "ok"),
        ("PYTHONDEVMODE=1 and a refusal", {"PYTHONDEVMODE": "1"}, ["infer", "nosuch.uai"], "refuse"),
        ("PYTHONDEVMODE=1 mission", {"PYTHONDEVMODE": "1"}, w, "ok"), ("PYTHONWARNINGS=error::DeprecationWarning", {"PYTHONWARNINGS": "error::DeprecationWarning"}, w, "ok"),
        ("PYTHONWARNINGS=error windowed", {"PYTHONWARNINGS": "error"}, [*WFLY, "--budget", "30", "--out", "run"], "ok"),
        ("OMP_NUM_THREADS=0", {"OMP_NUM_THREADS": "0"}, g, "ok"), ("MKL_NUM_THREADS=abc", {"MKL_NUM_THREADS": "abc"}, g, "ok"),
        ("NUMBA_NUM_THREADS=1.5", {"NUMBA_NUM_THREADS": "1.5"}, g, "refuse"), ("NUMBA_NUM_THREADS empty", {"NUMBA_NUM_THREADS": ""}, g, "handled"),
        ("NUMBA_OPT=4", {"NUMBA_OPT": "4"}, g, "refuse"), ("NUMBA_OPT=MAX", {"NUMBA_OPT": "MAX"}, g, "handled"),
        ("NUMBA_DEBUG_CACHE=1", {"NUMBA_DEBUG_CACHE": "1"}, ["gains", "M1", "--json"], "handled"),
        ("UAVMAP_GAIN_THREADS=abc", {"UAVMAP_GAIN_THREADS": "abc"}, g, "handled"), ("UAVMAP_ENGINE=NUMBA", {"UAVMAP_ENGINE": "NUMBA"}, ["infer", "M1"], "handled"),
        ("MPLBACKEND=module://nosuch", {"MPLBACKEND": "module://nosuch"}, w, "ok"), ("TERM=dumb NO_COLOR=1", {"TERM": "dumb", "NO_COLOR": "1"}, ["gains", "M1", "--n", "-2"], "refuse"),
        ("COLUMNS=100000", {"COLUMNS": "100000"}, ["benchmark", "--help"], "ok"), ("PYTHONIOENCODING=latin-1 and a Thai name", {"PYTHONIOENCODING": "latin-1"}, ["gains", "land.toml", "--json"], "handled"),
        ("PYTHONIOENCODING=bogus", {"PYTHONIOENCODING": "bogus"}, ["infer", "M1"], "handled"), ("PWD a lie", {"PWD": "/nonexistent"}, w, "ok"),
        ("USER and LOGNAME empty", {"USER": "", "LOGNAME": ""}, [*WFLY, "--budget", "30", "--out", "run"], "ok"),
    ]
    for name, e, argv, expect in env:
        files: dict[str, object] = {**_files(), **_wide()}
        if "Thai" in name:
            files["land.toml"] = _sub('name = "land-j"', 'name = "ทุ่งนา"')
        needles = tuple(k for k in e if k.startswith(("NUMBA", "UAVMAP")) and expect == "refuse") or (("--budget",) if "--budget" in argv else ("--n",) if "--n" in argv and expect == "refuse" else ())
        c.append(Case("environment", name, argv, files, env=e, expect=expect, needles=needles))
    return c


# ------------------------------------------------------------------------------ output failures
def output_cases() -> list[Case]:
    """Streams and limits on commands neither D nor H tried."""
    c: list[Case] = []
    for argv in (["gains", "land.toml", "--json"], [*WFLY, "--budget", "30", "--json", "--out", "run"], ["pddl", "land.toml", "--out", "run"],
                 ["infer", "net.uai", "--json"], ["fields", "--count", "1", "--sweeps", "2", "--out", "maps.npz"],
                 [*BENCH, "--out", "bench"], ["bench", "scale", "--help"], ["plan", ORIENT, "prob.pddl", "--json"]):
        c.append(Case("output", f"stdout on /dev/full: {' '.join(argv[:3])}", argv, {**_files(), **_wide(), "net.uai": NET}, expect="exit2", stdout="/dev/full"))
    for argv in (["gains", "land.toml", "--n", "0"], [*WFLY, "--budget", "-1"], ["pddl", "nosuch.toml"], ["sitl", "--port", "0", "--speed", "-2"]):
        c.append(Case("output", f"stderr on /dev/full: {' '.join(argv[:4])}", argv, {**_files(), **_wide()}, expect="exit2", stderr="/dev/full"))
    for argv in ([*WFLY, "--budget", "30", "--json", "--out", "run"], ["plan", NUMERIC, "prob.pddl", "--json"], ["infer", "land.toml", "--json"],
                 ["benchmark", "--help"]):
        c.append(Case("output", f"stdout a closed pipe: {' '.join(argv[:3])}", argv, {**_files(), **_wide()}, expect="handled", env={"__STDOUT": "closed"}))
    for argv, size, needle in (([*WFLY, "--budget", "40", "--out", "run", "--problems", "eps"], 40_000, "eps"),
                               ([*WFLY, "--budget", "40", "--out", "run"], 2_000, "run"),
                               ([*RND, "--out", "run"], 1_500, "run"), (["pddl", "wide.toml", "--out", "run"], 50_000, "run"),
                               ([*BENCH, "--out", "bench"], 200, "bench")):
        c.append(Case("output", f"file-size limit {size} B: {' '.join(argv[:3])} {needle}", argv, {**_files(), **_wide()}, expect="fail",
                      needles=(needle,), env={"__FSIZE": str(size)}))
    return c


# -------------------------------------------------------------------- options that do not apply
def option_cases() -> list[Case]:
    """Options that do not apply, repeated, empty or abbreviated, neither D's nor H's."""
    c: list[Case] = []
    ms = [(["--strategy", "greedy", "--problems", "eps"], "--problems", "refuse"), (["--strategy", "lawnmower", "--replan-every", "3"], "--replan-every", "refuse"),
          (["--strategy", "greedy", "--movement", "grid", "--planner", "orienteer"], "--planner", "refuse"),
          (["--strategy", "lawnmower", "--horizon", "paper"], "--horizon", "refuse"), (["--strategy", "greedy", "--use-budget"], "--use-budget", "refuse"),
          (["--vehicle", "kinematic", "--connect", "tcp:127.0.0.1:1"], "--connect", "refuse"), (["--vehicle", "kinematic", "--arm-timeout", "3"], "--arm-timeout", "refuse"),
          (["--strategy", "lawnmower", "--wind-seed", "2", "--wind-met", "2@0"], "--wind-seed", "handled"),
          (["--force", "--strategy", "greedy"], "--force", "handled"), (["--budget", "30", "--budget", "40"], "--budget", "handled"),
          (["--strategy=greedy", "--seed=3"], "--strategy", "handled"), (["--bud", "40", "--strategy", "greedy"], "--bud", "handled"),
          (["--strategy", "greedy", "--", "extra"], "--out", "refuse"), (["--strategy", "planning-sweep", "--planner", "enhsp"], "--planner", "handled")]
    for extra, flag, expect in ms:
        c.append(Case("options", f"mission {' '.join(extra)}", [*FLY, *extra, "--out", "run"], _files(), needles=(flag,), expect=expect))
    empties = [(["mission", "--field", "land.toml", "--quiet", "--out", "run", "--budget", ""], "--budget"), ([*FLY, "--seed", "", "--out", "run"], "--seed"),
               ([*FLY, "--wind", "", "--out", "run"], "--wind"), ([*FLY, "--movement", "", "--out", "run"], "--movement"),
               ([*FLY, "--strategy", "", "--out", "run"], "--strategy"), ([*FLY, "--horizon", "", "--out", "run"], "--horizon"),
               (["pddl", "land.toml", "--camera", "", "--out", "run"], "--camera"), (["pddl", "land.toml", "--domain", "", "--out", "run"], "--domain"),
               (["fields", "--model", "", "--count", "1", "--out", "maps.npz"], "--model"), (["plan", NUMERIC, ""], "PROBLEM"),
               ([*BENCH, "--out", "bench", "--camera", ""], "--camera"), (["sitl", "--port", "0", "--home", ""], "--home"),
               (["infer", ""], "MODEL"), ([*WFLY, "--budget", "30", "--out", "run", "--journal", " "], "--journal")]
    for argv, flag in empties:
        c.append(Case("options", f"empty {flag}: {' '.join(argv[:2])}", argv, {**_files(), **_wide()}, needles=(flag,)))
    others = [(["pddl", "land.toml", "--variant", "orienteering", "--domain", COST, "--out", "run"], "--domain", "refuse"),
              (["plan", NUMERIC, "prob.pddl", "--planner", "symk", "--timeout", "4"], "--planner", "handled"),
              (["gains", "land.toml", "--evidence", "ob.evid", "--n", "2"], "ob.evid", "handled"),
              (["infer", "land.toml", "--soft-evidence", "ob.sevid", "--soft-evidence", "ob.sevid"], "--soft-evidence", "handled"),
              (["benchmark", "--strategies", "greedy", "greedy", "--fields", "1", "--budgets", "35", "--quiet", "--workers", "1", "--no-figures", "--field", "land.toml", "--out", "bench"], "--strategies", "handled"),
              (["benchmark", "--strategies", "nosuch", "--out", "bench"], "--strategies", "refuse"),
              (["sitl", "--port", "0", "--field", "land.toml", "--speedup", "0"], "--speedup", "refuse")]
    for argv, flag, expect in others:
        c.append(Case("options", " ".join(argv[:6]), argv, _files(**{"ob.evid": "1 2 1\n", "ob.sevid": "2 1 1 1 3\n"}), needles=(flag,), expect=expect))
    return c


# ------------------------------------------------------------------------------------- malformed
def malformed_cases() -> list[Case]:  # noqa: C901 - tables of mutations
    """Malformed field TOML, PDDL, UAI, evidence and journals: mutations neither D nor H made."""
    c: list[Case] = []
    pd = [("(:objects a b c d - plot)", "(:objects a b c d - plot e)"), ("(:init", "(:init (not (at b))"), ("(at a)", "(at A)"),
          ("(near a a)", "(near a a a)"), ("(= (flown) 0)", "(= (flown) -0)"), ("(= (flown) 0)", "(= (flown) 1e400)"),
          ("(= (budget) 100)", "(= (budget) -100)"), ("(= (budget) 100)", "(= (budget) 100) (= (budget) 200)"),
          ("(:goal (and (covered d)))", "(:goal (or))"), ("(:goal (and (covered d)))", "(:goal (and (covered d) (at)))"),
          ("(:goal (and (covered d)))", "(:goal (and (= (flown) (flown))))"), ("(:metric minimize (flown))", "(:metric maximize (observe-cost))"),
          ("(:metric minimize (flown))", "(:metric minimize (total-time))"), ("(:domain uav-mapping)", "(:domain other-domain)"),
          ("(define (problem hand-written)", "(define (problem hand-written) (define"), ("(= (dist a b) 3)", "(= (dist a b) 3/4)"),
          ("(= (dist a b) 3)", "(= (dist a b) -inf)"), ("(link c d)", "(link c d) (:init (at b))"), ("(:objects a b c d - plot)", "(:objects)"),
          ("(:goal (and (covered d)))", "(:goal (and (covered d))) (:goal (and (covered c)))"), ("(at a)", "(at a) ; comment (at b)\n"),
          ("(:objects a b c d - plot)", "(:objects a b c d - plot)\n  (:constants e - plot)")]
    for old, new in pd:
        expect = "handled" if new in ("(= (flown) -0)", "(at a) ; comment (at b)\n", "(:metric maximize (observe-cost))", "(:goal (and (= (flown) (flown))))", "(:goal (or))",
                                      # corrected after the held-out run: PDDL names are case-insensitive, PDDL 1.2 init
                                      # takes literals, a negative budget is a well-formed unsolvable problem
                                      "(at A)", "(:init (not (at b))", "(= (budget) -100)") else "refuse"
        c.append(Case("malformed-pddl", f"problem {new.strip()[:52]}", PLANJ, _files(**{"prob.pddl": _hand(old, new)}), needles=("prob.pddl",), expect=expect))
    dom = open(NUMERIC).read()
    dm = [("(:predicates", "(:predicates (at ?p - plot)"), ("(:functions", "(:functions (flown) (flown)"), ("(:action", "(:action observe)\n(:action"),
          (":effect (and", ":effect (and (assign (nosuch) 1)"), (":parameters (?p - plot)", ":parameters (?p - plot ?p - plot)"),
          ("(define (domain", "(define (domain uav-mapping) (:requirements :typing)) (define (domain"), (":precondition (and", ":precondition (or")]
    for old, new in dm:
        if old in dom:
            c.append(Case("malformed-pddl", f"domain {new[:52]}", ["plan", "dom.pddl", "prob.pddl", "--timeout", "6"],
                          _files(**{"dom.pddl": dom.replace(old, new, 1)}), needles=("dom.pddl",), expect="handled" if ":precondition (or" in new else "refuse"))
    ua = ["MARKOV\n4\n2 2 2 2\n1\n2 0 1\n4\n1 1 1\n", "MARKOV\n4\n2 2 2 2\n1\n2 0 4\n4\n1 1 1 1\n", "MARKOV\n4\n2 2 2 2\n1\n2 0 1\n4\n1 1 1 1 1\n",
          "BAYES\n4\n2 2 2 2\n0\n", "MARKOV\n4\n2 2 2 2\n1\n2 0 1\n4\n1e-400 1 1 1\n", "MARKOV\n4\n2 2 2 2\n1\n2 0 1\n4\n1 1 1 -0\n",
          "MARKOV\n4\n2 2 2 2\n1\n2 0 1\n\n", "MARKOV\n4\n2 2 2 2\n1\n2 0 -1\n4\n1 1 1 1\n", "MARKOV\n4\n2 2 2 2\n1\n2 0 1\n4\n1 1 1 1 # c\n",
          "MARKOV\n4\n2 2 2 2\n2\n2 0 1\n2 0 1\n4\n1 1 1 1\n4\n1 1 1 1\n", "MARKOV\n4\n0 2 2 2\n0\n", "MARKOV\n4\n2 2 2 2\n1\n1 0\n2\n1 1\n2\n1 1\n"]
    for text in ua:
        expect = "handled" if text.startswith("MARKOV\n4\n2 2 2 2\n2\n2 0 1\n2 0 1") or "1 1 1 -0" in text or "1e-400" in text else "refuse"
        c.append(Case("malformed-uai", f"UAI {text.replace(chr(10), ' ')[:52]}", ["infer", "net.uai"], _files(**{"net.uai": text}), needles=("net.uai",), expect=expect))
    evs = [("ob.evid", "--evidence", "2 0 1\n"), ("ob.evid", "--evidence", "1 0 1 1\n"), ("ob.evid", "--evidence", "-1 0 1\n"),
           ("ob.evid", "--evidence", "1 0 01\n"), ("ob.evid", "--evidence", "1 0 1 # c\n"), ("ob.evid", "--evidence", "1, 0, 1\n"),
           ("ob.evid", "--evidence", "1 0 ١\n"), ("ob.sevid", "--soft-evidence", "0 1 1 1 1 extra\n"), ("ob.sevid", "--soft-evidence", "0 1 1 1 -inf\n"),
           ("ob.sevid", "--soft-evidence", "0 1 1 1 1\n0 1 1 1 1\n"), ("ob.sevid", "--soft-evidence", "0 1 1 1 ½\n"), ("ob.sevid", "--soft-evidence", "0x0 1 1 1 1\n")]
    for name, flag, text in evs:
        c.append(Case("malformed-evidence", f"infer {flag} {text.strip()[:40]!r}", ["infer", "M1", flag, name], _files(**{name: text}), needles=(name,),
                      expect="handled" if text in ("1 0 01\n", "0 1 1 1 1\n0 1 1 1 1\n") else "refuse"))
    tm = [(LAND.replace("[field.geo]", "[field.geo]\n[field.geo]"), "land.toml:9"), (LAND.replace("plot_size = 3.0", "plot_size = 3.0 # ok\nplot_size = 3"), "land.toml:4"),
          (LAND.replace("width = 6", "width = 6 6"), "land.toml:4"), (LAND.replace('name = "land-j"', "name = \"\"\"land"), "land.toml"),
          (LAND.replace('name = "land-j"', 'name = "land\\q"'), "land.toml:2"), (LAND.replace("home = [0, 0]", "home = [0, 0"), "land.toml"),
          (LAND.replace("[field]", "[field]\n[field.geo.x]\ny = 1"), "land.toml"), (LAND.replace("lat = 43.5296", "lat = 43,5296"), "land.toml:9"),
          (LAND.replace("width = 6", "width = 6_"), "land.toml:4"), (LAND.replace("alt = 10.0", "alt = .5"), "land.toml:12"),
          (LAND + "\n[pddl.facts]\nno-fly = [[0, 0]]\n[pddl.facts]\n", "land.toml"), (LAND + "\n[pddl]\nfacts.no-fly = [[0, 0]]\n[pddl.facts]\nx = 1\n", "land.toml"),
          (LAND + "\n[pddl.bogus]\nx = 1\n", "land.toml"), (LAND + "\n[pddl.values]\nobserve-cost = nan\n", "land.toml")]
    for text, needle in tm:
        diff = [ln for ln in text.splitlines() if ln not in LAND.splitlines()]
        c.append(Case("malformed-toml", f"field TOML → {needle}: {(diff[-1] if diff else '')[:36]}", [*FLY, "--strategy", "planning", "--out", "run"],
                      _files(**{"land.toml": text}), needles=(needle,)))
    start = _journal({"field": "land.toml", "seed": 8})
    obs = json.dumps({"event": "observation", "seq": 1, "t": 0.2, "step": 0, "plot": 0, "cls": 1, "expected": 1, "eps": 1.0, "energy_m": 3.6,
                      "distance_m": 0.0, "x": 1.5, "y": 1.5}) + "\n"
    js = [("two start events", start + start), ("an end event only", '{"event":"end","seq":0,"t":0.0}\n'), ("a JSON array line", start + "[1, 2]\n"),
          ("a truncated last line", start + obs[:40]), ("seq going backwards", start + obs.replace('"seq": 1', '"seq": 0')),
          ("an observation of plot 10^6", start + obs.replace('"plot": 0', '"plot": 1000000')), ("an observation of class 7", start + obs.replace('"cls": 1', '"cls": 7')),
          ("an observation of plot -1", start + obs.replace('"plot": 0', '"plot": -1')), ("NUL bytes after the start", start + "\x00" * 64 + "\n"),
          ("a blank line then an observation", start + "\n" + obs), ("an unknown event", start + '{"event":"teleport","seq":1,"t":0.1}\n'),
          ("energy_m nan", start + obs.replace('"energy_m": 3.6', '"energy_m": NaN')), ("the start line only, CRLF", start.replace("\n", "\r\n")),
          ("a start of another field's size", start.replace('"n_plots": 30', '"n_plots": 1600')), ("the whole journal twice", (start + obs) * 2)]
    for what, text in js:
        expect = "handled" if what in ("a truncated last line", "a blank line then an observation", "the start line only, CRLF") else "refuse"
        c.append(Case("malformed-journal", f"journal with {what}", ["mission", "--resume", "run.jsonl", "--quiet"], _files(**{"run.jsonl": text}),
                      needles=("run.jsonl",), expect=expect))
    return c


# --------------------------------------------------------------------------------- windowed fields
def window_cases() -> list[Case]:
    """Fields of more than 1000 plots (the default planning flies them in windows), budgets <= 300 m."""
    c: list[Case] = []
    hostile = [("[pddl.goals]\nobserved = [[3, 3]]\n", ("wide.toml", "pddl.goals"), "refuse"),
               ("[pddl.facts]\nno-fly = [[40, 0]]\n", ("wide.toml", "no-fly"), "refuse"),
               ("[pddl.facts]\nnosuch-predicate = [[1, 1]]\n", ("wide.toml", "nosuch-predicate"), "refuse"),
               ("[pddl.values]\nobserve-cost = [[[0, 0], 2.0], [[39, 40], 1.0]]\n", ("wide.toml", "observe-cost"), "refuse"),
               ("[pddl.values]\nobserve-cost = 1e308\n", ("wide.toml",), "handled"),
               ("[pddl.values]\nobserve-cost = -0.0\n", ("wide.toml",), "handled"),
               ("[pddl.values]\nobserve-cost = -1\n", ("wide.toml", "observe-cost"), "refuse"),
               ("[pddl.values]\nnosuch-function = 2\n", ("wide.toml", "nosuch-function"), "refuse"),
               ("[pddl.values]\nbudget = 1e9\n", ("wide.toml",), "handled"),
               ("[pddl.values]\nflown = 250\n", ("wide.toml",), "handled"),
               ("[pddl.values]\nobserve-cost = [" + ", ".join(f"[[{i % 40}, {i // 40}], 1.5]" for i in range(1600)) + "]\n", ("wide.toml",), "handled"),
               ("[pddl.bogus]\nx = 1\n", ("wide.toml", "bogus"), "refuse"),
               ("[pddl]\nfacts = {}\ngoals = {}\nvalues = {}\nextra = 1\n", ("wide.toml", "extra"), "refuse"),
               ("[pddl.goals]\n", ("wide.toml",), "handled")]
    for extra, needles, expect in hostile:
        c.append(Case("windows", f"40x40 {extra.strip().replace(chr(10), ' ')[:56]}", [*WFLY, "--budget", "60", "--out", "run"], _wide("\n" + extra),
                      needles=needles, expect=expect))
    c.append(Case("windows", "50x50 [pddl.goals] with no plots", [*WFLY, "--budget", "50", "--out", "run"], _wide("\n[pddl.goals]\nobserved = []\n", base=WIDE50),
                  expect="handled"))
    c.append(Case("windows", "50x50 [pddl.facts] nested plot pairs on the edge", ["pddl", "wide.toml", "--out", "run"],
                  _wide("\n[pddl.facts]\nno-fly = [[[49, 49], [0, 50]]]\n", base=WIDE50), needles=("wide.toml", "no-fly")))
    # 3.6 m affords exactly the home plot's observation (corrected after the held-out run)
    for budget, expect in (("1", "refuse"), ("3.6", "handled"), ("7.3", "handled"), ("0.5", "refuse"), ("300", "handled")):
        c.append(Case("windows", f"40x40 budget {budget}", [*WFLY, "--budget", budget, "--out", "run"], _wide(), needles=("--budget",), expect=expect))
    c.append(Case("windows", "50x50 budget 20 grid movement", [*WFLY, "--budget", "20", "--movement", "grid", "--out", "run"], _wide(base=WIDE50), expect="handled"))
    for name, value in (("a FIFO", FIFO), ("a symlink to /dev/full", symlink("/dev/full")), ("a regular file", "keep"),
                        ("a symlink to a FIFO", symlink("pj")), ("a dangling symlink", symlink("gone/eps"))):
        files = _wide(eps=value)
        if "to a FIFO" in name:
            files["pj"] = FIFO
        c.append(Case("windows", f"40x40 --problems into {name}", [*WFLY, "--budget", "40", "--out", "run", "--problems", "eps"], files,
                      needles=("eps",), expect="handled" if "dangling" in name else "refuse"))
    c.append(Case("windows", "40x40 --problems into the --out folder itself", [*WFLY, "--budget", "30", "--out", "run", "--problems", "run"], _wide(), expect="handled"))
    c.append(Case("windows", "40x40 --problems into a folder holding a FIFO p0.pddl", [*WFLY, "--budget", "30", "--out", "run", "--problems", "eps"],
                  _wide(**{"eps/problem-000.pddl": FIFO, "eps/problem-0.pddl": FIFO, "eps/episode-1.pddl": FIFO}), expect="handled"))
    for extra, flag, expect in ((["--planner", "fast-downward"], "--planner", "refuse"), (["--planner", "lapkt-siw"], "--planner", "refuse"),
                                (["--planner", "nosuch"], "--planner", "refuse"), (["--n", "1601"], "--n", "refuse"), (["--domain", ORIENT], "--domain", "handled"),
                                (["--domain", COVER, "--replan-every", "1"], "--replan-every", "handled"), (["--timeout", "0.001"], "--timeout", "handled"),
                                (["--strategy", "planning-choice", "--timeout", "2"], "--timeout", "handled"), (["--camera", "rgb"], "--camera", "handled")):
        c.append(Case("windows", f"40x40 {' '.join(a.rsplit('/', 1)[-1] for a in extra)}", [*WFLY, "--budget", "40", *extra, "--out", "run"], _wide(),
                      needles=(flag,), expect=expect))
    c.append(Case("windows", "50x50 pddl --goals 2501", ["pddl", "wide.toml", "--goals", "2501", "--out", "run"], _wide(base=WIDE50), needles=("--goals",)))
    c.append(Case("windows", "40x40 resume a journal of a 41x40 field", ["mission", "--resume", "run.jsonl", "--quiet"],
                  _wide(**{"run.jsonl": _journal({"field": "wide.toml", "budget_m": 40.0}).replace('"n_plots": 30', '"n_plots": 1640')}), needles=("run.jsonl",)))
    c.append(Case("windows", "40x40 benchmark of planning", ["benchmark", "--fields", "1", "--budgets", "30", "--quiet", "--workers", "1", "--strategies", "planning",
                                                              "--no-figures", "--field", "wide.toml", "--out", "bench"], _wide(), expect="handled"))
    return c


# --------------------------------------------------------------------------------- kill, writers, simulator
KILL_J = ["mission", "--field", "f.toml", "--budget", "95", "--seed", "9", "--strategy", "planning-tour", "--quiet"]
KILL_W = ["mission", "--field", "f.toml", "--budget", "45", "--seed", "2", "--quiet"]
"""The windowed kill mission runs on ``f.toml`` replaced by the 40 x 40 field (``hr.kill_case``'s field text)."""


def kill_cases() -> list[hr.Scripted]:
    """Kill points and missions neither D nor H used (one on a windowed field)."""
    c: list[hr.Scripted] = []
    for kills, resume_out in ((["events:2"], True), (["events:13"], False), (["end:0.02"], False),
                              (["report:summary.json"], True), (["events:4", "report:maps.png"], False)):
        name = f"planning-tour: SIGKILL at {' then '.join(kills)}{' (resume --out o)' if resume_out else ''}, then --resume"
        c.append(hr.Scripted("kill", name, lambda k=kills, r=resume_out: hr.kill_case(KILL_J, k, resume_out=r)))
    for kills in (["events:3"], ["end:0"]):
        c.append(hr.Scripted("kill", f"40x40 windowed: SIGKILL at {kills[0]}, then --resume",
                             lambda k=kills: hr.kill_case(KILL_W, k, field_text=WIDE)))
    return c


def writer_cases() -> list[hr.Scripted]:
    """Pairs of writers and offsets neither D nor H used."""
    c: list[hr.Scripted] = []
    a = ["mission", "--field", "f.toml", "--budget", "50", "--quiet", "--seed", "8", "--strategy", "greedy"]
    b = ["mission", "--field", "f.toml", "--budget", "40", "--quiet", "--seed", "9", "--strategy", "lawnmower"]
    for first, second, offset in ((a, b, "seconds:0.05"), (b, a, "seconds:0.5"), (a, b, "events:2"), (a, a, "done")):
        c.append(hr.Scripted("two-writers", f"{first[-1]} then {second[-1]} at {offset}", lambda f=first, s=second, o=offset: hr.two_writers(f, s, o)))
    return c


def _sim_scripts() -> dict[str, hr.SimScript]:
    from pymavlink import mavutil
    M = mavutil.mavlink
    REF = (M.MAV_RESULT_DENIED, M.MAV_RESULT_FAILED, M.MAV_RESULT_UNSUPPORTED, M.MAV_RESULT_TEMPORARILY_REJECTED)
    nan, inf = math.nan, math.inf

    def refused(command: int, *p: float, airborne: bool = True, as_int: bool = False, frame: int = 6) -> hr.SimScript:
        def go(c: Any, port: int) -> str | None:
            if airborne:
                bad = hr.sim_airborne(c, alt=7.0)
                if bad:
                    return bad
            r = hr.sim_cmd(c, command, *p, as_int=as_int, frame=frame)
            return None if r in REF else f"command {command} {p} answered {r}"
        return go

    def crowd(idle: int, beating: int) -> hr.SimScript:
        def go(c: Any, port: int) -> str | None:
            import socket
            import time
            socks = [socket.create_connection(("127.0.0.1", port), timeout=2) for _ in range(idle)]
            clients = [hr.sim_client(port, timeout=5.0) for _ in range(beating)]
            for k in clients:
                if k is not None:
                    k.mav.heartbeat_send(6, 8, 0, 0, 0)
            t0 = time.monotonic()
            late = hr.sim_client(port, timeout=2.0)
            took = time.monotonic() - t0
            for s in socks:
                s.close()
            for k in clients:
                if k is not None:
                    k.close()
            if late is None:
                return f"with {idle} idle and {beating} talking clients a new one got no heartbeat in 2 s"
            late.close()
            return None if took < 2.0 else f"took {took:.1f} s"
        return go

    def half_frame(c: Any, port: int) -> str | None:
        import socket
        s = socket.create_connection(("127.0.0.1", port), timeout=2)
        s.sendall(b"\xfd\xff\x00\x00\x00\x01\x01\x4c\x00\x00")  # a MAVLink2 header announcing 255 bytes, then silence
        late = hr.sim_client(port, timeout=2.0)
        s.close()
        if late is None:
            return "a half frame on another connection kept a new client out"
        late.close()
        return None

    s: dict[str, hr.SimScript] = {
        "DO_REPOSITION lat -90.0000001": refused(M.MAV_CMD_DO_REPOSITION, -1, 0, 0, 0, -90.0000001, 1.499, 8),
        "DO_REPOSITION lon 180.5 as COMMAND_INT": refused(M.MAV_CMD_DO_REPOSITION, -1, 0, 0, 0, 43.5297, 180.5, 8, as_int=True),
        "DO_REPOSITION 60 km away": refused(M.MAV_CMD_DO_REPOSITION, -1, 0, 0, 0, 44.07, 1.499, 8),
        "DO_CHANGE_SPEED 50.01": refused(M.MAV_CMD_DO_CHANGE_SPEED, 1, 50.01, -1),
        "NAV_TAKEOFF alt inf on the ground": refused(M.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, inf, airborne=False),
        "ARM_DISARM nan force 21196": refused(M.MAV_CMD_COMPONENT_ARM_DISARM, nan, 21196, airborne=False),
        "crowd: 40 idle and 12 talking": crowd(40, 12),
        "a half MAVLink2 frame then silence": half_frame,
    }
    return s


def sim_cases() -> list[hr.Scripted]:
    """``uavmap sitl`` sent frames and crowds neither D nor H sent."""
    return [hr.Scripted("simulator", name, lambda s=script: hr.sim_case(s, ("--speedup", "12", "--prearm-seconds", "0.4")))
            for name, script in _sim_scripts().items()]


CAPS = {"special-in": 24, "special-out": 20, "unwritable": 6, "depth": 14, "encoding": 22, "numbers": 26, "types": 20,
        "environment": 20, "output": 12, "options": 18, "malformed-pddl": 14, "malformed-uai": 6, "malformed-evidence": 6,
        "malformed-toml": 8, "malformed-journal": 9, "windows": 26}
"""How many cases of each kind corpus J draws (with :data:`SEED`) from its generators."""


def _every() -> list[Case]:
    every: list[Case] = []
    for part in (special_cases(), depth_cases(), encoding_cases(), number_cases(), type_cases(), environment_cases(),
                 output_cases(), option_cases(), malformed_cases(), window_cases()):
        every.extend(part)
    return every


def cases() -> list[hr.AnyCase]:
    """Corpus J."""
    rng = random.Random(SEED)
    every = _every()
    out: list[hr.AnyCase] = []
    for kind, cap in CAPS.items():
        of_kind = [k for k in every if k.kind == kind]
        keep = set(rng.sample(range(len(of_kind)), min(cap, len(of_kind))))
        out.extend(k for i, k in enumerate(of_kind) if i in keep)
    out.extend(sim_cases())
    out.extend(writer_cases())
    out.extend(kill_cases())
    return out


def _key(case: hr.AnyCase) -> tuple[Any, ...]:
    if isinstance(case, hr.Scripted):
        return ("scripted", case.kind, case.name)
    files = tuple(sorted((k, v if isinstance(v, (str, bytes, tuple)) else repr(type(v))) for k, v in case.files.items()))
    return (tuple(case.argv), files, tuple(sorted(case.env.items())), case.stdout, case.stderr)


def repeats() -> list[str]:
    """J's cases that repeat a case of corpus D, H or ``hostile_corpus.py`` (argv, files, environment and
    streams alike; scripted cases by kind and name), or one of J's own."""
    from tests.helpers import hostile_corpus, hostile_corpus_d, hostile_corpus_h
    old: dict[tuple[Any, ...], str] = {}
    for label, mod_cases in (("old", hostile_corpus.cases), ("D", hostile_corpus_d.cases), ("H", hostile_corpus_h.cases)):
        for k in mod_cases():
            old.setdefault(_key(k), f"{label}: {k.name}")
    out: list[str] = []
    seen: set[tuple[Any, ...]] = set()
    for k in cases():
        key = _key(k)
        if key in old:
            out.append(f"{k.name} repeats {old[key]}")
        if key in seen:
            out.append(f"{k.name} is in J twice")
        seen.add(key)
    return out


if __name__ == "__main__":
    if "--repeats" in sys.argv:
        found = repeats()
        print("\n".join(found) or f"no repeats: {len(cases())} cases of J against corpora D, H and hostile_corpus.py")
        sys.exit(1 if found else 0)
    sys.exit(hr.main(cases, "hostile corpus J (held out)"))
