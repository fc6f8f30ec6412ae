"""Malformed input on every command: one line naming the file (and line or key), exit 2, nothing changed.

Property-based (hypothesis): each test starts from a valid file or command line and applies a mutation
that makes it wrong by construction (an unknown key, a value out of range, a deleted line, a byte that
is not UTF-8, ...). Every command runs in this process through :func:`uavmap.cli.main`, so the whole
suite takes about a minute. CI runs the ``ci`` profile (fixed examples, see conftest.py); a soak run is
``pytest --hypothesis-profile soak tests/cli/test_fuzz.py``.
"""

from __future__ import annotations

import json
import math
import re
import shutil
import tempfile
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import pytest
from helpers import ROOT
from helpers.cli import assert_refused, run
from hypothesis import given
from hypothesis import strategies as st

from uavmap.field import FIELD_KEYS, GEO_KEYS, Field
from uavmap.mrf import m1
from uavmap.readwrite import write_uai


@contextmanager
def scratch() -> Iterator[Path]:
    """A fresh folder per example (pytest's tmp_path is one folder per test, shared by examples)."""
    d = Path(tempfile.mkdtemp(prefix="uavmap-fuzz-"))
    try:
        yield d
    finally:
        shutil.rmtree(d, ignore_errors=True)


def toml_value(v: Any) -> str:
    """A TOML literal (floats keep nan/inf, strings are JSON-escaped: TOML basic strings agree)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return "nan" if math.isnan(v) else ("inf" if v == math.inf else "-inf" if v == -math.inf else repr(v))
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    return str(v)


def toml_text(tables: dict[str, dict[str, Any]]) -> str:
    """Tables in order, each key on its own line."""
    out: list[str] = []
    for name, body in tables.items():
        out.append(f"[{name}]")
        out += [f"{k} = {toml_value(v)}" for k, v in body.items()]
        out.append("")
    return "\n".join(out)


def line_of(text: str, prefix: str) -> int:
    """1-based line of the first line starting with ``prefix``."""
    return next(n for n, line in enumerate(text.splitlines(), 1) if line.startswith(prefix))


FIELD = {"name": "f", "plot_size": 3.0, "width": 4, "height": 3, "home": [0, 0]}
GEO = {"lat": 43.5, "lon": 1.5, "heading": 0.0, "alt": 10.0}

garbage = st.from_regex(r"[a-z@#%]{1,6}", fullmatch=True).filter(lambda s: not _is_float(s))
not_finite = st.sampled_from([math.nan, math.inf, -math.inf])


def _is_float(s: str) -> bool:
    try:
        float(s)
        return True
    except ValueError:
        return False


def key_name(known: tuple[str, ...]) -> st.SearchStrategy[str]:
    return st.from_regex(r"[a-z][a-z_]{1,8}", fullmatch=True).filter(lambda k: k not in known)


# ------------------------------------------------------------------------------------ field TOML
def _bad_field(draw: Callable[..., Any]) -> tuple[dict[str, dict[str, Any]], str]:
    """A field TOML made wrong in one place, and the key the error must name."""
    field = dict(FIELD)
    geo = dict(GEO)
    kind = draw(st.sampled_from(["unknown", "plot_size", "size", "huge", "mask", "polygon", "geo",
                                 "geo_unknown", "home"]))
    key = ""
    if kind == "unknown":
        key = draw(key_name(FIELD_KEYS))
        field[key] = draw(st.integers(0, 9))
    elif kind == "plot_size":
        key = "plot_size"
        field[key] = draw(st.one_of(st.floats(max_value=0.0099, allow_nan=False),
                                    st.floats(min_value=10_000.5, allow_nan=False), not_finite,
                                    garbage, st.booleans()))
    elif kind == "size":
        key = draw(st.sampled_from(["width", "height"]))
        field[key] = draw(st.one_of(st.integers(max_value=0), garbage, st.booleans(),
                                    st.floats(allow_nan=False).filter(lambda v: v != int(v) if
                                                                      math.isfinite(v) else True)))
    elif kind == "huge":
        key = "width"
        field["width"] = field["height"] = draw(st.integers(10**5, 10**8))
    elif kind == "mask":
        key = "mask"
        del field["width"], field["height"]
        field["mask"] = draw(st.one_of(
            st.just([]), st.integers(), garbage,
            st.lists(st.from_regex(r"[#.]{0,3}[a-z0-9 x@][#.]{0,3}", fullmatch=True), min_size=1, max_size=3),
            st.lists(st.sampled_from(["#", "##", "###"]), min_size=2, max_size=4).filter(
                lambda rows: len({len(r) for r in rows}) > 1),
            st.lists(st.just("...."), min_size=1, max_size=3)))
    elif kind == "polygon":
        key = "polygon"
        del field["width"], field["height"]
        a = draw(st.floats(3.0, 100.0))
        field["polygon"] = draw(st.sampled_from([
            [[0.0, 0.0], [a, a], [a, 0.0], [0.0, a]],  # a bow tie: crosses itself
            [[0.0, 0.0], [a, "a"], [a, 0.0]],
            [[0.0, 0.0], [a, math.nan], [a, a]],
            [[0.0, 0.0], [a, 0.0, 1.0], [a, a]],
            [[0.0, 0.0], [a, 0.0]],
            42,
        ]))
    elif kind == "geo":
        key = draw(st.sampled_from(["lat", "lon", "heading", "alt"]))
        bad = {"lat": st.one_of(st.floats(90.01, 1e300), st.floats(-1e300, -90.01), not_finite),
               "lon": st.one_of(st.floats(180.01, 1e300), st.floats(-1e300, -180.01), not_finite),
               "heading": st.one_of(not_finite, st.floats(360.5, 1e300)),
               "alt": st.one_of(st.floats(-1e300, 0.0), not_finite, garbage)}[key]
        geo[key] = draw(bad)
    elif kind == "geo_unknown":
        key = draw(key_name(GEO_KEYS))
        geo[key] = 1.0
    else:
        key = "home"
        field["home"] = draw(st.one_of(st.tuples(st.integers(4, 10**6), st.integers(0, 2)).map(list),
                                       st.tuples(st.integers(), st.integers(max_value=-1)).map(list),
                                       garbage, st.just([0])))
    table = "field.geo" if kind.startswith("geo") else "field"
    return {"field": field, "field.geo": geo}, f"{table}.{key}"


@st.composite
def bad_field(draw: Callable[..., Any]) -> tuple[dict[str, dict[str, Any]], str]:
    return _bad_field(draw)


@given(bad_field())
def test_bad_field_toml_names_file_line_and_key(case: tuple[dict[str, dict[str, Any]], str]) -> None:
    tables, key = case
    with scratch() as d:
        path = d / "field.toml"
        text = toml_text(tables)
        path.write_text(text)
        table, _, name = key.rpartition(".")
        start = line_of(text, f"[{table}]")
        expect_line = start + next(n for n, line in enumerate(text.splitlines()[start:], 1)
                                   if line.startswith(f"{name} ="))
        assert_refused(["infer", str(path)], d, (str(path), key), rf":{expect_line}: ")


@given(key=key_name(("field", "model", "pddl", "camera")))
def test_unknown_top_level_table_is_named(key: str) -> None:
    with scratch() as d:
        path = d / "f.toml"
        path.write_text(toml_text({"field": FIELD, key: {"a": 1}}))
        assert_refused(["gains", str(path)], d, (str(path), key))


# ------------------------------------------------------------------------------------ model TOML
@st.composite
def bad_model(draw: Callable[..., Any]) -> tuple[dict[str, Any], str]:
    kind = draw(st.sampled_from(["unknown", "classes", "huge", "pairwise", "zero", "beta", "unary"]))
    if kind == "unknown":
        key = draw(key_name(("name", "classes", "unary", "pairwise", "pairwise_x", "pairwise_y", "preset")))
        return {"classes": 2, "pairwise": [[2.0, 1.0], [1.0, 2.0]], key: 1}, key
    if kind == "classes":
        return {"classes": draw(st.one_of(st.integers(max_value=1), garbage, st.booleans(),
                                          st.floats(2.5, 9.5))), "pairwise": [[1.0]]}, "classes"
    if kind == "huge":
        return {"preset": "M1", "classes": draw(st.integers(10**5, 10**9))}, "classes"
    if kind == "pairwise":
        bad = draw(st.sampled_from([[[1.0, -1.0], [1.0, 1.0]], [[1.0, 1.0]], [[1.0, math.nan], [1.0, 1.0]],
                                    [[1.0, "a"], [1.0, 1.0]], [[1.0, 1.0, 1.0], [1.0, 1.0, 1.0]]]))
        return {"classes": 2, "pairwise": bad}, "pairwise"
    if kind == "zero":
        return {"classes": 2, "pairwise": [[0.0, 0.0], [0.0, 0.0]]}, "pairwise"
    if kind == "unary":
        return {"classes": 2, "unary": draw(st.sampled_from([[0.0, 0.0], [1.0], [-1.0, 1.0]])),
                "pairwise": [[2.0, 1.0], [1.0, 2.0]]}, "unary"
    beta = draw(st.one_of(st.floats(50.5, 1e300), st.floats(-1e300, -50.5), not_finite))
    return {"preset": "M1", "beta": beta}, "beta"


@given(bad_model())
def test_bad_model_toml_names_file_line_and_key(case: tuple[dict[str, Any], str]) -> None:
    model, key = case
    with scratch() as d:
        path = d / "model.toml"
        text = toml_text({"field": FIELD, "model": model})
        path.write_text(text)
        start = line_of(text, "[model]")
        expect_line = start + next(n for n, line in enumerate(text.splitlines()[start:], 1)
                                   if line.startswith(f"{key} ="))
        assert_refused(["infer", str(path)], d, (str(path), f"model.{key}"), rf":{expect_line}: ")


# ------------------------------------------------------------------------------------ UAI, .evid
def uai_text() -> str:
    with scratch() as d:
        write_uai(m1(Field.grid(3, 2)), d / "m.uai")
        return (d / "m.uai").read_text()


UAI = uai_text()
UAI_TOKENS = [(n, t) for n, line in enumerate(UAI.splitlines(), 1) for t in line.split()]


@given(index=st.integers(0, len(UAI_TOKENS) - 1),
       token=st.one_of(garbage, st.sampled_from(["-1", "nan", "inf", "-0.5", "1e999"])),
       delete=st.booleans())
def test_bad_uai_names_file_and_line(index: int, token: str, delete: bool) -> None:
    lines = UAI.splitlines()
    line_no, _ = UAI_TOKENS[index]
    words = lines[line_no - 1].split()
    pos = sum(1 for n, _ in UAI_TOKENS[:index] if n == line_no)
    if delete:
        del words[pos]
    else:
        words[pos] = token
    lines[line_no - 1] = " ".join(words)
    with scratch() as d:
        path = d / "m.uai"
        path.write_text("\n".join(lines) + "\n")
        assert_refused(["infer", str(path)], d, (str(path),), rf"{re.escape(str(path))}:\d+: ")


@given(case=st.one_of(
    st.tuples(st.just("var"), st.one_of(st.integers(425, 10**9), st.integers(max_value=-1))),
    st.tuples(st.just("val"), st.one_of(st.integers(4, 10**9), st.integers(max_value=-1))),
    st.tuples(st.just("count"), st.integers(3, 50)),
    st.tuples(st.just("token"), garbage)))
def test_bad_evidence_names_file_and_line(case: tuple[str, Any]) -> None:
    kind, v = case
    text = {"var": f"2 0 1 {v} 2", "val": f"2 0 1 3 {v}", "count": f"{v} 0 1 3 2",
            "token": f"2 0 {v} 3 2"}[kind]
    with scratch() as d:
        path = d / "obs.evid"
        path.write_text(text + "\n")
        assert_refused(["infer", "M1", "--evidence", str(path)], d, (f"{path}:1: ",))


# ------------------------------------------------------------------------------------ PDDL
@pytest.fixture(scope="module")
def pddl_pair(tmp_path_factory: pytest.TempPathFactory) -> tuple[str, str]:
    d = tmp_path_factory.mktemp("pddl")
    (d / "f.toml").write_text(toml_text({"field": FIELD}))
    code, _, err = run(["pddl", str(d / "f.toml"), "--goals", "3", "--out", str(d)])
    assert code == 0, err
    return (d / "domain.pddl").read_text(), (d / "problem.pddl").read_text()


@given(which=st.sampled_from(["domain", "problem"]), pick=st.integers(0, 10**6))
def test_unbalanced_pddl_names_the_file(pddl_pair: tuple[str, str], which: str, pick: int) -> None:
    texts = dict(zip(("domain", "problem"), pddl_pair))
    text, parens, offset = texts[which], [], 0
    for line in text.splitlines(keepends=True):
        code = line.split(";", 1)[0]  # a parenthesis in a comment is no syntax
        parens += [offset + i for i, c in enumerate(code) if c in "()"]
        offset += len(line)
    i = parens[pick % len(parens)]
    texts[which] = texts[which][:i] + texts[which][i + 1:]
    with scratch() as d:
        for name, text in texts.items():
            (d / f"{name}.pddl").write_text(text)
        assert_refused(["plan", str(d / "domain.pddl"), str(d / "problem.pddl"), "--timeout", "5"], d,
                       (f"{d / (which + '.pddl')}:",))


@given(name=st.from_regex(r"[a-z][a-z0-9-]{0,12}", fullmatch=True))
def test_problem_of_another_domain_is_refused(pddl_pair: tuple[str, str], name: str) -> None:
    domain, problem = pddl_pair
    own = re.search(r"\(:domain\s+([^\s)]+)\)", problem)
    assert own is not None
    if name == own.group(1).lower():
        name += "-other"
    with scratch() as d:
        (d / "domain.pddl").write_text(domain)
        (d / "problem.pddl").write_text(problem.replace(own.group(0), f"(:domain {name})"))
        assert_refused(["plan", str(d / "domain.pddl"), str(d / "problem.pddl")], d,
                       (f"{d / 'problem.pddl'}:", name))


# ------------------------------------------------------------------------------------ journals
@pytest.fixture(scope="module")
def journal_lines(tmp_path_factory: pytest.TempPathFactory) -> list[str]:
    """A short real mission's journal, its end cut off as if it had been killed."""
    d = tmp_path_factory.mktemp("journal")
    (d / "f.toml").write_text(toml_text({"field": FIELD, "field.geo": GEO}))
    code, _, err = run(["mission", "--field", str(d / "f.toml"), "--strategy", "greedy", "--budget", "80",
                        "--journal", str(d / "j.jsonl"), "--quiet", "--json"])
    assert code == 0, err
    lines = (d / "j.jsonl").read_text().splitlines()
    assert json.loads(lines[-1])["event"] == "end" and len(lines) > 8
    return lines[:-1]


