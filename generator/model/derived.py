"""The derivation cache: SymPy products derived once, kept as NumPy source on disk.

Any symbolic product (reading models, Jacobians, the canonical H matrices, the
physical view's derivatives) is identified by a key, the SHA-256 of the model's
content: this format's version, the SymPy version, the product's name, the caller's
content parts (e.g. the stand's kinematics) and the code of the modules that derive
it (their syntax trees without docstrings and imports, so moving or reformatting the
code keeps the caches). The key is computed without importing SymPy.

A cache file `<name>-<key>.py` holds one header line and the generated source:

    # strapcal-derived <name> <key> sha256=<SHA-256 of the source> mac=<HMAC-SHA256>

The HMAC is keyed with a secret of this user (`.secret`, 32 random bytes, mode 0600,
created in the cache directory). `signed` writes and `verified` checks such a line
for any kind of cached file (`SignedFormat`: the protocol figures use it too,
strapcal.render.figure_cache). A cached file is executed only after its bytes are
read once and both the SHA-256 and the HMAC match: a file altered on disk (or written
by anyone without the secret) is never executed, only derived again and replaced.
The cache directory is `cache_dir`, else env STRAPCAL_CACHE_DIR, else
$XDG_CACHE_HOME/strapcal or ~/.cache/strapcal; it is safe to delete at any time.
"""

from __future__ import annotations

import ast
import hashlib
import hmac
import importlib.util
import os
import re
import stat
import tempfile
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from functools import cached_property, lru_cache
from pathlib import Path
from typing import Any

FORMAT_VERSION = "strapcal-derived-1"
PACKAGE_ROOT = Path(__file__).resolve().parent.parent  # the strapcal package
# The modules whose code decides how every cached product is stored and printed.
CACHE_FILES = ("model/derived.py", "model/numpy_source.py")
_SECRET_NAME = ".secret"
_MEMORY: dict[str, dict[str, Any]] = {}
# (file, derived now?) of every product this process took from disk or derived.
_LOADED: list[tuple[Path, bool]] = []


def cache_directory(cache_dir: str | os.PathLike[str] | None = None) -> Path:
    """Where cached products live: `cache_dir`, env STRAPCAL_CACHE_DIR, or the user cache."""
    if cache_dir is not None:
        return Path(cache_dir)
    env = os.environ.get("STRAPCAL_CACHE_DIR")
    if env:
        return Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "strapcal"


@lru_cache(maxsize=1)
def sympy_version() -> str:
    """The installed SymPy's version, read from its release file (no SymPy import)."""
    spec = importlib.util.find_spec("sympy")
    if spec is not None and spec.origin:
        try:
            text = (Path(spec.origin).parent / "release.py").read_text(encoding="utf-8")
            found = re.search(r"__version__\s*=\s*['\"]([^'\"]+)['\"]", text)
            if found:
                return found.group(1)
        except OSError:
            pass
    from importlib import metadata

    return metadata.version("sympy")


@lru_cache(maxsize=64)
def code_digest(relative: str) -> bytes:
    """What a module under the package does, not how its file looks: the syntax tree
    without docstrings, imports and positions. `relative`: a path relative to the
    package root, or a dotted module name (found without importing the module)."""
    try:
        if "/" in relative:
            path = PACKAGE_ROOT / relative
        else:
            spec = importlib.util.find_spec(relative)
            if spec is None or not spec.origin:
                raise OSError(relative)
            path = Path(spec.origin)
        source = path.read_bytes()
    except OSError:  # no source on disk (zipped install): the version must do
        from strapcal.version import __version__

        return f"{relative}:{__version__}".encode()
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


def derivation_key(name: str, parts: Iterable[str], code: Iterable[str]) -> str:
    """SHA-256 (hex) of a product's content: `parts` (the model) and the syntax trees
    of the modules `code` (paths relative to the package root) and of this cache."""
    h = hashlib.sha256()
    for p in (FORMAT_VERSION, sympy_version(), name, *parts):
        h.update(p.encode() + b"\0")
    for rel in (*code, *CACHE_FILES):
        h.update(code_digest(rel) + b"\0")
    return h.hexdigest()


def cached_namespace(
    name: str,
    key: str,
    derive: Callable[[], str],
    cache_dir: str | os.PathLike[str] | None = None,
    required: Iterable[str] = (),
) -> dict[str, Any]:
    """The namespace of product `name` with `key`: from memory, else from a verified
    cache file, else `derive()` (the NumPy source, built with SymPy) run and stored.
    `required`: names the namespace must define for a cached file to count."""
    directory = cache_directory(cache_dir)
    path = directory / f"{name}-{key}.py"
    memo = str(path)
    if memo in _MEMORY:
        return _MEMORY[memo]
    secret = _secret(directory)
    namespace = _load_verified(path, name, key, secret, tuple(required))
    _LOADED.append((path, namespace is None))
    if namespace is None:
        source = derive()
        namespace = _execute(source, str(path))
        if secret is not None:
            _store(path, _signed(name, key, source, secret))
    _MEMORY[memo] = namespace
    return namespace


