"""The mission journal: one JSON object a line, appended and flushed as events happen.

A journal loses nothing and is never shared:

- every event reaches the disk before the mission goes on; a truncated last line (a crash
  mid-write) is skipped when reading and trimmed before appending;
- every event carries its number ``seq`` (0 for ``start``), so lines deleted or moved in the middle
  are detected and refused with the line (journals written before ``seq`` existed are still read);
- a writer holds an exclusive lock (``flock``) on the file for as long as it is open, so a second
  mission or a second resume of the same journal is refused instead of interleaving events;
- a new mission never appends to another's journal, nor moves it silently: a finished one is
  refused unless the caller asks to replace it (``mission --force``), then kept beside as
  ``NAME.1.jsonl`` (``.2``, ...); an unfinished one is refused (resume it);
- the journal must be a regular file: ``/dev/null``, a FIFO or a device is refused.
"""

from __future__ import annotations

import fcntl
import json
import os
import time
from pathlib import Path
from typing import IO, Any

from uavmap.errors import InputError, read_text


class Journal:
    """Append-only JSONL writer holding an exclusive lock on its file.

    Parameters
    ----------
    path : str or Path
        The journal file; created if missing, appended to otherwise.
    durable : bool
        ``fsync`` after every event, so even a power cut keeps what was written.
    fresh : bool
        A new mission: a journal already at ``path`` is refused (an unfinished one: resume it; a
        finished one: unless ``replace``). Otherwise (a resume) events are appended.
    replace : bool
        With ``fresh``: a finished journal at ``path`` is kept as ``NAME.N.jsonl`` and a new one
        begun.

    Raises
    ------
    InputError
        If another process holds the journal, if ``path`` is not a regular file (a directory,
        ``/dev/null``, a FIFO), or (``fresh``) if a mission's journal is there. Nothing is changed
        then.
    """

    def __init__(self, path: str | Path, durable: bool = True, *, fresh: bool = False,
                 replace: bool = False) -> None:
        from uavmap.files import check_regular

        self.path = Path(path)
        check_regular(self.path, "journal", "--journal")
        self.replace = replace
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise InputError(f"cannot create the journal's folder: {e.strerror}", self.path,
                             field="--journal") from None
        self._file = _open_locked(self.path)
        if fresh and self.path.stat().st_size > 0:
            self._file = self._keep_finished()
        self.durable = durable
        self.t0 = time.monotonic()
        self.seq = _next_seq(self.path)
        self._tail_checked = False
        _WRITERS[_key(self.path)] = self

    @classmethod
    def attach(cls, path: str | Path) -> tuple[Journal, bool]:
        """The writer of ``path``: this process's open one if there is one (``owned`` false: do not
        close it), else a new appending one (``owned`` true). Two writers of one file in one process
        would number events twice and fight over the lock."""
        open_one = _WRITERS.get(_key(Path(path)))
        if open_one is not None:
            return open_one, False
        return cls(path), True

    def _keep_finished(self) -> IO[str]:
        """Move a finished journal aside (under our lock) and lock a new empty one in its place."""
        try:
            finished = any(e["event"] == "end" for e in read_journal(self.path))
        except InputError:
            finished = False
        if not finished:
            self._file.close()
            raise InputError("an unfinished mission's journal is here: resume it with --resume, or "
                             "choose another --out/--journal", self.path)
        if not self.replace:
            self._file.close()
            raise InputError("a finished mission's journal is here (with its report, if it had --out): "
                             "choose another --out/--journal, or give --force to keep it as "
                             f"{self.path.stem}.N{self.path.suffix} and replace the report", self.path)
        n = 1
        while (kept := self.path.with_name(f"{self.path.stem}.{n}{self.path.suffix}")).exists():
            n += 1
        self.path.rename(kept)
        self._file.close()
        return _open_locked(self.path)

    def write(self, event: str, **data: Any) -> None:
        """Append one event and push it to the disk."""
        if not self._tail_checked:
            _drop_partial_tail(self.path)
            self._tail_checked = True
        record = {"event": event, "seq": self.seq, "t": round(time.monotonic() - self.t0, 4), **data}
        try:
            self._file.write(json.dumps(record, separators=(",", ":"), default=_jsonable) + "\n")
            self._file.flush()
            if self.durable:
                os.fsync(self._file.fileno())
        except OSError as e:  # a full disk or a file-size limit: the journal names itself
            from uavmap.files import write_error

            raise write_error(e, self.path, "--journal") from None
        self.seq += 1

    @property
    def closed(self) -> bool:
        """Whether :meth:`close` was called."""
        return self._file.closed

    def close(self) -> None:
        """Close the file and release the lock; later writes are an error."""
        if _WRITERS.get(_key(self.path)) is self:
            del _WRITERS[_key(self.path)]
        try:
            self._file.close()
        except OSError:  # what a failed write left in the buffer cannot be written either
            pass

    def __enter__(self) -> Journal:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


