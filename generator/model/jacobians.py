"""Readings and their Jacobians as NumPy functions, derived once and cached on disk.

`model_jacobians` gives the model of a channel kind ("accelerometer", "gyro") in a
position view ("instant", "full-turn"): the reading n and its derivatives with
respect to the stand parameters (eq. 12) and the channel parameters (eq. 13),
derived by strapcal.model.jacobian_source and kept as text in the on-disk cache of
strapcal.model.derived (key: strapcal.model.jacobian_cache.model_key).
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike
from strapcal.model import derived
from strapcal.model.jacobian_cache import model_key
from strapcal.model.jacobian_source import CHANNEL_PARAMETERS, generate_source, normalise_model
from strapcal.model.kinematics import rate_of
from strapcal.service import Position, Stand

_MEMORY: dict[tuple[str, str], ChannelJacobians] = {}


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

    def _call(self, name: str, sv: StandValues, cv: ArrayLike, pos: PositionArrays) -> np.ndarray:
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
        self, stand_values: StandValues, channel_values: ArrayLike, positions: PositionArrays
    ) -> np.ndarray:
        """The reading n (LSB or tick ratio) at each position, (npos,)."""
        return self._call("reading", stand_values, channel_values, positions)[..., 0]

    def d_stand(
        self, stand_values: StandValues, channel_values: ArrayLike, positions: PositionArrays
    ) -> np.ndarray:
        """∂n/∂[g, Ω_E, Ω_c, φ, ψI, ψM, ψO, χ] (eq. 12), (npos, 8), reading units per SI."""
        return self._call("d_stand", stand_values, channel_values, positions)

    def d_channel(
        self, stand_values: StandValues, channel_values: ArrayLike, positions: PositionArrays
    ) -> np.ndarray:
        """∂n/∂[μ, β, τ, ρ, ε, α_X, α_Z] (eq. 13), (npos, 7), reading units per SI."""
        return self._call("d_channel", stand_values, channel_values, positions)


def model_jacobians(
    stand: Stand, kind: str, view: str = "instant", cache_dir: str | os.PathLike[str] | None = None
) -> ChannelJacobians:
    """The lambdified model of a channel `kind` for positions seen in `view`.

    `view`: "instant" (alias "static") or "full-turn" (alias "dynamic"). Loads
    the cached source if present and intact, else derives it (SymPy) and stores it.
    """
    kind, view = normalise_model(kind, view)
    key = model_key(stand, kind, view)
    path = derived.cache_file("jac", key, cache_dir)
    if (str(path), key) not in _MEMORY:
        namespace = derived.cached_namespace(
            "jac",
            key,
            lambda: generate_source(stand, kind, view, key),
            cache_dir,
            ("reading", "d_stand", "d_channel"),
        )
        _MEMORY[(str(path), key)] = ChannelJacobians(kind, view, key, namespace, str(path))
    return _MEMORY[(str(path), key)]


def clear_memory() -> None:
    """Forget the models loaded in this process (the disk cache stays)."""
    _MEMORY.clear()
    derived.clear_memory()
