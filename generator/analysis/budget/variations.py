"""Error budget of every position and channel by the method of variations (eq. 10–15).

For the mean reading N of a position (reading units, LSB or tick ratio)

    (σN)² = (σN_R)² + (σN_K)² + (δN)²                       # Eq. 11
    (σN_R)² = Σ_s (∂N/∂s · δs)², s ∈ [g, Ω_E, Ω_c, φ, ψI, ψM, ψO, χ]   # Eq. 12
    (σN_K)² = Σ_p (∂N/∂p · δp)², p ∈ [μ, β, τ, ρ, ε, α_X, α_Z]          # Eq. 13
    δN: the noise of the position mean at the averaging time          # Eq. 14

with δs the stand's 1σ accuracy (δΩ_c = rate·|Ω_c|, the accuracy of the rate being
relative) and δp the channel parameters' 1σ (canonical or regression: an argument).

Which derivative of a turning position: the budget is for the *mean over the
dwell*, so ∂N/∂s is the mean over the position's sample times of the instantaneous
("instant" view) derivative at ψI(t) = ψI0 + χ·Ω_c·t, plus the chain term through
ψI(t): a rate or χ error also turns the table by δ·t further (∂ψI/∂Ω_c = χ·t,
∂ψI/∂χ = Ω_c·t). Over whole revolutions this equals the full-turn view (k_c = 1:
the horizontal Earth rate averages out) apart from that chain term, which the
full-turn view drops (it assumes the dwell stays a whole turn); for dwells that
are not whole turns it is the only right one. A static position needs one time.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from os import PathLike

import numpy as np
from numpy.typing import ArrayLike
from strapcal.errors import StrapcalError
from strapcal.model.jacobians import ChannelJacobians, PositionArrays, StandValues, model_jacobians
from strapcal.model.kinematics import rate_of
from strapcal.results import CHANNEL_PARAMETERS, STAND_PARAMETERS, BudgetEntry, ParameterErrors
from strapcal.service import Channel, Position, ServiceFile, StandAccuracy

_BETA = CHANNEL_PARAMETERS.index("beta")
_RATE, _PSI_I, _CHI = (STAND_PARAMETERS.index(n) for n in ("rate", "psi_i", "chi"))


def sample_times(position: Position, sample_rate: float) -> np.ndarray:
    """Sample times of a position, s from its start: k/f_s for k = 0 … round(T·f_s)−1
    (T the dwell, f_s `sample_rate` in Hz), the reader's index / sample-rate clock.
    A static position gives [0]: its input vector does not change within the dwell."""
    if position.kind == "static":
        return np.zeros(1)
    if sample_rate <= 0:
        raise StrapcalError("", "interface/sample-rate", "the sample rate must be positive")
    n = max(1, int(round(position.duration * sample_rate)))
    return np.arange(n) / sample_rate


def nominal_channel_values(channel: Channel) -> np.ndarray:
    """The nominal physical parameters of `channel` in CHANNEL_PARAMETERS order:
    μ = bias (SI), β = scale (SI per reading unit), τ = ρ = ε = 0, α_X, α_Z (rad)."""
    return np.array([channel.bias, channel.scale, 0.0, 0.0, 0.0, channel.alpha_x, channel.alpha_z])


def stand_deltas(accuracy: StandAccuracy, omega_c: float) -> np.ndarray:
    """δs of eq. (12) in the Jacobian's units, STAND_PARAMETERS order: δg (m/s^2),
    δΩ_E (rad/s), δΩ_c = rate·|Ω_c| (rad/s, `omega_c` rad/s), δφ, δψI, δψM, δψO (rad), δχ."""
    return np.array(
        [
            accuracy.g,
            accuracy.earth_rate,
            accuracy.rate * abs(omega_c),
            accuracy.latitude,
            accuracy.psi_i,
            accuracy.psi_m,
            accuracy.psi_o,
            accuracy.chi,
        ]
    )


def channel_deltas(values: ArrayLike, sigma: ArrayLike) -> np.ndarray:
    """δp of eq. (13) in SI, CHANNEL_PARAMETERS order, from `sigma` whose β entry is
    relative (as ParameterErrors reports it) and the channel's `values` (β in SI)."""
    d = np.abs(np.asarray(sigma, dtype=float)).copy()
    d[_BETA] *= abs(float(np.asarray(values, dtype=float).reshape(-1)[_BETA]))
    return d


