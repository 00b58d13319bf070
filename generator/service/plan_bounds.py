"""Bounds on what a plan can sensibly be: sample rate, samples per position, plan time.

Each value passes the schema on its own (a finite positive number) and still may
describe no calibration at all: a sample rate of 1e308 Hz or 5e-324 Hz, a dwell of
1e308 s, a settle time of 1e300 s. Such a plan overflows the sample counts that every
reader, the simulator and the budget derive from it (dwell × rate), so it is refused
here, where the service file is read, naming the element and the bound.
"""

from __future__ import annotations

import math

from lxml import etree
from strapcal.errors import StrapcalError
from strapcal.service import ServiceFile
from strapcal.service.xmlsafe import child, where

MAX_SAMPLE_RATE_HZ = 1e6  # far above any IMU's output rate
MIN_SAMPLES = 1  # a position of less than one sample is no position
MAX_SAMPLES = 10**9  # per position: hours at kHz rates; more is a unit mistake
MAX_PLAN_S = 1e7  # s, dwell and settle times of the whole plan (≈ 116 days)


def check_bounds(service: ServiceFile, root: etree._Element, path: str) -> None:
    """Refuse a sample rate, a position's sample count (dwell × rate, samples) or a
    plan time (s) outside the bounds above; the error names the element or position."""
    iface = child(root, "interface")
    rate_el = child(iface, "sample-rate") if iface is not None else None
    fs = service.interface.sample_rate
    if not (0.0 < fs <= MAX_SAMPLE_RATE_HZ):
        raise StrapcalError(
            path,
            where(rate_el) if rate_el is not None else "interface",
            f"sample rate {fs:g} Hz is outside (0, {MAX_SAMPLE_RATE_HZ:g}] Hz",
        )
    plan_el = child(root, "plan")
    total = 0.0
    for p in service.plan.positions:
        place = f"line {p.line}: position {p.name}" if p.line else f"position {p.name}"
        n = p.duration * fs
        if not (math.isfinite(n) and MIN_SAMPLES <= round(n) and n <= MAX_SAMPLES):
            raise StrapcalError(
                path,
                place,
                f"dwell {p.duration:g} s at {fs:g} Hz gives {n:.3g} samples; a position "
                f"needs {MIN_SAMPLES} to {MAX_SAMPLES:.0e} (check the dwell's and the "
                "sample rate's units)",
            )
        total += p.duration + service.plan.settle_time
    if not total <= MAX_PLAN_S:
        raise StrapcalError(
            path,
            where(plan_el) if plan_el is not None else "plan",
            f"the plan takes {total:.3g} s (dwells and settle times), more than "
            f"{MAX_PLAN_S:.0e} s: check the dwell and settle-time units",
        )
