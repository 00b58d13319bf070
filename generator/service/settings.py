"""Model, analysis and protocol settings, and the whole loaded service file."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from strapcal.service.certificate import CertificateSettings
from strapcal.service.device import Device
from strapcal.service.interface import Interface
from strapcal.service.stand import Plan, Stand

InputName = Literal["a", "w", "T"]


@dataclass(frozen=True)
class ChannelModel:
    """Regression features of one channel.

    Every channel has the linear terms of R (1, a_x..a_z, w_x..w_z, and T where
    the plan has temperature). `degree` None means: choose 1..`max_degree` by
    cross-validation. Degree d adds all monomials of degree 2..d of the inputs in
    `nonlinear` ("a", "w", "T"), unless `terms` names the extra monomials
    explicitly (e.g. ("w_x^2", "w_x*w_y", "w_z^3")). `drop` names features left
    out of the fit, linear ones included (an accelerometer's w_x, w_y, w_z).
    `fixed` holds terms at a given non-zero value instead of fitting them: (feature
    name, K-row coefficient in reading units per SI unit of the feature).
    """

    channel: str
    degree: int | None = None
    max_degree: int = 3
    nonlinear: tuple[InputName, ...] = ()
    terms: tuple[str, ...] | None = None
    drop: tuple[str, ...] = ()  # feature names left out (held at 0), linear ones included
    fixed: tuple[tuple[str, float], ...] = ()  # (feature, value): held at a given value


@dataclass(frozen=True)
class ModelSettings:
    """Model and analysis settings. Times in s."""

    channels: tuple[ChannelModel, ...]
    averaging_time: float = 50.0
    gauss_newton_steps: int = 3
    residual_flag_sigma: float = 5.0
    cv_folds: int = 0  # 0: leave one position out

    def for_channel(self, channel_id: str) -> ChannelModel:
        """The settings of `channel_id` (defaults if the file names none)."""
        for cm in self.channels:
            if cm.channel == channel_id:
                return cm
        return ChannelModel(channel=channel_id)


@dataclass(frozen=True)
class ProtocolSettings:
    """Protocol rendering settings."""

    language: Literal["ru", "en"] = "en"
    operator: str = ""
    organisation: str = ""
    approvers: tuple[tuple[str, str], ...] = ()  # (role, name)


@dataclass(frozen=True)
class ServiceFile:
    """A loaded, validated service file. `sha256` is of the file's bytes."""

    path: str
    sha256: str
    device: Device
    interface: Interface
    stand: Stand
    plan: Plan
    model: ModelSettings
    protocol: ProtocolSettings
    certificate: CertificateSettings | None = None  # the <certificate> element
