"""Per-position error budget (strapcal.analysis.budget.variations, eq. 10–15) against
finite differences."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
from strapcal.analysis.budget import variations as B
from strapcal.errors import StrapcalError
from strapcal.model.jacobians import PositionArrays, StandValues, model_jacobians
from strapcal.model.kinematics import StandErrors, input_vectors
from strapcal.results import CHANNEL_PARAMETERS, STAND_PARAMETERS, ParameterErrors
from strapcal.service import (
    Channel,
    Device,
    Interface,
    Layout,
    ModelSettings,
    Plan,
    Position,
    ProtocolSettings,
    ServiceFile,
    Stand,
    StandAccuracy,
)
from test_jacobians import numeric_reading  # the one SymPy-free reference reading

ARCSEC = math.radians(1.0 / 3600.0)
ACCURACY = StandAccuracy(
    g=2e-5,
    earth_rate=1e-10,
    rate=1e-5,
    latitude=ARCSEC,
    psi_i=3 * ARCSEC,
    psi_m=3 * ARCSEC,
    psi_o=3 * ARCSEC,
    chi=1e-6,
)
DEG = math.radians(1.0)
FS = 10.0
# μ β τ ρ ε αX αZ: off-nominal cross terms so every column of eq. (13) is exercised.
VALUES = {
    "A1": np.array([-15.0, 30.0, 2e-3, -1e-3, 3e-3, 120 * DEG, 54.7356 * DEG]),
    "G1": np.array([1e-5, 1e-6, 2e-5, -1e-5, 3e-5, 240 * DEG, 54.7356 * DEG]),
}
SIGMA = {
    "A1": np.array([1e-4, 1e-5, 1e-5, 2e-5, 3e-5, 1e-5, 2e-5]),
    "G1": np.array([1e-8, 1e-5, 1e-7, 2e-7, 3e-7, 1e-5, 2e-5]),
}
NOISE = {"A1": 3e-7, "G1": 0.05}


def make_service(
    positions: tuple[Position, ...],
    accuracy: StandAccuracy = ACCURACY,
    lever_arm: tuple[float, float, float] = (0.02, -0.01, 0.03),
) -> ServiceFile:
    """A small in-memory service file: one accelerometer, one gyro, one thermometer."""
    chans = (
        Channel(
            "A1",
            "accelerometer",
            120 * DEG,
            54.7356 * DEG,
            30.0,
            "tick-ratio",
            2e-5,
            0.0,
            line=3,
            bias=-15.0,
        ),
        Channel("G1", "gyro", 240 * DEG, 54.7356 * DEG, 1e-6, "lsb", 3e-7, 0.0, line=4),
        Channel("T1", "temperature", 0.0, 0.0, 0.01, "lsb", 0.0, 0.0, line=5),
    )
    stand = Stand(
        "table", math.radians(55.7558), 9.81552, 7.292115e-5, lever_arm=lever_arm, accuracy=accuracy
    )
    return ServiceFile(
        "test.xml",
        "0" * 64,
        Device("dev", "bib", "m", "1", chans),
        Interface(FS, Layout("file-per-position", file_pattern="p{index}.csv")),
        stand,
        Plan(positions),
        ModelSettings(()),
        ProtocolSettings(),
    )


PLAN = (
    Position(1, "S1", "static", 30 * DEG, 70 * DEG, 20 * DEG, 10.0),
    Position(2, "D1", "dynamic", 10 * DEG, 90 * DEG, 0.0, 12.0, rate=30 * DEG),
    Position(3, "D2", "dynamic", 0.0, 45 * DEG, 60 * DEG, 5.0, rate=-10 * DEG),
)


@pytest.fixture(scope="module")
def cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("jac-cache")


def mean_reading(
    service: ServiceFile, p: Position, kind: str, ch: np.ndarray, errors: StandErrors | None = None
) -> float:
    """The position mean over its own sample clock k/f_s."""
    n = 1 if p.kind == "static" else int(round(p.duration * FS))
    R = input_vectors(service.stand, p, np.arange(n) / FS, None, errors=errors)
    return float(numeric_reading(service.stand, kind, R, ch).mean())


def fd_stand(service: ServiceFile, p: Position, kind: str, ch: np.ndarray) -> np.ndarray:
    """∂N̄/∂s per unit of each StandErrors field (rate relative), central differences."""
    scale = {"g": 9.81552, "earth_rate": 7.292115e-5}
    out = []
    for name in STAND_PARAMETERS:
        h = 1e-6 * scale.get(name, 1.0)
        plus = mean_reading(service, p, kind, ch, StandErrors(**{name: h}))
        minus = mean_reading(service, p, kind, ch, StandErrors(**{name: -h}))
        out.append((plus - minus) / (2 * h))
    return np.array(out)


def fd_channel(service: ServiceFile, p: Position, kind: str, ch: np.ndarray) -> np.ndarray:
    """∂N̄/∂p; μ, τ, ρ, ε enter linearly, so a large step is exact and beats round-off."""
    out = []
    for k in range(7):
        h = {1: 1e-6 * abs(ch[1]), 5: 1e-6, 6: 1e-6}.get(k, 0.1 * max(abs(ch[k]), 1e-6))
        d = np.zeros(7)
        d[k] = h
        out.append(
            (mean_reading(service, p, kind, ch + d) - mean_reading(service, p, kind, ch - d))
            / (2 * h)
        )
    return np.array(out)


def test_contributions_match_finite_differences(cache: Path) -> None:
    service = make_service(PLAN)
    entries = B.position_budget(service, VALUES, SIGMA, NOISE, cache_dir=cache)
    assert [(e.position, e.channel) for e in entries] == [
        (p.name, c) for p in PLAN for c in ("A1", "G1")
    ]
    acc = np.array([getattr(ACCURACY, n) for n in STAND_PARAMETERS])
    for e in entries:
        p = service.plan.position(e.position)
        kind = service.device.channel(e.channel).kind
        ch = VALUES[e.channel]
        want_s = np.abs(fd_stand(service, p, kind, ch) * acc)
        dp = SIGMA[e.channel].copy()
        dp[1] *= ch[1]  # β's σ is relative
        want_k = np.abs(fd_channel(service, p, kind, ch) * dp)
        np.testing.assert_allclose(e.stand, want_s, rtol=2e-5, atol=1e-7 * want_s.max())
        np.testing.assert_allclose(
            e.channel_parameters, want_k, rtol=2e-5, atol=1e-7 * want_k.max()
        )


def test_totals_add_in_quadrature(cache: Path) -> None:
    for e in B.position_budget(make_service(PLAN), VALUES, SIGMA, NOISE, cache_dir=cache):
        assert e.sigma_stand == pytest.approx(np.linalg.norm(e.stand), rel=1e-12)
        assert e.sigma_channel == pytest.approx(np.linalg.norm(e.channel_parameters), rel=1e-12)
        assert e.sigma_noise == NOISE[e.channel]
        assert e.total == pytest.approx(
            math.sqrt(e.sigma_stand**2 + e.sigma_channel**2 + e.sigma_noise**2), rel=1e-12
        )
        assert e.sigma_stand > 0 and e.sigma_channel > 0


def test_exact_stand_has_no_stand_part(cache: Path) -> None:
    service = make_service(PLAN, accuracy=StandAccuracy())
    for e in B.position_budget(service, VALUES, SIGMA, NOISE, cache_dir=cache):
        assert e.sigma_stand == 0.0 and not any(e.stand)
        assert e.total == pytest.approx(math.hypot(e.sigma_channel, e.sigma_noise), rel=1e-12)


def test_static_rate_term_is_zero_and_dynamic_is_not(cache: Path) -> None:
    entries = {
        (e.position, e.channel): e
        for e in B.position_budget(make_service(PLAN), VALUES, SIGMA, NOISE, cache_dir=cache)
    }
    rate = STAND_PARAMETERS.index("rate")
    assert entries[("S1", "G1")].stand[rate] == 0.0
    # δΩ_c = 1e-5·30°/s over β = 1e-6 rad/s per LSB: ≈ 5 LSB times the axis projection.
    assert 0.1 < entries[("D1", "G1")].stand[rate] < 6.0


def test_whole_turn_mean_equals_full_turn_view(cache: Path) -> None:
    """Over whole revolutions the sample mean of the instant view is the paper's k_c = 1
    view, apart from the (tiny) chain term of Ω_c and χ through ψI(t)."""
    p = PLAN[1]
    service = make_service((p,), lever_arm=(0.0, 0.0, 0.0))
    entry = B.position_budget(service, VALUES, SIGMA, NOISE, cache_dir=cache)[1]
    jac = model_jacobians(service.stand, "gyro", "full-turn", cache)
    ds = jac.d_stand(
        StandValues.from_stand(service.stand), VALUES["G1"], PositionArrays.from_positions([p])
    )[0]
    want = np.abs(ds * B.stand_deltas(ACCURACY, p.rate))
    exact = [STAND_PARAMETERS.index(n) for n in ("g", "earth_rate", "latitude", "psi_m", "psi_o")]
    np.testing.assert_allclose(
        np.array(entry.stand)[exact], want[exact], rtol=1e-9, atol=1e-12 * want.max()
    )
    chained = [STAND_PARAMETERS.index(n) for n in ("rate", "chi")]
    np.testing.assert_allclose(np.array(entry.stand)[chained], want[chained], rtol=1e-3)


def test_sigmas_from_parameter_errors() -> None:
    errs = [
        ParameterErrors("G1", "beta", "1", 3e-6, 4e-6, 1e-5),
        ParameterErrors("A1", "rate_cross_2", "m/s^2/(rad/s)", 1e-4, 0.0, 1e-3),
        ParameterErrors("G1", "alpha_z", "rad", 1e-6, 0.0, 1e-5),
    ]
    g = B.sigmas_from_errors(errs, "G1")
    assert g[CHANNEL_PARAMETERS.index("beta")] == pytest.approx(5e-6)
    assert g[CHANNEL_PARAMETERS.index("alpha_z")] == pytest.approx(1e-6)
    assert B.sigmas_from_errors(errs, "A1")[CHANNEL_PARAMETERS.index("rho")] == 1e-4
    nominal = B.nominal_channel_values(make_service(PLAN).device.channel("A1"))
    np.testing.assert_array_equal(nominal, [-15.0, 30.0, 0, 0, 0, 120 * DEG, 54.7356 * DEG])


def test_sample_times_follow_the_reader_clock() -> None:
    assert B.sample_times(PLAN[0], FS).tolist() == [0.0]
    t = B.sample_times(PLAN[1], FS)
    assert t.shape == (120,) and t[1] == pytest.approx(0.1) and t[-1] == pytest.approx(11.9)


@pytest.mark.parametrize(
    "change, needle",
    [
        (lambda v, s, n: ({"G1": v["G1"]}, s, n), "channel A1: no channel parameters"),
        (lambda v, s, n: (v, {**s, "A1": -s["A1"]}, n), "negative"),
        (lambda v, s, n: (v, s, {**n, "G1": math.nan}), "finite"),
        (lambda v, s, n: (v, {**s, "G1": s["G1"][:5]}, n), "7 values"),
    ],
)
def test_bad_input_is_a_user_error(change, needle: str, cache: Path) -> None:  # type: ignore[no-untyped-def]
    values, sigma, noise = change(VALUES, SIGMA, NOISE)
    with pytest.raises(StrapcalError, match=needle) as err:
        B.position_budget(make_service(PLAN), values, sigma, noise, cache_dir=cache)
    assert err.value.file == "test.xml" and "line" in err.value.where


def test_empty_plan_gives_no_entries(cache: Path) -> None:
    service = dataclasses.replace(make_service(PLAN), plan=Plan(()))
    assert B.position_budget(service, VALUES, SIGMA, NOISE, cache_dir=cache) == []
