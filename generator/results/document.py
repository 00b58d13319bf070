"""The calibration results: the one hand-off to protocol, documentation and code.

Everything downstream reads these dataclasses (through `strapcal.results.read`)
and never recomputes a number, so every printed or emitted value lives here.
Values are SI (m/s^2, rad, rad/s, s, m, K) unless a field says "reading units"
(LSB or tick ratio). Optional sections are None when the run did not make them.
The XML form is fixed by `schema/results.xsd`; `strapcal.results.write` maps
fields to it by their type (scalars become attributes, the rest child elements).
"""

from __future__ import annotations

from dataclasses import dataclass

from strapcal.model.apply.spec import ApplyModel
from strapcal.results.analyses import Budget, BudgetEntry, Canonical, Noise, Verdict
from strapcal.results.fits import ChannelFit
from strapcal.results.header import FileHash, Header, PositionQuality
from strapcal.results.sample_clock import SampleClock
from strapcal.results.stand_estimate import StandEstimate


@dataclass(frozen=True)
class Results:
    """A calibration run's results file."""

    header: Header
    quality: tuple[PositionQuality, ...]
    fits: tuple[ChannelFit, ...]
    apply_model: ApplyModel
    verdict: Verdict
    canonical: Canonical | None = None
    noise: Noise | None = None
    budget: Budget | None = None
    generated_code: tuple[FileHash, ...] | None = None
    warnings: tuple[str, ...] | None = None  # accepted defects (warned by the run)
    simulated: bool = False  # the raw data carry the simulator's SIMULATED marker
    stand_estimate: StandEstimate | None = None  # common stand offsets fitted with K
    sample_clock: SampleClock | None = None  # the turns' times on the device's clock

    def channel(self, channel_id: str) -> ChannelFit:
        """The regression fit of `channel_id`; KeyError if there is none."""
        for fit in self.fits:
            if fit.channel == channel_id:
                return fit
        raise KeyError(channel_id)

    def position_quality(self, position: str) -> PositionQuality:
        """The data-quality record of `position`; KeyError if there is none."""
        for q in self.quality:
            if q.position == position:
                return q
        raise KeyError(position)

    def budget_entry(self, position: str, channel_id: str) -> BudgetEntry:
        """The budget of one position and channel; KeyError if absent."""
        for e in self.budget.entries if self.budget else ():
            if e.position == position and e.channel == channel_id:
                return e
        raise KeyError((position, channel_id))
