"""The on-disk cache of derived reading models: its directory, key and files.

Cache: one text file `jac-<model_hash>.py` per model in the cache directory
(argument `cache_dir`, else env STRAPCAL_CACHE_DIR, else $XDG_CACHE_HOME/strapcal
or ~/.cache/strapcal). It is safe to delete at any time; writers write a temp
file and `os.replace` it, so concurrent runs never see half a file. The key
(`model_hash`) is the SHA-256 of the model's content: the format version, the
SymPy version, the kind, the view, the stand's kinematics (sequence, gravity
convention, lever arm) and the code of the derivation (`DERIVATION_FILES`:
symbolic.py, jacobian_source.py, this file and jacobians.py; their syntax trees
without docstrings and imports, so moving or reformatting the code keeps the key
and the caches). It is computed without importing SymPy, so a warm load never
waits on it; the file also records the SHA-256 of the expressions' srepr for audit.
"""

from __future__ import annotations

import ast
import hashlib
import importlib.metadata
import os
import tempfile
from pathlib import Path
from typing import Any

from strapcal.model.jacobian_source import FORMAT_VERSION, normalise_model
from strapcal.service import Stand

# The modules whose code decides what a cached model holds (siblings of this file).
DERIVATION_FILES = ("symbolic.py", "jacobian_source.py", "jacobian_cache.py", "jacobians.py")


def cache_directory(cache_dir: str | os.PathLike[str] | None = None) -> Path:
    """Where cached models live: `cache_dir`, env STRAPCAL_CACHE_DIR, or the user cache."""
    if cache_dir is not None:
        return Path(cache_dir)
    env = os.environ.get("STRAPCAL_CACHE_DIR")
    if env:
        return Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "strapcal"


def model_key(stand: Stand, kind: str, view: str = "instant") -> str:
    """SHA-256 (hex) of the model's content (see the module docstring)."""
    kind, view = normalise_model(kind, view)
    h = hashlib.sha256()
    here = Path(__file__).parent
    parts = [
        FORMAT_VERSION,
        importlib.metadata.version("sympy"),
        kind,
        view,
        repr([(r.axis, r.angle, r.sign) for r in stand.sequence]),
        stand.gravity_convention,
        repr(tuple(float(x) for x in stand.lever_arm)),
    ]
    for p in parts:
        h.update(p.encode() + b"\0")
    for name in DERIVATION_FILES:
        try:
            h.update(_code_digest((here / name).read_bytes()))
        except OSError:  # no source on disk (zipped install): the version must do
            from strapcal.version import __version__

            h.update(f"{name}:{__version__}".encode())
    return h.hexdigest()


def _code_digest(source: bytes) -> bytes:
    """What the derivation does, not how its file looks: the syntax tree without
    docstrings, imports and positions."""
    tree = ast.parse(source)
    for node in ast.walk(tree):
        body = getattr(node, "body", None)
        if not isinstance(body, list):
            continue
        kept = [n for n in body if not isinstance(n, (ast.Import, ast.ImportFrom))]
        if (
            kept
            and isinstance(kept[0], ast.Expr)
            and isinstance(kept[0].value, ast.Constant)
            and isinstance(kept[0].value.value, str)
        ):
            kept = kept[1:]
        body[:] = kept or [ast.Pass()]
    return ast.dump(tree, annotate_fields=False).encode()


def exec_source(source: str, filename: str) -> dict[str, Any]:
    """Run a cached model's text (our own generated source) and return its namespace."""
    namespace: dict[str, Any] = {}
    exec(compile(source, filename, "exec"), namespace)  # our own generated text
    return namespace


def load_cached(path: Path, key: str) -> dict[str, Any] | None:
    """The cached namespace, or None when missing, unreadable or not this model."""
    try:
        source = path.read_text(encoding="utf-8")
        namespace = exec_source(source, str(path))
    except Exception:  # a damaged cache file must only cost a re-derivation
        return None
    ok = namespace.get("MODEL_HASH") == key and all(
        callable(namespace.get(k)) for k in ("reading", "d_stand", "d_channel")
    )
    return namespace if ok else None


def store_source(path: Path, source: str) -> None:
    """Write atomically; a read-only cache only costs the next run a derivation."""
    tmp = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=".jac-", suffix=".tmp", dir=path.parent)
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(source)
        os.replace(tmp, path)
    except OSError:
        if tmp is not None and os.path.exists(tmp):
            os.unlink(tmp)