_WRITERS: dict[str, Journal] = {}
"""The journals this process has open, by resolved path (see :meth:`Journal.attach`)."""


def _key(path: Path) -> str:
    return str(path.resolve())


def _open_locked(path: Path) -> IO[str]:
    """Open ``path`` for appending with an exclusive lock, or refuse if another process holds it."""
    try:
        f = open(path, "a", encoding="utf-8")  # noqa: SIM115 - kept open on purpose, with its lock
    except OSError as e:
        raise InputError(f"cannot open the journal: {e.strerror}", path, field="--journal") from None
    try:
        fcntl.flock(f.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        f.close()
        raise InputError("the journal is in use by another running uavmap mission; wait for it to end "
                         "or choose another --out/--journal", path) from None
    return f


def journal_in_use(path: str | Path) -> bool:
    """Whether a running mission holds the journal at ``path`` (its lock is taken)."""
    try:
        fd = os.open(path, os.O_RDONLY)
    except OSError:
        return False
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        fcntl.flock(fd, fcntl.LOCK_UN)
        return False
    except OSError:
        return True
    finally:
        os.close(fd)


def _next_seq(path: Path) -> int:
    """The number the next event of the journal at ``path`` gets (0 for a new journal)."""
    if path.stat().st_size == 0:
        return 0
    events = read_journal(path)
    return int(events[-1].get("seq", len(events) - 1)) + 1


def _drop_partial_tail(path: Path) -> None:
    """Cut a last line that a crash left without its newline, so appending starts on a fresh line.

    Only bytes that never formed a complete event are removed.
    """
    if not path.exists() or path.stat().st_size == 0:
        return
    with open(path, "rb+") as f:
        data = f.read()
        if data.endswith(b"\n"):
            return
        f.truncate(data.rfind(b"\n") + 1)


def read_journal(path: str | Path) -> list[dict[str, Any]]:
    """All complete events of a journal, in order (see :func:`read_journal_lines`)."""
    return [e for _, e in read_journal_lines(path)]


def read_journal_lines(path: str | Path) -> list[tuple[int, dict[str, Any]]]:
    """All complete events of a journal with the 1-based line each stands on.

    A last line without its newline, or that does not parse, is a write cut short by a crash and is
    dropped; a bad line anywhere else means the file is not a journal and is an error, and so is an
    event whose number does not follow the one before (lines deleted or moved).
    """
    p = Path(path)
    if p.is_dir():
        raise InputError("is a directory, not a journal file", p)
    text = read_text(p, "uavmap journal")
    lines = text.split("\n")
    events: list[tuple[int, dict[str, Any]]] = []
    numbered = False
    for n, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            rec = json.loads(line)
        except (json.JSONDecodeError, RecursionError):
            if n >= len(lines) - 1:
                break
            raise InputError("not a uavmap journal (a line is not JSON)", p, n) from None
        if not isinstance(rec, dict) or not isinstance(rec.get("event"), str):
            raise InputError("not a uavmap journal (a line has no event)", p, n)
        if "seq" in rec or numbered:
            seq = rec.get("seq")
            if type(seq) is not int or seq != len(events):
                raise InputError(f"event number {seq!r} where {len(events)} was due: lines of the journal "
                                 "were deleted, moved or edited; it cannot be resumed", p, n)
            numbered = True
        events.append((n, rec))
    if not events or events[0][1]["event"] != "start":
        raise InputError("not a uavmap journal (it does not begin with a start event)", p, 1)
    if not isinstance(events[0][1].get("config"), dict):
        raise InputError("not a uavmap journal (its start event has no config)", p, events[0][0])
    return events


def _jsonable(o: Any) -> Any:
    """numpy scalars and arrays to plain JSON."""
    if hasattr(o, "tolist"):
        return o.tolist()
    if isinstance(o, (set, frozenset)):
        return sorted(o)
    if isinstance(o, Path):
        return str(o)
    raise TypeError(f"{type(o).__name__} is not JSON serialisable")
