"""The stand's errors as nuisance parameters of the regression (issue 11.5).

Where the service file asks for it (<accuracy estimate="psi-i psi-m ...">), the
common offsets δs_E of the table (zero offsets ψI, ψM, ψO, χ, the rate scale) are
estimated jointly with every channel's K, linearised about the nominal stand
(one Gauss–Newton step: the offsets are arc-seconds and ppm, so the next term is
of order δs² ≈ 1e-10 of the signal). The stand errors that are not estimated as
fixed offsets — each position's own table errors (one stand: shared by every
channel), the common offsets left out, each channel's position-constant bias —
enter the same fit as random effects with their priors: the fit is the
generalised least squares of K over all channels at once
(`strapcal.analysis.nuisance_gls`), so the ± faces, the headings and the other
channels (an accelerometer sees the tilt a gyro's turn suffers) take the stand's
share out of K where the plan allows. Every source is carried through, so each
K covariance and the offsets' covariance are the joint ones: the estimated
offsets' prior is gone from K's σ and their estimate's uncertainty is in it.

Observability: the information on the candidates, Ñ = D·(Q_Cᵀ Σ⁺ Q_C)·D with
D = diag(σ_common) (their common-part priors). A parameter is left out, worst
first, while Ñ's condition number exceeds COND_MAX (the one with the largest
share of the weakest direction: absorbed by the fit's own terms, or acting like
another), or while the data determine one worse than its prior (√(Ñ⁻¹)_ss > 1:
its estimate would add more error than it removes). A parameter left out stays a
random effect with its prior.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

import numpy as np
from strapcal import results as R
from strapcal.analysis.bias_length import LengthShares
from strapcal.analysis.nuisance_bias import joint_bias
from strapcal.analysis.nuisance_checks import joint_checks, joint_rows
from strapcal.analysis.nuisance_gls import (
    joint_fit,
    normal_matrix,
    pseudo_inverse,
    residual_covariance,
    sources,
)
from strapcal.analysis.nuisance_length import (
    bias_law,
    bias_parts,
    joint_length_shares,
    offset_shares,
)
from strapcal.analysis.nuisance_maps import channel_maps
from strapcal.analysis.plan_design import PlanDesign, clock_dof, plan_design
from strapcal.analysis.regression_errors import accuracy_vector
from strapcal.fit.bias_process import position_weights
from strapcal.fit.channels import ChannelFit, uses_temperature
from strapcal.fit.collect import Collected
from strapcal.results import STAND_PARAMETERS
from strapcal.service import ServiceFile
from strapcal.service.features import parse_feature
from strapcal.service.stand_model import stand_split

COND_MAX = 1e8
_UNIT = {"psi_i": "rad", "psi_m": "rad", "psi_o": "rad", "chi": "1", "rate": "1"}


def _xml(name: str) -> str:
    return name.replace("_", "-")


def _prior(service: ServiceFile) -> tuple[np.ndarray, np.ndarray]:
    """(common, per-position) variances of every stand parameter, (8,) each."""
    delta = accuracy_vector(service.stand.accuracy)
    split = np.array([stand_split(service.stand, n) for n in STAND_PARAMETERS])
    return split[:, 0] * delta**2, split[:, 1] * delta**2


def _select(
    normal: np.ndarray, prior_sd: np.ndarray, names: list[str]
) -> tuple[list[int], list[R.StandLeftOut], float]:
    """The indices (into `names`) the plan makes observable (module doc), the ones
    left out with the reason, and the final scaled condition number."""
    keep = list(range(len(names)))
    left: list[R.StandLeftOut] = []
    cond = 0.0
    while keep:
        D = prior_sd[keep]
        Nt = normal[np.ix_(keep, keep)] * np.outer(D, D)
        lam, vec = np.linalg.eigh(Nt)
        cond = float(lam[-1] / lam[0]) if lam[0] > 0 else float("inf")
        if cond > COND_MAX:
            share = np.abs(vec[:, 0])
            k = len(keep) - 1 - int(np.argmax(share[::-1]))  # ties: the later one
            partners = [names[keep[j]] for j in range(len(keep)) if j != k and share[j] > 0.1]
            absorbed = Nt[k, k] <= 1e-8 * max(float(np.max(np.diag(Nt))), 1e-300)
            kind: R.LeftOutKind = "absorbed" if absorbed or not partners else "collinear"
            why = (
                "not observable with this plan: the fit's own terms absorb it"
                if kind == "absorbed"
                else "not observable with this plan: it acts like "
                + ", ".join(_xml(p) for p in partners)
            )
            left.append(R.StandLeftOut(names[keep[k]], kind, f"{why} (condition {cond:.3g})"))
            del keep[k]
            continue
        ratio = np.sqrt(np.diag(np.linalg.inv(Nt)))
        k = int(np.argmax(ratio))
        if ratio[k] <= 1.0:
            break
        left.append(
            R.StandLeftOut(
                names[keep[k]],
                "weak",
                f"the plan determines it only to {ratio[k]:.3g} times its prior 1-sigma: "
                "estimating it would add more error than it removes",
            )
        )
        del keep[k]
    return keep, left, (cond if keep else 0.0)


def stand_offsets(
    service: ServiceFile,
    data: Collected,
    fits: Sequence[ChannelFit],
    notes: list[str] | None = None,
    groups: dict[str, tuple[R.BiasLengthGroup, ...]] | None = None,
    adequacy: dict[str, tuple[float, int, float]] | None = None,
) -> tuple[list[ChannelFit], R.StandEstimate | None]:
    """`fits` (combined σ, strapcal.analysis.uncertainty) with K, residuals, flags and
    covariance of the joint fit with the stand offsets the service file asks for,
    and what was estimated; unchanged and None when it asks for none. `groups` gets,
    per channel the joint fit's length groups (strapcal.analysis.nuisance_length; ():
    one σ) where it is made, `adequacy` its χ² (T, ν, p) (nuisance_checks)."""
    if not service.stand.estimate:
        return list(fits), None
    design = plan_design(
        service, with_temperature=uses_temperature(service), temperatures=data.mean_temperature
    )
    return estimate_stand(service, design, fits, notes, groups, adequacy)


def estimate_stand(
    service: ServiceFile,
    design: PlanDesign,
    fits: Sequence[ChannelFit],
    notes: list[str] | None = None,
    groups: dict[str, tuple[R.BiasLengthGroup, ...]] | None = None,
    adequacy: dict[str, tuple[float, int, float]] | None = None,
) -> tuple[list[ChannelFit], R.StandEstimate | None]:
    """`stand_offsets` on the plan's `design` (strapcal.analysis.plan_design)."""
    asked = list(service.stand.estimate)
    if not asked:
        return list(fits), None
    index = {p.name: k for k, p in enumerate(service.plan.positions)}
    chans = [i for i, f in enumerate(fits) if f.kind in ("accelerometer", "gyro")]
    rbar: dict[int, np.ndarray] = {}
    for i in chans:
        got = {r.position: r.mean_residual for r in fits[i].positions}
        if set(got) != set(index):
            if notes is not None:
                notes.append(
                    f"no stand offsets estimated: channel {fits[i].channel} lacks positions"
                )
            return list(fits), None
        rbar[i] = np.array([got[p.name] for p in service.plan.positions])
    maps = {
        i: channel_maps(
            design,
            tuple(parse_feature(f) for f in fits[i].features),
            fits[i].coefficients,
            f"channel {fits[i].channel}",
            fits[i].fixed,
        )
        for i in chans
    }
    var_c, var_i = _prior(service)
    cand = [STAND_PARAMETERS.index(n) for n in asked]
    acting = [s for s in cand if any(np.any(maps[i].q[:, s]) for i in chans)]
    left = [
        R.StandLeftOut(
            STAND_PARAMETERS[s],
            "not-acting",
            "it does not act on the data (the table angle is logged)",
        )
        for s in cand
        if s not in acting
    ]
    src = sources([maps[i] for i in chans], [fits[i] for i in chans], var_c, var_i)
    rbar_all = np.concatenate([rbar[i] for i in chans])
    # The bias instability again, by the main path's rule on the joint design: the
    # acting offsets' patterns projected out (nuisance_bias).
    fits = list(fits)
    static = np.array([p.kind == "static" for p in service.plan.positions])
    lengths: dict[int, LengthShares] = {}  # no τ_c stated: by length group (nuisance_length)
    for n, i in enumerate(chans):
        ch = service.device.channel(fits[i].channel)
        sheet = ch.bias_instability / abs(ch.scale)
        flag = service.model.residual_flag_sigma
        w = None  # a Gauss–Markov bias: each mean keeps w_p·B² (fit.bias_process)
        if not math.isinf(fits[i].correlation_samples):
            w = position_weights(maps[i].counts, fits[i].correlation_samples)
        q = fits[i].quantisation
        b, _, nu = joint_bias(src, n, rbar[i], static, acting, sheet, q, flag, w)
        fits[i] = dataclasses.replace(fits[i], position_bias=b, bias_dof=nu)
        if w is None:
            rate = service.interface.sample_rate
            found = joint_length_shares(src, n, design, fits[i], rbar[i], acting, sheet, rate)
            if found is not None:
                lengths[n] = found
    src = sources([maps[i] for i in chans], [fits[i] for i in chans], var_c, var_i)
    names = [STAND_PARAMETERS[s] for s in acting]
    normal, Sinv = normal_matrix(src, acting)
    keep, dropped, cond = _select(normal, np.sqrt(var_c[acting]), names)
    E = sorted(acting[k] for k in keep)
    left += dropped
    for lo in left:
        if notes is not None:
            notes.append(f"stand offset {_xml(lo.name)} not estimated: {lo.reason}")
    law = bias_law(src, lengths) if lengths else None  # the σ under the length groups
    if E != sorted(acting):
        Sinv = pseudo_inverse(residual_covariance(src, E))
    joint = joint_fit(src, rbar_all, E, Sinv, law)
    # flags and χ² from the joint residuals and their covariance (nuisance_checks)
    checks = joint_checks(src, E, Sinv, joint.residuals, law)
    out = list(fits)
    P = len(service.plan.positions)
    names_p = [p.name for p in service.plan.positions]
    parts = bias_parts(joint, lengths, [fits[i].bias_dof for i in chans]) if lengths else None
    for n, i in enumerate(chans):
        f, new_r = fits[i], joint.residuals[n * P : (n + 1) * P]
        rows = joint_rows(service, design, f, new_r, checks.sigma[n])
        out[i] = dataclasses.replace(
            f,
            coefficients=f.coefficients - joint.corrections[n],
            covariance=_with_temperature(joint.covariances[n], f),
            clock_part=_clock_part(service, joint.stand_maps[n]),
            # the budget's parts (strapcal.analysis.budget.parts) are the joint fit's
            noise_covariance=joint.noise_parts[n],
            correlated_covariance=joint.bias_parts[n],
            # one offset σ (nuisance_bias) or by length group (nuisance_length)
            bias_parts=None if parts is None else parts[n],
            offset_shares=offset_shares(lengths.get(n), names_p),
            positions=rows,
            flagged=tuple(r.position for r in rows if r.flagged),
        )
        if adequacy is not None:
            adequacy[f.channel] = checks.adequacy[n]
        if groups is not None:
            groups[f.channel] = lengths[n].records if n in lengths else ()
    sd = np.sqrt(np.diag(joint.offsets_cov))
    corr = joint.offsets_cov / np.outer(sd, sd) if E else np.zeros((0, 0))
    offsets = tuple(
        R.StandOffset(
            STAND_PARAMETERS[s],
            float(joint.offsets[k]),
            float(sd[k]),
            float(np.sqrt(var_c[s])),
            _UNIT[STAND_PARAMETERS[s]],
        )
        for k, s in enumerate(E)
    )
    return out, R.StandEstimate(
        offsets, tuple(left), tuple(tuple(float(x) for x in row) for row in corr), float(cond)
    )


def _clock_part(service: ServiceFile, stand_maps: np.ndarray) -> tuple[np.ndarray, float] | None:
    """The sample clock's part of a channel's joint covariance and its ν, from the map of
    the rate's common column into K̂ (`JointFit.stand_maps`; 0 where the rate is
    estimated: its prior is then not in the covariance); None without a Type A clock."""
    nu = clock_dof(service)
    if nu is None:
        return None
    m = stand_maps[:, STAND_PARAMETERS.index("rate")]
    return np.outer(m, m), nu


def _with_temperature(covariance: np.ndarray, fit: ChannelFit) -> np.ndarray:
    """`covariance` plus `fit`'s temperature-reading part where it has one: a source
    the joint stand fit does not estimate, independent of its offsets (GUM 5.1.2)."""
    t = fit.temperature_covariance
    return covariance if t is None else covariance + t