def cache_file(name: str, key: str, cache_dir: str | os.PathLike[str] | None = None) -> Path:
    """The path of product `name`'s cache file (whether present or not)."""
    return cache_directory(cache_dir) / f"{name}-{key}.py"


def loaded_products() -> list[tuple[Path, bool]]:
    """(cache file, derived in this process?) of each product loaded so far."""
    return list(_LOADED)


def clear_memory() -> None:
    """Forget the products loaded in this process (the disk cache stays)."""
    _MEMORY.clear()
    _LOADED.clear()


def _execute(source: str, filename: str) -> dict[str, Any]:
    """Run generated source whose bytes this process derived or verified."""
    namespace: dict[str, Any] = {}
    exec(compile(source, filename, "exec"), namespace)  # verified above: our own text
    return namespace


@dataclass(frozen=True)
class SignedFormat:
    """The first line of a kind of signed cache file, `opening name key sha256=<hex>
    mac=<hex>closing`, and the `domain` that starts its HMAC message (a file of one
    kind never passes for another)."""

    opening: str
    closing: str = ""
    domain: str = ""

    @cached_property
    def header(self) -> re.Pattern[bytes]:
        """The first line, its groups: name, key, SHA-256, HMAC."""
        hex64 = "([0-9a-f]{64})"
        line = f"{re.escape(self.opening)} (\\S+) {hex64} sha256={hex64} mac={hex64}"
        return re.compile((line + re.escape(self.closing) + "\n").encode())

    def mac(self, secret: bytes, name: str, key: str, digest: str) -> str:
        """HMAC-SHA256 (hex) of the domain, name, key and the body's SHA-256."""
        message = f"{self.domain}{name}\0{key}\0{digest}".encode()
        return hmac.new(secret, message, hashlib.sha256).hexdigest()


DERIVED = SignedFormat("# strapcal-derived")


def signed(form: SignedFormat, name: str, key: str, body: bytes, secret: bytes) -> bytes:
    """`body` behind its header line: its SHA-256 and our HMAC of it."""
    digest = hashlib.sha256(body).hexdigest()
    head = f"{form.opening} {name} {key} sha256={digest} "
    head += f"mac={form.mac(secret, name, key, digest)}{form.closing}\n"
    return head.encode() + body


def verified(form: SignedFormat, data: bytes, name: str, key: str, secret: bytes) -> bytes | None:
    """The body of the file bytes `data` if its header names `name` and `key` and
    carries the body's own SHA-256 and our HMAC; None otherwise."""
    head = form.header.match(data)
    if head is None or head.group(1).decode() != name or head.group(2).decode() != key:
        return None
    body = data[head.end() :]
    digest = hashlib.sha256(body).hexdigest()
    ok = hmac.compare_digest(digest, head.group(3).decode()) and hmac.compare_digest(
        form.mac(secret, name, key, digest), head.group(4).decode()
    )
    return body if ok else None


def _signed(name: str, key: str, source: str, secret: bytes) -> bytes:
    return signed(DERIVED, name, key, source.encode("utf-8"), secret)


def _load_verified(
    path: Path, name: str, key: str, secret: bytes | None, required: tuple[str, ...]
) -> dict[str, Any] | None:
    """The namespace of `path` if its bytes carry this product's key, their own SHA-256
    and our HMAC; None (never executed) otherwise."""
    if secret is None:
        return None
    try:
        data = path.read_bytes()
    except OSError:
        return None
    body = verified(DERIVED, data, name, key, secret)
    if body is None:
        return None
    try:
        namespace = _execute(body.decode("utf-8"), str(path))
    except Exception:  # verified yet failing (e.g. another NumPy): derive again
        return None
    return namespace if all(k in namespace for k in required) else None


def _secret(directory: Path) -> bytes | None:
    """This user's cache secret (created once, mode 0600); None when the directory
    cannot hold one we trust (then nothing is read from or written to the cache)."""
    path = directory / _SECRET_NAME
    for _ in range(2):
        try:
            fd = os.open(path, os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0))
        except FileNotFoundError:
            _create_secret(directory, path)
            continue
        except OSError:
            return None
        with os.fdopen(fd, "rb") as fh:
            st = os.fstat(fh.fileno())
            ours = not hasattr(os, "getuid") or st.st_uid == os.getuid()
            if not stat.S_ISREG(st.st_mode) or not ours or st.st_mode & 0o077:
                return None  # someone else's or readable by others: do not trust it
            data = fh.read()
        return data if len(data) == 32 else None
    return None


def _create_secret(directory: Path, path: Path) -> None:
    try:
        directory.mkdir(parents=True, exist_ok=True)
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    except OSError:  # another process made it first, or a read-only cache
        return
    with os.fdopen(fd, "wb") as fh:
        fh.write(os.urandom(32))


def _store(path: Path, data: bytes) -> None:
    """Write atomically; a read-only cache only costs the next run a derivation."""
    tmp = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.stem[:12]}-", suffix=".tmp", dir=path.parent)
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.replace(tmp, path)
    except OSError:
        if tmp is not None and os.path.exists(tmp):
            os.unlink(tmp)
