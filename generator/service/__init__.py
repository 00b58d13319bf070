"""The service file stage: one XML file describes the device, its raw-data interface,
the stand and the test plan. It reads the XML (`loader` and the `*_xml`, `expand`
modules it calls, the one place that parses it) and hands on typed, SI-valued
dataclasses, re-exported here, to every later stage.
"""

from strapcal.service.device import Channel, ChannelKind, Device, ReadingKind, Tolerance
from strapcal.service.interface import (
    BinaryFormat,
    BlockPattern,
    Checksum,
    Field,
    FieldRole,
    FieldType,
    Interface,
    Layout,
    QualityLimits,
    TextFormat,
)
from strapcal.service.settings import (
    ChannelModel,
    InputName,
    ModelSettings,
    ProtocolSettings,
    ServiceFile,
)
from strapcal.service.stand import (
    DEFAULT_SEQUENCE,
    AxisRotation,
    Plan,
    PlanKind,
    Position,
    PositionKind,
    Stand,
    StandAccuracy,
    StandParameters,
)

__all__ = [
    "DEFAULT_SEQUENCE",
    "AxisRotation",
    "BinaryFormat",
    "BlockPattern",
    "Channel",
    "ChannelKind",
    "ChannelModel",
    "Checksum",
    "Device",
    "Field",
    "FieldRole",
    "FieldType",
    "InputName",
    "Interface",
    "Layout",
    "ModelSettings",
    "Plan",
    "PlanKind",
    "Position",
    "PositionKind",
    "ProtocolSettings",
    "QualityLimits",
    "ReadingKind",
    "ServiceFile",
    "Stand",
    "StandAccuracy",
    "StandParameters",
    "TextFormat",
    "Tolerance",
]
