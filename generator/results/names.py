"""Names and orders shared by the results file's vectors and tables."""

from __future__ import annotations

FORMAT_VERSION = "1"
# Order of the per-stand-parameter vectors (names as in `StandAccuracy`): eq. (12).
STAND_PARAMETERS: tuple[str, ...] = (
    "g",
    "earth_rate",
    "rate",
    "latitude",
    "psi_i",
    "psi_m",
    "psi_o",
    "chi",
)
# Order of the per-channel-parameter vectors: eq. (13).
CHANNEL_PARAMETERS: tuple[str, ...] = ("mu", "beta", "tau", "rho", "epsilon", "alpha_x", "alpha_z")
# The canonical K row (degree 1), eq. (9).
CANONICAL_FEATURES: tuple[str, ...] = ("1", "a_x", "a_y", "a_z", "w_x", "w_y", "w_z")
