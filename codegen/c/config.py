"""C back end settings: the scalar type and what follows from it."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

Scalar = Literal["double", "float"]


@dataclass(frozen=True)
class CConfig:
    """`scalar`: the C type of every real (double by default). `float` prints
    9-digit literals with an `f` suffix and calls the `f` math functions."""

    scalar: Scalar = "double"

    def __post_init__(self) -> None:
        if self.scalar not in ("double", "float"):
            raise ValueError(f"scalar must be 'double' or 'float', not {self.scalar!r}")

    @property
    def math_suffix(self) -> str:
        """Suffix of <math.h> functions for the scalar (sqrt / sqrtf)."""
        return "f" if self.scalar == "float" else ""
