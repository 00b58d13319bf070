"""Stand requirements (strapcal.analysis.stand_requirements): admissible stand errors, 3σ rule."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from strapcal.analysis import regression_errors as RE
from strapcal.analysis import stand_requirements as SR
from strapcal.errors import StrapcalError
from strapcal.results import STAND_PARAMETERS
from strapcal.service import Channel, ServiceFile, Tolerance
from test_regression_errors import FEATURES, make_service, true_row


def analyses(
    service: ServiceFile, design: RE.PlanDesign, relative_sigma: float = 1e-6
) -> list[RE.ChannelErrors]:
    """Each channel's analysis with a correlated K covariance of `relative_sigma`·|K|."""
    out = []
    for ch in service.device.channels:
        K = true_row(service, ch.id)
        D = np.diag(relative_sigma * (np.abs(K) + 1e-3 * np.abs(K).max()))
        A = np.random.default_rng(5).normal(size=(K.shape[0], K.shape[0]))
        C = D @ (A @ A.T / K.shape[0] + np.eye(K.shape[0])) @ D
        out.append(
            RE.channel_errors(
                service, design, ch.id, tuple(f.name for f in FEATURES[ch.id]), K, C, 1e-3
            )
        )
    return out


@pytest.fixture(scope="module")
def setup() -> tuple[ServiceFile, list[RE.ChannelErrors]]:
    service = make_service()
    return service, analyses(service, RE.plan_design(service))


def by_key(budget: list[SR.ToleranceBudget]) -> dict[tuple[str, str], SR.ToleranceBudget]:
    return {(t.channel, t.parameter): t for t in budget}


def test_admissible_accuracy_puts_the_limiting_parameter_at_a_third(setup) -> None:  # type: ignore[no-untyped-def]
    service, an = setup
    reqs = SR.stand_requirements(service, an)
    assert [r.parameter for r in reqs] == list(STAND_PARAMETERS)
    checked = 0
    for r in reqs:
        assert r.current == getattr(service.stand.accuracy, r.parameter)
        if not (math.isfinite(r.admissible) and r.admissible > 0):
            continue
        at = SR.with_accuracy(service.stand.accuracy, r.parameter, r.admissible)
        budget = by_key(SR.tolerance_budget(service, an, at))
        lim = budget[(r.limiting_channel, r.limiting_parameter)]
        assert lim.sigma_total == pytest.approx(lim.limit / SR.COVERAGE, rel=1e-6)
        assert all(t.ratio <= 1 + 1e-9 for t in budget.values())
        over = SR.with_accuracy(at, r.parameter, r.admissible * 1.01)
        assert not by_key(SR.tolerance_budget(service, an, over))[
            (r.limiting_channel, r.limiting_parameter)
        ].passed
        checked += 1
    assert checked >= 6


def test_plan_budget_matches_parameter_errors(setup) -> None:  # type: ignore[no-untyped-def]
    service, an = setup
    budget = by_key(SR.tolerance_budget(service, an))
    assert len(budget) == 11
    for a in an:
        for e in RE.parameter_errors(a, service.stand.accuracy):
            if (a.channel, e.parameter) in budget:
                t = budget[(a.channel, e.parameter)]
                assert t.sigma_total == pytest.approx(math.hypot(e.sigma_noise, e.sigma_stand))
                assert t.ratio == pytest.approx(3 * t.sigma_total / t.limit)
                assert t.unit == e.unit
    assert all(t.passed for t in budget.values())


def test_worse_other_parameters_leave_less_room(setup) -> None:  # type: ignore[no-untyped-def]
    service, an = setup
    worse = dataclasses.replace(
        service,
        stand=dataclasses.replace(
            service.stand, accuracy=SR.with_accuracy(service.stand.accuracy, "psi_m", 3e-5)
        ),
    )
    base = {r.parameter: r.admissible for r in SR.stand_requirements(service, an)}
    for r in SR.stand_requirements(worse, an):
        if r.parameter != "psi_m":
            assert r.admissible <= base[r.parameter] * (1 + 1e-12)


