"""The largest inputs a calibration plan applies, per quantity: what the
apply limits' output range is a margin over (`strapcal.model.apply.limits`)."""

from __future__ import annotations

import numpy as np
from strapcal.model.kinematics import input_vectors
from strapcal.service import ServiceFile

# Instants per turning position at which its inputs are sampled (M(t) turns).
SAMPLES_PER_TURN = 33
ROOM_TEMPERATURE = 293.15  # K, where a position sets no temperature


def plan_magnitudes(service: ServiceFile) -> dict[str, float]:
    """{"a": max |a| (m/s²), "w": max |ω| (rad/s), "T": max T (K)} over every
    plan position (static: its one attitude; turning: SAMPLES_PER_TURN instants
    of the dwell), nominal stand, instantaneous input vectors (SPEC §2)."""
    a = w = T = 0.0
    for pos in service.plan.positions:
        if pos.kind == "static":
            t = np.zeros(1)
        else:
            t = np.linspace(0.0, pos.duration, SAMPLES_PER_TURN)
        temp = np.full(t.shape, pos.temperature or ROOM_TEMPERATURE)
        R = input_vectors(service.stand, pos, t, None, temp)
        a = max(a, float(np.max(np.linalg.norm(R[:, 1:4], axis=1))))
        w = max(w, float(np.max(np.linalg.norm(R[:, 4:7], axis=1))))
        T = max(T, float(np.max(temp)))
    return {"a": a, "w": w, "T": T}
