"""What ``uavmap mission`` says while a real (MAVLink) vehicle flies: one line per phase.

The vehicle reports its phases through its ``log(phase, message)`` hook (connect, waiting for a
position, arming and each reason it was refused, take-off, link loss and reconnection, RTL,
landing); the executor's progress hook adds one line per observation. Each line goes to the
terminal (stderr) and, as a ``vehicle`` event, to the mission's journal, so a journal tells the
same story as the terminal did.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path
from typing import Any, TextIO


class FlightLog:
    """The vehicle's ``log`` hook and an observation line per progress call.

    Parameters
    ----------
    journal : path, optional
        The mission's journal; events are appended to it (opened at the first event, after the
        mission has set its journal up).
    echo : bool
        Print the lines (``--quiet`` turns them off).
    out : file
        Where lines are printed.
    """

    def __init__(self, journal: str | Path | None, echo: bool = True, out: TextIO = sys.stderr) -> None:
        self.path = Path(journal) if journal is not None else None
        self.echo = echo
        self.out = out
        self.t0 = time.monotonic()
        self._journal: Any = None
        self._seen: int | None = None

    def __call__(self, phase: str, message: str) -> None:
        """The vehicle's hook: print ``[t] phase: message`` and journal it."""
        self._emit(phase, message)

    def _emit(self, phase: str, message: str, **data: Any) -> None:
        if self.echo:
            self.out.write(f"  {time.monotonic() - self.t0:6.1f} s  {phase:<8} {message}\n")
            self.out.flush()
        if self.path is not None:
            if self._journal is None:
                from uavmap.mission.journal import Journal

                self._journal = Journal(self.path)
            self._journal.write("vehicle", phase=phase, message=message, **data)

    def observed(self, m: Any) -> None:
        """The executor's progress hook (called after each observation): a line per new one."""
        if self._seen is None:  # the first call: one new observation (a resume replays the rest)
            self._seen = len(m.observed) - 1
        for i in range(self._seen, len(m.observed)):
            plot, cls = m.observed[i], m.classes[i]
            x, y = m.field.centers[plot]
            self._emit("observe", f"observation {i + 1}: plot {plot} at ({x:.1f}, {y:.1f}) m is class {cls}; "
                                  f"energy {m.energy_m:.1f} m", plot=int(plot))
        self._seen = len(m.observed)

    def close(self) -> None:
        """Close the journal writer."""
        if self._journal is not None:
            self._journal.close()
            self._journal = None
