"""Generated, cached RK4 loops: write the module text of ``seasim.kernels.integrator``
to a cache directory once, import it, and let numba cache its compiled code.

Directory: ``SEASIM_CACHE_DIR`` or ``~/.cache/seasim/loops``; file name: the hash of
the text and of the sources of every compiled function the loop can call
(``seasim/kernels``, ``seasim/forces``, ``seasim/simulator``), so a changed kernel set,
template or kernel body gives a new module: numba's own cache would not notice a
changed callee and would keep running the old machine code.  Written atomically
(temporary file + ``os.replace``) so parallel processes do not see half a file.
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
import sys
from pathlib import Path

from seasim.kernels.integrator import loop_source_for, six_dof_loop_source

_loaded: dict[str, object] = {}
_PACKAGE = Path(__file__).resolve().parents[1]
_CALLEE_DIRS = ("kernels", "forces", "simulator")


def _callee_digest() -> str:
    """sha256 of the sources of the packages whose compiled functions a loop calls."""
    h = hashlib.sha256()
    for sub in _CALLEE_DIRS:
        for path in sorted((_PACKAGE / sub).glob("*.py")):
            h.update(path.name.encode())
            h.update(path.read_bytes())
    return h.hexdigest()


_CALLEES = _callee_digest()


def cache_directory() -> Path:
    """Where generated loop modules live: $SEASIM_CACHE_DIR or ~/.cache/seasim/loops."""
    root = os.environ.get("SEASIM_CACHE_DIR")
    return Path(root) if root else Path.home() / ".cache" / "seasim" / "loops"


def _module_name(source: str) -> str:
    return f"seasim_loop_{hashlib.sha256((_CALLEES + source).encode()).hexdigest()[:16]}"


def load_generated_module(source: str):
    """Write (if needed) and import the module with this source text."""
    name = _module_name(source)
    if name in _loaded:
        return _loaded[name]
    directory = cache_directory()
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / f"{name}.py"
    if not path.is_file() or path.read_text() != source:
        tmp = path.with_suffix(f".tmp{os.getpid()}")
        tmp.write_text(source)
        os.replace(tmp, path)
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    _loaded[name] = module
    return module


def loop_is_compiled(sim) -> bool:
    """Is the time loop of this prepared simulation already compiled (in this process or in
    numba's cache on disk)?  False means the first chunk will compile it (minutes)."""
    source = six_dof_loop_source([f.kernel for f in sim.forces],
                                 {i: f.post_kernel for i, f in enumerate(sim.forces) if f.post_kernel is not None})
    name = _module_name(source)
    module = _loaded.get(name)
    if module is not None and module.rk4_run.signatures:
        return True
    return any((cache_directory() / "__pycache__").glob(f"{name}.rk4_run-*.nbi"))


def compiled_loop(kernels, post_kernels=None):
    """The compiled 6-DOF loop module (``rk4_run``) for these force kernels."""
    return load_generated_module(six_dof_loop_source(kernels, post_kernels))


def compiled_loop_for(derivative):
    """The compiled loop module whose ``rk4_run`` integrates ``derivative``."""
    return load_generated_module(loop_source_for(derivative))
