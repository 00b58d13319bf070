"""The canonical method's model bias, estimated from the regression's full row.

The strict formulas assume the linear model; where a channel has higher-degree
terms (k₃·ω³, cross products …) the canonical means hold them too and the
formulas turn them into a bias, e.g. k₃(e·Ω)² in β at the largest rate. The
regression estimates those terms: each canonical position's mean is predicted by
the full row, Ȳ = Σ_j K_j·φ̄_j, and by its linear part alone, and the formulas run
on both. The difference is the bias the formulas carry; it is reported as a
standard uncertainty beside noise and stand (GUM 6.3.1: an uncorrected systematic
effect enters the combined uncertainty), since the higher terms' own estimate is
uncertain and the canonical values stay the formulas' own.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from strapcal.analysis.canonical.method import canonical_calibration
from strapcal.analysis.canonical.positions import CanonicalSubset
from strapcal.fit.channels import ChannelFit
from strapcal.fit.collect import Collected
from strapcal.service import ServiceFile
from strapcal.service.features import linear_features, parse_feature


def model_bias(
    service: ServiceFile,
    data: Collected,
    fits: Sequence[ChannelFit],
    subset: CanonicalSubset,
    rates: Mapping[str, float] | None,
) -> dict[str, dict[str, float]]:
    """channel → canonical physical parameter → |bias| (its unit, β absolute) that
    the regression's higher-degree terms put into the strict formulas."""
    acc = data.accumulator
    linear = {f.name for f in linear_features()}
    names = [p.position for p in (*subset.static, *subset.dynamic)]
    ids = [c.id for c in service.device.channels]
    full = {n: np.array(data.means[n], dtype=float) for n in names}
    lin = {n: np.array(data.means[n], dtype=float) for n in names}
    for fit in fits:
        if fit.kind not in ("accelerometer", "gyro"):
            continue
        c = ids.index(fit.channel)
        cols = acc.columns(tuple(parse_feature(f) for f in fit.features))
        keep = np.array([f in linear for f in fit.features])
        for n in names:
            part = acc.position(n)
            phi = part.mean[cols] * acc.feature_scale[cols]  # φ̄ in SI feature units
            full[n][c] = float(fit.coefficients @ phi)
            lin[n][c] = float(fit.coefficients[keep] @ phi[keep])
    a = canonical_calibration(service.device, service.stand, subset, full, rates)
    b = canonical_calibration(service.device, service.stand, subset, lin, rates)
    out: dict[str, dict[str, float]] = {}
    for ca, cb in zip(a.channels, b.channels):
        out[ca.channel] = {
            k: abs(_deviation(k, ca.physical[k], cb.physical[k])) for k in ca.physical
        }
    return out


def _deviation(name: str, x: float, y: float) -> float:
    """x − y, angles wrapped to ±π; 0 where either is undefined."""
    if not (np.isfinite(x) and np.isfinite(y)):
        return 0.0
    d = x - y
    if name.startswith("alpha"):
        d = (d + np.pi) % (2 * np.pi) - np.pi
    return float(d)
