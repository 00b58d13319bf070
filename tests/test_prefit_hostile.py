"""Hostile inputs at the checks ahead of the fit (h74): a mean so large that the nominal
model overflows is refused by name, never warned about, and the late-stamp repair keeps
its edges (benchmarks/prefit_hostile.py runs the whole sweep)."""

from __future__ import annotations

import sys
import warnings
from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLES
from strapcal.errors import StrapcalError
from strapcal.fit.channels import specs_from_service
from strapcal.fit.collect import collect
from strapcal.fit.plausibility import check_plausible
from strapcal.readers import read_data
from strapcal.service.loader import load_service_file

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

BIB = load_service_file(str(EXAMPLES / "bib" / "service.xml"))


@pytest.fixture(scope="module")
def bib_means():
    raw = read_data(BIB, EXAMPLES / "bib" / "data")
    got = collect(BIB, raw, specs_from_service(BIB), quiet=True)
    return got.means, got.mean_inputs, {q.position: q.source for q in got.quality}


@pytest.mark.parametrize("value", [1.7e308, -5e307])
def test_a_mean_that_overflows_the_nominal_model_is_refused_by_name(bib_means, value) -> None:
    """A1's mean at S001 finite but so large that μ + β·n̄ and off/ℓ overflow: before,
    a raw NumPy overflow warning; now a refusal naming the file and the position."""
    means, inputs, sources = bib_means
    means = {k: np.array(v) for k, v in means.items()}
    means["S001"][0] = value
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(StrapcalError, match="overflows") as err:
            check_plausible(BIB, means, inputs, sources)
    assert err.value.file == sources["S001"] and err.value.where == "position S001"


@pytest.mark.parametrize(
    "case",
    [
        "late-second",
        "late-first",
        "jump-9q-first-five",
        "late-chunk-first",
        "late-chunk-last",
        "late-two-apart",
        "late-burst-chunk-edge",
        "late-burst-5",
        "jump-9q-last-five",
        "t-equal",
        "jump-9q",
    ],
)
def test_late_stamps_at_the_edges(tmp_path: Path, case: str) -> None:
    """A late stamp on the first sample (a head, h86) or the second, on the first or the
    last of a read chunk, two one sample apart, a burst of three across a chunk's edge, a
    burst of five, a clock 9 ms (9 q_t) ahead from the sixth sample or the fifth-to-last
    or from mid-turn on: accepted with a warning naming the position, and the turn's rate
    that of the unedited data to 1e-9 (the times on the device's sample clock, each
    stretch between the stamps' steps with its own offset; before the sample clock the
    bursts and jumps tilted the rate, G3's β 18.6σ off at 9 ms, and were refused; with
    the stretches fitted as one line the rate is 1.4e-6 off at 9 ms). A repeated time:
    refused naming the file and the position (no traceback, no warning)."""
    from prefit_hostile import run_case

    assert run_case(case, tmp_path, 50) == ""


@pytest.mark.parametrize("into,source", [("D01", "D03"), ("D01", "D05")])
def test_a_swapped_turn_names_the_position_whose_data_it_holds(bib_means, into, source):
    """D01 holding D03's (or D05's) data: gravity alone fits several statics of that
    face better, so the refusal named a static; every kind's channels held together
    name the position the data came from (4032 of 4032 bib pairs, 832 before)."""
    means, inputs, sources = bib_means
    means = dict(means)
    means[into] = means[source]
    with pytest.raises(StrapcalError) as err:
        check_plausible(BIB, means, inputs, sources)
    assert f"{into}'s data look like {source}'s" in str(err.value) or (
        f" or {source}'s" in str(err.value)
    ), str(err.value)