def _config_mutation(draw: Callable[..., Any]) -> tuple[str, Any]:
    key, bad = draw(st.sampled_from([
        ("seed", st.one_of(garbage, st.floats(0.5, 9.5), st.just(None), st.integers(max_value=-1))),
        ("budget_m", st.one_of(garbage, st.booleans(), st.floats(max_value=-0.5))),
        ("strategy", st.one_of(st.integers(), garbage.map(lambda s: "no-" + s))),
        ("use_budget", st.one_of(st.integers(), garbage)),
        ("n_goals", st.one_of(garbage, st.integers(max_value=0))),
    ]))
    return key, draw(bad)


@given(data=st.data())
def test_damaged_journal_is_refused_untouched(journal_lines: list[str], data: st.DataObject) -> None:
    lines = list(journal_lines)
    kind = data.draw(st.sampled_from(["gap", "config", "class", "plot", "not-json", "binary"]))
    obs = [i for i, line in enumerate(lines) if '"event":"observation"' in line]
    needles: tuple[str, ...] = ()
    if kind == "gap":
        i = data.draw(st.integers(1, len(lines) - 2))
        del lines[i]
        bad_line = i + 1
    elif kind == "config":
        key, value = _config_mutation(data.draw)
        start = json.loads(lines[0])
        start["config"][key] = value
        lines[0] = json.dumps(start)
        bad_line, needles = 1, ("config",)
    elif kind in ("class", "plot"):
        i = data.draw(st.sampled_from(obs))
        e = json.loads(lines[i])
        if kind == "class":
            e["cls"] = data.draw(st.one_of(st.integers(4, 10**6), st.integers(max_value=-1), garbage))
        else:
            e["plot"] = data.draw(st.one_of(st.integers(12, 10**6), st.integers(max_value=-1), garbage))
        lines[i] = json.dumps(e, separators=(",", ":"))
        bad_line = i + 1
    elif kind == "not-json":
        i = data.draw(st.integers(1, len(lines) - 2))
        lines[i] = lines[i][: data.draw(st.integers(1, len(lines[i]) - 2))]  # an empty line is skipped
        bad_line = i + 1
    else:
        i = data.draw(st.integers(0, len(lines) - 1))
        bad_line = i + 1
    with scratch() as d:
        path = d / "j.jsonl"
        raw = ("\n".join(lines) + "\n").encode()
        if kind == "binary":
            offset = sum(len(x) + 1 for x in lines[:i]) + data.draw(st.integers(0, len(lines[i])))
            raw = raw[:offset] + data.draw(st.sampled_from([b"\xff", b"\xc3\x28", b"\x00", b"\x80abc"])) \
                + raw[offset:]
        path.write_bytes(raw)
        assert_refused(["mission", "--resume", str(path), "--quiet", "--json"], d,
                       (f"{path}:{bad_line}: ", *needles))


