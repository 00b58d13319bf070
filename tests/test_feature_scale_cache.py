"""The feature scales Π s_k^e_k are made once per input scale (issue 16: ~1000 times a
calibration before): the kept values equal the formula, and a caller that writes into
the array it was given never changes what the next caller gets."""

from __future__ import annotations

import numpy as np
from strapcal.fit.accumulate import Accumulator
from strapcal.fit.feature_plan import feature_scale
from strapcal.service.features import Feature


def test_feature_scale_is_the_formula_and_a_fresh_array() -> None:
    feats = (Feature((0,) * 7), Feature((1, 0, 0, 0, 0, 0, 0)), Feature((0, 0, 2, 0, 1, 0, 1)))
    scale = (2.0, 4.0, 8.0, 0.5, 0.25, 0.125, 512.0)
    first = feature_scale(scale, feats)
    want = [np.prod(np.asarray(scale) ** np.asarray(f.exponents)) for f in feats]
    assert first.tolist() == want == [1.0, 2.0, 64.0 * 0.25 * 512.0]
    first[:] = -1.0
    assert feature_scale(scale, feats).tolist() == want  # the kept values are untouched
    other = (1.0,) * 6 + (300.0,)
    assert feature_scale(other, feats).tolist() == [1.0, 1.0, 300.0]


def test_accumulator_feature_scale_follows_its_input_scale() -> None:
    feats = (Feature((0,) * 7), Feature((0, 0, 1, 0, 0, 0, 0)))
    acc = Accumulator(feats, 1, (1.0, 1.0, 16.0, 1.0, 1.0, 1.0, 1.0))
    got = acc.feature_scale
    got *= 3.0
    assert acc.feature_scale.tolist() == [1.0, 16.0]
