"""The main path (no `<accuracy estimate>`, no τ_c stated) pools the length groups its
design cannot determine, as the joint fit does (strapcal.analysis.bias_pooling, issue
11): on bdus-d with the bias at its datasheet figure the gyros' 3 s turns kept a group
of their own whose REML variance is noise (ν ≈ 0.1, ŝ 2.3× the datasheet in this run),
which gave the coefficients the turns fix a ν_eff of 6 and a σ 3–7 % larger. Pooled,
they share a group with the longer positions; the coefficients are the same to the
last bit, only the covariance (and ν) moves."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
from strapcal.analysis import bias_length
from strapcal.analysis.montecarlo.runs import draw_stand_errors
from strapcal.analysis.pipeline import calibrate
from strapcal.results import Results
from strapcal.service.loader import load_service_file
from strapcal.simulate.inmemory import simulated_raw
from strapcal.simulate.truth import load_truth

EXAMPLES = Path(__file__).parent.parent / "examples"
SEED = 5  # a run whose G1 3 s turns the former rule kept apart (REML ν 0.1)


def _calibrate() -> Results:
    """One bdus-d run on the shipped truth (bias = datasheet), stand errors drawn,
    the main path (the service file estimates no stand offset)."""
    sf = load_service_file(str(EXAMPLES / "bdus-d" / "service.xml"))
    assert not sf.stand.estimate  # the main path
    truth = load_truth(str(EXAMPLES / "bdus-d" / "truth.xml"), sf)
    common, own = draw_stand_errors(sf, SEED)
    raw = simulated_raw(sf, dataclasses.replace(truth, stand=common, position_stand=own), SEED)
    return calibrate(sf, raw, True, [], None, with_budget=False)


def _short_apart(res: Results) -> dict[str, list[tuple[float, float, float]]]:
    """Per channel the recorded groups of 3 s or 6 s turns that hold no longer
    position: (shortest, longest, ν) of each."""
    return {
        f.channel: [
            (g.shortest, g.longest, g.dof)
            for g in f.bias_length_groups or ()
            if g.shortest < 10.0 and g.longest < 10.0
        ]
        for f in res.fits
    }


def test_main_path_pools_bdus_d_short_turns_and_keeps_k(monkeypatch: pytest.MonkeyPatch) -> None:
    """The same run under the former rule (every length group apart: `pool=False`)
    and the current one: the former keeps G1's 3 s turns apart with ν < 1 and a
    coefficient's ν_eff below 8 (5.9: k 2.5); the current keeps no 3 s or 6 s group
    apart on any channel, G1's smallest ν_eff is above 50 (here ∞: the pooled groups
    sit at the datasheet floor, k 2), the coefficients are bit-identical, and
    G1's covariance differs (the pooled groups are what it rests on)."""
    now = _calibrate()
    original = bias_length.grouped_variances

    def former(*args, **kwargs):  # type: ignore[no-untyped-def]
        kwargs["pool"] = False
        return original(*args, **kwargs)

    monkeypatch.setattr(bias_length, "grouped_variances", former)
    old = _calibrate()
    monkeypatch.undo()

    was = _short_apart(old)
    assert any(lo == 3.0 and nu < 1.0 for lo, _, nu in was["G1"]), was["G1"]
    g1_old, g1_now = ({f.channel: f for f in r.fits}["G1"] for r in (old, now))
    assert min(g1_old.effective_dofs or (np.inf,)) < 8.0, g1_old.effective_dofs

    assert all(not groups for groups in _short_apart(now).values()), _short_apart(now)
    assert min(g1_now.effective_dofs or (np.inf,)) > 50.0, g1_now.effective_dofs
    for a, b in zip(old.fits, now.fits, strict=True):
        assert a.coefficients == b.coefficients, a.channel
    assert g1_old.covariance != g1_now.covariance
