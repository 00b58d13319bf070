"""The plan design is built once per service file and temperatures (issue 16)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from conftest import EXAMPLES
from strapcal.analysis import design_memo, plan_design
from strapcal.service.loader import load_service_file


@pytest.fixture(autouse=True)
def _fresh() -> None:
    design_memo.forget()


def test_same_service_same_design_read_only() -> None:
    sf = load_service_file(EXAMPLES / "bib" / "service.xml")
    calls = []
    real = plan_design._build

    def counting(*a, **k):
        calls.append(1)
        return real(*a, **k)

    plan_design._build = counting  # type: ignore[assignment]
    try:
        a = plan_design.plan_design(sf)
        b = plan_design.plan_design(sf, temperatures={"S001": 300.0})  # ignored: no T
        c = plan_design.plan_design(sf, chi=1.0 + 1e-9)
        d = plan_design.plan_design(dataclasses.replace(sf))  # another object: rebuilt
        warm = {p.name: 301.0 for p in sf.plan.positions}
        e = plan_design.plan_design(sf, with_temperature=True, temperatures=warm)
        f = plan_design.plan_design(sf, with_temperature=True, temperatures={**warm, "S001": 302.0})
        g = plan_design.plan_design(sf, with_temperature=True, temperatures=dict(warm))
    finally:
        plan_design._build = real  # type: ignore[assignment]
    assert a is b and a is not c and a is not d and e is not f and e is g
    assert len(calls) == 5
    np.testing.assert_array_equal(a.R, d.R)
    np.testing.assert_array_equal(a.dR, d.dR)
    with pytest.raises(ValueError):
        a.R[0, 0] = 1.0  # no caller can change what the next one reads
