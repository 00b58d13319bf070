"""Readings and their Jacobians as NumPy functions, derived once and cached on disk.

For a channel kind ("accelerometer", "gyro") and a position view ("instant":
k_c = 0, M at the given ψI; "full-turn": k_c = 1, see strapcal.model.symbolic),
SymPy derives the reading n, its partial derivatives with respect to the stand
parameters [g, Ω_E, Ω_c, φ, ψI, ψM, ψO, χ] (eq. 12) and the channel parameters
[μ, β, τ, ρ, ε, α_X, α_Z] (eq. 13); `sympy.cse` shares subexpressions and a
NumPy printer writes them as plain Python source.

Cache: one text file `jac-<model_hash>.py` per model in the cache directory
(argument `cache_dir`, else env STRAPCAL_CACHE_DIR, else $XDG_CACHE_HOME/strapcal
or ~/.cache/strapcal). It is safe to delete at any time; writers write a temp
file and `os.replace` it, so concurrent runs never see half a file. The key
(`model_hash`) is the SHA-256 of the model's content: the format version, the
SymPy version, the kind, the view, the stand's kinematics (sequence, gravity
convention, lever arm) and the code of the derivation (symbolic.py, this
file; its syntax tree without docstrings and imports, so moving or reformatting
the code keeps the key and the caches). It is computed without importing SymPy, so a warm load never waits on
it; the file also records the SHA-256 of the expressions' srepr for audit.
"""

from __future__ import annotations

import ast
import hashlib
import importlib.metadata
import os
import tempfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.model.kinematics import rate_of
from strapcal.service import Position, Stand

FORMAT_VERSION = "strapcal-jacobians-1"
STAND_PARAMETERS = ("g", "Omega_E", "Omega_c", "phi", "psi_I", "psi_M", "psi_O", "chi")
CHANNEL_PARAMETERS = ("mu", "beta", "tau", "rho", "epsilon", "alpha_X", "alpha_Z")
_ARGS = STAND_PARAMETERS + CHANNEL_PARAMETERS
_VIEW_ALIASES = {
    "instant": "instant",
    "static": "instant",
    "full-turn": "full-turn",
    "dynamic": "full-turn",
}
_MEMORY: dict[str, ChannelJacobians] = {}


@dataclass(frozen=True)
class StandValues:
    """The site and table constants: g (m/s^2), Ω_E (rad/s), φ (rad), χ (1)."""

    g: float
    earth_rate: float
    latitude: float
    chi: float = 1.0

    @classmethod
    def from_stand(cls, stand: Stand, chi: float = 1.0) -> StandValues:
        """The nominal values of `stand`."""
        return cls(stand.g, stand.earth_rate, stand.latitude, chi)


@dataclass(frozen=True)
class PositionArrays:
    """Per-position table angles ψI, ψM, ψO (rad) and rate Ω_c (rad/s), each (npos,)."""

    psi_i: np.ndarray
    psi_m: np.ndarray
    psi_o: np.ndarray
    omega_c: np.ndarray

    @classmethod
    def from_positions(cls, positions: Sequence[Position]) -> PositionArrays:
        """The plan's angles and commanded rates (strapcal.model.kinematics.rate_of)."""
        col = lambda f: np.array([f(p) for p in positions], dtype=float)  # noqa: E731
        return cls(
            col(lambda p: p.psi_i), col(lambda p: p.psi_m), col(lambda p: p.psi_o), col(rate_of)
        )

    def __len__(self) -> int:
        return int(np.asarray(self.psi_i).shape[0])


class ChannelJacobians:
    """Lambdified reading model of one channel kind and view.

    All three methods take (stand_values: StandValues, channel_values: (7,) in
    CHANNEL_PARAMETERS order — μ (SI), β (SI per reading unit), τ, ρ, ε, α_X,
    α_Z (rad) — and positions: PositionArrays of npos), vectorised over positions.
    For accelerometers τ, ρ, ε are the rate cross-sensitivity (nominally 0).
    """

    def __init__(
        self, kind: str, view: str, model_hash: str, namespace: dict[str, Any], source_file: str
    ) -> None:
        self.kind, self.view, self.model_hash = kind, view, model_hash
        self.source_file = source_file
        self._f: dict[str, Callable[..., tuple]] = {
            k: namespace[k] for k in ("reading", "d_stand", "d_channel")
        }

    def _call(
        self, name: str, sv: StandValues, cv: Sequence[float], pos: PositionArrays
    ) -> np.ndarray:
        ch = np.asarray(cv, dtype=float).reshape(-1)
        if ch.shape[0] != len(CHANNEL_PARAMETERS):
            raise ValueError(f"channel_values needs {len(CHANNEL_PARAMETERS)} values")
        args = (
            sv.g,
            sv.earth_rate,
            np.asarray(pos.omega_c, float),
            sv.latitude,
            np.asarray(pos.psi_i, float),
            np.asarray(pos.psi_m, float),
            np.asarray(pos.psi_o, float),
            sv.chi,
            *ch,
        )
        shape = np.broadcast(*args[2:7]).shape
        out = self._f[name](*args)
        return np.stack([np.broadcast_to(np.asarray(x, float), shape) for x in out], -1)

    def reading(
        self, stand_values: StandValues, channel_values: Sequence[float], positions: PositionArrays
    ) -> np.ndarray:
        """The reading n (LSB or tick ratio) at each position, (npos,)."""
        return self._call("reading", stand_values, channel_values, positions)[..., 0]

    def d_stand(
        self, stand_values: StandValues, channel_values: Sequence[float], positions: PositionArrays
    ) -> np.ndarray:
        """∂n/∂[g, Ω_E, Ω_c, φ, ψI, ψM, ψO, χ] (eq. 12), (npos, 8), reading units per SI."""
        return self._call("d_stand", stand_values, channel_values, positions)

    def d_channel(
        self, stand_values: StandValues, channel_values: Sequence[float], positions: PositionArrays
    ) -> np.ndarray:
        """∂n/∂[μ, β, τ, ρ, ε, α_X, α_Z] (eq. 13), (npos, 7), reading units per SI."""
        return self._call("d_channel", stand_values, channel_values, positions)


