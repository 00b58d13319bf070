"""The results file's bias-length-groups (strapcal.analysis.bias_length): what the σ
of a channel rest on when no correlation time is stated, recorded, round-tripped and
shown in the protocol's budget section with every number traced."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from conftest import EXAMPLES
from strapcal.errors import StrapcalError
from strapcal.render import i18n
from strapcal.render.protocol.budget_groups import length_groups_table
from strapcal.render.protocol.format import Formatter, resolve
from strapcal.render.typst.escape import markup
from strapcal.results import BiasLengthGroup, Results
from strapcal.results.read import load_results, results_from_bytes
from strapcal.results.write import results_to_bytes


def _w(lang: str):
    return lambda key: markup(i18n.word(key, lang))


@pytest.fixture(scope="module")
def bdus_d() -> Results:
    return load_results(EXAMPLES / "bdus-d" / "results.xml")


def _grouped(r: Results) -> list:
    return [c for c in r.fits if c.bias_length_groups]


def test_recorded_where_used_and_consistent(bdus_d: Results) -> None:
    grouped = _grouped(bdus_d)
    assert grouped, "bdus-d's gyros (no τ_c stated, plan lengths 3–72 s) use length groups"
    for c in bdus_d.fits:
        if c.bias_correlation_time is not None:  # a stated τ_c takes precedence
            assert c.bias_length_groups is None
    for c in grouped:
        groups = c.bias_length_groups
        assert sum(g.positions for g in groups) == len(c.residuals)
        assert [g.shortest for g in groups] == sorted(g.shortest for g in groups)
        # the residuals' sample counts, sorted, fall into the groups in order, each
        # chunk spanning the group's longest/shortest (one sample rate for all)
        samples = sorted(r.samples for r in c.residuals)
        start, rates = 0, []
        for g in groups:
            chunk = samples[start : start + g.positions]
            start += g.positions
            assert chunk[-1] / chunk[0] == pytest.approx(g.longest / g.shortest, rel=1e-9)
            rates.append(chunk[0] / g.shortest)
        assert np.allclose(rates, rates[0], rtol=1e-9)
        # σ used is the larger of the data's and one datasheet floor, common to all
        floors = {g.sigma for g in groups if g.sigma > g.sigma_data}
        assert len(floors) <= 1
        floor = floors.pop() if floors else 0.0
        for g in groups:
            assert g.sigma == max(g.sigma_data, floor)
            # Type B (ν = ∞) exactly where the datasheet floor is the σ used
            assert math.isinf(g.dof) == (g.sigma_data <= floor)
            assert g.dof > 0


def test_roundtrip_bit_exact(bdus_d: Results) -> None:
    data = (EXAMPLES / "bdus-d" / "results.xml").read_bytes()
    assert results_to_bytes(bdus_d) == data
    assert results_from_bytes(data) == bdus_d


def test_absent_where_unused_no_element(bdus_d: Results) -> None:
    none = dataclasses.replace(
        bdus_d, fits=tuple(dataclasses.replace(c, bias_length_groups=None) for c in bdus_d.fits)
    )
    data = results_to_bytes(none)
    assert b"bias-length-group" not in data
    assert all(c.bias_length_groups is None for c in results_from_bytes(data).fits)


def test_schema_refuses_a_bad_group(bdus_d: Results) -> None:
    i = bdus_d.fits.index(_grouped(bdus_d)[0])
    bad = BiasLengthGroup(3.0, 3.0, 0, 1.0, 1.0, 4.0)  # no positions
    fits = list(bdus_d.fits)
    fits[i] = dataclasses.replace(fits[i], bias_length_groups=(bad,))
    with pytest.raises(StrapcalError, match="bias-length-group"):
        results_to_bytes(dataclasses.replace(bdus_d, fits=tuple(fits)), "x.xml")


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_budget_table_traces_every_number(bdus_d: Results, lang: str) -> None:
    f = Formatter(decimal="," if lang == "ru" else ".")
    table = length_groups_table(bdus_d, f, _w(lang))
    assert table is not None
    groups = sum(len(c.bias_length_groups) for c in _grouped(bdus_d))
    assert len(f.numbers) >= 4 * groups  # length, count, σ used, σ data per group
    for n in f.numbers:
        assert "bias_length_groups" in n.source
        assert float(resolve(bdus_d, n.source)) == n.value
    none = dataclasses.replace(
        bdus_d, fits=tuple(dataclasses.replace(c, bias_length_groups=None) for c in bdus_d.fits)
    )
    assert length_groups_table(none, Formatter(), _w(lang)) is None
