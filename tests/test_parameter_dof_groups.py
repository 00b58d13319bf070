"""ν_eff of a regression row whose offset part comes by length group (fit.parameter_dof).

Each group's part of the K covariance carries its own ν (analysis.bias_length): a
coefficient's ν_eff is Welch–Satterthwaite (GUM G.2b) over white noise, each group's
part and the Type B rest, written out here by hand. One channel-wide ν (the smallest
group's) would give a coefficient that only the first group moves the second group's
few dof.
"""

from __future__ import annotations

import math

import numpy as np
from strapcal.fit.channels import ChannelFit
from strapcal.fit.parameter_dof import coefficient_dofs


def _fit(parts: tuple[tuple[np.ndarray, float], ...] | None, bias_dof: float) -> ChannelFit:
    noise = np.diag([1.0, 1.0])
    correlated = sum((c for c, _ in parts), np.zeros((2, 2))) if parts else np.diag([4.0, 9.0])
    stand = np.diag([1.0, 2.0])
    return ChannelFit(
        "G1", "gyro", 1, "fixed", ("1", "w_x"), np.zeros(2), noise + correlated + stand,
        1.0, 1.0, 1.0, 2, 100, 98, (), (), (),
        correlated_covariance=correlated,
        noise_covariance=noise,
        noise_dof=50.0,
        bias_dof=bias_dof,
        bias_parts=parts,
    )  # fmt: skip


def test_groups_combine_by_welch_satterthwaite() -> None:
    parts = ((np.diag([4.0, 0.0]), 5.0), (np.diag([0.0, 9.0]), 3.0))
    got = coefficient_dofs(_fit(parts, math.inf))
    # by hand: (Σ u_i²)² / Σ u_i⁴/ν_i, the stand part Type B (ν = ∞)
    want0 = (1.0 + 4.0 + 1.0) ** 2 / (1.0 / 50.0 + 16.0 / 5.0)
    want1 = (1.0 + 9.0 + 2.0) ** 2 / (1.0 / 50.0 + 81.0 / 3.0)
    assert np.allclose(got, [want0, want1], rtol=1e-12)
    # one ν for the whole offset part (the smallest group's) gives coefficient 0 less
    one = coefficient_dofs(_fit(None, 3.0))
    assert one[0] < 0.7 * want0 and math.isclose(one[1], want1, rel_tol=1e-12)


def test_a_group_on_its_datasheet_floor_is_type_b() -> None:
    parts = ((np.diag([4.0, 0.0]), math.inf), (np.diag([0.0, 9.0]), math.inf))
    # only the white noise is Type A: the statics' bias_dof (7) is not the parts' ν
    got = coefficient_dofs(_fit(parts, 7.0))
    assert np.allclose(got, [6.0**2 * 50.0, 12.0**2 * 50.0], rtol=1e-12)
