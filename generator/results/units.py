"""The unit each physical parameter of a channel kind is written in (the results
file's SI units); the writer uses it and the trust check holds a read file to it."""

from __future__ import annotations

_UNIT = {"accelerometer": "m/s^2", "gyro": "rad/s", "temperature": "K"}


def parameter_units(kind: str) -> dict[str, str]:
    """The unit of each physical parameter of a channel kind, as the results print it."""
    q = _UNIT[kind]
    u = {"mu": q, "beta": f"{q} per reading unit", "alpha_x": "rad", "alpha_z": "rad"}
    u.update({"delta_1": "rad", "delta_2": "rad"})
    cross = "rad/s/(m/s^2)" if kind == "gyro" else "(m/s^2)/(rad/s)"
    u.update(
        {
            n: cross
            for n in ("tau", "rho", "epsilon", "rate_cross_1", "rate_cross_2", "rate_cross_3")
        }
    )
    return u
