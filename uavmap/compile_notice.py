"""Say so when numba starts compiling, so a first run does not sit silent for half a minute.

numba compiles the ``@njit(cache=True)`` kernels on first use and caches them beside the sources
(``__pycache__``), or in ``NUMBA_CACHE_DIR`` when it is set; a fresh checkout, a new numba or an edited
source file pays the compilation once (about 30 s for a whole mission). numba broadcasts a
``numba:compile`` event only when it really compiles (not when it loads a kernel from its cache), so
:func:`announce_compiles` prints :data:`NOTICE` once, at the first real compilation: before the wait,
and never on a warm run.

Examples
--------
>>> import io
>>> out = io.StringIO()
>>> with announce_compiles(out):
...     pass
>>> out.getvalue()
''
"""

from __future__ import annotations

import os
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any, TextIO

NOTICE = "compiling kernels (first run only, ~30 s)"


@contextmanager
def announce_compiles(stream: TextIO | None = None) -> Iterator[None]:
    """Within the block, print ``uavmap: NOTICE`` on ``stream`` (stderr) at numba's first compilation.

    Worker processes forked inside the block stay silent: this process has already said it.
    Without numba nothing compiles and nothing is printed.
    """
    try:
        from numba.core import event
    except ImportError:  # no numba (UAVMAP_ENGINE=numpy everywhere): nothing compiles
        yield
        return
    pid = os.getpid()

    class _Notice(event.Listener):
        said = False

        def on_start(self, ev: Any) -> None:
            if not self.said and os.getpid() == pid:
                self.said = True
                out = stream if stream is not None else sys.stderr
                out.write(f"uavmap: {NOTICE}\n")
                out.flush()

        def on_end(self, ev: Any) -> None:
            pass

    listener = _Notice()
    event.register("numba:compile", listener)
    try:
        yield
    finally:
        event.unregister("numba:compile", listener)
