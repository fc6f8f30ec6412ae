"""The ``uavmap`` command line: thin wrappers that parse, call the library and print.

Each sub-module of :mod:`uavmap.cli` owns a few sub-commands and exposes ``register(subparsers)``;
heavy libraries are imported inside the handlers so ``uavmap --help`` stays instant.
Every :class:`~uavmap.errors.InputError` becomes one line on stderr and exit code 2.
"""

from __future__ import annotations

import argparse
import importlib
import sys
import warnings
from collections.abc import Sequence
from contextlib import AbstractContextManager, nullcontext
from typing import Any

from uavmap.cli.args import STRATEGY_LIST, strategy_list
from uavmap.errors import InputError, printable, shown_path
from uavmap.vehicle import VehicleError

COMMAND_MODULES = (
    "uavmap.cli.belief",
    "uavmap.cli.planning",
    "uavmap.cli.mission",
    "uavmap.cli.campaign",
    "uavmap.cli.sitl",
    "uavmap.cli.bench",
)


class _Help(argparse.HelpFormatter):
    """Help that always tells the default: written in the text, or appended when it is a value."""

    def _get_help_string(self, action: argparse.Action) -> str | None:
        text = action.help or ""
        if STRATEGY_LIST in text:
            text = text.replace(STRATEGY_LIST, strategy_list().replace("%", "%%"))
        if "default" in text.lower() or action.default is None or action.default is False \
                or action.default == argparse.SUPPRESS or action.required:
            return text
        return f"{text} (default %(default)s)"


class _Parser(argparse.ArgumentParser):
    """An argparse parser whose usage errors exit 2 with one line, like every other input error."""

    def __init__(self, *args: Any, **kw: Any) -> None:
        kw.setdefault("formatter_class", _Help)
        super().__init__(*args, **kw)

    def _print_message(self, message: str, file: Any = None) -> None:
        """Write help, version or usage; a failed write is raised (argparse would drop it silently
        and exit 0 with the answer lost), and :func:`main` makes it the one-line error, exit 2."""
        if message:
            (file or sys.stderr).write(message)

    def error(self, message: str) -> None:  # type: ignore[override]
        command = self.prog.removeprefix("uavmap").strip()
        sys.stderr.write(f"uavmap: error: {command + ': ' if command else ''}{message}\n")
        raise SystemExit(2)


