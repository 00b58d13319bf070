"""The key of a derived reading model in the derivation cache (strapcal.model.derived).

The key (`model_key`) is the SHA-256 of the model's content: the format version, the
SymPy version, the kind, the view, the stand's kinematics (sequence, gravity
convention, lever arm) and the code of the derivation (`DERIVATION_FILES`:
symbolic.py, jacobian_source.py, this file and jacobians.py; their syntax trees
without docstrings and imports, so moving or reformatting the code keeps the key
and the caches). It is computed without importing SymPy, so a warm load never
waits on it; the file also records the SHA-256 of the expressions' srepr for audit.
The results file records it (through strapcal.fit.assemble.model_hash).
"""

from __future__ import annotations

from strapcal.model.derived import cache_directory, derivation_key
from strapcal.model.jacobian_source import FORMAT_VERSION, normalise_model
from strapcal.service import Stand

__all__ = ["DERIVATION_FILES", "cache_directory", "model_key", "stand_parts"]

# The modules whose code decides what a cached model holds.
DERIVATION_FILES = (
    "model/symbolic.py",
    "model/jacobian_source.py",
    "model/jacobian_cache.py",
    "model/jacobians.py",
)


def stand_parts(stand: Stand) -> tuple[str, ...]:
    """The stand's model content (site values are inputs, not content): the rotation
    sequence, the gravity convention and the lever arm (m)."""
    return (
        repr([(r.axis, r.angle, r.sign) for r in stand.sequence]),
        stand.gravity_convention,
        repr(tuple(float(x) for x in stand.lever_arm)),
    )


def model_key(stand: Stand, kind: str, view: str = "instant") -> str:
    """SHA-256 (hex) of the model's content (see the module docstring)."""
    kind, view = normalise_model(kind, view)
    return derivation_key(
        "jac", (FORMAT_VERSION, kind, view, *stand_parts(stand)), DERIVATION_FILES
    )