# ------------------------------------------------------------------------------------ any file, bad bytes
BAD_BYTES = st.sampled_from([b"\xff", b"\xfe\xfe", b"\xc3\x28", b"\xe2\x82", b"\x00", b"\x80"])


@given(kind=st.sampled_from(["field", "model", "uai", "evid", "domain", "problem", "journal-field"]),
       where=st.integers(0, 10**6), junk=BAD_BYTES)
def test_non_utf8_or_binary_file_is_named_with_its_line(pddl_pair: tuple[str, str], kind: str,
                                                         where: int, junk: bytes) -> None:
    with scratch() as d:
        texts = {"field": toml_text({"field": FIELD}),
                 "model": toml_text({"field": FIELD, "model": {"preset": "M2", "beta_t": 3.0}}),
                 "uai": UAI, "evid": "2 0 1 3 2\n", "domain": pddl_pair[0], "problem": pddl_pair[1],
                 "journal-field": toml_text({"field": FIELD, "field.geo": GEO})}
        names = {"field": "f.toml", "model": "m.toml", "uai": "m.uai", "evid": "o.evid",
                 "domain": "domain.pddl", "problem": "problem.pddl", "journal-field": "g.toml"}
        for k, text in texts.items():
            (d / names[k]).write_text(text)
        target = d / names[kind]
        raw = target.read_bytes()
        at = where % (len(raw) + 1)
        target.write_bytes(raw[:at] + junk + raw[at:])
        line = raw[:at].count(b"\n") + 1
        argv = {"field": ["infer", str(target)], "model": ["gains", str(target)],
                "uai": ["infer", str(target)], "evid": ["infer", "M1", "--evidence", str(target)],
                "domain": ["plan", str(d / "domain.pddl"), str(d / "problem.pddl")],
                "problem": ["plan", str(d / "domain.pddl"), str(d / "problem.pddl")],
                "journal-field": ["sitl", "--field", str(target)]}[kind]
        assert_refused(argv, d, (f"{target}:{line}: ",))