def build_parser() -> argparse.ArgumentParser:
    """The full parser, with every installed command module's sub-commands."""
    parser = _Parser(prog="uavmap", description="Map crop-field weed abundance with an autonomous UAV "
                     "that replans online under a flight budget.")
    from uavmap import __version__

    parser.add_argument("--version", action="version", version=f"uavmap {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for name in COMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as e:
            if e.name == name:
                continue
            raise
        module.register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``uavmap`` console script."""
    from uavmap._lazy_deps import defer_configspace, defer_unused, plain_imports

    # the command line only (a library user's process is left alone): unified-planning imports
    # ConfigSpace (scipy.stats, ~1 s of CPU) for engine tuning and networkx for causal graphs, numba
    # scipy.linalg to learn that BLAS is there; each is imported when first used instead
    defer_configspace() if plain_imports() else defer_unused()
    from uavmap.environment import check_environment, keep_warnings_warnings

    try:
        check_environment()  # before the parser: building it imports numba, which reads NUMBA_*
    except InputError as e:
        return _fail(f"uavmap: error: {e.render()}", 2)
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as e:  # a usage error (one line already written, code 2), --help or --version
        code = e.code if isinstance(e.code, int) else 0
        if code == 0:  # the help or version must reach stdout, or it is an error like any answer's
            try:
                _flush_stdout()
            except BrokenPipeError:
                return 0
            except OSError as oe:
                return _fail(f"uavmap: error: {_os_error(oe)}", 2)
        return code
    except OSError as oe:  # --help or --version on a full stdout, or the usage error on a full stderr
        if isinstance(oe, BrokenPipeError):
            return 0
        return _fail(f"uavmap: error: {_os_error(oe)}", 2)
    if not getattr(args, "handler", None):
        parser.print_help()
        return 2
    empty = empty_option(parser, args)
    if empty is not None:  # "--out ''" would write into the working folder, "--planner ''" pick "auto"
        return _fail(f"uavmap: error: {empty}: is empty: give a value", 2)
    with warnings.catch_warnings(record=True) as caught:
        try:
            keep_warnings_warnings()
            with _compile_notice(args):
                code = int(args.handler(args) or 0)
            _flush_stdout()
        except InputError as e:  # the error is the one line: warnings on the way to it are noise
            return _fail(f"uavmap: error: {_with_option(e, parser, args).render()}", 2)
        except MemoryError:
            return _fail("uavmap: error: out of memory: the field, model or count asked for is too "
                         "large for this machine", 2)
        except VehicleError as e:
            return _fail(f"uavmap: vehicle error: {e}", 1)
        except KeyboardInterrupt:
            return _fail("uavmap: interrupted", 130)
        except BrokenPipeError:
            return 0
        except OSError as e:  # a file or the output that cannot be written (disk full, name too long)
            return _fail(f"uavmap: error: {_os_error(e, parser, args)}", 2)
        except RecursionError:
            return _fail("uavmap: error: an input is nested too deeply to be read", 2)
    for w in caught:  # a command that succeeded shows its warnings, after its output
        try:
            warnings.showwarning(w.message, w.category, w.filename, w.lineno)
        except OSError:
            break
    if argv is None and getattr(args, "fast_exit", False):
        _exit_now(code)
    return code


def _with_option(e: InputError, parser: argparse.ArgumentParser, args: argparse.Namespace) -> InputError:
    """``e`` with the option that named its file, when it says nothing of a line or a field.

    ``--evidence NAME`` of 256 bytes is refused for its name, shown cut: the line still names
    ``--evidence``.
    """
    if e.path is None or e.line is not None or e.field is not None:
        return e
    option = option_naming(parser, args, e.path)
    return e if option is None else e.at(field=option)


def _command_actions(parser: argparse.ArgumentParser, args: argparse.Namespace) -> list[argparse.Action]:
    """The options and positionals of the command ``args`` is of."""
    for a in parser._actions:
        if isinstance(a, argparse._SubParsersAction) and getattr(args, "command", None) in a.choices:
            return list(a.choices[args.command]._actions)
    return list(parser._actions)


def _option_name(a: argparse.Action) -> str:
    return a.option_strings[0] if a.option_strings else str(a.metavar or a.dest).upper()


def option_naming(parser: argparse.ArgumentParser, args: argparse.Namespace, value: str) -> str | None:
    """The option (or positional's metavar) of the chosen command whose value is ``value``, if one."""
    for a in _command_actions(parser, args):
        if not a.dest or a.dest == argparse.SUPPRESS:
            continue
        given = getattr(args, a.dest, None)
        values = given if isinstance(given, list) else [given]
        if any(isinstance(v, str) and v == value for v in values):
            return _option_name(a)
    return None


OUTPUT_DESTS = ("out", "journal", "problems", "record")
"""The options that name files or folders a command writes."""


def _outputs_given(parser: argparse.ArgumentParser, args: argparse.Namespace) -> list[str]:
    """``--out DIR``, ``--journal FILE``, ... as given to this command (for an error that names no file)."""
    out = []
    for a in _command_actions(parser, args):
        value = getattr(args, a.dest, None) if a.dest in OUTPUT_DESTS else None
        if isinstance(value, str) and value:
            out.append(f"{_option_name(a)} {shown_path(printable(value))}")
    return out


def empty_option(parser: argparse.ArgumentParser, args: argparse.Namespace) -> str | None:
    """The first option (or positional) given an empty or blank string, if one: no option takes one."""
    for a in _command_actions(parser, args):
        if not a.dest or a.dest == argparse.SUPPRESS or a.default == getattr(args, a.dest, None):
            continue
        given = getattr(args, a.dest, None)
        values = given if isinstance(given, list) else [given]
        if any(isinstance(v, str) and not v.strip() for v in values):
            return _option_name(a)
    return None


class _OutputError(OSError):
    """Standard output could not take the command's answer (``> /dev/full``, a closed descriptor)."""


def _flush_stdout() -> None:
    """Push the answer out now, so a failed write is an error of this command, not of the exit.

    On failure the descriptor is pointed at ``/dev/null`` so the interpreter's own flush at exit
    does not fail again (and turn exit 2 into 120).
    """
    import os

    try:
        sys.stdout.flush()
    except BrokenPipeError:
        raise
    except OSError as e:
        try:
            fd = sys.stdout.fileno()
            os.dup2(os.open(os.devnull, os.O_WRONLY), fd)
        except (OSError, ValueError, AttributeError):
            pass
        raise _OutputError(e.errno, e.strerror) from None


def _os_error(e: OSError, parser: argparse.ArgumentParser | None = None,
              args: argparse.Namespace | None = None) -> str:
    """One line for an operating-system error no reader turned into an :class:`InputError`: the file
    (cut if long) and, when the command line named it, its option."""
    if isinstance(e, _OutputError):
        return f"cannot write the output: {e.strerror or e}"
    if e.filename is None and e.errno is not None:  # a write that failed half-way names no file
        given = _outputs_given(parser, args) if parser is not None and args is not None else []
        where = f" ({', '.join(given)})" if given else ""
        return printable(f"cannot write the output{where}: {e.strerror or e}")
    error = InputError(str(e.strerror or e), str(e.filename))
    if parser is not None and args is not None:
        error = _with_option(error, parser, args)
    return error.render()


def _fail(line: str, code: int) -> int:
    """Say ``line`` on stderr (if stderr can still be written) and return ``code``."""
    try:
        sys.stderr.write(line + "\n")
        sys.stderr.flush()
    except OSError:
        pass
    return code


def _exit_now(code: int) -> None:
    """End a one-shot command's process now, its output flushed, without tearing the interpreter down.

    Freeing numba's and unified-planning's objects one by one at exit costs ``uavmap plan`` about
    0.3 s of CPU (``uavmap bench plan``); the command has nothing left to clean up (engines'
    temporary files and processes are closed before it prints). Only for the console script
    (``argv is None``): a caller of :func:`main` gets its return value.
    """
    import os

    from uavmap._lazy_deps import plain_imports

    if plain_imports():
        return
    try:
        sys.stdout.flush()
        sys.stderr.flush()
    except (BrokenPipeError, OSError):
        pass
    os._exit(code)


def _compile_notice(args: argparse.Namespace) -> AbstractContextManager[None]:
    """Say so when numba starts compiling (a fresh checkout waits ~30 s, once).

    Commands that run compiled kernels say ``set_defaults(compiles=True)``; ``--quiet`` silences the
    notice.
    """
    if getattr(args, "compiles", False) and not getattr(args, "quiet", False):
        from uavmap.compile_notice import announce_compiles

        return announce_compiles()
    return nullcontext()


if __name__ == "__main__":
    raise SystemExit(main())
