"""Finite-difference check of the common stand response: simulate noise-free with one
common offset at its 1σ accuracy, fit, and compare the parameter change with the
linearised σ stand_covariance gives for that source alone (common model, f = 1).

    .venv/bin/python benchmarks/stand_common_response.py [EXAMPLE] [SCALE]
"""

import dataclasses
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from draw_conditioned import calibrated
from montecarlo import varied_truth
from strapcal.analysis.montecarlo.runs import make_context
from strapcal.analysis.plan_design import plan_design
from strapcal.analysis.stand_covariance import stand_covariance
from strapcal.cli.demo import example_file
from strapcal.fit.assemble import physical_parameters
from strapcal.fit.channels import uses_temperature
from strapcal.model.kinematics import StandErrors
from strapcal.model.physical import NAMES
from strapcal.results import STAND_PARAMETERS
from strapcal.service.features import parse_feature
from strapcal.service.loader import load_service_file
from strapcal.simulate.truth import load_truth

ex = sys.argv[1] if len(sys.argv) > 1 else "bdus-d"
scale = float(sys.argv[2]) if len(sys.argv) > 2 else 1.0
sf = load_service_file(str(example_file(ex, "service.xml")))
truth = varied_truth(sf, load_truth(str(example_file(ex, "truth.xml")), sf))
ctx, _ = make_context(sf, truth)
acc = sf.stand.accuracy


def run(stand):
    """(data, fits) of a noise-free calibration with the common stand errors `stand`."""
    _, fits, data = calibrated(ctx, truth, stand, noise=False)
    return data, fits


def params(fit, C=None):
    ch = sf.device.channel(fit.channel)
    f = fit if C is None else dataclasses.replace(fit, covariance=C)
    got = {p.name: (p.value, p.sigma) for p in physical_parameters(ch, f)}
    v = np.array([got[n][0] for n in NAMES[fit.kind]])
    s = np.array([got[n][1] for n in NAMES[fit.kind]])
    return v, s


data0, fits0 = run(StandErrors())
design = plan_design(sf, with_temperature=uses_temperature(sf), temperatures=data0.mean_temperature)
base = {f.channel: params(f)[0] for f in fits0 if f.kind in NAMES}
for name in STAND_PARAMETERS:
    d = float(getattr(acc, name)) * scale
    if d == 0:
        continue
    _, fits = run(StandErrors(**{name: d}))
    only = dataclasses.replace(
        acc, **{n: (getattr(acc, n) if n == name else 0.0) for n in STAND_PARAMETERS}
    )
    sfo = dataclasses.replace(
        sf, stand=dataclasses.replace(sf.stand, accuracy=only, error_model="common")
    )
    print(f"== {name} δ={d:.3e}")
    for f, f0 in zip(fits, fits0):
        if f.kind not in NAMES:
            continue
        feats = tuple(parse_feature(x) for x in f.features)
        st = stand_covariance(sfo, design, feats, f0.coefficients)
        v, _ = params(f)
        _, s = params(f0, st.common * scale**2)
        dv = v - base[f.channel]
        b = NAMES[f.kind].index("beta")
        dv[b] /= abs(v[b])
        s[b] /= abs(v[b])
        row = " ".join(
            f"{n}:{dv[k]:+.2e}/{s[k]:.2e}={abs(dv[k]) / s[k] if s[k] > 0 else float('nan'):.3f}"
            for k, n in enumerate(NAMES[f.kind])
            if s[k] > 1e-30 or abs(dv[k]) > 1e-30
        )
        print(f"  {f.channel} {row}")