def cache_directory(cache_dir: str | os.PathLike[str] | None = None) -> Path:
    """Where cached models live: `cache_dir`, env STRAPCAL_CACHE_DIR, or the user cache."""
    if cache_dir is not None:
        return Path(cache_dir)
    env = os.environ.get("STRAPCAL_CACHE_DIR")
    if env:
        return Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "strapcal"


def _normalise(kind: str, view: str) -> tuple[str, str]:
    if kind not in ("accelerometer", "gyro"):
        raise StrapcalError(
            "",
            f"channel kind {kind!r}",
            "the measurement model exists for accelerometer and gyro channels",
        )
    if view not in _VIEW_ALIASES:
        raise StrapcalError("", f"view {view!r}", f"one of {sorted(_VIEW_ALIASES)}")
    return kind, _VIEW_ALIASES[view]


def model_key(stand: Stand, kind: str, view: str = "instant") -> str:
    """SHA-256 (hex) of the model's content (see the module docstring)."""
    kind, view = _normalise(kind, view)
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
    for name in ("symbolic.py", "jacobians.py"):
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


def model_jacobians(
    stand: Stand, kind: str, view: str = "instant", cache_dir: str | os.PathLike[str] | None = None
) -> ChannelJacobians:
    """The lambdified model of a channel `kind` for positions seen in `view`.

    `view`: "instant" (alias "static") or "full-turn" (alias "dynamic"). Loads
    the cached source if present and intact, else derives it (SymPy) and stores it.
    """
    kind, view = _normalise(kind, view)
    key = model_key(stand, kind, view)
    directory = cache_directory(cache_dir)
    memo = f"{directory}/{key}"
    if memo in _MEMORY:
        return _MEMORY[memo]
    path = directory / f"jac-{key}.py"
    namespace = _load(path, key)
    if namespace is None:
        source = generate_source(stand, kind, view, key)
        _store(path, source)
        namespace = _exec(source, str(path))
    jac = ChannelJacobians(kind, view, key, namespace, str(path))
    _MEMORY[memo] = jac
    return jac


def clear_memory() -> None:
    """Forget the models loaded in this process (the disk cache stays)."""
    _MEMORY.clear()


def _exec(source: str, filename: str) -> dict[str, Any]:
    namespace: dict[str, Any] = {}
    exec(compile(source, filename, "exec"), namespace)  # our own generated text
    return namespace


def _load(path: Path, key: str) -> dict[str, Any] | None:
    """The cached namespace, or None when missing, unreadable or not this model."""
    try:
        source = path.read_text(encoding="utf-8")
        namespace = _exec(source, str(path))
    except Exception:  # a damaged cache file must only cost a re-derivation
        return None
    ok = namespace.get("MODEL_HASH") == key and all(
        callable(namespace.get(k)) for k in ("reading", "d_stand", "d_channel")
    )
    return namespace if ok else None


def _store(path: Path, source: str) -> None:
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


def model_expressions(stand: Stand, kind: str, view: str) -> dict[str, list[Any]]:
    """The SymPy expressions of the model: reading [n], d_stand (8), d_channel (7)."""
    from strapcal.model import symbolic as S

    kind, view = _normalise(kind, view)
    try:
        n = S.model_reading(stand, kind, view)
    except ValueError as exc:
        raise StrapcalError("", "stand/kinematics", str(exc)) from exc
    return {
        "reading": [n],
        "d_stand": [n.diff(s) for s in S.STAND_SYMBOLS],
        "d_channel": [n.diff(s) for s in S.CHANNEL_SYMBOLS],
    }


def expression_hash(expressions: dict[str, list[Any]]) -> str:
    """SHA-256 of the expressions' srepr (recorded in the cached file)."""
    import sympy as sp

    h = hashlib.sha256()
    for name in sorted(expressions):
        for e in expressions[name]:
            h.update(sp.srepr(e).encode() + b"\0")
    return h.hexdigest()


def _function_source(name: str, exprs: list[Any]) -> str:
    """One Python function of the stand and channel parameters, after sympy.cse."""
    import sympy as sp
    from sympy.printing.numpy import NumPyPrinter

    printer = NumPyPrinter({"fully_qualified_modules": True})
    replacements, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("x"))
    lines = [f"def {name}({', '.join(_ARGS)}):"]
    lines += [f"    {sym} = {printer.doprint(e)}" for sym, e in replacements]
    lines.append(f"    return ({''.join(printer.doprint(e) + ', ' for e in reduced)})")
    return "\n".join(lines)


def generate_source(stand: Stand, kind: str, view: str, key: str) -> str:
    """The cached module's text: numpy import, hashes and the three functions."""
    import sympy as sp

    exprs = model_expressions(stand, kind, view)
    head = [
        f"# Generated by strapcal.model.jacobians ({FORMAT_VERSION}, sympy {sp.__version__}).",
        f"# Model: {kind}, view {view}. Do not edit; safe to delete.",
        "import numpy",
        "",
        f"MODEL_HASH = {key!r}",
        f"EXPR_SHA256 = {expression_hash(exprs)!r}",
        f"KIND = {kind!r}",
        f"VIEW = {view!r}",
        "",
    ]
    body = [_function_source(name, exprs[name]) for name in ("reading", "d_stand", "d_channel")]
    return "\n".join(head) + "\n" + "\n\n\n".join(body) + "\n"
