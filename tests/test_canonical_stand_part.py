"""The stand errors' part of a model-corrected canonical value on a unit with fixed
terms (issue 11): ∂p'/∂s of `stand_sensitivities` against finite differences.

The benchmark device benchmarks/devices/skew5 (five gyros on a 60° cone, degree 3 and
2 in rate, so every row has a higher-degree part the canonical value is corrected
by; G1 holds its a-terms fixed, G2 its ten cubic terms, G3 its a_z), noise-free and
unrounded, the truth's own stand errors set to 0. A stand offset h is put in (the
whole run: the common direction; one position only: a canonical static, a canonical
turning and a position the canonical method does not use), the real chain refitted
and the corrected canonical value recomputed; its change over h must be the printed
sensitivity. The regression's response to a stand error is that of the fit as made,
with its fixed terms held: a gain taken as if they were estimated (the position sums
asked without `fit.fixed`, as before this test) gives G2's μ 2.101e-5 rad/s per rad
of a common ψ_M offset where the refit moves it by 2.186e-5 (4 %, tolerance 0.5 %),
and its β stand part 3× too small.
"""

from __future__ import annotations

import dataclasses
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from strapcal.analysis.canonical.correction import higher_degree_parts
from strapcal.analysis.canonical.correction_stand import stand_sensitivities
from strapcal.analysis.canonical.formulas import PHYSICAL_NAMES
from strapcal.analysis.canonical.positions import find_canonical
from strapcal.analysis.sections import noise_curve, run_canonical
from strapcal.errors import StrapcalError
from strapcal.model.kinematics import StandErrors
from strapcal.results import STAND_PARAMETERS
from strapcal.service import ServiceFile
from strapcal.service.loader import load_service_file
from strapcal.simulate.inmemory import fit_in_memory
from strapcal.simulate.truth import Truth, load_truth

DEVICE = Path(__file__).resolve().parents[1] / "benchmarks" / "devices" / "skew5"
H = {"psi_i": 2e-5, "psi_m": 2e-5}  # rad: ≈ 4″, the finite-difference steps


@cache
def _unit() -> tuple[ServiceFile, Truth]:
    sf = load_service_file(str(DEVICE / "service.xml"))
    return sf, dataclasses.replace(load_truth(str(DEVICE / "truth.xml"), sf), stand=StandErrors())


def _canonical(truth: Truth) -> tuple:
    """(physical values (C, 7), the run, the canonical result) of a noise-free run."""
    sf = _unit()[0]
    got = fit_in_memory(sf, truth, 1, noise=False, quantise=False)
    out = run_canonical(sf, got.collected, noise_curve(sf, got.collected), got.fits)
    assert not isinstance(out, StrapcalError)
    result = out[0]
    values = np.array([[ch.physical[n] for n in PHYSICAL_NAMES] for ch in result.channels])
    return values, got, result


def test_the_fixed_terms_are_there() -> None:
    """The test is about them: G1, G2, G3 hold terms, every row is corrected."""
    sf, _ = _unit()
    held = {ch.id: sf.model.for_channel(ch.id).fixed for ch in sf.device.channels}
    assert [len(held[c]) for c in ("G1", "G2", "G3", "G4", "G5")] == [3, 10, 1, 0, 0]


def test_stand_sensitivities_match_finite_differences() -> None:
    sf, truth = _unit()
    base, got, result = _canonical(truth)
    subset = find_canonical(sf.plan, sf.stand, require_turning=True)
    higher = higher_degree_parts(sf, got.collected, got.fits, subset)
    assert set(higher) == {ch.channel for ch in result.channels}
    sens = stand_sensitivities(sf, got.collected, got.fits, subset, result, higher, None)
    names = [p.name for p in sf.plan.positions]
    static, turning, unused = subset.static[0].position, subset.dynamic[0].position, names[-1]
    assert unused not in {p.position for p in (*subset.static, *subset.dynamic)}
    cases = [("psi_m", q) for q in ("common", static, turning, unused)] + [("psi_i", turning)]
    for source, label in cases:
        h, s = H[source], STAND_PARAMETERS.index(source)
        error = StandErrors(**{source: h})
        run = (
            dataclasses.replace(truth, stand=error)
            if label == "common"
            else dataclasses.replace(truth, position_stand={label: error})
        )
        fd = (_canonical(run)[0] - base) / h
        moved = 0.0
        for c, ch in enumerate(result.channels):
            own = sens[ch.channel][:, s, :]
            want = own.sum(axis=1) if label == "common" else own[:, names.index(label)]
            for k, name in enumerate(PHYSICAL_NAMES):
                if not np.isfinite(want[k]):
                    continue
                # a scale: the parameter's largest response to any one position's error
                # or to the common offset (the worst seen: 2.6e-3 of it, G2 α_Z, ψ_M)
                scale = max(float(np.nanmax(np.abs(own[k]))), abs(float(want[k])))
                # …and the difference's round-off: 1e-9 of the value over h
                floor = 1e-9 * abs(float(base[c, k])) / h
                assert fd[c, k] == pytest.approx(want[k], abs=5e-3 * scale + floor), (
                    source,
                    label,
                    ch.channel,
                    name,
                )
                moved = max(moved, abs(float(fd[c, k])))
        assert moved > 0.0, (source, label)  # the case means something: the value moves
