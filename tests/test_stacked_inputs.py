"""All positions' inputs in one stack (strapcal.model.stacked_inputs) give, bit for
bit, the per-position `input_vectors`; the features' partials are kept per design."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from conftest import EXAMPLES
from strapcal.analysis.design_memo import forget
from strapcal.analysis.feature_partials import partials
from strapcal.analysis.plan_design import design_times, feature_increment, plan_design
from strapcal.errors import StrapcalError
from strapcal.model.kinematics import StandErrors, input_vectors
from strapcal.model.stacked_inputs import stacked_input_vectors
from strapcal.service import AxisRotation, Position, Stand
from strapcal.service.features import Feature, evaluate, monomials
from strapcal.service.loader import load_service_file

D = np.radians
POSITIONS = (
    Position(1, "S1", "static", D(10.0), D(-35.0), D(120.0), 2.0),
    Position(2, "D1", "dynamic", 0.3, D(90.0), D(0.0), 4.0, rate=D(-90.0)),
    Position(3, "S2", "static", D(-170.0), D(0.0), D(-90.0), 1.0),
    Position(4, "R1", "rotation", -0.1, D(45.0), D(30.0), 3.0, total_angle=D(270.0)),
    Position(5, "D2", "dynamic", 0.0, D(-90.0), D(180.0), 2.0, rate=D(30.0)),
)
# (a sequence that is not the default, a lever arm, the other convention)
ODD = Stand(
    "odd",
    D(48.1),
    9.8071,
    7.292115e-5,
    lever_arm=(0.03, -0.01, 0.02),
    sequence=(AxisRotation(3, "O", 1), AxisRotation(2, "M", -1), AxisRotation(1, "I", -1)),
    gravity_convention="specific-force",
)
ERRORS = (
    None,
    StandErrors(g=1e-3),
    StandErrors(earth_rate=-1e-9, latitude=2e-6),
    StandErrors(rate=1e-4, chi=-3e-5),
    StandErrors(psi_i=1e-5, psi_m=-2e-5, psi_o=3e-5),
)


def _same_bits(a: np.ndarray, b: np.ndarray) -> bool:
    """Equal values and equal signs of zero."""
    return (
        a.shape == b.shape and np.array_equal(a, b) and bool(np.all(np.signbit(a) == np.signbit(b)))
    )


@pytest.mark.parametrize("stand", [Stand("plain", D(55.7), 9.8155, 7.292115e-5), ODD])
@pytest.mark.parametrize("errors", ERRORS)
def test_stack_is_per_position_bit_for_bit(stand: Stand, errors: StandErrors | None) -> None:
    times = [np.arange(int(p.duration * 25)) / 25.0 for p in POSITIONS]
    temps = [np.full(t.shape, 290.0 + k) for k, t in enumerate(times)]
    for T in (None, temps):
        one = [
            input_vectors(stand, p, t, None, None if T is None else T[k], chi=1.02, errors=errors)
            for k, (p, t) in enumerate(zip(POSITIONS, times))
        ]
        stacked = stacked_input_vectors(stand, POSITIONS, times, T, chi=1.02, errors=errors)
        assert _same_bits(stacked, np.vstack(one))


@pytest.mark.parametrize("example", ["bib", "bdus-d", "bdus-v"])
def test_example_plans_bit_for_bit(example: str) -> None:
    sf = load_service_file(EXAMPLES / example / "service.xml")
    fs = sf.interface.sample_rate
    times = [design_times(p, fs)[0] for p in sf.plan.positions]
    for errors in ERRORS:
        one = [
            input_vectors(sf.stand, p, t, None, errors=errors)
            for p, t in zip(sf.plan.positions, times)
        ]
        stacked = stacked_input_vectors(sf.stand, sf.plan.positions, times, errors=errors)
        assert _same_bits(stacked, np.vstack(one))


def test_bad_stacks_are_refused() -> None:
    no_inner = dataclasses.replace(ODD, sequence=(AxisRotation(3, "O", 1), AxisRotation(2, "M", 1)))
    times = [np.zeros(3) for _ in POSITIONS]
    with pytest.raises(StrapcalError, match="inner-axis"):
        stacked_input_vectors(no_inner, POSITIONS, times)
    with pytest.raises(StrapcalError, match="2 values for 15 samples"):
        stacked_input_vectors(ODD, POSITIONS, times, [np.zeros(2)] + [np.zeros(0)] * 4)
    with pytest.raises(StrapcalError, match="no positions"):
        stacked_input_vectors(ODD, (), ())


def test_partials_kept_for_a_design_only() -> None:
    forget()
    sf = load_service_file(EXAMPLES / "bib" / "service.xml")
    design = plan_design(sf)
    feats = monomials(("a", "w"), 1) + monomials(("a", "w"), 2) + monomials(("a",), 3)
    first = partials(feats, design.R)
    assert partials(list(feats), design.R) is first  # read-only R: kept
    # dX against the monomials' derivative written out
    for d in design.dR[:3]:
        want = np.zeros((design.R.shape[0], len(feats)))
        for j, f in enumerate(feats):
            for k, e in enumerate(f.exponents):
                if e:
                    low = list(f.exponents)
                    low[k] -= 1
                    col = evaluate((Feature(tuple(low)),), design.R)[:, 0]
                    want[:, j] += e * col * d[:, k + 1]
        assert _same_bits(feature_increment(feats, design.R, d), want)
    R = np.array(design.R)  # writable: never kept, so a change is seen
    before = feature_increment(feats, R, design.dR[0])
    R[:, 1] *= 2.0
    assert not np.array_equal(feature_increment(feats, R, design.dR[0]), before)
