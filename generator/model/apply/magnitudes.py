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
    of the dwell), nominal stand, instantaneous input vectors (SPEC §2).

    A hand-held plan commands no rate: its magnitudes are the channels' full
    scale instead (`full_scale`), so the routine's limits stay a function of the
    service file alone, whatever a session's hand turned."""
    if service.plan.kind == "hand-held":
        return full_scale(service)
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


def full_scale(service: ServiceFile) -> dict[str, float]:
    """{"a": m/s², "w": rad/s, "T": 0} the channels can report: the largest
    |raw| of each reading's integer field times its nominal scale, the largest
    over the channels of a kind; a kind read from float fields (no width) gets 0,
    which the limits raise to their floor. Tick-ratio readings are left out."""
    fmt = service.interface.text or service.interface.binary
    fields = fmt.columns if hasattr(fmt, "columns") else fmt.fields  # type: ignore[union-attr]
    width = {
        f.channel: float(max(-np.iinfo(np.dtype(f.type)).min, np.iinfo(np.dtype(f.type)).max))
        for f in fields
        if f.role == "reading" and f.channel is not None and f.type.startswith(("int", "uint"))
    }
    out = {"a": 0.0, "w": 0.0, "T": 0.0}
    for c in service.device.channels:
        group = {"accelerometer": "a", "gyro": "w"}.get(c.kind)
        if group is not None and c.id in width:
            out[group] = max(out[group], width[c.id] * abs(c.scale))
    return out
