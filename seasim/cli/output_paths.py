"""Output paths checked before any work: a long run must not end in a file it cannot write.

``check_output_file(path, option)`` and ``check_output_directory(path, option)`` create
the missing parent folders, try to create (and remove) a file there, and raise
:class:`OutputPathError` (a ValueError naming the option, the path, the problem and the
fix) when the path is a directory, sits under a file, cannot be written, or (with
``overwrite=False``) already holds a result.  ``default_output_path`` is the one rule
for default output paths of every command.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path


def default_output_path(scenario, filename: str) -> Path:
    """Where a command writes ``filename`` by default: the scenario's ``[outputs] directory``
    taken relative to the working directory (as every shell tool does), not to the scenario's
    folder."""
    return Path(scenario.outputs.directory) / filename


class OutputPathError(ValueError):
    """An output path cannot be written (or would overwrite a result without being asked)."""


def _writable_directory(directory: Path, option: str, path: Path) -> None:
    for parent in [directory, *directory.parents]:
        if parent.exists() and not parent.is_dir():
            raise OutputPathError(f"{option} {path}: {parent} is a file, not a folder; choose another path")
        if parent.exists():
            break
    try:
        directory.mkdir(parents=True, exist_ok=True)
        fd, probe = tempfile.mkstemp(prefix=".seasim-write-test-", dir=directory)
        os.close(fd)
        os.unlink(probe)
    except OSError as exc:
        raise OutputPathError(f"{option} {path}: cannot write into {directory} ({exc.strerror or exc}); choose a "
                              "folder you can write to") from None


def check_output_file(path: Path, option: str, *, overwrite: bool = True) -> Path:
    """Check that ``path`` can be written as a file; with overwrite=False an existing file is refused."""
    path = Path(path)
    if path.is_dir():
        raise OutputPathError(f"{option} {path}: is an existing folder; give a file name, e.g. "
                              f"{path / 'result'}{path.suffix or '.h5'}")
    if path.exists() and not overwrite:
        raise OutputPathError(f"{option} {path}: a result file is already there; pass --overwrite to replace it "
                              "or -o to write elsewhere")
    if path.exists() and not os.access(path, os.W_OK):
        raise OutputPathError(f"{option} {path}: the existing file is read-only; choose another path")
    _writable_directory(path.parent if str(path.parent) else Path("."), option, path)
    return path


def check_output_directory(path: Path, option: str) -> Path:
    """Check that ``path`` is (or can be made) a folder that can be written into."""
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise OutputPathError(f"{option} {path}: is a file, not a folder; give a folder for the plots")
    _writable_directory(path, option, path)
    return path
