"""Where the project's data and built artefacts live, and how files are written safely."""
from __future__ import annotations

import ast
import hashlib
import inspect
import os
import tempfile
from pathlib import Path
from types import ModuleType

# The corpora ship as package data beside the code, in a checkout and in an installed copy alike.
CORPORA_DIR = Path(__file__).resolve().parent.parent / "corpora"


def _user_dir(variable: str, xdg: str, default: str) -> Path:
    """A per-user directory: the variable if set, else handover/ in the XDG base directory."""
    if os.environ.get(variable):
        return Path(os.environ[variable])
    return Path(os.environ.get(xdg) or Path.home() / default) / "handover"


def cache_dir() -> Path:
    """Built models and caches (rebuilt when missing): HANDOVER_CACHE, else ~/.cache/handover."""
    path = _user_dir("HANDOVER_CACHE", "XDG_CACHE_HOME", ".cache")
    path.mkdir(parents=True, exist_ok=True)
    return path


def data_dir() -> Path:
    """What a user keeps (session logs): HANDOVER_DATA, else ~/.local/share/handover."""
    return _user_dir("HANDOVER_DATA", "XDG_DATA_HOME", ".local/share")


def write_atomic(path: Path, data: bytes) -> None:
    """Write via a temporary file and rename, so a crash never leaves half a file."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.")
    try:
        os.fchmod(fd, 0o644)  # mkstemp's 0600 would hide reports and models from other users
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def code_digest(modules: tuple[ModuleType, ...]) -> str:
    """A hash of what the modules' code does: their syntax trees without docstrings, so that an
    edited comment or docstring does not rebuild the models built with them."""
    digest = hashlib.sha256()
    for module in modules:
        tree = ast.parse(inspect.getsource(module))
        for node in ast.walk(tree):
            body = getattr(node, "body", None)
            if isinstance(body, list) and body and isinstance(body[0], ast.Expr) \
                    and isinstance(body[0].value, ast.Constant) and isinstance(body[0].value.value, str):
                node.body = body[1:] or [ast.Pass()]
        digest.update(ast.dump(tree).encode())
    return digest.hexdigest()
