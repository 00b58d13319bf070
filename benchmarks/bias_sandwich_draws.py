"""Direct check of benchmarks/bias_sandwich.py: draw the simulator's own bias paths
(strapcal.simulate.files.physical_noise, bias instability only) position by position,
push them through the LS on the recorded per-sample design, and compare the sample
covariance of δK (as physical σ) with the exact sandwich and the position-constant model.

    .venv/bin/python benchmarks/bias_sandwich_draws.py [DRAWS] [CHANNEL]   (bdus-d varied; 1000 G1)
"""

import dataclasses
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from bias_sandwich import ar1_middle, design, recorded_inputs
from montecarlo import varied_truth
from strapcal.analysis.montecarlo.runs import make_context
from strapcal.cli.demo import example_file
from strapcal.fit.assemble import physical_parameters
from strapcal.model.physical import NAMES
from strapcal.service.features import parse_feature
from strapcal.service.loader import load_service_file
from strapcal.simulate.files import physical_noise
from strapcal.simulate.truth import ChannelNoise, load_truth

runs = int(sys.argv[1]) if len(sys.argv) > 1 else 1000
CID = sys.argv[2] if len(sys.argv) > 2 else "G1"
sf = load_service_file(str(example_file("bdus-d", "service.xml")))
truth = varied_truth(sf, load_truth(str(example_file("bdus-d", "truth.xml")), sf))
ctx, _ = make_context(sf, truth)
fits, inputs, data = recorded_inputs(sf, truth, ctx.specs)
fs = sf.interface.sample_rate
fit = next(f for f in fits if f.channel == CID)
ch = sf.device.channel(CID)
feats = [parse_feature(f) for f in fit.features]
Xs = [design(inputs[p], feats) for p in data.accumulator.positions]
inv = np.linalg.inv(sum(X.T @ X for X in Xs))
noise = ChannelNoise(bias_instability=1.0, correlation_time=100.0)
rng = np.random.default_rng(7)
dK = np.zeros((runs, len(feats)))
for r in range(runs):
    rhs = np.zeros(len(feats))
    for X in Xs:
        rhs += X.T @ physical_noise(noise, len(X), fs, rng)
    dK[r] = inv @ rhs
S = np.cov(dK.T)
phi = np.exp(-1 / (100.0 * fs))
exact = inv @ sum(ar1_middle(X, phi) for X in Xs) @ inv
const = inv @ sum(np.outer(X.sum(0), X.sum(0)) for X in Xs) @ inv


def sig(C):
    got = {q.name: q.sigma for q in physical_parameters(ch, dataclasses.replace(fit, covariance=C))}
    return np.array([got[n] for n in NAMES["gyro"]])


s, e, c = sig(S), sig(exact), sig(const)
print(f"bdus-d {CID} varied truth, B = 1, τ_c 100 s, {runs} draws of the simulator's bias paths")
print(
    f"{'param':9} {'sample/exact':>12} {'sample/pos-const':>16} {'exact/pos-const':>15}"
    f"   (±{1 / np.sqrt(2 * (runs - 1)):.3f} sampling on a σ)"
)
for j, n in enumerate(NAMES["gyro"]):
    print(f"{n:9} {s[j] / e[j]:12.3f} {s[j] / c[j]:16.3f} {e[j] / c[j]:15.3f}")
