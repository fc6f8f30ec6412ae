"""Errors a user can cause, and how they are told.

Every mistake in a file or an argument a user gives becomes an :class:`InputError`: the CLI prints it
on one line (``uavmap: error: FILE:LINE: FIELD: what is wrong``) and exits with code 2, without a
traceback. Library code raises it with as much context as it knows.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path


class InputError(ValueError):
    """A bad file or argument, with where it was found.

    Parameters
    ----------
    message : str
        What is wrong, in one sentence.
    path : str or Path, optional
        The file it was found in.
    line : int, optional
        The 1-based line of that file.
    field : str, optional
        The key, argument or entry at fault (``"model.beta"``, ``"--budget"``).
    """

    def __init__(
        self,
        message: str,
        path: str | Path | None = None,
        line: int | None = None,
        field: str | None = None,
    ) -> None:
        self.message = message
        self.path = None if path is None else str(path)
        self.line = line
        self.field = field
        super().__init__(self.render())

    def render(self) -> str:
        """The one-line form: ``file:line: field: message``."""
        where = ""
        if self.path is not None:
            where = shown_path(self.path) + (f":{self.line}" if self.line is not None else "") + ": "
        elif self.line is not None:
            where = f"line {self.line}: "
        if self.field is not None:
            where += f"{shorten(printable(self.field))}: "
        return printable(where + self.message)

    def at(self, path: str | Path | None = None, field: str | None = None) -> InputError:
        """The same error, placed in a file or field if it had none yet."""
        return InputError(
            self.message,
            self.path if self.path is not None else path,
            self.line,
            self.field if self.field is not None else field,
        )


FIELD_WIDTH = 80
"""Longest field (key, argument) an error line shows whole; a longer one is cut in the middle."""

PATH_WIDTH = 160
"""Longest path an error line shows whole (a 4,900-character ``--out``); a longer one is cut."""


def printable(text: str) -> str:
    """``text`` on one line: newlines become spaces, other control characters ``\\xNN`` escapes.

    A file named ``"a\\nb"`` or ``"e\\t\\r"`` must not split the one error line in two.

    >>> printable("a\\nb\\r\\x00c")
    'a b\\\\x0d\\\\x00c'
    """
    if text.isprintable():
        return text
    return "".join(_printable_char(ch) for ch in text)


def _printable_char(ch: str) -> str:
    """One character of :func:`printable`."""
    if ch == "\n":
        return " "
    if ch.isprintable():
        return ch
    return f"\\x{ord(ch):02x}" if ord(ch) < 256 else f"\\u{ord(ch):04x}"


def shown_path(path: str) -> str:
    """``path`` as an error line shows it: whole if short, else cut in the middle (see :func:`shorten`)."""
    return shorten(path, PATH_WIDTH)


def shorten(text: str, width: int = FIELD_WIDTH) -> str:
    """``text`` if short, else its start and end around ``...`` and its length (a 10^5-character key).

    >>> shorten("k" * 100, 20)
    'kkkkkkkk...kkkkkkkk (100 characters)'
    """
    if len(text) <= width:
        return text
    half = (width - 4) // 2
    return f"{text[:half]}...{text[-half:]} ({len(text)} characters)"


def read_text(path: str | Path, what: str = "") -> str:
    """The text of a user's file, or one :class:`InputError` saying why it cannot be read.

    A missing or unreadable file, a directory, a FIFO or device (never opened for reading: it would
    block), bytes that are not UTF-8 and binary content (NUL bytes) are each refused with the file
    and, for bad bytes, the line they stand on.

    Parameters
    ----------
    path : str or Path
        The file.
    what : str
        What the file should be (``"journal"``, ``"PDDL domain"``), for the message.

    Examples
    --------
    >>> import tempfile, os
    >>> p = os.path.join(tempfile.mkdtemp(), "x.toml")
    >>> _ = open(p, "wb").write(b"a = 1\\n\\xff\\n")
    >>> try:
    ...     read_text(p, "field TOML")
    ... except InputError as e:
    ...     print(e.line, e.message)
    2 not a field TOML: byte 0xff is not UTF-8 text
    """
    p = Path(path)
    data = read_regular_bytes(p, what)
    kind = what or "text file"
    for bom, name in ((b"\xff\xfe\0\0", "UTF-32"), (b"\0\0\xfe\xff", "UTF-32"), (b"\xff\xfe", "UTF-16"),
                      (b"\xfe\xff", "UTF-16")):
        if data.startswith(bom):
            raise InputError(f"not a {kind}: {name} text (uavmap reads UTF-8: save the file as UTF-8)", p, 1)
    if b"\0" in data:
        at = data.index(b"\0")
        raise InputError(f"not a {kind}: binary data (a NUL byte)", p, data.count(b"\n", 0, at) + 1)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise InputError(f"not a {kind}: byte 0x{data[e.start]:02x} is not UTF-8 text", p,
                         data.count(b"\n", 0, e.start) + 1) from None
    return text.removeprefix("\ufeff")


FILE_KINDS = ((stat.S_ISFIFO, "a FIFO"), (stat.S_ISSOCK, "a socket"), (stat.S_ISCHR, "a character device"),
              (stat.S_ISBLK, "a block device"), (stat.S_ISDIR, "a directory"))
"""What a non-regular file is, for the messages (tested in this order on its mode)."""


def mode_kind(mode: int) -> str:
    """What a file of this ``st_mode`` is: ``"file"`` for a regular one, else ``"a FIFO"``, ..."""
    if stat.S_ISREG(mode):
        return "file"
    return next((kind for test, kind in FILE_KINDS if test(mode)), "not a regular file")


def read_regular_bytes(path: str | Path, what: str = "") -> bytes:
    """The bytes of a regular file; a FIFO, device or directory is refused without blocking.

    The file is opened without blocking (``O_NONBLOCK``: opening a FIFO would wait for a writer)
    and checked on the open descriptor, so a file swapped in between cannot slip through.
    """
    noun = f"{what.removesuffix(' file')} " if what else ""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK)
    except IsADirectoryError:
        raise InputError(f"is a directory, not a {noun}file".replace("a  ", "a "), path) from None
    except OSError as e:
        raise InputError(f"cannot read {noun}file: {e.strerror or e}".replace("  ", " "), path) from None
    mode = os.fstat(fd).st_mode
    if not stat.S_ISREG(mode):
        os.close(fd)
        kind = mode_kind(mode)
        if kind == "a directory":
            raise InputError(f"is a directory, not a {noun}file".replace("a  ", "a "), path)
        raise InputError(f"not a regular file ({kind}): give a {noun}file".replace("a  ", "a "), path)
    with os.fdopen(fd, "rb") as f:
        os.set_blocking(fd, True)
        try:
            return f.read()
        except OSError as e:
            raise InputError(f"cannot read {noun}file: {e.strerror or e}".replace("  ", " "),
                             path) from None


def refuse_beyond_memory(nbytes: float, what: str, path: str | Path | None = None,
                         field: str | None = None) -> None:
    """Refuse, with the reason, a size whose arrays would not fit in the memory budget.

    The budget is :data:`MEMORY_SHARE` of the memory free when the command starts (``MemAvailable``;
    the physical memory where that cannot be read): the machine is shared, and the estimates are
    lower bounds (LBP's messages and temporaries come on top).

    Parameters
    ----------
    nbytes : float
        A lower estimate of the memory the request needs.
    what : str
        What is being built, for the message (``"a field of 100000 x 100000 plots"``).
    path, field : optional
        Where the size was given, as for :class:`InputError`.
    """
    free = _memory_bytes()
    if nbytes > MEMORY_SHARE * free:
        raise InputError(f"{what} needs about {_size(nbytes)} of memory, more than this machine's "
                         f"budget of {_size(MEMORY_SHARE * free)} (half of the {_size(free)} free)",
                         path, field=field)


MEMORY_SHARE = 0.5
"""Share of the free memory one command may plan to use (see :func:`refuse_beyond_memory`)."""


def _memory_bytes() -> float:
    """Memory free on this machine (``MemAvailable``), else its physical memory, bytes (16 GB if
    neither can be told)."""
    import os

    try:
        with open("/proc/meminfo", encoding="ascii") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return float(line.split()[1]) * 1024.0
    except (OSError, ValueError, IndexError):
        pass
    try:
        return float(os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE"))
    except (ValueError, OSError, AttributeError):
        return 16e9


def _size(nbytes: float) -> str:
    for unit, scale in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6)):
        if nbytes >= scale:
            return f"{nbytes / scale:.3g} {unit}"
    return f"{nbytes / 1e3:.3g} kB"
