"""Files a user names: only regular files are read or written, and outputs appear whole or not at all.

Three rules, one place each:

1. **Regular files only.** A FIFO, a socket or a device given as an input or an output (``--field
   FIFO``, ``--journal /dev/null``, a report file that is a symlink to ``/dev/full``) would block
   forever or fail half-way; :func:`check_regular` refuses it at once, naming the file (readers go
   through :func:`uavmap.errors.read_text`, which opens without blocking and checks the descriptor).
2. **Atomic outputs.** :func:`atomic_write` writes into a temporary file beside the target and
   renames it over the target, so a process killed mid-write leaves the old file or none, never a
   partial one (the report of a killed mission can be regenerated, see ``mission --resume``).
3. **Write errors are user errors.** A full disk, a read-only folder, a name over 255 bytes or a
   directory where a file is due become one :class:`~uavmap.errors.InputError` naming the file.

Examples
--------
>>> import os, tempfile
>>> d = tempfile.mkdtemp()
>>> with atomic_write(os.path.join(d, "a.txt")) as tmp:
...     _ = tmp.write_text("whole")
>>> open(os.path.join(d, "a.txt")).read()
'whole'
>>> os.mkfifo(os.path.join(d, "pipe"))
>>> try:
...     check_regular(os.path.join(d, "pipe"), "field TOML")
... except InputError as e:
...     print(e.message)
not a regular file (a FIFO): give a field TOML file
"""

from __future__ import annotations

import errno
import os
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from uavmap.errors import InputError, mode_kind


def file_kind(path: str | Path) -> str:
    """What ``path`` is: ``"file"``, ``"missing"`` or the kind of a non-regular entry (``"a FIFO"``).

    Symlinks are followed (a symlink to ``/dev/full`` is a character device); names too long for the
    file system are ``"missing"`` (the open that follows says why).
    """
    try:
        mode = os.stat(path).st_mode
    except OSError as e:
        if e.errno == errno.ENAMETOOLONG:
            return "a name too long"
        if e.errno == errno.ELOOP:
            return "a symlink loop"
        return "missing"
    return mode_kind(mode)


def check_regular(path: str | Path, what: str = "", field: str | None = None, *,
                  missing_ok: bool = True) -> None:
    """Refuse ``path`` if it exists and is not a regular file (or a symlink to one).

    Parameters
    ----------
    path : str or Path
        An input or output file.
    what : str
        What the file should be (``"journal"``), for the message.
    field : str, optional
        The option that named it.
    missing_ok : bool
        A missing file is fine (an output to create; an input's reader says it is missing).
    """
    kind = file_kind(path)
    if kind == "file" or (kind == "missing" and missing_ok):
        return
    noun = f"{what} file" if what else "regular file"
    if kind == "missing":
        raise InputError(f"no such {noun}", path, field=field)
    if kind == "a directory":
        raise InputError(f"is a directory, not a {noun}", path, field=field)
    if kind == "a name too long":
        raise InputError("file name too long (a name is at most 255 bytes)", path, field=field)
    if kind == "a symlink loop":
        raise InputError(f"is a symbolic link that loops (it never reaches a file): give a {noun}", path,
                         field=field)
    raise InputError(f"not a regular file ({kind}): give a {noun}", path, field=field)


def check_folder(path: str | Path, field: str | None = None, what: str = "folder") -> None:
    """Refuse a folder to create or write into when it, or a folder above it, is not a folder.

    ``--problems x.txt`` (a file), ``--journal notes.txt/j.jsonl`` (under a file) and ``--record
    a/b/r.jsonl`` (``a`` a file) are refused before anything is written, naming the entry at fault,
    instead of failing half-way with ``File exists`` or ``Not a directory``.
    """
    p = Path(path)
    for q in (p, *p.parents):
        kind = file_kind(q)
        if kind == "missing":
            continue
        if kind == "a directory":
            return
        if kind == "a name too long":
            raise InputError("file name too long (a name is at most 255 bytes)", q, field=field)
        if kind == "a symlink loop":
            raise InputError("is a symbolic link that loops, not a folder", q, field=field)
        noun = "is" if q == p else f"is above the {what} and is"
        raise InputError(f"{noun} {'a regular file' if kind == 'file' else kind}, not a folder", q,
                         field=field)


def write_error(e: OSError, path: str | Path, field: str | None = None) -> InputError:
    """The one-line error of a failed write to ``path``."""
    if isinstance(e, IsADirectoryError):
        return InputError("is a directory: cannot write a file there", path, field=field)
    return InputError(f"cannot write: {e.strerror or e}", path, field=field)


@contextmanager
def atomic_write(path: str | Path, field: str | None = None) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; on success it replaces ``path`` in one rename.

    A symlink to a regular file is written through (its target is replaced); a non-regular target
    is refused first (:func:`check_regular`). Any ``OSError`` becomes an
    :class:`~uavmap.errors.InputError` naming ``path``; the temporary file never stays behind.
    """
    target = Path(path)
    check_regular(target, field=field)
    if target.is_symlink():
        target = target.resolve()
    tmp = target.with_name(f".{target.name[:200]}.{os.getpid()}.tmp")
    try:
        yield tmp
        with open(tmp, "rb+") as f:
            os.fsync(f.fileno())
        os.replace(tmp, target)
    except OSError as e:
        raise write_error(e, path, field) from None
    finally:
        try:
            tmp.unlink()
        except OSError:
            pass


def write_text_atomic(path: str | Path, text: str, field: str | None = None) -> None:
    """Write ``text`` (UTF-8) to ``path`` whole or not at all (see :func:`atomic_write`)."""
    with atomic_write(path, field) as tmp:
        tmp.write_text(text, encoding="utf-8")



@contextmanager
def locked_folder(path: str | Path, field: str | None = "--out") -> Iterator[Path]:
    """Create ``path`` if needed and hold an exclusive lock on it for the ``with`` block.

    Two missions writing into one ``--out`` at any offset in time (one flying, one writing its
    report, one starting) cannot interleave: the second is refused with one line.

    Raises
    ------
    InputError
        If another process holds the folder, or it cannot be created.
    """
    import fcntl

    folder = Path(path)
    made = [q for q in (folder, *folder.parents) if not q.exists()]  # the folders this call creates
    try:
        folder.mkdir(parents=True, exist_ok=True)
        fd = os.open(folder, os.O_RDONLY | os.O_DIRECTORY)
    except OSError as e:
        raise write_error(e, folder, field) from None
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            raise InputError("the folder is in use by another running uavmap mission (flying or "
                             "writing its report); wait for it to end or choose another --out", folder,
                             field=field) from None
        yield folder
    except (InputError, OSError):  # refused before writing anything: the folders made for it go again
        for q in made:
            try:
                q.rmdir()  # only if still empty
            except OSError:
                break
        raise
    finally:
        os.close(fd)


def remove_stale_temporaries(folder: str | Path) -> None:
    """Remove the temporary files :func:`atomic_write` left in ``folder`` when its process was killed.

    Only ``.NAME.PID.tmp`` files whose process no longer runs are removed; call it while holding the
    folder (:func:`locked_folder`), so no live writer's file is touched.
    """
    for tmp in Path(folder).glob(".*.tmp"):
        pid = tmp.name.rsplit(".", 2)[-2]
        if not pid.isdigit() or int(pid) == os.getpid():
            continue
        try:
            os.kill(int(pid), 0)
        except ProcessLookupError:
            tmp.unlink(missing_ok=True)
        except OSError:
            continue
