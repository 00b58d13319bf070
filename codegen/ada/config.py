"""Ada back end settings: the scalar type and what follows from it."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

Scalar = Literal["double", "float"]


@dataclass(frozen=True)
class AdaConfig:
    """`scalar`: "double" → Long_Float (default), "float" → Float (IEEE single
    with GNAT)."""

    scalar: Scalar = "double"

    def __post_init__(self) -> None:
        if self.scalar not in ("double", "float"):
            raise ValueError(f"scalar must be 'double' or 'float', not {self.scalar!r}")

    @property
    def real_type(self) -> str:
        """The Ada floating-point type the generated `Real` is a subtype of."""
        return "Float" if self.scalar == "float" else "Long_Float"