# ------------------------------------------------------------------------------------ arguments
def bad_int(lo: int, hi: int | None = None) -> st.SearchStrategy[str]:
    outside = st.integers(max_value=lo - 1)
    if hi is not None:
        outside = st.one_of(outside, st.integers(min_value=hi + 1))
    return st.one_of(outside.map(str), garbage, st.sampled_from(["1.5", "nan", "2e3"]))


def bad_float(lo: float, strict: bool, hi: float | None = None, allow_inf: bool = False
              ) -> st.SearchStrategy[str]:
    below = st.floats(max_value=lo, exclude_max=not strict, allow_nan=False, allow_infinity=False)
    parts = [below.filter(lambda v: v < lo or (strict and v == lo)).map(repr), st.just("nan"), garbage]
    if hi is not None:
        parts.append(st.floats(min_value=hi, exclude_min=True, allow_nan=False).map(repr))
    if not allow_inf:
        parts.append(st.sampled_from(["inf", "-inf"]))
    return st.one_of(*parts)


SEED = bad_int(0, 2**32 - 1)
COUNT = bad_int(1)
PORT = bad_int(0, 65535)
POSITIVE = bad_float(0.0, strict=True)
NON_NEGATIVE = bad_float(0.0, strict=False).filter(lambda s: s not in ("0.0", "-0.0"))
TOO_FAST = st.floats(1000.5, 1e300).map(repr)
BAD_HOST = st.one_of(
    st.tuples(st.integers(256, 999), st.integers(0, 255)).map(lambda t: f"{t[0]}.1.1.{t[1]}"),
    st.from_regex(r"[a-z]{1,4}[ @_!][a-z]{1,4}", fullmatch=True), st.just("-bad-"), st.just("a..b"))
