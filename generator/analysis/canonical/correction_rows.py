"""One channel's linearisation of a model-corrected canonical value, for its error parts.

The corrected value p' = f(Ȳ − Φ·K̂_nl) (strapcal.analysis.canonical.correction)
moves with the canonical means through Ay = J·H (eq. 16 and the physical Jacobian)
and with the regression's higher-degree coefficients through A = Ay·Φ. The stand
part (`correction_stand`) and the temperature-reading part
(`correction_temperature`) both start from these two maps.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from strapcal.analysis.canonical.correction import HigherDegree
from strapcal.analysis.canonical.derivatives import canonical_formulas, physical_jacobian
from strapcal.analysis.canonical.formulas import STAND_NAMES, alpha_x_fallback
from strapcal.analysis.canonical.method import CanonicalChannel, CanonicalResult
from strapcal.analysis.canonical.positions import CanonicalPosition, CanonicalSubset
from strapcal.fit.channels import ChannelFit
from strapcal.service import ServiceFile
from strapcal.service.features import Feature, linear_features, parse_feature


@dataclass(frozen=True)
class CorrectedRow:
    """`features` of the fit and which are `nonlinear` (F,) bool; the canonical
    `positions` the formulas read (in their order); `Ay` (7, Y) ∂p'/∂Ȳ and `A`
    (7, F_nl) ∂p'/∂K̂_nl, in each parameter's unit (β absolute) per reading unit;
    `fixed` the nominal α_X where the estimated axis leaves it undefined (else None)."""

    features: tuple[Feature, ...]
    nonlinear: np.ndarray
    positions: tuple[CanonicalPosition, ...]
    Ay: np.ndarray
    A: np.ndarray
    fixed: float | None


def corrected_rows(
    service: ServiceFile,
    fits: Sequence[ChannelFit],
    subset: CanonicalSubset,
    result: CanonicalResult,
    higher: Mapping[str, HigherDegree],
) -> Iterator[tuple[CanonicalChannel, ChannelFit, CorrectedRow]]:
    """Each canonical channel with a higher-degree part and a fit, its fit and its
    `CorrectedRow`, linearised at the canonical row and the nominal stand."""
    linear = {f.name for f in linear_features()}
    canon = {p.label: p for p in (*subset.static, *subset.dynamic)}
    s_nom = np.array([result.stand[n] for n in STAND_NAMES])
    by_id = {f.channel: f for f in fits}
    for ch in result.channels:
        h, fit = higher.get(ch.channel), by_id.get(ch.channel)
        if h is None or fit is None:
            continue
        f = canonical_formulas(ch.kind, subset, result.inputs)
        H = np.asarray(f.dk_dy(np.zeros(len(f.labels)), s_nom), dtype=float)  # eq. 16
        fixed = alpha_x_fallback(ch.k_row, ch.kind, service.device.channel(ch.channel))
        J = np.asarray(physical_jacobian(ch.kind, fixed)(np.array(ch.k_row)), dtype=float)
        Ay = J @ H
        yield (
            ch,
            fit,
            CorrectedRow(
                features=tuple(parse_feature(n) for n in fit.features),
                nonlinear=np.array([n not in linear for n in fit.features]),
                positions=tuple(canon[lb] for lb in f.labels),
                Ay=Ay,
                A=Ay @ np.array([h.phi[canon[lb].position] for lb in f.labels]),
                fixed=fixed,
            ),
        )
