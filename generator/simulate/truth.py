"""The truth file: the real device and stand a simulation starts from.

Loaded like the service file (safe parse, XSD, units to SI once); channels are
matched to the service file's and their deviations turned into absolute true
parameters (`strapcal.simulate.forward.TrueChannel`).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

from lxml import etree
from strapcal.errors import StrapcalError
from strapcal.model.kinematics import StandErrors
from strapcal.service import Channel, Position, ServiceFile, xmlsafe
from strapcal.service.stand_xml import TIME_BASE_MAX
from strapcal.simulate.forward import TrueChannel
from strapcal.simulate.pc_stamps import PcStamps
from strapcal.simulate.thermal_xml import load_thermal

_BIAS_KIND = {
    "accelerometer": "acceleration",
    "gyro": "angular-rate",
    "temperature": "temperature-interval",
}
_WALK_KIND = {
    "accelerometer": "acceleration-random-walk",
    "gyro": "rate-random-walk",
    "temperature": "temperature-random-walk",
}
_NOISE_KIND = {
    "accelerometer": "acceleration-noise-density",
    "gyro": "rate-noise-density",
    "temperature": "temperature-noise-density",
}


@dataclass(frozen=True)
class ChannelNoise:
    """Noise of one channel's physical quantity, SI.

    `white`: density N (SI/√Hz; per-sample σ = N·√f_s); `bias_instability`: σ of
    a first-order Gauss–Markov bias with `correlation_time` (s); `random_walk`:
    K (SI/√s).
    """

    white: float = 0.0
    bias_instability: float = 0.0
    correlation_time: float = 100.0
    random_walk: float = 0.0


@dataclass(frozen=True)
class Truth:
    """A loaded truth file. `channels` and `noise` are in device channel order."""

    path: str
    device: str
    stand: StandErrors
    channels: tuple[TrueChannel, ...]
    noise: tuple[ChannelNoise, ...]
    clock: float = 16.0e6  # Hz, time-tick clock of tick-ratio channels
    temperature: float = 298.15  # K
    extra: dict[str, float] = field(default_factory=dict)
    # Per-position stand errors on top of `stand` (position name → errors): the
    # independent part of the stand-error model (strapcal.service.stand_model).
    position_stand: dict[str, StandErrors] = field(default_factory=dict)
    # The true device temperature (K) at named positions, over the plan's set one.
    position_temperature: dict[str, float] = field(default_factory=dict)
    # The error of the temperature the fit reads (K: read − true), the run's common
    # offset and each position's own (strapcal.simulate.temperature_error)
    temperature_error: float = 0.0
    position_temperature_error: dict[str, float] = field(default_factory=dict)
    # How the log's time stamps are written: None on the exact sample grid (as the
    # shipped examples), else a PC's jittered, rounded stamps (strapcal.simulate.pc_stamps).
    stamps: PcStamps | None = None
    # The relative rate error of the clock the log's times are counted in: logged time
    # = (1 + time_base_error)·true time (<time-base-error>; strapcal.simulate.files)
    time_base_error: float = 0.0

    def temperature_at(self, position: Position) -> float:
        """The device temperature (K) at `position`: the truth's own for it, else the
        plan's set temperature, else the truth's temperature."""
        if position.name in self.position_temperature:
            return self.position_temperature[position.name]
        return self.temperature if position.temperature is None else position.temperature

    def temperature_error_at(self, position: str) -> float:
        """The error of the temperature read at `position` (K): common + its own."""
        return self.temperature_error + self.position_temperature_error.get(position, 0.0)

    def stand_at(self, position: str) -> StandErrors:
        """The stand errors acting at `position`: the run's common ones plus its own."""
        extra = self.position_stand.get(position)
        if extra is None:
            return self.stand
        names = [f.name for f in dataclasses.fields(StandErrors)]
        return StandErrors(**{n: getattr(self.stand, n) + getattr(extra, n) for n in names})


def _q(parent: etree._Element, name: str, kind: str, path: str, default: float) -> float:
    value = xmlsafe.opt_quantity(parent, name, kind, path, default)
    assert value is not None
    return value


def _vector(parent: etree._Element, name: str, kind: str, path: str) -> tuple[float, float, float]:
    elem = xmlsafe.child(parent, name)
    if elem is None:
        return (0.0, 0.0, 0.0)
    x, y, z = xmlsafe.quantity_list(elem, kind, path)
    return (x, y, z)


def _stand_errors(root: etree._Element, path: str) -> StandErrors:
    elem = xmlsafe.child(root, "stand-errors")
    if elem is None:
        return StandErrors()
    return StandErrors(
        g=_q(elem, "g", "acceleration", path, 0.0),
        earth_rate=_q(elem, "earth-rate", "angular-rate", path, 0.0),
        rate=_q(elem, "rate", "ratio", path, 0.0),
        latitude=_q(elem, "latitude", "angle", path, 0.0),
        psi_i=_q(elem, "psi-i", "angle", path, 0.0),
        psi_m=_q(elem, "psi-m", "angle", path, 0.0),
        psi_o=_q(elem, "psi-o", "angle", path, 0.0),
        chi=_q(elem, "chi", "ratio", path, 0.0),
    )


