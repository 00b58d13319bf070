"""The calibration run of a hand-held plan: `strapcal.fit.handheld` fits the two
triads, this assembles the same Results a stand run gives (header, quality, K rows
with their physical view and combined σ, apply model, verdict).

There is no canonical strict-formula method without a stand (its positions need
known headings and angles), no stand-error budget (no stand), and no Allan curve:
those sections are left out and `notes` says so. Each channel's adequacy is the χ²
of its triad fit (accelerometers: Σ of whitened face residuals at P − 9 degrees of
freedom; gyros: rᵀS⁻¹r at 2J − 9), marked below p = 0.001 as in the stand runs.
"""

from __future__ import annotations

import dataclasses

# chdtrc(ν, t) is chi2.sf(t, ν) (scipy.stats' own sf) without importing scipy.stats (≈0.6 s)
from scipy.special import chdtrc
from strapcal import results as R
from strapcal.analysis.handheld_frame import fix_frame_parameters
from strapcal.analysis.uncertainty import ADEQUACY_P
from strapcal.fit.assemble import channel_fit, header, quality, verdict
from strapcal.fit.handheld.run import HandheldRun, fit_handheld
from strapcal.model.apply.build import build_apply_model
from strapcal.model.apply.magnitudes import plan_magnitudes
from strapcal.model.apply.spec import ApplyRow
from strapcal.readers import ServiceRawData
from strapcal.service import ServiceFile


def _adequacy(chan: R.ChannelFit, t: float, dof: int) -> R.ChannelFit:
    if dof <= 0:
        return chan
    p = float(chdtrc(dof, t))
    return dataclasses.replace(
        chan, adequacy_chi2=float(t), adequacy_dof=int(dof), adequacy_p=p, adequate=p >= ADEQUACY_P
    )


def handheld_results(
    service: ServiceFile,
    raw: ServiceRawData,
    test_date: str | None,
    notes: list[str] | None = None,
) -> tuple[R.Results, HandheldRun]:
    """The Results of a hand-held run (module doc), and the run's fit."""
    run = fit_handheld(service, raw, notes)
    chans = []
    for fit in run.rows:
        chan = channel_fit(service.device.channel(fit.channel), fit)
        tri = run.accel if fit.kind == "accelerometer" else run.gyro
        chans.append(_adequacy(chan, tri.chi2, tri.dof))
    acc = [k for k, c in enumerate(chans) if c.kind == "accelerometer"]
    fixed = fix_frame_parameters([service.device.channel(chans[k].channel) for k in acc],
                                 [chans[k] for k in acc])  # fmt: skip
    for k, chan in zip(acc, fixed):
        chans[k] = chan
    channels = [(c.id, c.kind) for c in service.device.channels]
    model = build_apply_model(
        channels,
        [ApplyRow(f.channel, f.features, tuple(map(float, f.coefficients))) for f in run.rows],
        service.model.gauss_newton_steps,
        service.path,
        residual_sigma=[f.sigma for f in run.rows],
        # the service file's, not the session's: the routine is per device type
        magnitude=plan_magnitudes(service),
    )
    if notes is not None:
        notes.append(
            "hand-held plan: no canonical calibration, stand-error budget or Allan curve "
            "(no stand); the body frame is the accelerometer triad's"
        )
    results = R.Results(
        header=header(service, raw.file_sha256, "instantaneous", test_date),
        quality=quality(run.data.quality),
        fits=tuple(chans),
        apply_model=model,
        verdict=verdict(chans),
        warnings=tuple(raw.warnings) or None,
        simulated=raw.simulated,
    )
    return results, run
