"""The canonical method's values of a thermal unit are the sensor's at T_ref (issue 11).

The model correction removes the regression's higher-degree part from the position
means; a temperature feature T^k·g only beyond T_ref (its T_ref^k·K·g stays), so the
strict formulas give the linear row at T_ref, the temperature the regression states
its parameters at. Checked on the thermal test unit (tests/data/thermal: T and T·ω
terms, a bias of 0.5 °/h per K, a scale of 50 ppm per K, one absolute-T K-row term)
with the static headings 0/90/180/270 that give the canonical subset, noise-free and
without stand errors: canonical μ, β and the angles equal the truth's K row folded to
T_ref (`row_at`, the sensor's own parameters at the truth's reference) to 1e-9, while
the same truth at 0 K is far from them.
"""

from __future__ import annotations

import dataclasses
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from strapcal.analysis.pipeline import calibrate
from strapcal.fit.channels import specs_from_service
from strapcal.model.kinematics import StandErrors
from strapcal.model.physical import paper_angles, physical_view
from strapcal.model.reference_row import row_at
from strapcal.render import i18n
from strapcal.render.protocol.document import protocol_source
from strapcal.render.typst.escape import markup
from strapcal.results import ChannelFit, Results
from strapcal.service import ServiceFile
from strapcal.service.features import parse_feature
from strapcal.service.loader import load_service_file
from strapcal.simulate.forward import true_k_row
from strapcal.simulate.inmemory import simulated_raw
from strapcal.simulate.truth import Truth, load_truth

DATA = Path(__file__).resolve().parent / "data" / "thermal"
HEADINGS = '<headings unit="deg">0 180</headings>'


@cache
def _run(tmp: str) -> tuple[Results, ServiceFile, Truth]:
    text = (DATA / "service.xml").read_text()
    assert HEADINGS in text
    path = Path(tmp) / "service.xml"
    path.write_text(text.replace(HEADINGS, '<headings unit="deg">0 90 180 270</headings>'))
    sf = load_service_file(str(path))
    truth = dataclasses.replace(load_truth(str(DATA / "truth.xml"), sf), stand=StandErrors())
    raw = simulated_raw(sf, truth, 1, noise=False, quantise=False)
    return calibrate(sf, raw, True, [], specs_from_service(sf)), sf, truth


@pytest.fixture(scope="module")
def thermal(tmp_path_factory: pytest.TempPathFactory) -> tuple[Results, ServiceFile, Truth]:
    return _run(str(tmp_path_factory.mktemp("thermal-canonical")))


def _truth_at(
    fit: ChannelFit, sf: ServiceFile, truth: Truth, t_ref: float | None
) -> dict[str, float]:
    """The truth's μ, β, α_X, α_Z of `fit`'s channel, its K row folded to `t_ref` (K)."""
    ids = [c.id for c in sf.device.channels]
    true, ch = truth.channels[ids.index(fit.channel)], sf.device.channel(fit.channel)
    kind = ch.kind
    K = true_k_row(kind, true, [parse_feature(n) for n in fit.features])
    row, _ = row_at(fit.features, K, None, t_ref)
    view = physical_view(kind, row, nominal=(ch.alpha_x, ch.alpha_z))
    angles = paper_angles(kind, row)
    assert angles is not None
    (ax, az), _ = angles
    mu, beta = (view.values[view.names.index(n)] for n in ("mu", "beta"))
    return {"mu": mu, "beta": beta, "alpha_x": ax, "alpha_z": az}


def test_canonical_values_are_the_truth_at_t_ref(
    thermal: tuple[Results, ServiceFile, Truth],
) -> None:
    res, sf, truth = thermal
    t_ref = res.header.parameters_temperature
    assert t_ref is not None and t_ref.value == pytest.approx(298.15)
    assert res.canonical is not None
    for ch in res.canonical.channels:
        fit = next(f for f in res.fits if f.channel == ch.channel)
        want = _truth_at(fit, sf, truth, t_ref.value)
        at_zero = _truth_at(fit, sf, truth, None)
        got = {p.name: p.value for p in ch.parameters}
        for name, value in want.items():
            g = got[name]
            if name == "alpha_x":  # α_X comes back in (−π, π]; the table's beside nominal
                g = float(np.angle(np.exp(1j * (g - value)))) + value
            scale = abs(value) if name in ("mu", "beta") else 1.0
            assert abs(g - value) <= 1e-9 * scale, (ch.channel, name, g, value)
        # the test means something: at 0 K μ is off by K_T·T_ref (0.5 °/h per K · 298 K)
        assert abs(at_zero["mu"] - want["mu"]) > 1e-5
        assert abs(at_zero["beta"] / want["beta"] - 1.0) > 1e-3


def test_canonical_beside_the_regression_at_the_same_temperature(
    thermal: tuple[Results, ServiceFile, Truth],
) -> None:
    """The protocol's side-by-side comparison: the two methods' μ and β agree at T_ref."""
    res, _, _ = thermal
    assert res.canonical is not None
    for ch in res.canonical.channels:
        fit = next(f for f in res.fits if f.channel == ch.channel)
        for p in ch.parameters:
            if p.name in ("mu", "beta"):
                reg = fit.parameter(p.name).value
                assert p.value == pytest.approx(reg, rel=1e-9), (ch.channel, p.name)


@pytest.mark.parametrize(
    ("lang", "words"),
    [("en", "are, like the regression"), ("ru", "как и регрессии")],
)
def test_protocol_says_the_canonical_is_at_t_ref(
    thermal: tuple[Results, ServiceFile, Truth], lang: str, words: str
) -> None:
    """The protocol's canonical section says so where the parameters name a T_ref."""
    res, _, _ = thermal
    source = protocol_source(res, "0" * 64, lang)[0]
    canonical = source[source.index(markup(i18n.word("canonical-vs-regression", lang))) :]
    assert markup(i18n.word("canonical-at-t-ref", lang)) in canonical and words in canonical
    assert markup(i18n.word("parameters-at", lang)) in source
