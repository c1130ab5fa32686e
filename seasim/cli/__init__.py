"""The ``seasim`` command line.

Each sub-command lives in its own module of this package and exposes
``register(subparsers)``; it adds its parser and sets ``func`` to a function
``func(args) -> int``. Adding a command is adding a module name to
``_COMMAND_MODULES``. The commands are thin: they parse, call the library and
print; the physics lives in the library.

Errors: seasim's input errors (ValueError subclasses raised by seasim, hulls or spectra
code, which name the field, the value and the fix) and operating-system errors on a
named file (not found, not permitted, a folder where a file was expected) are printed
as one line and exit 2.  Anything else, including a ValueError raised inside a
third-party library, is a bug and keeps its traceback.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from pathlib import Path

_OWN_CODE = tuple(str(Path(__file__).resolve().parents[2] / name) for name in ("seasim", "hulls", "spectra"))

_COMMAND_MODULES = [
    "seasim.cli.hull",
    "seasim.cli.waves",
    "seasim.cli.validate",
    "seasim.cli.criteria",
    "seasim.cli.decay",
    "seasim.cli.stats",
    "seasim.cli.stability",
    "seasim.cli.run",
    "seasim.cli.replay",
    "seasim.cli.bem",
    "seasim.cli.ensemble",
    "seasim.cli.polar",
    "seasim.cli.verify",
    "seasim.cli.risk",
]


def build_parser() -> argparse.ArgumentParser:
    from seasim import __version__

    parser = argparse.ArgumentParser(
        prog="seasim",
        description=(
            "seasim: time-domain seakeeping simulation of ships in irregular seas, "
            "built to answer whether a ship rolls parametrically, how far and how often."
        ),
    )
    parser.add_argument("--version", action="version", version=f"seasim {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in _COMMAND_MODULES:
        importlib.import_module(name).register(sub)
    return parser


def _print_warning(message, category, filename, lineno, file=None, line=None) -> None:
    """Warnings in the command line: the message only, not the Python source line."""
    print(f"seasim: warning: {message}", file=file if file is not None else sys.stderr, flush=True)


def _raised_by_own_code(exc: BaseException) -> bool:
    """Was ``exc`` raised in seasim, hulls or spectra code (not inside a third-party library)?"""
    tb = exc.__traceback__
    last = None
    while tb is not None:
        last = tb
        tb = tb.tb_next
    return last is not None and str(Path(last.tb_frame.f_code.co_filename).resolve()).startswith(_OWN_CODE)


def user_error_message(exc: BaseException) -> str | None:
    """The one-line message for an input or file error; None for anything that is a bug."""
    if isinstance(exc, OSError) and getattr(exc, "filename", None) is not None:
        return f"{exc.filename}: {exc.strerror or exc}"
    if isinstance(exc, FileNotFoundError):
        return str(exc)
    if isinstance(exc, ValueError) and (type(exc).__module__.split(".")[0] in ("seasim", "hulls", "spectra")
                                        or _raised_by_own_code(exc)):
        return str(exc)
    return None


def _format_warning(message, category, filename, lineno, line=None) -> str:
    """A warning as its message only (the user did not write the line that raised it)."""
    return f"warning ({category.__name__}): {message}\n"


def main(argv: list[str] | None = None) -> int:
    import warnings

    warnings.formatwarning = _format_warning
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 1
    previous, warnings.showwarning = warnings.showwarning, _print_warning
    try:
        return int(args.func(args) or 0)
    except KeyboardInterrupt:
        print("seasim: interrupted", file=sys.stderr)
        return 130
    except (ValueError, OSError) as exc:
        message = user_error_message(exc)
        if message is None:
            raise
        print(f"seasim {args.command}: error: {message}", file=sys.stderr)
        return 2
    finally:
        warnings.showwarning = previous


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
