"""The ``seasim`` command line.

Each sub-command lives in its own module of this package and exposes
``register(subparsers)``; it adds its parser and sets ``func`` to a function
``func(args) -> int``. Adding a command is adding a module name to
``_COMMAND_MODULES``. The commands are thin: they parse, call the library and
print; the physics lives in the library.
"""

from __future__ import annotations

import argparse
import importlib
import sys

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


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 1
    try:
        return int(args.func(args) or 0)
    except KeyboardInterrupt:
        print("seasim: interrupted", file=sys.stderr)
        return 130
    except (ValueError, FileNotFoundError) as exc:
        # Input errors (scenario, mesh, spectrum) are ValueError subclasses that
        # already say what was received and how to fix it: print them plainly.
        print(f"seasim {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
