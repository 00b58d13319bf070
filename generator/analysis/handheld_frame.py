"""The accelerometers' physical parameters that the hand-held body frame fixes.

The hand-held frame is the accelerometer triad's own (`strapcal.fit.handheld.accel`):
channel r's row K_a lies in span(C_0 … C_r), C the Gram–Schmidt frame of the nominal
axes (the first channel along its nominal axis, the second in the plane of the first
two). A physical parameter p of channel r whose derivative along every direction the
fit estimates (the bias K1 and K_a along C_0 … C_r) vanishes is set by that definition,
not measured: its σ is exactly 0 and its value is the nominal row's (the nominal row
lies in the same span, and p is constant over it). The delta method gives such a p a
σ of rounding (1e-28 rad) instead, and the value a rounding of the nominal angles
(cos 90° = 6e-17); this module states them exactly.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from strapcal import results as R
from strapcal.fit.handheld.accel import frame
from strapcal.model.apply.structure import nominal_axis
from strapcal.model.physical import paper_jacobian, paper_view_defined, view_jacobian
from strapcal.model.reference_row import row_at
from strapcal.results.rule import passes
from strapcal.service import Channel

# |∂p/∂d| below this fraction of |∂p/∂K|·|d| is rounding: p does not depend on d
RELATIVE_ZERO = 1e-9


def _free_directions(C: np.ndarray, r: int) -> np.ndarray:
    """(r + 2, 7): the directions in the linear row [K1, K_a, K_ω] that channel r's
    hand-held fit estimates (K1, and K_a along C_0 … C_r)."""
    out = [np.eye(7)[0]]
    for k in range(r + 1):
        out.append(np.concatenate([[0.0], C[k], np.zeros(3)]))
    return np.array(out)


def _jacobian(ch: Channel, k: np.ndarray, names: tuple[str, ...]) -> np.ndarray:
    """∂(parameters named `names`, physical view then paper angles)/∂(linear row)."""
    J = view_jacobian(ch.kind, k, (ch.alpha_x, ch.alpha_z))
    if len(names) > J.shape[0] and paper_view_defined((ch.alpha_x, ch.alpha_z)):
        J = np.vstack([J, paper_jacobian(ch.kind, k)[1]])
    return J


def frame_fixed_names(ch: Channel, chan: R.ChannelFit, C: np.ndarray, r: int) -> set[str]:
    """The names of channel r's parameters the frame fixes (module doc); `chan` its
    results row (linear accelerometer features)."""
    cov = np.asarray(chan.covariance, dtype=float)
    k, _ = row_at(chan.features, chan.coefficients, cov, None)
    names = tuple(p.name for p in chan.parameters)
    J = _jacobian(ch, k, names)
    if J.shape[0] != len(names):
        return set()
    D = _free_directions(C, r)
    along = np.abs(J @ D.T)  # (parameters, directions)
    scale = np.linalg.norm(J, axis=1)[:, None] * np.linalg.norm(D, axis=1)[None, :]
    fixed = np.all(along <= RELATIVE_ZERO * scale, axis=1) & (scale[:, 0] > 0.0)
    return {n for n, f in zip(names, fixed) if f}


def fix_frame_parameters(channels: list[Channel], fits: list[R.ChannelFit]) -> list[R.ChannelFit]:
    """The accelerometer rows `fits` (in the order of `channels`, the triad) with the
    parameters the frame fixes held at their nominal value, σ exactly 0 (module doc)."""
    C = frame(np.array([nominal_axis(ch.alpha_x, ch.alpha_z) for ch in channels]))
    out = []
    for r, (ch, chan) in enumerate(zip(channels, fits)):
        names = frame_fixed_names(ch, chan, C, r)
        pars = tuple(
            dataclasses.replace(
                p,
                value=p.nominal,
                sigma=0.0,
                passed=passes(p.nominal, p.nominal, p.tolerance),
            )
            if p.name in names
            else p
            for p in chan.parameters
        )
        out.append(dataclasses.replace(chan, parameters=pars))
    return out