# An accelerometer's rate cross-sensitivity sits where a gyro's τ, ρ, ε do (eq. 13).
_SLOT = {
    **{n: k for k, n in enumerate(CHANNEL_PARAMETERS)},
    "rate_cross_1": 2,
    "rate_cross_2": 3,
    "rate_cross_3": 4,
}


def sigmas_from_errors(errors: Sequence[ParameterErrors], channel_id: str) -> np.ndarray:
    """The 1σ of a channel's parameters (CHANNEL_PARAMETERS order; β relative, others
    SI) from its ParameterErrors: the combined σ_total (noise ⊕ bias instability ⊕
    stand where it is not set), an accelerometer's
    rate_cross_1..3 in the τ, ρ, ε slots; a parameter not listed is 0."""
    out = np.zeros(len(CHANNEL_PARAMETERS))
    for e in errors:
        if e.channel == channel_id and e.parameter in _SLOT:
            # GUM 5.1.2: noise ⊕ bias instability ⊕ stand where no total is recorded
            total = e.sigma_total or math.hypot(
                e.sigma_noise, e.sigma_bias_instability, e.sigma_stand
            )
            out[_SLOT[e.parameter]] = total
    return out


@dataclass(frozen=True)
class _PlanGrid:
    """Every position's sample times laid end to end: `start[k]` is the first row of
    plan position k; arrays (m,) are t (s), ψI(t), ψM, ψO (rad), Ω_c (rad/s)."""

    start: np.ndarray
    t: np.ndarray
    arrays: PositionArrays


def _plan_grid(service: ServiceFile, chi: float) -> _PlanGrid:
    parts, starts, row = [], [], 0
    for p in service.plan.positions:
        t = sample_times(p, service.interface.sample_rate)
        starts.append(row)
        row += t.shape[0]
        parts.append(
            (
                t,
                np.full_like(t, p.psi_i) + chi * rate_of(p) * t,
                np.full_like(t, p.psi_m),
                np.full_like(t, p.psi_o),
                np.full_like(t, rate_of(p)),
            )
        )
    t, psi_i, psi_m, psi_o, omega_c = (np.concatenate(c) for c in zip(*parts))
    return _PlanGrid(np.array(starts), t, PositionArrays(psi_i, psi_m, psi_o, omega_c))


def _segment_mean(x: np.ndarray, start: np.ndarray) -> np.ndarray:
    """Mean of the rows of `x` (m, k) over each position's segment."""
    counts = np.diff(np.append(start, x.shape[0]))
    return np.add.reduceat(x, start, axis=0) / counts[:, None]


def mean_sensitivities(
    jac: ChannelJacobians,
    stand_values: StandValues,
    channel_values: ArrayLike,
    grid: _PlanGrid,
) -> tuple[np.ndarray, np.ndarray]:
    """∂N̄/∂s (npos, 8) and ∂N̄/∂p (npos, 7) of each position's mean reading, reading
    units per SI unit (Ω_c per rad/s), with the chain term through ψI(t) (module doc)."""
    cv = [float(x) for x in np.asarray(channel_values, dtype=float).reshape(-1)]
    ds = jac.d_stand(stand_values, cv, grid.arrays)
    dc = jac.d_channel(stand_values, cv, grid.arrays)
    # ψI(t) = ψI0 + χ·Ω_c·t: Ω_c and χ also move the table angle.
    ds[:, _RATE] += ds[:, _PSI_I] * stand_values.chi * grid.t
    ds[:, _CHI] += ds[:, _PSI_I] * grid.arrays.omega_c * grid.t
    return _segment_mean(ds, grid.start), _segment_mean(dc, grid.start)


def _lookup(table: Mapping[str, object], ch: Channel, what: str, path: str) -> object:
    if ch.id not in table:
        raise StrapcalError(path, f"line {ch.line}: channel {ch.id}", f"no {what} given")
    return table[ch.id]


