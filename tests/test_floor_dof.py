"""ν of a floored offset variance (benchmarks/floor_dof.py, a diagnostic of
benchmarks/nu_diagnose.py, not used by the code) against references
that do not use its closed form: the scaled-χ² law's truncated moments by numerical
integration, and a seeded simulation of max(ŝ², f)."""

from __future__ import annotations

import math
import sys

import numpy as np
import pytest
from conftest import ROOT
from scipy import integrate, stats

sys.path.insert(0, str(ROOT / "benchmarks"))
from floor_dof import floored_dof  # noqa: E402


def _by_quadrature(s2: float, nu: float, f: float, q2: float) -> float:
    law = stats.chi2(nu, scale=s2 / nu)  # ŝ² ~ s²·χ²_ν/ν
    top = law.ppf(1 - 1e-13)
    m1 = f * law.cdf(f) + integrate.quad(lambda x: x * law.pdf(x), f, top, limit=200)[0]
    m2 = f**2 * law.cdf(f) + integrate.quad(lambda x: x * x * law.pdf(x), f, top, limit=200)[0]
    return 2.0 * (s2 + q2) ** 2 / (m2 - m1**2)


@pytest.mark.parametrize(
    ("s2", "nu", "f", "q2"),
    [(1.0, 1.44, 0.54, 0.0), (2.0, 4.0, 1.2, 0.1), (1.0, 20.0, 0.9, 0.0), (3.0, 0.7, 2.9, 0.0)],
)
def test_the_floored_law_matches_numerical_integration(
    s2: float, nu: float, f: float, q2: float
) -> None:
    assert floored_dof(s2, nu, f, q2) == pytest.approx(_by_quadrature(s2, nu, f, q2), rel=1e-5)


def test_the_floored_law_matches_a_seeded_simulation() -> None:
    s2, nu, f, q2 = 1.0, 2.0, 0.6, 0.05
    rng = np.random.default_rng(11)
    v = np.maximum(s2 * rng.chisquare(nu, 1_000_000) / nu, f) + q2
    assert floored_dof(s2, nu, f, q2) == pytest.approx(2.0 * (s2 + q2) ** 2 / np.var(v), rel=0.02)


def test_far_above_the_floor_it_is_the_untruncated_figure_and_below_it_type_b() -> None:
    # f → 0: ν·(v/ŝ²)², the rule of strapcal.analysis.dof.offset_dof
    assert floored_dof(2.0, 6.0, 1e-9, 0.5) == pytest.approx(6.0 * (2.5 / 2.0) ** 2, rel=1e-6)
    assert math.isinf(floored_dof(1.0, 3.0, 1.0))  # the datasheet figure is used
    assert math.isinf(floored_dof(1.0, math.inf, 0.5))
    # just above the floor the used variance spreads far less than ŝ²: ν grows
    assert floored_dof(1.0, 4.0, 0.95) > 1.5 * 4.0
