"""From a run's fit and data to the Results dataclasses (header, quality, fits,
apply model, verdict). The analyses add their optional sections elsewhere
(`strapcal.analysis.sections`)."""

from __future__ import annotations

import hashlib
import math
import os
from collections.abc import Sequence
from datetime import UTC, datetime
from typing import Any, Literal

import numpy as np
from strapcal import results as R
from strapcal.fit.channels import ChannelFit as Fit
from strapcal.fit.parameter_dof import coefficient_dofs, parameter_dofs
from strapcal.fit.parameter_view import parameter_view
from strapcal.model.apply.build import build_apply_model
from strapcal.model.apply.magnitudes import plan_magnitudes
from strapcal.model.apply.spec import ApplyRow
from strapcal.model.jacobian_cache import model_key
from strapcal.model.physical import (
    angle_deviation,
)
from strapcal.readers.samples import Quality
from strapcal.results.coverage import NORMAL_FACTOR, coverage_factor, stated_dof
from strapcal.results.rule import passes, verdict_from
from strapcal.results.units import parameter_units
from strapcal.service import Channel, ServiceFile
from strapcal.service.features import linear_features, parse_feature
from strapcal.service.fixed_terms import si_unit
from strapcal.service.temperature_accuracy import TemperatureAccuracy
from strapcal.version import __version__

_LINEAR = tuple(f.name for f in linear_features())


def linear_part(fit: Fit) -> tuple[np.ndarray, np.ndarray]:
    """The degree-1 K row [K1, K_a, K_ω] of a fit and its covariance (7, 7); a linear
    term the channel model drops is held at 0 (σ 0)."""
    S = np.zeros((len(_LINEAR), len(fit.features)))
    for i, n in enumerate(_LINEAR):
        if n in fit.features:
            S[i, fit.features.index(n)] = 1.0
    return S @ fit.coefficients, S @ fit.covariance @ S.T


def _nominal(ch: Channel, name: str) -> float:
    return {"mu": ch.bias, "beta": ch.scale, "alpha_x": ch.alpha_x, "alpha_z": ch.alpha_z}.get(
        name, 0.0
    )


def _tolerance(ch: Channel, name: str) -> float | None:
    for t in ch.tolerances:
        if t.parameter == name:
            return t.limit * abs(ch.scale) if name == "beta" else t.limit
    return None


def physical_parameters(
    ch: Channel, fit: Fit, t_ref: float | None = None
) -> tuple[R.PhysicalParameter, ...]:
    """The physical view of a fit's linear part at temperature `t_ref` (K; None: the
    T features are left out, i.e. at 0 K), with σ, its ν_eff and coverage factor
    (strapcal.fit.parameter_dof), nominal and pass/fail."""
    names, values, sigmas = parameter_view(ch, fit, t_ref)
    dofs = parameter_dofs(fit, sigmas, lambda C: parameter_view(ch, fit, t_ref, C)[2])
    units = parameter_units(ch.kind)
    out = []
    for name, value, sigma, nu in zip(names, values, sigmas, dofs):
        nominal = _nominal(ch, name)
        if name.startswith("alpha"):
            # α_X comes back in (−π, π]; print it next to its nominal (240° not −120°).
            value = nominal + angle_deviation(value, nominal)
        tol = _tolerance(ch, name)
        passed = passes(float(value), float(nominal), tol)
        out.append(
            R.PhysicalParameter(
                name,
                float(value),
                float(sigma),
                units[name],
                float(nominal),
                tol,
                passed,
                coverage_factor=coverage_factor(nu),
                effective_dof=stated_dof(nu),
            )
        )
    return tuple(out)


def _factors(fit: Fit) -> tuple[tuple[float, ...], tuple[float, ...]] | None:
    """(k, ν_eff) per K coefficient (strapcal.fit.parameter_dof; ν_eff ∞ where k = 2
    exactly, as `stated_dof` leaves it out); None where every k is 2."""
    nus = coefficient_dofs(fit)
    ks = tuple(coverage_factor(nu) for nu in nus)
    if all(k == NORMAL_FACTOR for k in ks):
        return None
    stated = (stated_dof(nu) for nu in nus)
    return ks, tuple(math.inf if nu is None else nu for nu in stated)


def channel_fit(ch: Channel, fit: Fit, t_ref: float | None = None) -> R.ChannelFit:
    """The results-file form of one channel's fit; its physical parameters at `t_ref`
    (K) where its row has temperature features."""
    # "lowest identifiable" is still the cross-validation's choice among what the plan sees
    selection: Literal["fixed", "cross-validation"] = (
        "fixed" if fit.degree_source == "service file" else "cross-validation"
    )
    factors = _factors(fit)
    return R.ChannelFit(
        channel=ch.id,
        kind=ch.kind,
        reading=ch.reading,
        nominal_scale=ch.scale,
        nominal_alpha_x=ch.alpha_x,
        nominal_alpha_z=ch.alpha_z,
        degree=fit.degree,
        degree_selection=selection,
        features=fit.features,
        coefficients=tuple(map(float, fit.coefficients)),
        covariance=tuple(tuple(map(float, row)) for row in fit.covariance),
        residual_sigma=float(fit.sigma),
        noise_sigma=float(fit.noise_sigma),
        condition_number=float(fit.condition_number),
        rank=int(fit.rank),
        n_samples=int(fit.n_samples),
        dof=int(fit.dof),
        degree_table=tuple(
            R.DegreeScore(
                s.degree,
                s.n_features,
                float(s.rms_in_sample),
                None
                if s.rms_held_out is None or not np.isfinite(s.rms_held_out)
                else float(s.rms_held_out),
                s.identifiable,
            )
            for s in fit.degree_table
        ),
        residuals=tuple(
            R.PositionResidual(
                p.position, p.samples, float(p.mean_residual), float(p.rms_residual), p.flagged
            )
            for p in fit.positions
        ),
        flagged_positions=tuple(fit.flagged),
        parameters=physical_parameters(ch, fit, t_ref),
        fixed_terms=fixed_terms(fit),
        coverage_factors=None if factors is None else factors[0],
        effective_dofs=None if factors is None else factors[1],
    )


