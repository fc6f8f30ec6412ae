"""The mission journal: one JSON object a line, appended and flushed as events happen.

A journal loses nothing: every event reaches the disk before the mission goes on, a truncated last
line (a crash mid-write) is skipped when reading, and a mission can be resumed from it
(:func:`uavmap.mission.resume_mission`).
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path
from typing import Any

from uavmap.errors import InputError


class Journal:
    """Append-only JSONL writer.

    Parameters
    ----------
    path : str or Path
        The journal file; created if missing, appended to otherwise.
    durable : bool
        ``fsync`` after every event, so even a power cut keeps what was written.
    """

    def __init__(self, path: str | Path, durable: bool = True) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        _drop_partial_tail(self.path)
        self._file = open(self.path, "a", encoding="utf-8")  # noqa: SIM115 - kept open on purpose
        self.durable = durable
        self.t0 = time.monotonic()

    def write(self, event: str, **data: Any) -> None:
        """Append one event and push it to the disk."""
        record = {"event": event, "t": round(time.monotonic() - self.t0, 4), **data}
        self._file.write(json.dumps(record, separators=(",", ":"), default=_jsonable) + "\n")
        self._file.flush()
        if self.durable:
            os.fsync(self._file.fileno())

    def close(self) -> None:
        """Close the file; later writes are an error."""
        self._file.close()

    def __enter__(self) -> Journal:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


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
    """All complete events of a journal, in order.

    A last line without its newline, or that does not parse, is a write cut short by a crash and is
    dropped; a bad line anywhere else means the file is not a journal and is an error.
    """
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as e:
        raise InputError(f"cannot read journal: {e.strerror}", p) from None
    lines = text.split("\n")
    events = []
    for n, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            rec = json.loads(line)
        except json.JSONDecodeError:
            if n >= len(lines) - 1:
                break
            raise InputError("not a uavmap journal (a line is not JSON)", p, n) from None
        if not isinstance(rec, dict) or "event" not in rec:
            raise InputError("not a uavmap journal (a line has no event)", p, n)
        events.append(rec)
    if not events or events[0]["event"] != "start":
        raise InputError("not a uavmap journal (it does not begin with a start event)", p, 1)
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
