"""The hand-held fits as strapcal's per-channel K rows (`fit.channels.ChannelFit`):
accelerometers n = K1 + K_a·a (rate terms held at 0), gyros n = K1 + K_a·a + K_ω·ω
(the g-sensitivity K_a held at 0 where the channel models drop it), each row's
covariance the combined one of its triad fit.

Residuals per position (reading units): an accelerometer's at each static face
(mean reading less the fitted row at the face's fitted attitude), a gyro's at each
turn (the mean rate error, G·misfit / duration, that would close the turn's
gravity direction).
"""

from __future__ import annotations

import numpy as np
from strapcal.fit.channels import ChannelFit
from strapcal.fit.crossval import DegreeScore
from strapcal.fit.handheld.accel import AccelFit
from strapcal.fit.handheld.gyro import GyroFit
from strapcal.fit.handheld.samples import HandheldData
from strapcal.fit.position_flags import PositionResidual
from strapcal.service import Channel

ACCEL_FEATURES = ("1", "a_x", "a_y", "a_z")
GYRO_FEATURES = ("1", "w_x", "w_y", "w_z")
GYRO_G_FEATURES = ("1", "a_x", "a_y", "a_z", "w_x", "w_y", "w_z")
FLAG_SIGMA = 5.0


def _row(
    ch: Channel,
    i: int,
    coefficients: np.ndarray,
    cov: np.ndarray,
    sigma: float,
    n_samples: int,
    dof: int,
    condition: float,
    residuals: list[PositionResidual],
) -> ChannelFit:
    feats: tuple[str, ...]
    if ch.kind == "accelerometer":  # cov over [c, A]
        feats, idx = ACCEL_FEATURES, [i, 3 + 3 * i, 4 + 3 * i, 5 + 3 * i]
    elif len(coefficients) == 4:  # cov over [k, Sg, G], Sg not fitted
        feats, idx = GYRO_FEATURES, [i, 12 + 3 * i, 13 + 3 * i, 14 + 3 * i]
    else:
        feats = GYRO_G_FEATURES
        idx = [i, 3 + 3 * i, 4 + 3 * i, 5 + 3 * i, 12 + 3 * i, 13 + 3 * i, 14 + 3 * i]
    means = np.array([r.mean_residual for r in residuals])
    rms = float(np.sqrt(np.mean(means**2))) if residuals else 0.0
    return ChannelFit(
        channel=ch.id,
        kind=ch.kind,
        degree=1,
        degree_source="service file",
        features=feats,
        coefficients=np.asarray(coefficients, dtype=float),
        covariance=cov[np.ix_(idx, idx)],
        sigma=sigma,
        noise_sigma=sigma,
        condition_number=condition,
        rank=len(feats),
        n_samples=n_samples,
        dof=dof,
        degree_table=(DegreeScore(1, len(feats), rms, rms, True),),
        positions=tuple(residuals),
        flagged=tuple(r.position for r in residuals if r.flagged),
    )


def accel_rows(
    channels: list[Channel], cols: list[int], data: HandheldData, fit: AccelFit
) -> list[ChannelFit]:
    """The accelerometer channels' rows (`cols` their columns in the readings)."""
    sigma = data.white_sigma()[cols]
    n = sum(s.n for s in data.statics)
    out = []
    for i, ch in enumerate(channels):
        res = []
        for p, s in enumerate(data.statics):
            sd = sigma[i] / np.sqrt(s.n)
            m = float(fit.residuals[p, i])
            flagged = abs(m) > FLAG_SIGMA * sd
            res.append(
                PositionResidual(
                    s.name,
                    s.n,
                    m,
                    float(np.hypot(m, sigma[i])),
                    bool(flagged),
                    f"mean residual beyond {FLAG_SIGMA:g} σ" if flagged else "",
                    float(sigma[i]),
                )  # fmt: skip
            )
        coef = np.concatenate([[fit.c[i]], fit.A[i]])
        out.append(_row(ch, i, coef, fit.cov, float(sigma[i]), n, fit.dof, fit.condition, res))
    return out


def gyro_rows(
    channels: list[Channel],
    cols: list[int],
    data: HandheldData,
    fit: GyroFit,
    g_sensitivity: bool,
) -> list[ChannelFit]:
    """The gyro channels' rows (`cols` their columns in the readings), with their
    a_x, a_y, a_z terms where `g_sensitivity`."""
    sigma = data.white_sigma()[cols]
    n = data.statics[0].n + sum(t.samples for t in data.turns)
    mean_err = np.array(
        [fit.G @ m / float(t.dt.sum()) for m, t in zip(fit.misfit, data.turns)]
    ).reshape(-1, 3)
    out = []
    for i, ch in enumerate(channels):
        res = []
        for j, t in enumerate(data.turns):
            nj = t.samples
            m = float(mean_err[j, i])
            flagged = float(np.linalg.norm(fit.misfit[j])) > FLAG_SIGMA * fit.misfit_sigma[j]
            res.append(
                PositionResidual(
                    t.name,
                    nj,
                    m,
                    float(np.hypot(m, sigma[i])),
                    bool(flagged),
                    f"turn misfit beyond {FLAG_SIGMA:g} σ" if flagged else "",
                    float(sigma[i]),
                )  # fmt: skip
            )
        coef = np.concatenate([[fit.k[i]], fit.Sg[i], fit.G[i]] if g_sensitivity else
                              [[fit.k[i]], fit.G[i]])  # fmt: skip
        out.append(_row(ch, i, coef, fit.cov, float(sigma[i]), n, fit.dof, fit.condition, res))
    return out
