"""A calibration whose printed U carry k > 2: benchmarks/devices/mems6 simulated at 5×
its datasheet bias instability, stand errors drawn (seed 3). The offsets its σ uses
come from the data on a few dof (analysis.bias_length), so its accelerometers' k follow
their ν_eff; shared by the coverage-factor and archive tests."""

from __future__ import annotations

import dataclasses

from conftest import ROOT
from strapcal.results import Results
from strapcal.service.loader import load_service_file


def mems6_biased() -> Results:
    """The results of one simulated mems6 run at 5× its datasheet bias instability."""
    from strapcal.analysis.montecarlo.runs import draw_stand_errors, run_seeds
    from strapcal.analysis.pipeline import calibrate
    from strapcal.simulate.inmemory import simulated_raw
    from strapcal.simulate.truth import load_truth

    folder = ROOT / "benchmarks" / "devices" / "mems6"
    service = load_service_file(str(folder / "service.xml"))
    truth = load_truth(str(folder / "truth.xml"), service)
    noise = tuple(
        dataclasses.replace(n, bias_instability=5.0 * n.bias_instability) for n in truth.noise
    )
    sim, seq = run_seeds(3, 1)[0]
    common, own = draw_stand_errors(service, seq)
    truth = dataclasses.replace(truth, stand=common, position_stand=own, noise=noise)
    raw = simulated_raw(service, truth, sim)
    return calibrate(service, raw, True, [], None, with_budget=False)
