"""Errors a user can cause, and how they are told.

Every mistake in a file or an argument a user gives becomes an :class:`InputError`: the CLI prints it
on one line (``uavmap: error: FILE:LINE: FIELD: what is wrong``) and exits with code 2, without a
traceback. Library code raises it with as much context as it knows.
"""

from __future__ import annotations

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
            where = self.path + (f":{self.line}" if self.line is not None else "") + ": "
        elif self.line is not None:
            where = f"line {self.line}: "
        if self.field is not None:
            where += f"{self.field}: "
        return (where + self.message).replace("\n", " ")

    def at(self, path: str | Path | None = None, field: str | None = None) -> InputError:
        """The same error, placed in a file or field if it had none yet."""
        return InputError(
            self.message,
            self.path if self.path is not None else path,
            self.line,
            self.field if self.field is not None else field,
        )