BAD_TARGET = st.one_of(garbage, BAD_HOST.map(lambda h: f"{h}:14550"), PORT.map(lambda p: f"127.0.0.1:{p}"))
BAD_CONNECT = st.one_of(garbage, PORT.map(lambda p: f"udpin:127.0.0.1:{p}"),
                        BAD_HOST.map(lambda h: f"tcp:{h}:5760"), st.just("serial"))

ARGUMENT_CASES: list[tuple[list[str], str, st.SearchStrategy[str]]] = [
    (["mission"], "--seed", SEED), (["mission"], "--budget", bad_float(0.0, False, allow_inf=True)),
    (["mission"], "--n", COUNT), (["mission"], "--timeout", POSITIVE),
    (["mission"], "--realtime", NON_NEGATIVE),
    (["mission"], "--obs-cost", NON_NEGATIVE), (["mission"], "--threshold", NON_NEGATIVE),
    (["mission"], "--radius", NON_NEGATIVE), (["mission"], "--stop-at", bad_float(0.0, True, hi=1.0)),
    (["mission", "--vehicle", "mavlink", "--start-sitl"], "--speedup", st.one_of(POSITIVE, TOO_FAST)),
    (["mission", "--vehicle", "mavlink"], "--connect", BAD_CONNECT),
    (["gains", "M1"], "--radius", NON_NEGATIVE), (["gains", "M1"], "--n", COUNT),
    (["fields"], "--count", COUNT), (["fields"], "--seed", SEED), (["fields"], "--sweeps", COUNT),
    (["pddl", "M1"], "--budget", NON_NEGATIVE), (["pddl", "M1"], "--goals", COUNT),
    (["pddl", "M1"], "--seed", SEED), (["pddl", "M1"], "--obs-cost", NON_NEGATIVE),
    (["plan", "d.pddl", "p.pddl"], "--timeout", POSITIVE),
    (["benchmark"], "--seed", SEED), (["benchmark"], "--workers", COUNT),
    (["benchmark"], "--thresholds", NON_NEGATIVE), (["benchmark"], "--n", COUNT),
    (["benchmark"], "--budget", bad_float(0.0, False, allow_inf=True)),
    (["benchmark"], "--stop-at", bad_float(0.0, True, hi=1.0).filter(lambda s: s not in ("none", "off"))),
    (["bench", "belief"], "--seeds", COUNT),
    (["sitl"], "--port", PORT), (["sitl"], "--host", BAD_HOST), (["sitl"], "--udpout", BAD_TARGET),
    (["sitl"], "--speedup", st.one_of(POSITIVE, TOO_FAST)), (["sitl"], "--battery-m", POSITIVE),
    (["sitl"], "--prearm-seconds", NON_NEGATIVE), (["sitl"], "--loss", bad_float(0.0, False, hi=0.9999)),
    (["sitl"], "--home", st.one_of(st.floats(90.5, 1e300).map(lambda v: f"{v!r},0"),
                                   st.just("nan,1"), st.just("1"), garbage)),
]


