"""Position sums and stand responses computed once per design (issue 16), with the
values a fresh computation gives."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from conftest import EXAMPLES
from strapcal.analysis.design_memo import forget
from strapcal.analysis.design_products import shared_position_sums, stand_response
from strapcal.analysis.plan_design import feature_increment, plan_design, position_sums
from strapcal.service.features import monomials
from strapcal.service.loader import load_service_file

FEATS = monomials(("a", "w"), 0) + monomials(("a", "w"), 1) + monomials(("w",), 2)


def test_kept_for_a_design_and_equal_to_fresh() -> None:
    forget()
    design = plan_design(load_service_file(EXAMPLES / "bib" / "service.xml"))
    K = np.linspace(-1.0, 2.0, len(FEATS))
    ps = shared_position_sums(design, FEATS, "here")
    assert shared_position_sums(design, list(FEATS), "elsewhere") is ps
    assert not ps.X.flags.writeable  # no caller changes what the next one reads
    fresh = position_sums(design, FEATS, "here")
    for name in ("X", "w", "inv", "starts", "counts", "xbar"):
        assert np.array_equal(getattr(ps, name), getattr(fresh, name))
    b = stand_response(design, FEATS, K, 3)
    assert stand_response(design, FEATS, K.copy(), 3) is b
    assert np.array_equal(b, feature_increment(FEATS, design.R, design.dR[3]) @ K)
    assert stand_response(design, FEATS, K + 1e-9, 3) is not b  # another K
    assert stand_response(design, FEATS, K, 4) is not b  # another source
    assert shared_position_sums(design, FEATS, "here", ("a_x",)) is not ps  # fixed terms
    with pytest.raises(ValueError, match="temperature"):
        stand_response(design, FEATS, K, None)  # this design carries no T


def test_writable_design_is_not_kept() -> None:
    forget()
    kept = plan_design(load_service_file(EXAMPLES / "bib" / "service.xml"))
    design = dataclasses.replace(kept, R=np.array(kept.R))  # writable R
    K = np.ones(len(FEATS))
    b = stand_response(design, FEATS, K, 1)
    design.R[:, 4] *= 2.0
    assert not np.array_equal(stand_response(design, FEATS, K, 1), b)
    assert shared_position_sums(design, FEATS, "") is not shared_position_sums(design, FEATS, "")


def test_within_covariance_in_blocks_is_the_whole_plan_sum() -> None:
    from strapcal.analysis.within_position import CHUNK_ROWS, _within_covariance

    rng = np.random.default_rng(7)
    sizes = [1, 1, 720, 3, CHUNK_ROWS + 5, 1, 700, 700, 700, 2, 1]
    starts = np.r_[0, np.cumsum(sizes)[:-1]]
    m = int(np.sum(sizes))
    w, dX = rng.uniform(1.0, 9.0, m), rng.normal(size=(m, 5))
    whole = np.add.reduceat(np.einsum("i,ij,ik->ijk", w, dX, dX), starts, axis=0)
    assert np.array_equal(_within_covariance(w, dX, starts), whole)