def fixed_terms(fit: Fit) -> tuple[R.FixedTerm, ...] | None:
    """The results-file record of the terms a fit holds at a given value (None: none)."""
    if not fit.fixed:
        return None
    return tuple(
        R.FixedTerm(n, float(fit.coefficients[fit.features.index(n)]), si_unit(parse_feature(n)))
        for n in fit.fixed
    )


def verdict(fits: Sequence[R.ChannelFit]) -> R.Verdict:
    """Pass/fail of every channel against its tolerances (regression values); no
    verdict (None) where no parameter has a tolerance."""
    return verdict_from([(f.channel, [(p.name, p.passed) for p in f.parameters]) for f in fits])


def created_from() -> str:
    """What dates this results file: SOURCE_DATE_EPOCH if set, never the clock."""
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    if epoch and epoch.strip().isdigit():
        when = datetime.fromtimestamp(int(epoch), tz=UTC)
        return f"SOURCE_DATE_EPOCH {when.strftime('%Y-%m-%dT%H:%M:%SZ')}"
    return "undated (SOURCE_DATE_EPOCH not set)"


def model_hash(service: ServiceFile) -> str:
    """SHA-256 over the symbolic models the run used and every channel's features."""
    h = hashlib.sha256()
    for kind in sorted({c.kind for c in service.device.channels} - {"temperature"}):
        h.update(model_key(service.stand, kind).encode())
    for cm in service.model.channels:
        h.update(repr((cm.channel, cm.degree, cm.max_degree, cm.nonlinear, cm.terms)).encode())
        if cm.fixed:  # absent before fixed terms existed: earlier hashes stay the same
            h.update(repr(cm.fixed).encode())
    return h.hexdigest()


def header(
    service: ServiceFile,
    raw_sha: dict[str, str],
    kinematics: Literal["instantaneous", "full-turn-average"],
    test_date: str | None,
    logged_temperature: R.LoggedTemperature | None = None,
    parameters_temperature: R.ReferenceTemperature | None = None,
) -> R.Header:
    """Provenance, device, stand, plan and protocol settings; T_ref of the physical
    parameters (`strapcal.fit.reference_temperature`) when a row has T features."""
    st, dev, pr = service.stand, service.device, service.protocol
    return R.Header(
        format_version=R.FORMAT_VERSION,
        tool_version=__version__,
        created_from=created_from(),
        service_file=R.FileHash(os.path.basename(service.path), service.sha256),
        model_hash=model_hash(service),
        raw_files=tuple(R.FileHash(p, s) for p, s in sorted(raw_sha.items())),
        device=R.DeviceInfo(dev.id, dev.type, dev.model, dev.serial, dev.description),
        stand=R.StandInfo(
            st.name,
            st.latitude,
            st.g,
            st.earth_rate,
            st.lever_arm,
            st.accuracy,
            st.sequence,
            st.gravity_convention,
            kinematics,
            st.error_model,  # type: ignore[arg-type]
            service.plan.placement_error if service.plan.kind == "hand-held" else None,
            *_temperature_accuracy(st.temperature_accuracy),
            st.time_base_accuracy or None,
        ),
        plan=tuple(
            R.PlanPosition(
                p.index,
                p.name,
                p.kind,
                p.psi_i,
                p.psi_m,
                p.psi_o,
                p.rate,
                p.total_angle,
                p.duration,
                p.temperature,
                service.plan.settle_time,
            )
            for p in service.plan.positions
        ),
        protocol=R.ProtocolInfo(
            pr.language,
            pr.operator,
            pr.organisation,
            tuple(R.Approver(r, n) for r, n in pr.approvers),
        ),
        test_date=test_date,
        certificate=service.certificate,
        logged_temperature=logged_temperature,
        parameters_temperature=parameters_temperature,
    )


def apply_model(service: ServiceFile, fits: Sequence[Fit]):
    """The apply model of the fitted rows (pseudo-inverse tables for every mask),
    its status limits from the fits' residual σ and the plan's largest inputs."""
    rows = [ApplyRow(f.channel, f.features, tuple(map(float, f.coefficients))) for f in fits]
    channels = [(c.id, c.kind) for c in service.device.channels]
    sigma = {f.channel: f.sigma for f in fits}
    return build_apply_model(
        channels,
        rows,
        service.model.gauss_newton_steps,
        service.path,
        residual_sigma=[sigma.get(c, float("nan")) for c, _ in channels],
        magnitude=plan_magnitudes(service),
    )


def quality(rows: Sequence[Quality]) -> tuple[R.PositionQuality, ...]:
    """Frozen copies of the readers' quality records."""
    return tuple(R.PositionQuality.from_quality(q) for q in rows)


def _temperature_accuracy(acc: TemperatureAccuracy) -> tuple[float | None, Any]:
    """(σ K, model) of the temperature accuracy for the header; (None, None) when exact."""
    return (None, None) if acc.sigma <= 0.0 else (acc.sigma, acc.model)
