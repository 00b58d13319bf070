"""Errors of the canonical parameters: the H matrices of eq. (16)–(17).

Each canonical parameter p = f(Ȳ_1 … Ȳ_k) is a function of position means. SymPy
differentiates the very formulas of `strapcal.analysis.canonical.formulas` (they are written over
plain arithmetic) with respect to the means — H of eq. (16) — and the position
means' model Ȳ_k(s) = K·R̄_k(s) (`strapcal.model.symbolic`, "instant" view for static,
"full-turn" view for turning positions) with respect to the stand parameters
s = [g, Ω_E, Ω_c, φ, ψI, ψM, ψO, χ] (eq. 12); H_R = H·∂Ȳ/∂s. Physical parameters
follow by the chain rule through the symbolic physical view, J(K)·H.

var(p) = Σ_k H_k²·σ_k² + Σ_s (H_R,s·δs)²   — eq. (16).

Eq. (17) solves (δK)² = [E − H²P_K²]⁻¹·[(H²K_R² + H_R²)δR² + δN²]. Here:
* the bracket [E − H²·P_K²] is E: H is exact (the formulas are differentiated, not
  iterated) and no estimated channel parameter feeds back into the means, so there
  is no P_K term to solve for;
* H²K_R² (the stand error seen through each mean) *is* our H_R. The formulas' own
  explicit dependence on the nominal g, Ω_E, Ω_c, φ, χ is, to first order, its
  negative (f(Ȳ(s), s) ≡ p for exact positions) and is not added a second time —
  `test_canonical_errors` checks that identity and the whole budget by Monte Carlo.

The site's stand errors (g, Ω_E, φ) are common to all positions; the table's (Ω_c
relative, ψI, ψM, ψO, χ) act as the stand-error model says
(strapcal.service.stand_model): independent per position ("per-position", the
paper's element-wise squares), one common offset ("common"), or both.

The derivatives (H, J, ∂Ȳ/∂s) are built in `strapcal.analysis.canonical.derivatives`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
from strapcal.analysis.allan import NoiseCurve
from strapcal.analysis.canonical.derivatives import (
    CanonicalFormulas,
    canonical_formulas,
    mean_sensitivities,
    physical_jacobian,
)
from strapcal.analysis.canonical.formulas import (
    K_ROW_NAMES,
    PHYSICAL_NAMES,
    STAND_NAMES,
    alpha_x_fallback,
)
from strapcal.analysis.canonical.method import CanonicalChannel, CanonicalResult
from strapcal.analysis.canonical.positions import CanonicalSubset
from strapcal.errors import StrapcalError
from strapcal.results import STAND_PARAMETERS
from strapcal.service import Device, Stand, StandAccuracy
from strapcal.service.stand_model import stand_split

AngleErrors = Literal["per-position", "common", "both"]


@dataclass(frozen=True)
class ParameterError:
    """1σ error of one parameter: noise, stand (total and per STAND_PARAMETERS), total.
    Units: those of the parameter (K row: reading units per SI input; physical: SI,
    β as given, relative values in the Table 1 view only)."""

    name: str
    value: float
    sigma_noise: float
    sigma_stand: float
    sigma_by_stand: dict[str, float]
    sigma_total: float


@dataclass(frozen=True)
class ChannelErrors:
    """The error budget of one channel: its K row and its physical parameters."""

    channel: str
    kind: str
    k_row: tuple[ParameterError, ...]
    physical: tuple[ParameterError, ...]

    def parameter(self, name: str) -> ParameterError:
        """The entry called `name` (K_ROW_NAMES or PHYSICAL_NAMES)."""
        for p in (*self.k_row, *self.physical):
            if p.name == name:
                return p
        raise KeyError(name)


@dataclass(frozen=True)
class CanonicalErrors:
    """All channels' budgets; `table` the paper's Table 1: per channel, σ_total of
    (μ, β, τ, ρ, ε, α_X, α_Z) — μ SI, β relative (σβ/β), τ ρ ε SI, angles rad —
    divided by the largest entry of the table (units mixed, as the paper does)."""

    channels: tuple[ChannelErrors, ...]
    table: tuple[tuple[str, tuple[float, ...]], ...]
    angle_errors: str


def _stand_deltas(acc: StandAccuracy) -> np.ndarray:
    return np.array(
        [acc.g, acc.earth_rate, acc.rate, acc.latitude, acc.psi_i, acc.psi_m, acc.psi_o, acc.chi]
    )


def _budget(
    H: np.ndarray, sigma: np.ndarray, G: np.ndarray, delta: np.ndarray, split: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """σ_noise (m,) and σ per stand parameter (m, 8) for parameters p = H·Ȳ (eq. 16)."""
    noise = np.sqrt((H**2) @ (sigma**2))
    # The stand-error model (strapcal.service.stand_model): a common offset moves every
    # mean together, H·G; independent per-position errors add as H²·G². `split` (8, 2):
    # each parameter's (common, per-position) variance fractions (`stand_split`).
    common = (H @ G) ** 2 * split[:, 0]
    own = ((H**2) @ (G**2)) * split[:, 1]
    stand = np.sqrt(common + own) * delta
    return noise, stand


def _entries(
    names: tuple[str, ...], values: np.ndarray, noise: np.ndarray, stand: np.ndarray
) -> tuple[ParameterError, ...]:
    s_stand = np.sqrt((stand**2).sum(axis=1))
    return tuple(
        ParameterError(
            n,
            float(v),
            float(a),
            float(b),
            dict(zip(STAND_PARAMETERS, map(float, st))),
            float(np.hypot(a, b)),
        )
        for n, v, a, b, st in zip(names, values, noise, s_stand, stand)
    )


def _sigmas(
    labels: tuple[str, ...], names: dict[str, str], c: int, sigma_means: Mapping[str, np.ndarray]
) -> np.ndarray:
    try:
        return np.array([float(np.asarray(sigma_means[names[lb]]).reshape(-1)[c]) for lb in labels])
    except (KeyError, IndexError) as err:
        raise StrapcalError(
            "", "canonical errors", f"no noise σ for a canonical mean: {err}"
        ) from None


def _channel_errors(
    ch: CanonicalChannel,
    c: int,
    device: Device,
    stand: Stand,
    f: CanonicalFormulas,
    ctx: dict[str, Any],
) -> ChannelErrors:
    """The budget of one channel (K row, then physical view by J = ∂phys/∂K)."""
    K = np.array(ch.k_row)
    H = np.asarray(f.dk_dy(np.zeros(len(f.labels)), ctx["s"]), dtype=float)  # Eq. 16
    G = mean_sensitivities(
        stand, tuple(ctx["by_label"][lb] for lb in f.labels), K, ctx["rates"], ctx["chi"]
    )
    sig = _sigmas(f.labels, ctx["names"], c, ctx["sigma_means"])
    fixed = alpha_x_fallback(ch.k_row, ch.kind, device.channels[c])
    J = np.asarray(physical_jacobian(ch.kind, fixed)(K), dtype=float)
    k_entries = _entries(K_ROW_NAMES, K, *_budget(H, sig, G, ctx["delta"], ctx["split"]))
    noise, st = _budget(J @ H, sig, G, ctx["delta"], ctx["split"])
    if fixed is not None:  # α_X undefined: no error either
        noise[PHYSICAL_NAMES.index("alpha_x")] = np.nan
        st[PHYSICAL_NAMES.index("alpha_x")] = np.nan
    phys_vals = np.array([ch.physical[n] for n in PHYSICAL_NAMES])
    return ChannelErrors(
        ch.channel, ch.kind, k_entries, _entries(PHYSICAL_NAMES, phys_vals, noise, st)
    )


def canonical_errors(
    device: Device,
    stand: Stand,
    subset: CanonicalSubset,
    result: CanonicalResult,
    sigma_means: Mapping[str, np.ndarray],
    *,
    angle_errors: AngleErrors = "per-position",
    rates_used: Mapping[str, float] | None = None,
    chi: float = 1.0,
) -> CanonicalErrors:
    """The error budget of every canonical parameter (eq. 16, see the module notes).

    `sigma_means`: position name → (C,) σ of that position's mean per channel,
    reading units (the Allan deviation / σ of the mean at its dwell, e.g.
    `mean_sigmas`). Stand accuracies (1σ, SI; rate relative) come from
    `stand.accuracy`. H_R uses each channel's estimated K row from `result`.
    """
    canon = (*subset.static, *subset.dynamic)
    ctx = {
        "s": np.array([result.stand[n] for n in STAND_NAMES]),
        "delta": _stand_deltas(stand.accuracy),
        "split": np.array([stand_split(stand, n, angle_errors) for n in STAND_PARAMETERS]),
        "names": {p.label: p.position for p in canon},
        "by_label": {p.label: p for p in canon},
        "rates": dict(rates_used or {}),
        "chi": chi,
        "sigma_means": sigma_means,
    }
    formulas = {
        k: canonical_formulas(k, subset, result.inputs)
        for k in ("accelerometer", "gyro")
        if any(c.kind == k for c in result.channels)
    }
    ids = [d.id for d in device.channels]
    out = [
        _channel_errors(ch, ids.index(ch.channel), device, stand, formulas[ch.kind], ctx)
        for ch in result.channels
    ]
    return CanonicalErrors(tuple(out), _table(out), angle_errors)


def _table(channels: list[ChannelErrors]) -> tuple[tuple[str, tuple[float, ...]], ...]:
    """Table 1: σ_total with β relative, divided by the table's largest finite entry."""
    rows = []
    for ch in channels:
        beta = ch.parameter("beta").value
        rows.append(
            [p.sigma_total / abs(beta) if p.name == "beta" else p.sigma_total for p in ch.physical]
        )
    arr = np.array(rows, dtype=float)
    top = np.nanmax(arr) if np.isfinite(arr).any() else 1.0
    arr = arr / (top if top > 0 else 1.0)
    return tuple((ch.channel, tuple(map(float, r))) for ch, r in zip(channels, arr))


def mean_sigmas(
    curve: NoiseCurve, subset: CanonicalSubset, which: str = "adev"
) -> dict[str, np.ndarray]:
    """σ of each canonical position's mean at its own dwell, (C,) reading units, from
    the median noise curve (`which`: "adev" or "std_mean"), log-log interpolated."""
    return {
        p.position: curve.at(p.source.duration, which) for p in (*subset.static, *subset.dynamic)
    }
