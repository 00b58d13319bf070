"""The hand-held accelerometer fit converges where the faces fix the x–y coupling
only weakly. Seed 1088 of the MPU-6050 twin, with the truth from the real session's
fit as in `benchmarks/handheld.py`, was one run in 100 that stopped with "did not
converge" after 200 trial steps. It creeps along a curved valley instead. Its
statics fix the x–y coupling so weakly that they alone land it 17° off. With the
turns fitted together (`strapcal.fit.handheld.joint`) it comes back to the truth."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import EXAMPLES
from strapcal.analysis.handheld import handheld_results
from strapcal.errors import StrapcalError
from strapcal.fit.handheld.accel import fit_accel
from strapcal.fit.handheld.samples import gather
from strapcal.readers import read_data
from strapcal.service.handheld_check import nominal_axis
from strapcal.service.loader import load_service_file
from strapcal.simulate.handheld import HandheldTruth, truth_parameters, twin_raw

MPU = EXAMPLES / "mpu6050-handheld"


def test_weakly_determined_coupling_converges() -> None:
    """Seed 1088 fails at the old limit of 200 trial steps. It converges at the default
    limit, to χ² below 20 at P − 9 = 1 dof, with AY's x–y coupling more than 10° off
    the truth. The joint fit over statics and turns brings it within 3 printed σ,
    with σ < 0.5°."""
    sf = load_service_file(str(MPU / "service.xml"))
    run = handheld_results(sf, read_data(sf, str(MPU / "data")), None, [])[1]
    truth = HandheldTruth(run.accel.c, run.accel.A, run.gyro.k, run.gyro.G,
                          run.data.white_sigma())  # fmt: skip
    data = gather(sf, twin_raw(sf, truth, 1088))
    acc = [k for k, c in enumerate(sf.device.channels) if c.kind == "accelerometer"]
    chans = [sf.device.channels[k] for k in acc]
    means = np.array([s.mean[acc] for s in data.statics])
    var = np.array([data.white_sigma()[acc] ** 2 / s.n for s in data.statics])
    axes = np.array([nominal_axis(c.alpha_x, c.alpha_z) for c in chans])
    scale = np.array([c.scale for c in chans])
    args = (means, var, sf.stand.g, 1.0, axes, scale, "twin")
    with pytest.raises(StrapcalError, match="did not converge"):
        fit_accel(*args, iterations=200)  # the hard case this test is about
    fit = fit_accel(*args)
    assert fit.chi2 < 20.0 and fit.dof == 1

    def coupling(A: np.ndarray) -> float:  # AY's angle towards body x (rad)
        return float(np.arctan2(A[1, 0], A[1, 1]))

    assert abs(coupling(fit.A) - coupling(truth.A)) > np.radians(10.0)
    results, _ = handheld_results(sf, twin_raw(sf, truth, 1088), None, [])
    d1 = results.channel("AY").parameter("delta_1")
    want = truth_parameters(sf, truth)[("AY", "delta_1")]
    assert abs(d1.value - want) < 3 * d1.sigma and d1.sigma < np.radians(0.5), (d1, want)
