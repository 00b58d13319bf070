"""The σ one calibration predicts (run 0 of the Monte Carlo), per method."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from strapcal.analysis.montecarlo.runs import Context
from strapcal.fit.channels import ChannelFit
from strapcal.model.physical import NAMES
from strapcal.service import ServiceFile
from strapcal.simulate.inmemory import InMemoryRun

Prediction = dict[str, dict[str, tuple[np.ndarray, tuple[str, ...]]]]


def regression_prediction(
    service: ServiceFile, fits: Sequence[ChannelFit]
) -> dict[str, tuple[np.ndarray, tuple[str, ...]]]:
    """channel → (σ per parameter (NAMES order; β relative), units): σ_noise of the
    LS covariance ⊕ σ_stand at the stand's accuracy (strapcal.analysis.regression_errors).

    The covariance is taken at the first-difference noise σ (`noise_sigma`), not at
    the residual σ: a stand error the nominal model cannot absorb leaves a misfit in
    the residuals (a 1e-4 rad ψM error makes bib's gyro residual 20× its noise), and
    counting it as noise would predict it a second time, besides σ_stand."""
    from strapcal.analysis.plan_design import plan_design
    from strapcal.analysis.regression_errors import channel_errors

    design = plan_design(service)
    out = {}
    for f in fits:
        if f.kind not in NAMES:
            continue
        noise = f.noise_sigma / f.sigma if np.isfinite(f.noise_sigma) and f.sigma > 0 else 1.0
        corr = f.correlated_covariance if f.correlated_covariance is not None else 0.0
        ce = channel_errors(
            service,
            design,
            f.channel,
            f.features,
            f.coefficients,
            (f.covariance - corr) * noise**2 + corr,
            f.sigma,
        )
        out[f.channel] = (
            np.hypot(ce.sigma_noise, ce.sigma_stand(service.stand.accuracy)),
            ce.units,
        )
    return out


def canonical_prediction(ctx: Context, run: InMemoryRun) -> dict[str, np.ndarray]:
    """channel → σ_total of the canonical parameters (NAMES order; β relative; NaN for
    an accelerometer's cross terms), with common table-angle errors as drawn here."""
    from strapcal.analysis.canonical.errors import canonical_errors
    from strapcal.analysis.canonical.method import canonical_calibration
    from strapcal.analysis.plan_design import rate_immune
    from strapcal.analysis.sections import noise_curve, position_mean_sigmas

    if ctx.subset is None:
        return {}
    sf, rates = ctx.service, run.realised_rate or None
    result = canonical_calibration(
        sf.device, sf.stand, ctx.subset, run.means, rates, source=sf.path
    )
    errors = canonical_errors(
        sf.device,
        rate_immune(sf).stand,
        ctx.subset,
        result,
        position_mean_sigmas(sf, noise_curve(sf, run.collected), ctx.subset),
        angle_errors="common",
        rates_used=rates,
    )
    out = {}
    for ch in errors.channels:
        beta = abs(ch.parameter("beta").value)
        sig = {p.name: p.sigma_total / (beta if p.name == "beta" else 1.0) for p in ch.physical}
        # The paper's angles to the misalignment about the nominal, to first order:
        # δ1 = Δα_Z, δ2 = sin α_Z0 · Δα_X (symbolic.nominal_view).
        nominal = sf.device.channel(ch.channel)
        sig["delta_1"] = sig.get("alpha_z", np.nan)
        sig["delta_2"] = abs(np.sin(nominal.alpha_z)) * sig.get("alpha_x", np.nan)
        out[ch.channel] = np.array([sig.get(n, np.nan) for n in NAMES[ch.kind]])
    return out