def test_noise_beyond_tolerance_admits_nothing(setup) -> None:  # type: ignore[no-untyped-def]
    service, _ = setup
    tight = tuple(
        dataclasses.replace(ch, tolerances=ch.tolerances + (Tolerance("mu", 1e-15),))
        if ch.id == "G1"
        else ch
        for ch in service.device.channels
    )
    service = dataclasses.replace(
        service, device=dataclasses.replace(service.device, channels=tight)
    )
    an = analyses(service, RE.plan_design(service))
    for r in SR.stand_requirements(service, an):
        assert r.admissible == 0.0
        assert (r.limiting_channel, r.limiting_parameter) == ("G1", "mu")


def test_independent_parameter_has_no_limit() -> None:
    """An accelerometer row without rate terms does not see Ω_E: no requirement on it."""
    service = make_service()
    acc_only = (service.device.channels[0],)
    service = dataclasses.replace(
        service, device=dataclasses.replace(service.device, channels=acc_only)
    )
    K = true_row(service, "A1")
    K[4:7] = 0.0
    an = [
        RE.channel_errors(
            service,
            RE.plan_design(service),
            "A1",
            tuple(f.name for f in FEATURES["A1"]),
            K,
            np.eye(7) * 1e-16,
            1e-3,
        )
    ]
    reqs = {r.parameter: r for r in SR.stand_requirements(service, an)}
    assert reqs["earth_rate"].admissible == math.inf
    assert reqs["earth_rate"].limiting_channel == "" and reqs["earth_rate"].limiting_parameter == ""
    assert math.isfinite(reqs["psi_m"].admissible) and reqs["psi_m"].limiting_channel == "A1"


def test_no_tolerances_no_requirements(setup) -> None:  # type: ignore[no-untyped-def]
    service, an = setup
    bare = tuple(dataclasses.replace(ch, tolerances=()) for ch in service.device.channels)
    service = dataclasses.replace(
        service, device=dataclasses.replace(service.device, channels=bare)
    )
    assert SR.stand_requirements(service, an) == [] and SR.tolerance_budget(service, an) == []


@pytest.mark.parametrize(
    "tol, needle", [(Tolerance("tau", 1e-6), "has mu, beta"), (Tolerance("beta", 0.0), "positive")]
)
def test_bad_tolerances_are_user_errors(setup, tol: Tolerance, needle: str) -> None:  # type: ignore[no-untyped-def]
    service, an = setup
    ch: Channel = dataclasses.replace(service.device.channels[0], tolerances=(tol,))
    service = dataclasses.replace(
        service,
        device=dataclasses.replace(service.device, channels=(ch,) + service.device.channels[1:]),
    )
    with pytest.raises(StrapcalError, match=needle) as err:
        SR.stand_requirements(service, an)
    assert err.value.file == "test.xml" and err.value.where == "line 3: channel A1"
    with pytest.raises(StrapcalError, match="no stand parameter"):
        SR.with_accuracy(service.stand.accuracy, "azimuth", 1.0)


def test_heading_is_unconstrained_on_the_bib_plan():
    """Averaged over four headings, the heading error cancels to first order: the
    linear 'admissible' value would exceed a full turn, so it is reported as ∞."""
    import math

    from conftest import EXAMPLES
    from strapcal.analysis.stand_requirements import stand_requirements
    from strapcal.cli.budget import nominal_analyses
    from strapcal.service.loader import load_service_file

    service = load_service_file(str(EXAMPLES / "bib" / "service.xml"))
    reqs = {r.parameter: r for r in stand_requirements(service, nominal_analyses(service))}
    assert math.isinf(reqs["psi_i"].admissible) and reqs["psi_i"].limiting_channel == ""
    assert 0 < reqs["psi_m"].admissible < 0.1
