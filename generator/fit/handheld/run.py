"""One hand-held fit: gather the run, fit the accelerometer triad from the static
faces, then the gyro triad from the turns, then both together (the turns fix the
angles between the faces: `strapcal.fit.handheld.joint`); the K rows in device order.

A turn with a saturated reading (at a limit of its raw range) cannot be
integrated: it is left out of the gyro fit, and `notes` says so.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.fit.channels import ChannelFit
from strapcal.fit.handheld.accel import AccelFit, fit_accel
from strapcal.fit.handheld.blame import blamed, blamed_face, worst_face
from strapcal.fit.handheld.gyro import GyroFit, GyroInputs, fit_gyro
from strapcal.fit.handheld.joint import Statics, fit_jointly
from strapcal.fit.handheld.rows import accel_rows, gyro_rows
from strapcal.fit.handheld.samples import HandheldData, gather
from strapcal.readers import ServiceRawData
from strapcal.service import ServiceFile
from strapcal.service.handheld_check import gyro_g_sensitivity, nominal_axis
from strapcal.service.table_angles import body_up


@dataclass(frozen=True)
class HandheldRun:
    """The data, both triad fits and the K rows (device order) of a hand-held run."""

    data: HandheldData
    accel: AccelFit
    gyro: GyroFit
    rows: tuple[ChannelFit, ...]
    used_turns: tuple[str, ...]


def fit_handheld(
    service: ServiceFile, raw: ServiceRawData, notes: list[str] | None = None
) -> HandheldRun:
    """Fit a hand-held run (module doc). StrapcalError if the plan's data cannot."""
    data = gather(service, raw)
    chans = service.device.channels
    acc = [k for k, c in enumerate(chans) if c.kind == "accelerometer"]
    gyr = [k for k, c in enumerate(chans) if c.kind == "gyro"]
    sigma = data.white_sigma()
    # a failure the data cause names the position's own file (else the service file)
    sources = {q.position: q.source for q in data.quality if q.source}
    for k in acc + gyr:
        if not sigma[k] > 0.0:
            first = data.statics[0].name  # the data are at fault: name the first static's
            raise StrapcalError(sources.get(first, service.path),
                                f"position {first}: channel {chans[k].id}",
                                "no noise in the static positions (constant readings): a "
                                "stuck or disconnected channel?")  # fmt: skip
    means = np.array([s.mean for s in data.statics])
    counts = np.array([s.n for s in data.statics], dtype=float)
    axes_a = np.array([nominal_axis(chans[k].alpha_x, chans[k].alpha_z) for k in acc])
    scale_a = np.array([chans[k].scale for k in acc])
    sign = 1.0 if service.stand.gravity_convention == "specific-force" else -1.0
    try:
        afit = fit_accel(means[:, acc], sigma[acc] ** 2 / counts[:, None], service.stand.g,
                         sign, axes_a, scale_a, service.path)  # fmt: skip
    except StrapcalError as err:  # name the face that fits worst, and its data
        bias = np.array([chans[k].bias for k in acc])
        p, size = worst_face(means[:, acc], axes_a, bias, scale_a, service.stand.g)
        names = [s.name for s in data.statics]
        raise blamed_face(err, names, p, size, service.stand.g, sources) from None
    _check_faces(service, data, afit, sources)
    saturated = {q.position for q in data.quality if q.saturated > 0}
    turns = [t for t in data.turns if t.name not in saturated]
    if notes is not None and len(turns) < len(data.turns):
        left = ", ".join(t.name for t in data.turns if t.name in saturated)
        notes.append(f"turns {left} left out of the gyro fit: a reading saturates in them")
    axes_g = np.array([nominal_axis(chans[k].alpha_x, chans[k].alpha_z) for k in gyr])
    G0 = np.diag(1.0 / np.array([chans[k].scale for k in gyr])) @ axes_g
    g_sens = gyro_g_sensitivity(service)
    Ainv = np.linalg.inv(afit.A)

    def force(N: np.ndarray) -> np.ndarray:  # calibrated specific force, m/s²
        return (N[:, acc] - afit.c) @ Ainv.T

    inputs = GyroInputs(
        turns=[(t.readings[:, gyr], t.dt, t.before, t.after) for t in turns],
        ups=afit.ups,
        tangent=afit.tangent,
        ups_cov=afit.ups_cov,
        rest_mean=data.statics[0].mean[gyr],
        rest_n=data.statics[0].n,
        sigma=sigma[gyr],
        earth_rate=service.stand.earth_rate,
        latitude=service.stand.latitude,
        accel=[force(t.readings) for t in turns] if g_sens else None,
        rest_accel=force(data.statics[0].mean[None, :])[0] if g_sens else None,
    )
    try:
        gfit = fit_gyro(inputs, G0, service.path)
    except StrapcalError as err:  # name the turn that fits worst, and its data
        raise blamed(err, inputs, G0, [t.name for t in turns], sources) from None
    # the turns also fix the angles between the faces (strapcal.fit.handheld.joint)
    statics = Statics(means[:, acc], sigma[acc] ** 2 / counts[:, None], service.stand.g, sign,
                      axes_a)  # fmt: skip
    afit, gfit = fit_jointly(statics, afit, inputs, gfit, service.path)
    kept = HandheldData(data.statics, tuple(turns), data.quality)
    by_id = {
        r.channel: r
        for r in accel_rows([chans[k] for k in acc], acc, data, afit)
        + gyro_rows([chans[k] for k in gyr], gyr, kept, gfit, g_sens)
    }
    return HandheldRun(
        data, afit, gfit, tuple(by_id[c.id] for c in chans), tuple(t.name for t in turns)
    )


def _check_faces(
    service: ServiceFile, data: HandheldData, fit: AccelFit, sources: dict[str, str]
) -> None:
    """Each static face's fitted up direction within 5 σ (at least 15°) of its nominal
    one, σ the placement error ⊕ the fitted direction's own σ (a weakly determined
    triad moves every face with it): a face more off is a wrong face in the plan."""
    for p_index, (s, u) in enumerate(zip(data.statics, fit.ups)):
        block = fit.ups_cov[2 * p_index : 2 * p_index + 2, 2 * p_index : 2 * p_index + 2]
        own = float(np.sqrt(np.max(np.linalg.eigvalsh(block))))
        limit = max(5.0 * math.hypot(service.plan.placement_error, own), math.radians(15.0))
        p = service.plan.position(s.name)
        up = body_up(service.stand, p)
        tilt = math.acos(max(-1.0, min(1.0, float(u @ up))))
        if tilt > limit:
            # the data or the plan is wrong: name the position's data, and the plan's line
            raise StrapcalError(
                sources.get(p.name, service.path),
                f"position {p.name}",
                f"the calibrated up direction is {math.degrees(tilt):.1f} deg from the "
                f"position's face ({service.path} line {p.line}), more than "
                f"{math.degrees(limit):.1f} deg (5 σ: placement ⊕ the fitted direction): a "
                "wrong face in the plan, or swapped, sign-flipped or mislabelled data?",
            )
