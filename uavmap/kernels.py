"""The compiled-kernel switch: numba when it is there (and wanted), plain numpy otherwise.

The belief, gain and sampling kernels are written once as numba functions; without numba (or with
``UAVMAP_ENGINE=numpy``) :func:`njit` is the identity, so the same code runs as Python, and the
numpy paths give the same answers.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from typing import Any

from uavmap.errors import InputError

try:  # numba is a dependency, but the numpy path must keep working without it
    if os.environ.get("UAVMAP_ENGINE", "").lower() == "numpy":
        raise ImportError
    from numba import njit

    HAVE_NUMBA = True
except ImportError:  # pragma: no cover - exercised by UAVMAP_ENGINE=numpy in CI only
    HAVE_NUMBA = False

    def njit(*args: Any, **kwargs: Any) -> Callable[..., Any]:  # type: ignore[no-redef]
        """Identity stand-in so kernels stay importable (and run as Python) without numba."""
        if args and callable(args[0]):
            return args[0]  # type: ignore[no-any-return]
        return lambda f: f


ENGINES = ("numba", "numpy")
"""The kernel engines (``auto`` picks numba when installed)."""


def check_engine(engine: str) -> str:
    """The engine to run: ``auto`` resolved, an unknown or uninstalled one refused.

    Raises
    ------
    InputError
        For an engine not in :data:`ENGINES` (or ``numba`` without numba).
    """
    if engine == "auto":
        return "numba" if HAVE_NUMBA else "numpy"
    if engine not in ENGINES:
        raise InputError(f"unknown LBP engine {engine!r} (known: auto, {', '.join(ENGINES)})",
                         field="engine")
    if engine == "numba" and not HAVE_NUMBA:
        raise InputError("the numba engine needs numba installed", field="engine")
    return engine


def worker_threads(cap: int = 4) -> int:
    """Threads for independent compiled runs (the kernels release the GIL): the processors this
    process may use, at most ``cap``; 1 without numba (Python kernels hold the GIL).

    ``UAVMAP_GAIN_THREADS`` (the gain sweeps' setting, which campaigns of one process per core set
    to 1) overrides it, so those processes do not oversubscribe the cores either.
    """
    if not HAVE_NUMBA:
        return 1
    env = os.environ.get("UAVMAP_GAIN_THREADS", "").strip()
    if env:
        return max(1, min(cap, int(env))) if env.isdigit() else 1
    cpus = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    return max(1, min(cap, cpus))


def per_edge(pairwise: Any, fn: Callable[[Any], Any]) -> Any:
    """``fn(pairwise)`` for an ``(E, K, K)`` table per edge, computed once when every edge has the same
    table (M1, M3: one Potts table) and returned as a read-only broadcast view of that one result.

    ``fn`` must act on each edge's table alone (an elementwise map, a per-table scaling), so the view
    holds exactly the numbers ``fn(pairwise)`` would: the Gibbs kernel reads the same values from one
    ``K x K`` table instead of ``E`` copies (256 MB each on a million plots). Not for LBP: its
    ``fastmath`` kernel, compiled for a broadcast view, sums in another order (other last bits).
    """
    import numpy as np

    if len(pairwise) > 1 and pairwise.strides[0] != 0 and bool(np.all(pairwise == pairwise[:1])):
        return np.broadcast_to(fn(pairwise[:1]), pairwise.shape)
    return fn(pairwise)
