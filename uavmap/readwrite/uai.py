"""The UAI graphical-model format (``MARKOV`` networks) and its ``.evid`` evidence files, in and out.

A UAI file lists the variables' cardinalities, the scope of each factor, then each factor's table
(the last variable of the scope changes fastest). uavmap reads Markov networks whose factors cover one
or two variables; factors on the same scope multiply. Variables may have different cardinalities:
the model is padded to the largest, K, the extra states of a smaller variable getting potential 0
(impossible), and :meth:`~uavmap.mrf.PairwiseMRF.own_states` trims them from what is reported;
:func:`write_uai` writes each variable's own cardinality back.
An ``.evid`` file is one line: the number of observed variables, then variable-value pairs
(``2 0 1 3 2`` observes ``x0 = 1`` and ``x3 = 2``). The older form with a leading sample count of
``1`` is accepted too.

Every malformed file raises a one-line :class:`~uavmap.errors.InputError` naming the file and line.

Examples
--------
>>> import tempfile, os
>>> from uavmap.mrf import m1
>>> from uavmap.field import Field
>>> mrf = m1(Field.grid(3, 2))
>>> path = os.path.join(tempfile.mkdtemp(), "m.uai")
>>> write_uai(mrf, path)
>>> read_uai(path).n_vars
6
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from uavmap.errors import InputError, read_text
from uavmap.mrf import PairwiseMRF, check_model_size, pad_states


def plain_number(tok: str) -> bool:
    """Whether ``tok`` is written in ASCII without digit separators: Python's ``int`` and ``float``
    also take ``'١'`` (Arabic-Indic one) or ``'1_000'``, which no UAI reader does."""
    return tok.isascii() and "_" not in tok


class _Tokens:
    """Whitespace-separated tokens of a text, remembering the line of each."""

    def __init__(self, text: str, path: Path) -> None:
        self.path = path
        self.items: list[tuple[str, int]] = []
        for n, line in enumerate(text.splitlines(), 1):
            line = line.split("c ", 1)[0] if line.lstrip().startswith("c ") else line
            self.items.extend((t, n) for t in line.split())
        self.pos = 0
        self.last_line = len(text.splitlines()) or 1

    def line(self) -> int:
        return self.items[self.pos][1] if self.pos < len(self.items) else self.last_line

    def next(self, what: str) -> str:
        if self.pos >= len(self.items):
            raise InputError(f"file ends early: expected {what}", self.path, self.last_line)
        tok = self.items[self.pos][0]
        self.pos += 1
        return tok

    def _number(self, what: str, kind: type, noun: str) -> tuple[int, int | float]:
        """The next token as ``kind``, with the line it stands on."""
        line = self.line()
        tok = self.next(what)
        try:
            if not plain_number(tok):  # int() and float() take other scripts' digits and '1_000'
                raise ValueError(tok)
            return line, kind(tok)
        except ValueError:  # a word, or an integer of more digits than Python converts
            raise InputError(f"expected {what} ({noun}), got {_shown(tok)}", self.path, line) from None

    def int(self, what: str, lo: int = 0, hi: int | None = None) -> int:
        line, v = self._number(what, int, "an integer")
        if v < lo or (hi is not None and v > hi):
            rng = f"{lo}..{hi}" if hi is not None else f">= {lo}"
            raise InputError(f"{what} must be {rng}, got {v}", self.path, line)
        return int(v)

    def float(self, what: str) -> float:
        line, v = self._number(what, float, "a number")
        tok = f"{v:g}"
        if not np.isfinite(v):
            raise InputError(f"{what} is {tok}: potentials must be finite", self.path, line)
        if v < 0:
            raise InputError(f"{what} is {tok}: potentials must be non-negative", self.path, line)
        return v


def read_uai(path: str | Path) -> PairwiseMRF:
    """Read a pairwise ``MARKOV`` network from a UAI file.

    Raises
    ------
    InputError
        On a missing file, a wrong header, factors over more than two variables, a table whose size
        does not match its scope, negative or non-finite entries, or trailing data; with the line.
    """
    p = Path(path)
    t = _Tokens(read_text(p, "UAI file"), p)
    line = t.line()
    kind = t.next("the network type MARKOV")
    if kind.upper() != "MARKOV":
        raise InputError(f"only MARKOV networks are supported, got {kind!r}", p, line)
    n = t.int("the number of variables", 1)
    line = t.line()
    cards = [t.int(f"the cardinality of variable {i}", 1) for i in range(n)]
    k = max(cards)
    line = t.line()
    n_factors = t.int("the number of factors", 0)
    try:
        check_model_size(n, n_factors, k)
    except InputError as e:
        raise InputError(e.message, p, line) from None
    scopes: list[tuple[list[int], int]] = []
    for f in range(n_factors):
        line = t.line()
        size = t.int(f"the scope size of factor {f}", 1)
        if size > 2:
            raise InputError(f"factor {f} has {size} variables; uavmap models are pairwise", p, line)
        scope = [t.int(f"a variable of factor {f}", 0, n - 1) for _ in range(size)]
        if len(set(scope)) != len(scope):
            raise InputError(f"factor {f} repeats a variable", p, line)
        scopes.append((scope, line))
    unary = np.array([pad_states(np.ones(c), k) for c in cards])
    pair: dict[tuple[int, int], np.ndarray] = {}
    for f, (scope, _) in enumerate(scopes):
        line = t.line()
        shape = tuple(cards[v] for v in scope)
        want = int(np.prod(shape))
        count = t.int(f"the table size of factor {f}", 0)
        if count != want:
            states = " x ".join(str(c) for c in shape)
            raise InputError(f"factor {f} over variable(s) {' '.join(map(str, scope))} with {states} states "
                             f"needs {want} entries, the file says {count}", p, line)
        table = np.array([t.float(f"entry {e} of factor {f}") for e in range(count)])
        if count and not table.any():
            raise InputError(f"the table of factor {f} (over variable(s) {' '.join(map(str, scope))}) is all "
                             "zero: no state is possible", p, line)
        vals = pad_states(table.reshape(shape), k)
        if len(scope) == 1:
            unary[scope[0]] *= vals
        else:
            i, j = scope
            if i > j:
                i, j, vals = j, i, vals.T
            pair[(i, j)] = pair.get((i, j), np.ones((k, k))) * vals
    if t.pos < len(t.items):
        raise InputError(f"unexpected data after the last factor table: {t.items[t.pos][0]!r} "
                         "(a table longer than its size?)", p, t.items[t.pos][1])
    keys = sorted(pair)
    edges = np.array(keys, dtype=np.int64).reshape(-1, 2)
    pairwise = np.array([pair[key] for key in keys]).reshape(-1, k, k)
    for v in np.flatnonzero(~unary.any(axis=1)).tolist():  # tables that each allow something, not together
        lines = [str(ln) for scope, ln in scopes if scope == [v]]
        raise InputError(f"the unary factors of variable {v} multiply to all zero: no state is possible "
                         f"(their scopes on line(s) {', '.join(lines)})", p, int(lines[0]))
    return PairwiseMRF(unary, edges, pairwise, None, p.stem, str(p), tuple(cards))


def write_uai(mrf: PairwiseMRF, path: str | Path) -> None:
    """Write ``mrf`` as a UAI ``MARKOV`` file: one unary factor per variable, one per edge.

    Each variable is written with its own cardinality (padding states of a mixed model dropped).
    """
    n = mrf.n_vars
    cards = mrf.cardinalities.tolist()
    out = ["MARKOV", str(n), " ".join(map(str, cards)), str(n + len(mrf.edges))]
    out += [f"1 {i}" for i in range(n)]
    out += [f"2 {i} {j}" for i, j in mrf.edges.tolist()]
    out.append("")
    for i in range(n):
        out += [str(cards[i]), " ".join(repr(float(v)) for v in mrf.unary[i, :cards[i]]), ""]
    for e, (i, j) in enumerate(mrf.edges.tolist()):
        out.append(str(cards[i] * cards[j]))
        out += [" ".join(repr(float(v)) for v in row[:cards[j]]) for row in mrf.pairwise[e, :cards[i]]]
        out.append("")
    Path(path).write_text("\n".join(out))


def read_evid(path: str | Path, mrf: PairwiseMRF | None = None) -> dict[int, int]:
    """Read a UAI ``.evid`` file into ``{variable: class}``.

    Parameters
    ----------
    path : str or Path
        The evidence file.
    mrf : PairwiseMRF, optional
        If given, variables must be ``0..N-1`` and values within each variable's own states.

    Raises
    ------
    InputError
        On a malformed file, a count that does not match the pairs, an unknown variable, a value out
        of range or a variable given twice; with the line.
    """
    p = Path(path)
    t = _Tokens(read_text(p, "UAI evidence file"), p)
    if not t.items:
        return {}
    raw = [tok for tok, _ in t.items]
    if not all(re.fullmatch(r"-?[0-9]{1,18}", tok) for tok in raw):  # 18 digits: any index or value
        bad = next(i for i, tok in enumerate(raw) if not re.fullmatch(r"-?[0-9]{1,18}", tok))
        raise InputError(f"expected integers of at most 18 digits, got {_shown(raw[bad])}", p,
                         t.items[bad][1])
    nums = [int(x) for x in raw]
    if len(nums) >= 2 and len(nums) == 2 + 2 * nums[1] and nums[0] == 1 and len(nums) != 1 + 2 * nums[0]:
        t.pos = 1  # legacy form: a sample count of 1, then one sample
    count = t.int("the number of observed variables", 0)
    remaining = len(t.items) - t.pos
    if remaining != 2 * count:
        raise InputError(f"the count says {count} observed variables but {remaining} numbers follow "
                         f"(need {2 * count})", p, t.items[0][1])
    evidence: dict[int, int] = {}
    n = mrf.n_vars if mrf is not None else None
    cards = mrf.cardinalities if mrf is not None else None
    for _ in range(count):
        line = t.line()
        var = int(t.next("a variable"))
        val = int(t.next("a value"))
        if var < 0 or (n is not None and var >= n):
            rng = f" (the model has variables 0..{n - 1})" if n is not None else ""
            raise InputError(f"unknown variable {var}{rng}", p, line)
        if val < 0 or (cards is not None and val >= cards[var]):
            rng = f" 0..{cards[var] - 1}" if cards is not None else " >= 0"
            raise InputError(f"value {val} of variable {var} is outside{rng}", p, line)
        if var in evidence and evidence[var] != val:
            raise InputError(f"variable {var} is observed twice with different values", p, line)
        evidence[var] = val
    return evidence


def write_evid(evidence: dict[int, int], path: str | Path) -> None:
    """Write ``{variable: class}`` as a one-line UAI ``.evid`` file."""
    items = sorted((int(v), int(x)) for v, x in evidence.items())
    Path(path).write_text(" ".join([str(len(items))] + [f"{v} {x}" for v, x in items]) + "\n")


def _shown(tok: str, width: int = 40) -> str:
    """A token as an error message quotes it: cut to ``width`` characters (a 5000-digit number)."""
    return repr(tok) if len(tok) <= width else f"{tok[:width]!r}... ({len(tok)} characters)"
