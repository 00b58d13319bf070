"""The Earth-rate swap check as it was before the pair-deletion F test (main at
15c8c87, `strapcal.fit.static_rates`): the baseline `static_false_refusals.py`
measures in the same run. Kept verbatim but for this paragraph.

The Earth rate the gyros see at rest, before the fit: are two static positions
swapped?

A gyro-only unit has no accelerometer to show gravity, and at rest its gyros see
only the Earth rate (≈ 15 °/h), far below what `strapcal.fit.plausibility` allows
for an unknown bias. The bias cancels between positions, though: per gyro channel,
over the static positions p, the rate the nominal model reads (eq. 7: μ + β·n̄_p)
minus the Earth rate along the nominal axis the table angles give (e·Ω_p, eq. 2)
is an offset plus a g-sensitivity, d_p = b + k·a_p (a_p the gravity the table
angles give; with its squares where the model is nonlinear in a, and a temperature
term where the statics' temperatures differ). These are fitted out by least squares
over the static positions; what is left, r_p, is noise unless the position's data
were taken elsewhere.

The rule: r_p is refused when |r_p| > K·σ_p (K = the model's residual-flag σ,
default 5) on any gyro channel, σ_p² = the white noise of the mean (N²/T, the
datasheet density N over the dwell T) ⊕ the datasheet bias instability ⊕ what
the nominal scale and axis within their tolerances leave of the Earth rate
(tol_β·|e·Ω_p| ⊕ tol_α·|Ω_p|), or the positions' own scatter 1.4826·MAD of
r_p/√(1 − h_p) where that is larger (a bias instability above the datasheet's),
scaled by √(1 − h_p), h_p the position's leverage. Where the noise does not allow
(σ_p above the Earth rate contrast of two positions) nothing is refused.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.service import Channel, ServiceFile

MIN_STATIC = 6  # offset and three g-sensitivities need 4; 2 more to see a residual
# (and 2 more than the columns of `_design`, when it has more).


def _tolerance(ch: Channel, name: str) -> float:
    return next((t.limit for t in ch.tolerances if t.parameter == name), 0.0)


def _axis(ch: Channel) -> np.ndarray:
    """The nominal sensing axis from α_X, α_Z (eq. 7)."""
    sz = np.sin(ch.alpha_z)
    return np.array([np.cos(ch.alpha_z), -sz * np.cos(ch.alpha_x), sz * np.sin(ch.alpha_x)])


def _design(service: ServiceFile, R: np.ndarray, gyros: list[int]) -> np.ndarray:
    """The columns fitted out per gyro over the statics: offset, gravity (m/s²),
    its squares and products where a gyro's model is nonlinear in a, and the
    temperature (K) where the positions' differ."""
    a = R[:, 1:4]
    cols = [np.ones(len(R)), *a.T]
    models = [service.model.for_channel(service.device.channels[i].id) for i in gyros]
    if any("a" in m.nonlinear for m in models):
        cols += [a[:, u] * a[:, v] for u in range(3) for v in range(u, 3)]
    if R.shape[1] > 7 and np.ptp(R[:, 7]) > 0:
        cols.append(R[:, 7] - R[:, 7].mean())
    return np.column_stack(cols)


def check_static_rates(
    service: ServiceFile,
    means: Mapping[str, np.ndarray],
    mean_inputs: Mapping[str, np.ndarray],
    sources: Mapping[str, str] | None = None,
) -> None:
    """Raise StrapcalError naming the first static position whose gyro means
    (reading units, device order) contradict the Earth rate its table angles give
    (module doc); `mean_inputs` the mean nominal R (SI) of each position."""
    static = [
        p
        for p in service.plan.positions
        if p.kind == "static" and p.name in means and p.name in mean_inputs
    ]
    gyros = [(i, c) for i, c in enumerate(service.device.channels) if c.kind == "gyro"]
    if len(static) < MIN_STATIC or not gyros:
        return
    R = np.array([np.asarray(mean_inputs[p.name], dtype=float) for p in static])
    A = _design(service, R, [i for i, _ in gyros])
    if len(static) < A.shape[1] + 2 or np.linalg.matrix_rank(A) < A.shape[1]:
        return
    Q, _ = np.linalg.qr(A)
    lever = np.clip(np.sum(Q**2, axis=1), 0.0, 1.0)
    omega = R[:, 4:7]
    k = service.model.residual_flag_sigma
    dwell = np.array([max(p.duration, 1e-9) for p in static])
    rows = []  # per gyro: (channel, seen rate μ + β·n̄, expected e·Ω, coefficients, r, σ)
    for i, ch in gyros:
        n = np.array([float(np.asarray(means[p.name])[i]) for p in static])
        if not np.all(np.isfinite(n)):
            return  # the quality checks own non-finite data
        expected = omega @ _axis(ch)
        seen = ch.bias + ch.scale * n
        d = seen - expected
        r = d - Q @ (Q.T @ d)
        tol_axis = max(_tolerance(ch, "alpha_x"), _tolerance(ch, "alpha_z"))
        sigma = np.sqrt(
            ch.noise_density**2 / dwell
            + ch.bias_instability**2
            + (_tolerance(ch, "beta") * expected) ** 2
            + (tol_axis * np.linalg.norm(omega, axis=1)) ** 2
        )
        # The scatter the positions show (robust: a swap moves two of them) stands
        # in where it exceeds the datasheet's: a bias instability above the
        # datasheet is not a swap. It is taken of the standardised residuals
        # r_p/√(1 − h_p): the raw residuals' scatter already holds the leverage
        # shrink, which the line after applies once.
        shrink = np.sqrt(np.maximum(1.0 - lever, 1e-12))
        z = r / shrink
        spread = 1.4826 * float(np.median(np.abs(z - np.median(z))))
        sigma = np.maximum(sigma, spread) * shrink
        rows.append((ch, seen, expected, np.linalg.lstsq(A, d)[0], r, sigma))
    ratio = np.array([np.abs(r) / sigma for *_, r, sigma in rows])
    c, j = np.unravel_index(int(np.argmax(ratio)), ratio.shape)
    if ratio[c, j] <= k:
        return
    raise StrapcalError(
        (sources or {}).get(static[j].name, service.path),
        f"position {static[j].name}",
        _message(static, int(j), rows[int(c)], _look_alike(rows, A, int(j), k, static), k),
    )


def _look_alike(rows, A, j, k, static) -> str:
    """The static position whose Earth rate (and gravity, through the fitted offset
    and g-sensitivity) every gyro's reading at position j fits, if one does."""
    scores = np.zeros(len(static))
    for _, seen, expected, coef, _, sigma in rows:
        scores = np.maximum(scores, np.abs(seen[j] - A @ coef - expected) / sigma[j])
    scores[j] = np.inf
    best = int(np.argmin(scores))
    return f"{static[j].name}'s data look like {static[best].name}'s: " if scores[best] <= k else ""


def _message(static, j, row, like, k) -> str:
    """What one gyro's reading shows against the table angles' Earth rate."""
    ch, _, expected, _, r, sigma = row
    return (
        f"{like}gyro {ch.id} at rest sees {expected[j] + r[j]:.4g} rad/s of Earth rate (after "
        f"the fitted offset and g-sensitivity) where the table angles give {expected[j]:.4g} "
        f"rad/s: off by {abs(r[j]) / sigma[j]:.0f}σ of noise and tolerances, the limit {k:g}σ "
        "(the model's residual-flag-sigma); a swapped or mislabelled static position?"
    )