@pytest.mark.parametrize("prefix, flag, values", ARGUMENT_CASES,
                         ids=[f"{c[0][0]}{c[1]}" for c in ARGUMENT_CASES])
def test_bad_argument_is_named_exit_2(tmp_path: Path, prefix: list[str], flag: str,
                                      values: st.SearchStrategy[str]) -> None:
    out = ["--out", str(tmp_path / "out")] if prefix[0] in ("mission", "benchmark", "fields", "pddl") else []
    if prefix[0] == "fields":
        out = ["--out", str(tmp_path / "out.npz")]

    @given(value=values)
    def check(value: str) -> None:
        assert_refused([*prefix, f"{flag}={value}", *out], tmp_path, (flag,))

    check()


@pytest.mark.parametrize("argv, flag", [
    (["mission", "--speedup", "5"], "--speedup"), (["mission", "--start-sitl"], "--start-sitl"),
    (["mission", "--connect", "tcp:127.0.0.1:5760"], "--connect"),
    (["mission", "--signing-key", "k"], "--signing-key"),
    (["mission", "--vehicle", "mavlink", "--realtime", "2"], "--realtime"),
    (["mission", "--vehicle", "mavlink", "--speedup", "5"], "--speedup"),
    (["pddl", "M1", "--variant", "cost", "--domain", str(ROOT / "domain" / "uav-numeric.pddl")], "--variant"),
])
def test_options_that_would_be_ignored_are_refused(tmp_path: Path, argv: list[str], flag: str) -> None:
    assert_refused([*argv, "--out", str(tmp_path / "o")], tmp_path, (flag,))
