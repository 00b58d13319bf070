"""The thresholds behind the apply statuses, derived from the calibration.

OK must mean: the output is finite and inside the range the calibration
exercised (with a margin), the Gauss–Newton solve converged, and the used
channels agree with each other as well as the calibration's noise allows.
Everything here is a pure function of the fitted rows, the fit's residual σ and
the largest inputs the plan applied; the Python reference and the generated C
and Ada read the same numbers.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from strapcal.model.apply.spec import ApplyLimits

# Outputs up to this multiple of the largest input the plan applied are OK; the
# polynomial rows are an extrapolation beyond what the calibration saw.
RANGE_MARGIN = 2.0
# Smallest range per quantity (SI): a plan at rest still calibrates 1 g, 1 rad/s, 1 K.
RANGE_FLOOR: dict[str, float] = {"a": 9.80665, "w": 1.0, "T": 1.0}
# χ² false-alarm probability per call: 1e-6 keeps a 1 kHz loop to one false
# RESIDUAL_TOO_LARGE in ~17 minutes of healthy data, while a channel off by
# 6σ-9σ is flagged (χ²_1 threshold 23.9, i.e. 4.9σ on one redundant channel).
FALSE_ALARM = 1e-6
# The last Gauss–Newton step (scaled to reading units) must be below this
# fraction of the smallest channel σ: it moves the prediction by < 1/10 noise.
STEP_FRACTION = 0.1
# Gauss–Newton iterates are evaluated only inside GUARD × output_range (no
# overflow in the cubic terms); leaving it is NOT_CONVERGED.
GUARD = 4.0
# A reading farther than this many σ beyond the largest |f_c| over the output
# box cannot be explained by an in-range output: OUT_OF_RANGE before arithmetic.
READING_SIGMAS = 10.0
# Smallest Cholesky pivot of the scaled normal matrix (its diagonal is ~1 per
# channel; an admissible mask has condition <= 100, so pivots >= ~1e-4).
PIVOT_MIN = 1e-8
# Rounding allowance: k·ε·|n_c| is added (in quadrature) to σ_c and to the step
# tolerance, ε of the scalar the code computes in (float32 resolves ~1 LSB of 1e7).
ROUNDING_ULPS = 8.0
EPSILON: dict[str, float] = {"double": 2.0**-52, "float": 2.0**-23}


def _group(name: str) -> str:
    return "T" if name == "T" else name[0]


def input_ranges(names: Sequence[str], magnitude: Mapping[str, float]) -> tuple[float, ...]:
    """RANGE_MARGIN × the largest magnitude of each input's quantity ("a", "w",
    "T") the plan applied (SI), no smaller than RANGE_FLOOR."""
    return tuple(
        RANGE_MARGIN * max(float(magnitude.get(_group(n), 0.0)), RANGE_FLOOR[_group(n)])
        for n in names
    )


def chi2_thresholds(count: int) -> tuple[float, ...]:
    """The χ² statistic exceeded with probability FALSE_ALARM, for 1 .. `count`
    degrees of freedom (empty if `count` < 1)."""
    # chdtri is chi2.isf without scipy.stats (≈0.9 s of imports): the same values, bit
    # for bit; imported here, as scipy.special alone takes ≈0.25 s and the results
    # checks that build the structure (protocol, codegen) never use the thresholds.
    from scipy.special import chdtri

    return tuple(float(chdtri(d, FALSE_ALARM)) for d in range(1, count + 1))


def derive_limits(
    channels: int,
    unknowns: Sequence[str],
    auxiliary: Sequence[str],
    residual_sigma: Sequence[float],
    magnitude: Mapping[str, float],
) -> ApplyLimits:
    """The limits of a device with `channels` rows whose fit left residual σ
    `residual_sigma` (reading units, per channel), the plan's largest input
    magnitude per quantity `magnitude` ({"a": m/s², "w": rad/s, "T": K})."""
    sigma = tuple(float(s) for s in residual_sigma)
    if len(sigma) != channels or not all(np.isfinite(s) and s > 0.0 for s in sigma):
        raise ValueError(f"need {channels} positive finite residual sigmas, got {sigma}")
    dof = range(1, channels - len(unknowns) + 1)
    return ApplyLimits(
        residual_sigma=sigma,
        output_range=input_ranges(unknowns, magnitude),
        auxiliary_range=input_ranges(auxiliary, magnitude),
        chi2_threshold=chi2_thresholds(len(dof)),
        step_tolerance=STEP_FRACTION * min(sigma),
        false_alarm=FALSE_ALARM,
    )


def row_bounds(
    terms: Sequence[Sequence[tuple[float, tuple[int, ...]]]], box: Sequence[float]
) -> tuple[float, ...]:
    """max |f_c| over the box |v_k| <= box[k] (v = x then aux): Σ |coef|·Π box^e."""
    out = []
    for row in terms:
        b = 0.0
        for coefficient, exponents in row:
            b += abs(coefficient) * float(np.prod([box[k] ** e for k, e in enumerate(exponents)]))
        out.append(b)
    return tuple(out)


def reading_limits(
    limits: ApplyLimits, terms: Sequence[Sequence[tuple[float, tuple[int, ...]]]]
) -> tuple[float, ...]:
    """Largest |reading| per channel an in-range output explains (reading units):
    the row's bound over the output and auxiliary box plus READING_SIGMAS σ."""
    box = limits.output_range + limits.auxiliary_range
    return tuple(
        b + READING_SIGMAS * s for b, s in zip(row_bounds(terms, box), limits.residual_sigma)
    )


def chi2_of_mask(limits: ApplyLimits, mask: int, unknowns: int) -> float:
    """χ² threshold of a mask (0.0: no redundancy, nothing to check)."""
    d = bin(mask).count("1") - unknowns
    return limits.chi2_threshold[d - 1] if d > 0 else 0.0


# A channel whose redundancy number is below this is not checked by the others
# (it alone determines a direction): it cannot be named the worst.
REDUNDANCY_MIN = 1e-6


def isolation_weights(L: np.ndarray, pinv: np.ndarray, mask: int) -> tuple[float, ...]:
    """Per channel, 1/(I − L·P)_cc for the healthy channels of `mask` (0 for the
    others and below REDUNDANCY_MIN): z_c times this is Baarda's w-test² of
    channel c, largest at a single faulty channel (the raw residual spreads a
    fault over the channels its error projects onto)."""
    C = L.shape[0]
    healthy = [c for c in range(C) if mask >> c & 1]
    H = L[healthy] @ pinv[:, healthy]
    out = [0.0] * C
    for i, c in enumerate(healthy):
        r = 1.0 - float(H[i, i])
        out[c] = 1.0 / r if r > REDUNDANCY_MIN else 0.0
    return tuple(out)
