"""The command line's process environment: values that would crash a library are refused or neutralised.

A command reads files and arguments, and also a few environment variables through the libraries it
imports. Those are checked once, before anything runs (:func:`check_environment`):

- ``NUMBA_NUM_THREADS``, ``NUMBA_OPT`` and numba's 0/1 switches (:data:`NUMBA_FLAGS`), which numba
  parses at import and rejects with a traceback, are refused with one line naming the variable;
- ``MPLBACKEND``: uavmap only renders to files (``Agg``), so a bogus or interactive backend is
  replaced for this process;
- the encoding of stdout and stderr (``PYTHONIOENCODING=ascii``, a C locale): a character they
  cannot encode (a field named ``champ-été``) is written escaped instead of raising;
- ``PYTHONWARNINGS=error``: warnings (a float overflow in huge potentials) stay warnings, shown
  after the output, instead of becoming tracebacks (:func:`keep_warnings_warnings`).

Only :func:`uavmap.cli.main` calls them, before it builds its parser (which imports the strategies,
and numba with them): a library user's process is left alone.
"""

from __future__ import annotations

import os
import sys
import warnings

from uavmap.errors import InputError

NUMBA_OPT_VALUES = ("0", "1", "2", "3", "max")
"""What numba's ``NUMBA_OPT`` takes."""

MAX_THREADS = 4096
"""Most threads ``NUMBA_NUM_THREADS`` may ask for (numba starts them all: 10^20 is no count)."""

NUMBA_FLAGS = ("NUMBA_DISABLE_JIT", "NUMBA_BOUNDSCHECK", "NUMBA_DEBUG", "NUMBA_DEVELOPER_MODE",
               "NUMBA_FULL_TRACEBACKS", "NUMBA_DISABLE_PERFORMANCE_WARNINGS", "NUMBA_ENABLE_AVX",
               "NUMBA_LOOP_VECTORIZE", "NUMBA_SLP_VECTORIZE", "NUMBA_DEBUGINFO")
"""numba's integer switches (0 off, 1 on): a value that is no integer makes numba print a warning with
a traceback at import."""


def check_environment() -> None:
    """Refuse environment values no command could run with; neutralise the harmless ones.

    Raises
    ------
    InputError
        ``NUMBA_NUM_THREADS`` that is not an integer >= 1, or ``NUMBA_OPT`` outside 0..3 and ``max``,
        naming the variable.
    """
    threads = os.environ.get("NUMBA_NUM_THREADS")
    if threads is not None and not (threads.strip().isdigit() and 1 <= int(threads) <= MAX_THREADS):
        raise InputError(f"must be an integer 1..{MAX_THREADS} (numba's thread count), got {threads!r}",
                         field="environment variable NUMBA_NUM_THREADS")
    for name in NUMBA_FLAGS:
        value = os.environ.get(name)
        if value is not None and value.strip() and not value.strip().removeprefix("-").isdigit():
            raise InputError(f"must be an integer (0 off, 1 on), got {value!r}",
                             field=f"environment variable {name}")
    opt = os.environ.get("NUMBA_OPT")
    if opt is not None and opt.strip().lower() not in NUMBA_OPT_VALUES:
        raise InputError(f"must be one of {', '.join(NUMBA_OPT_VALUES)}, got {opt!r}",
                         field="environment variable NUMBA_OPT")
    if "matplotlib" not in sys.modules:
        os.environ["MPLBACKEND"] = "Agg"
    for stream in (sys.stdout, sys.stderr):
        reconfigure = getattr(stream, "reconfigure", None)
        if reconfigure is not None:
            try:
                reconfigure(errors="backslashreplace")
            except (ValueError, OSError):
                pass


def keep_warnings_warnings() -> None:
    """``PYTHONWARNINGS=error`` (or ``-W error``): warnings stay warnings for this command.

    Call it inside the command's ``warnings.catch_warnings()``, which restores the filters after.
    """
    if any(f[0] == "error" for f in warnings.filters):
        warnings.simplefilter("default")
