"""A feature whose centred moment rounds below zero is refused as constant, with no
NumPy warning (a noise-free run with a zero reading step made sqrt warn here)."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from strapcal.fit.moments import NormalStats
from strapcal.fit.solve import factor


def test_negative_rounded_moment_is_a_constant_feature() -> None:
    M2 = np.diag([2.0, -1e-18, 0.0])  # the constant, a feature, the reading
    stats = NormalStats(5, np.array([1.0, 3.0, 0.5]), M2, 2, np.ones(2), ())
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(np.linalg.LinAlgError, match="does not vary"):
            factor(stats, np.array([0, 1]), const=0)  # centred: M2 itself
