"""Soft-evidence files: noisy observations as likelihood vectors, for ``uavmap infer --soft-evidence``.

UAI ``.evid`` files (:mod:`uavmap.uai`) hold hard evidence, a class per observed variable. A noisy
camera does not tell the class; it tells how likely its reading is under each class. A soft-evidence
file (``.sevid`` by convention) is plain text, one observation per line::

    # uavmap soft evidence: VARIABLE then K likelihoods P(reading | class 0 .. K-1)
    12  0.80 0.20 0.00 0.00
    12  0.15 0.70 0.15 0.00     # the same plot seen again: the likelihoods multiply
    40  0    0    1    0        # a single positive entry is a perfect reading (a clamp)

``#`` starts a comment; blank lines are skipped. Each line is a variable index ``0..N-1`` followed by
exactly K non-negative numbers, not all zero (only their ratios matter). A variable may appear on
several lines. A file whose observations leave some variable with no possible class (their product
with its prior, or with its hard evidence, is zero everywhere) is refused at the line that does it.

Examples
--------
>>> import os, tempfile
>>> from uavmap.mrf import m1
>>> from uavmap.field import Field
>>> path = os.path.join(tempfile.mkdtemp(), "obs.sevid")
>>> write_soft_evidence([(3, [0.8, 0.2, 0.0, 0.0])], path)
>>> [(v, lik.tolist()) for v, lik in read_soft_evidence(path, m1(Field.grid(3, 2)))]
[(3, [0.8, 0.2, 0.0, 0.0])]
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path

import numpy as np

from uavmap.errors import InputError, read_text
from uavmap.mrf import PairwiseMRF
from uavmap.readwrite.uai import plain_number


def read_soft_evidence(path: str | Path, mrf: PairwiseMRF,
                       hard: Mapping[int, int] | None = None) -> list[tuple[int, np.ndarray]]:
    """Read a soft-evidence file into ``(variable, likelihood)`` pairs, in file order.

    Parameters
    ----------
    path : str or Path
        The file.
    mrf : PairwiseMRF
        Gives the variables ``0..N-1``, the classes K and the prior (for the contradiction check).
    hard : mapping of int to int, optional
        Hard evidence the observations are combined with (checked for contradictions too).

    Raises
    ------
    InputError
        With the file and line: a token that is not a number, a line without K likelihoods, an
        unknown variable, a negative, infinite or all-zero likelihood, or an observation that
        leaves its variable no possible class.
    """
    p = Path(path)
    text = read_text(p, "soft-evidence")
    n, k = mrf.n_vars, mrf.n_classes
    belief = mrf.unary / mrf.unary.sum(axis=1, keepdims=True).clip(1e-300)
    state: dict[int, np.ndarray] = {}
    for var, cls in (hard or {}).items():
        one = np.zeros(k)
        one[cls] = 1.0
        state[int(var)] = one
    out: list[tuple[int, np.ndarray]] = []
    for line_no, raw in enumerate(text.splitlines(), 1):
        tokens = raw.split("#", 1)[0].split()
        if not tokens:
            continue
        if len(tokens) != k + 1:
            raise InputError(f"expected a variable and {k} likelihoods, got {len(tokens)} numbers", p,
                             line_no)
        try:
            if not plain_number(tokens[0]):
                raise ValueError(tokens[0])
            var = int(tokens[0])
        except ValueError:
            raise InputError(f"expected a variable index (an integer), got {tokens[0]!r}", p,
                             line_no) from None
        if not 0 <= var < n:
            raise InputError(f"unknown variable {var} (the model has variables 0..{n - 1})", p, line_no)
        try:
            if not all(plain_number(t) for t in tokens[1:]):
                raise ValueError(tokens[1:])
            lik = np.array([float(t) for t in tokens[1:]])
        except ValueError:
            bad = next(t for t in tokens[1:] if not _is_float(t))
            raise InputError(f"expected a likelihood (a number), got {bad!r}", p, line_no) from None
        if not np.all(np.isfinite(lik)) or np.any(lik < 0):
            raise InputError("likelihoods must be finite and non-negative", p, line_no)
        if not lik.max() > 0:
            raise InputError(f"the likelihoods of variable {var} are all 0", p, line_no)
        now = state.get(var, belief[var]) * lik
        if not now.max() > 0:
            raise InputError(f"this observation leaves variable {var} no possible class (it contradicts "
                             "its prior or its earlier evidence)", p, line_no)
        state[var] = now / now.max()
        out.append((var, lik))
    return out


def _is_float(t: str) -> bool:
    if not plain_number(t):
        return False
    try:
        float(t)
    except ValueError:
        return False
    return True


def write_soft_evidence(items: Iterable[tuple[int, Sequence[float] | np.ndarray]], path: str | Path) -> None:
    """Write ``(variable, likelihood)`` pairs as a soft-evidence file, one per line."""
    lines = ["# uavmap soft evidence: VARIABLE then K likelihoods P(reading | class 0 .. K-1)"]
    for var, lik in items:
        lines.append(f"{int(var)} " + " ".join(repr(float(v)) for v in lik))
    Path(path).write_text("\n".join(lines) + "\n")