def _nonlinearity(elem: etree._Element | None, ch: Channel, path: str) -> tuple[float, float]:
    """(k2, k3) in 1/SI and 1/SI² from the relative deviations at full scale."""
    if elem is None:
        return 0.0, 0.0
    full = _q(elem, "full-scale", _BIAS_KIND[ch.kind], path, 1.0)
    if full <= 0.0:
        raise StrapcalError(path, xmlsafe.where(elem), "full-scale must be positive")
    quad = _q(elem, "quadratic", "ratio", path, 0.0)
    cubic = _q(elem, "cubic", "ratio", path, 0.0)
    return quad / full, cubic / full**2


def _channel(
    elem: etree._Element, ch: Channel, path: str, temperature: float
) -> tuple[TrueChannel, ChannelNoise]:
    bias_kind = _BIAS_KIND[ch.kind]
    thermal_elem = xmlsafe.child(elem, "temperature-dependence")
    if thermal_elem is not None and ch.kind == "temperature":
        raise StrapcalError(
            path,
            xmlsafe.where(thermal_elem),
            f"channel {ch.id} is a temperature channel: it has no temperature dependence",
        )
    k2, k3 = _nonlinearity(xmlsafe.child(elem, "nonlinearity"), ch, path)
    tau, rho, eps = _vector(elem, "g-sensitivity", "g-sensitivity", path)
    true = TrueChannel(
        mu=_q(elem, "bias", bias_kind, path, 0.0),
        beta=ch.scale * (1.0 + _q(elem, "scale-error", "ratio", path, 0.0)),
        alpha_x=ch.alpha_x + _q(elem, "alpha-x-error", "angle", path, 0.0),
        alpha_z=ch.alpha_z + _q(elem, "alpha-z-error", "angle", path, 0.0),
        tau=tau,
        rho=rho,
        epsilon=eps,
        k2=k2,
        k3=k3,
        lever_arm=_vector(elem, "lever-arm", "length", path),
        rate_cross=_vector(elem, "rate-sensitivity", "rate-sensitivity", path),
        thermal=load_thermal(thermal_elem, bias_kind, temperature, path),
    )
    n = xmlsafe.child(elem, "noise")
    noise = (
        ChannelNoise()
        if n is None
        else ChannelNoise(
            white=_q(n, "white", _NOISE_KIND[ch.kind], path, 0.0),
            bias_instability=_q(n, "bias-instability", bias_kind, path, 0.0),
            correlation_time=_q(n, "correlation-time", "time", path, 100.0),
            random_walk=_q(n, "random-walk", _WALK_KIND[ch.kind], path, 0.0),
        )
    )
    return true, noise


def _position_temperatures(
    root: etree._Element, service: ServiceFile, path: str
) -> dict[str, float]:
    names = {p.name for p in service.plan.positions}
    out: dict[str, float] = {}
    for elem in xmlsafe.children(root, "position-temperature"):
        name = elem.get("position", "")
        if name not in names:
            raise StrapcalError(
                path, xmlsafe.where(elem), f"position {name!r} is not in the service file's plan"
            )
        if name in out:
            raise StrapcalError(path, xmlsafe.where(elem), f"position {name!r} given twice")
        out[name] = xmlsafe.quantity(elem, "temperature", path)
    return out


def load_truth(path: str, service: ServiceFile) -> Truth:
    """Load and validate the truth file at `path` against `service`'s device.

    Every channel of the service file must appear exactly once; a channel the
    service file does not have is an error naming its line.
    """
    tree = xmlsafe.parse_xml(path)
    xmlsafe.validate(tree, "truth.xsd", path)
    root = tree.getroot()
    if root.get("device") != service.device.id:
        raise StrapcalError(
            path,
            xmlsafe.where(root),
            f"truth is for device {root.get('device')!r}, "
            f"the service file describes {service.device.id!r}",
        )
    by_id: dict[str, etree._Element] = {}
    for elem in xmlsafe.children(root, "channel"):
        ref = elem.get("ref", "")
        if ref in by_id:
            raise StrapcalError(path, xmlsafe.where(elem), f"channel {ref!r} given twice")
        if ref not in {c.id for c in service.device.channels}:
            raise StrapcalError(
                path, xmlsafe.where(elem), f"channel {ref!r} is not in the service file"
            )
        by_id[ref] = elem
    missing = [c.id for c in service.device.channels if c.id not in by_id]
    if missing:
        raise StrapcalError(
            path, xmlsafe.where(root), f"no truth for channel(s) {', '.join(missing)}"
        )
    temperature = _q(root, "temperature", "temperature", path, 298.15)
    pairs = [_channel(by_id[c.id], c, path, temperature) for c in service.device.channels]
    clock = _q(root, "clock", "frequency", path, 16.0e6)
    if not math.isfinite(clock) or clock <= 0:
        raise StrapcalError(path, xmlsafe.where(root), "clock must be positive")
    return Truth(
        path=path,
        device=service.device.id,
        stand=_stand_errors(root, path),
        channels=tuple(p[0] for p in pairs),
        noise=tuple(p[1] for p in pairs),
        clock=clock,
        temperature=temperature,
        position_temperature=_position_temperatures(root, service, path),
        time_base_error=_time_base_error(root, path),
    )


def _time_base_error(root: etree._Element, path: str) -> float:
    """<time-base-error> (relative; 0 where absent), refused from 5 % on as the service
    file's time-base-accuracy is (strapcal.service.stand_xml.TIME_BASE_MAX)."""
    value = _q(root, "time-base-error", "ratio", path, 0.0)
    if not abs(value) < TIME_BASE_MAX:
        elem = xmlsafe.child(root, "time-base-error")
        raise StrapcalError(
            path, xmlsafe.where(elem), f"time-base-error {value:g}: its size must be below 5 %"
        )
    return value
