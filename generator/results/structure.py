"""What no output can show, so that even --accept-edited refuses it: a value in a unit
unknown for its parameter, a covariance of another size than the features or with a
negative variance, the noise curves' vectors of different lengths. A results file
sealed again after such an edit passes its seal and schema; protocol, docs, codegen and
the archive refuse it here with the record named, instead of failing inside."""

from __future__ import annotations

import numpy as np
from strapcal.results import Results


def unit_problems(r: Results) -> list[str]:
    """Every physical parameter whose unit is not the one strapcal writes for its name
    and channel kind (`strapcal.results.units`): its value cannot be shown in any unit."""
    from strapcal.results.units import parameter_units

    out = []
    for f in r.fits:
        try:
            units = parameter_units(f.kind)
        except KeyError:
            out.append(f"channel {f.channel} has the unknown kind {f.kind!r}")
            continue
        for p in f.parameters:
            want = units.get(p.name)
            if want is not None and p.unit != want:
                out.append(f"channel {f.channel} {p.name} is in {p.unit!r}, not in {want!r}")
    return out


def covariance_problems(r: Results) -> list[str]:
    """Every fit whose covariance is not a symmetric n × n matrix with a non-negative
    diagonal, n its number of features (a σ is the root of a diagonal entry)."""
    out = []
    for f in r.fits:
        n = len(f.features)
        cov = f.covariance
        if len(f.coefficients) != n or len(cov) != n or any(len(row) != n for row in cov):
            out.append(
                f"channel {f.channel} has {n} features, {len(f.coefficients)} coefficients "
                f"and a {len(cov)}-row covariance: they must agree"
            )
            continue
        c = np.array(cov, float)
        scale = float(np.max(np.abs(c))) if c.size else 0.0
        if np.any(np.diag(c) < 0.0) or not np.allclose(c, c.T, rtol=1e-9, atol=1e-12 * scale):
            out.append(f"channel {f.channel}'s covariance is not symmetric with a diagonal ≥ 0")
    return out


def noise_problems(r: Results) -> list[str]:
    """Every noise channel whose σ of the mean and Allan deviation are not one value per
    averaging time τ (the protocol draws them against τ)."""
    if r.noise is None:
        return []
    return [
        f"noise channel {c.channel} has {len(c.taus)} averaging times, "
        f"{len(c.sigma_of_mean)} σ of the mean and {len(c.allan_deviation)} Allan "
        f"deviations: they must agree"
        for c in r.noise.channels
        if not len(c.taus) == len(c.sigma_of_mean) == len(c.allan_deviation)
    ]


def structure_problems(r: Results) -> list[str]:
    """Everything in `r` that no output can show (module doc); empty if nothing."""
    return unit_problems(r) + covariance_problems(r) + noise_problems(r)
