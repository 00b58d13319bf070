"""The results file stage: the one hand-off from the calibration to every renderer
and emitter. The fit and analysis stages fill these dataclasses (re-exported here);
`write` seals them into the XML of `schema/results.xsd`, `read` loads them back.
"""

from strapcal.results.analyses import (
    Budget,
    BudgetEntry,
    Canonical,
    CanonicalChannel,
    CanonicalCheck,
    CanonicalParameter,
    CanonicalUsage,
    ChannelVerdict,
    Noise,
    NoiseChannel,
    NormalisedError,
    ParameterErrors,
    StandRequirement,
    Verdict,
)
from strapcal.results.document import Results
from strapcal.results.fits import (
    BiasLengthGroup,
    ChannelFit,
    DegreeScore,
    FixedTerm,
    PhysicalParameter,
    PositionResidual,
)
from strapcal.results.header import (
    Approver,
    DeviceInfo,
    FileHash,
    Header,
    LoggedTemperature,
    PlanPosition,
    PositionQuality,
    ProtocolInfo,
    ReferenceTemperature,
    StandInfo,
)
from strapcal.results.names import (
    CANONICAL_FEATURES,
    CHANNEL_PARAMETERS,
    FORMAT_VERSION,
    STAND_PARAMETERS,
)
from strapcal.results.sample_clock import SampleClock
from strapcal.results.stand_estimate import (
    LeftOutKind,
    StandEstimate,
    StandLeftOut,
    StandOffset,
)

__all__ = [
    "CANONICAL_FEATURES",
    "CHANNEL_PARAMETERS",
    "FORMAT_VERSION",
    "STAND_PARAMETERS",
    "Approver",
    "Budget",
    "BudgetEntry",
    "Canonical",
    "CanonicalChannel",
    "CanonicalCheck",
    "CanonicalParameter",
    "CanonicalUsage",
    "BiasLengthGroup",
    "ChannelFit",
    "ChannelVerdict",
    "DegreeScore",
    "DeviceInfo",
    "FileHash",
    "LeftOutKind",
    "Header",
    "LoggedTemperature",
    "Noise",
    "NoiseChannel",
    "NormalisedError",
    "ParameterErrors",
    "PhysicalParameter",
    "FixedTerm",
    "PlanPosition",
    "PositionQuality",
    "PositionResidual",
    "ProtocolInfo",
    "ReferenceTemperature",
    "Results",
    "SampleClock",
    "StandEstimate",
    "StandInfo",
    "StandLeftOut",
    "StandOffset",
    "StandRequirement",
    "Verdict",
]