def _entries(
    service: ServiceFile,
    ch: Channel,
    values: np.ndarray,
    dp: np.ndarray,
    noise: float,
    grid: _PlanGrid,
    cache_dir: str | PathLike[str] | None,
    chi: float,
) -> list[BudgetEntry]:
    jac = model_jacobians(service.stand, ch.kind, "instant", cache_dir)
    sv = StandValues.from_stand(service.stand, chi)
    d_stand, d_chan = mean_sensitivities(jac, sv, values, grid)
    positions = service.plan.positions
    deltas = np.array([stand_deltas(service.stand.accuracy, rate_of(p)) for p in positions])
    # Element by element as per position; each row's norm is its own dot product, as
    # np.linalg.norm takes it (the same bits, without its overhead on 8 values).
    DS = np.abs(d_stand[: len(positions)] * deltas)  # Eq. 12
    DK = np.abs(d_chan[: len(positions)] * dp)  # Eq. 13
    out = []
    for p, ds, dk in zip(positions, DS, DK):
        s_r, s_k = float(np.sqrt(ds.dot(ds))), float(np.sqrt(dk.dot(dk)))
        total = float(np.sqrt(s_r**2 + s_k**2 + noise**2))  # Eq. 11, 15
        out.append(
            BudgetEntry(
                p.name, ch.id, s_r, tuple(ds.tolist()), s_k, tuple(dk.tolist()), noise, total
            )
        )
    return out


def _checked(
    ch: Channel, values: object, sigma: object, noise: object, path: str
) -> tuple[np.ndarray, np.ndarray, float]:
    v = np.asarray(values, dtype=float).reshape(-1)
    s = np.asarray(sigma, dtype=float).reshape(-1)
    n = np.asarray(noise, dtype=float)
    where = f"line {ch.line}: channel {ch.id}"
    n7 = len(CHANNEL_PARAMETERS)
    if v.shape[0] != n7 or s.shape[0] != n7:
        raise StrapcalError(path, where, f"channel parameters and their σ need {n7} values")
    if not (np.all(np.isfinite(v)) and np.all(np.isfinite(s)) and np.all(np.isfinite(n))):
        raise StrapcalError(path, where, "channel parameters, σ and noise must be finite")
    if np.any(s < 0) or np.any(n < 0):
        raise StrapcalError(path, where, "a σ must not be negative")
    if v[_BETA] == 0:
        raise StrapcalError(path, where, "the scale β must not be zero")
    return v, channel_deltas(v, s), float(n)


def position_budget(
    service: ServiceFile,
    channel_params: Mapping[str, ArrayLike],
    channel_sigma: Mapping[str, ArrayLike],
    noise_sigma_mean: Mapping[str, float],
    *,
    chi: float = 1.0,
    cache_dir: str | PathLike[str] | None = None,
) -> list[BudgetEntry]:
    """The error budget of every plan position × accelerometer/gyro channel (eq. 10–15).

    `channel_params[id]`: (7,) physical parameters in CHANNEL_PARAMETERS order (μ SI,
    β SI per reading unit, τ ρ ε, α_X α_Z rad): nominal (`nominal_channel_values`)
    or estimated. `channel_sigma[id]`: (7,) their 1σ, β relative, others SI.
    `noise_sigma_mean[id]`: σ of a position mean at the averaging time, reading
    units. Entries are 1σ in reading units, plan order then device order;
    temperature channels are skipped. Raises StrapcalError on missing/bad input.
    """
    if not service.plan.positions:
        return []
    grid = _plan_grid(service, chi)
    out: list[BudgetEntry] = []
    for ch in service.device.channels:
        if ch.kind == "temperature":
            continue
        values, dp, noise = _checked(
            ch,
            _lookup(channel_params, ch, "channel parameters", service.path),
            _lookup(channel_sigma, ch, "channel-parameter σ", service.path),
            _lookup(noise_sigma_mean, ch, "noise σ of the mean", service.path),
            service.path,
        )
        out += _entries(service, ch, values, dp, noise, grid, cache_dir, chi)
    order = {p.name: k for k, p in enumerate(service.plan.positions)}
    return sorted(out, key=lambda e: order[e.position])
