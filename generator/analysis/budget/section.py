"""The results file's budget section: the method of variations per position
(eq. 10–15), the regression parameters' errors beside the canonical ones
(eq. 16–19) and the stand requirements, from one run's fit and analyses."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from strapcal import results as R
from strapcal.analysis.allan import NoiseCurve
from strapcal.analysis.budget.parts import combined_parameter_errors, combined_parts
from strapcal.analysis.budget.variations import position_budget, sigmas_from_errors
from strapcal.analysis.plan_design import plan_design, rate_immune
from strapcal.analysis.regression_errors import channel_errors, parameter_errors
from strapcal.analysis.stand_requirements import stand_requirements
from strapcal.fit.channels import ChannelFit as Fit
from strapcal.fit.channels import uses_temperature
from strapcal.service import ServiceFile, StandAccuracy

# Where an accelerometer's rate cross-sensitivity sits in CHANNEL_PARAMETERS (τ, ρ, ε slots).
_SLOT_NAME = {
    "tau": ("tau", "rate_cross_1"),
    "rho": ("rho", "rate_cross_2"),
    "epsilon": ("epsilon", "rate_cross_3"),
}


def _canonical_sigma(canonical: R.Canonical, channel: str) -> dict[str, float]:
    """Canonical 1σ per parameter as the canonical section states it (of the
    model-corrected value where there is one), β relative as the regression reports it."""
    for ch in canonical.channels:
        if ch.channel == channel:
            out = {}
            for p in ch.parameters:
                if not np.isfinite(p.sigma_total):
                    continue
                out[p.name] = p.sigma_total / abs(p.value) if p.name == "beta" else p.sigma_total
            return out
    return {}


def _estimated(fit: R.ChannelFit) -> np.ndarray:
    """The run's physical parameters in CHANNEL_PARAMETERS order."""
    names = {p.name: p.value for p in fit.parameters}
    out = []
    for slot in R.CHANNEL_PARAMETERS:
        candidates = _SLOT_NAME.get(slot, (slot,))
        out.append(next((names[n] for n in candidates if n in names), 0.0))
    return np.array(out)


def _mean_noise(curve: NoiseCurve, ids: list[str], fits: Sequence[Fit], channel: str) -> float:
    """σ of a position mean at the averaging time (reading units): the Allan deviation
    (undefined for constant readings: 0) ⊕ the quantisation floor that stays put."""
    adev = float(curve.adev_at[ids.index(channel)])
    q = next((f.quantisation for f in fits if f.channel == channel), 0.0)
    return float(np.hypot(adev if np.isfinite(adev) else 0.0, q))


def budget_section(
    service: ServiceFile,
    fits: Sequence[Fit],
    chans: Sequence[R.ChannelFit],
    curve: NoiseCurve,
    canonical: R.Canonical | None,
    temperatures: Mapping[str, float] | None = None,
    t_ref: float | None = None,
    declared: StandAccuracy | None = None,
) -> R.Budget:
    """Budget, parameter errors side by side, and stand requirements of the run.
    `temperatures`: position → mean logged T (K), where the model uses T; `t_ref`
    (K): the temperature the results state the physical parameters at (None: the
    run has no temperature feature), so the budget's parts are those of the printed
    parameters; `declared`: the service file's stand accuracies where `service` is
    the sample clock's view (`stand_requirements`)."""
    design = plan_design(
        service, with_temperature=uses_temperature(service), temperatures=temperatures
    )
    accuracy = service.stand.accuracy
    analyses, params = [], []
    for fit, chan in zip(fits, chans):
        if chan.kind not in ("accelerometer", "gyro"):
            continue
        noise = fit.noise_covariance if fit.noise_covariance is not None else fit.covariance
        analysis = channel_errors(
            service,
            design,
            fit.channel,
            fit.features,
            fit.coefficients,
            noise,
            fit.sigma,
            fit.fixed,
            t_ref=t_ref,
        )
        analyses.append(analysis)
        canon = _canonical_sigma(canonical, fit.channel) if canonical else None
        # The canonical method and eq. (13) speak the paper's angles: append them here.
        nominal = (chan.nominal_alpha_x, chan.nominal_alpha_z)
        params += combined_parameter_errors(
            parameter_errors(analysis, accuracy, canon),
            combined_parts(fit, nominal, t_ref),
        )
    ids = [c.id for c in service.device.channels]
    measured = [c for c in chans if c.kind in ("accelerometer", "gyro")]
    entries = position_budget(
        rate_immune(service),
        channel_params={c.channel: _estimated(c) for c in measured},
        channel_sigma={c.channel: sigmas_from_errors(params, c.channel) for c in measured},
        noise_sigma_mean={c.channel: _mean_noise(curve, ids, fits, c.channel) for c in measured},
    )
    return R.Budget(
        tuple(entries), tuple(params), tuple(stand_requirements(service, analyses, declared))
    )
