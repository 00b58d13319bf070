"""The device's sample clock, reconstructed from a PC's time stamps over the whole run.

A PC stamps each record with the true instant plus jitter, rounded to its quantum q_t,
while the device samples on its own clock, off the PC's by tens of ppm. The rounding of
a drifting grid is a sawtooth, so a 12 s turn's slope of the logged angle against its
stamps is off by ~q_t/T (5e-5 at 1 ms), not white: no σ from the turn's own residuals
holds it, and the turn-line screen took the one-quantum flips for late stamps (hE,
/work/briefs/REPORT-hE.md: gyro β +11…14σ, U coverage 0 % at 1 ms, 0.5 ms, 50 ppm).

**Model.** Sample k of a position is taken at t_k = a_p + b·k, b the device's period in
PC seconds; the logged angle is taken at those instants, so ψ is linear in k to the
angle's quantum. A stamp's error (rounding, jitter, latency) has an independent phase
in each position, so it averages out of b fitted over every position of the run, while
it does not within one turn.

**Rule.** Only where the stamps are not already a uniform grid: when every stamp of
every position equals b_nom·k (b_nom = 1/f_s, k below) to half the time field's quantum
(1e-6·b_nom for a floating field), nothing changes (the shipped examples; a device that
stamps with its own clock; data without a time field, whose time is k/f_s). Else, per
position: k_0 = 0, k_i = k_{i−1} + rint(Δs_i/b_nom) (a dropped sample jumps by 2), or
k_i = i where the position's stamps confirm its records' order
(`stamp_numbers.in_order`: jitter or a tick near half a period miscounts single steps,
and a 50 Hz log with 3 ms jitter kept every position's stamps: canonical gyro β 10–30σ
off, silently). A stamp step beyond the grid's, |Δs_i − b_nom·Δk_i − median| > q_e +
5σ_Δ (σ_Δ the steps' robust σ; q_e the stamps' resolution,
strapcal.fit.stamp_resolution: the field's quantum q_t, or the coarser tick a PC wrote
into it, whose rounding moves a step by up to q_e), is a late stamp (a step out and one
back) or a step of the logging clock: the position is split there
(strapcal.fit.stamp_stretches), each stretch keeps its own offset (so neither tilts the
period), and the position is warned. A position whose order is not confirmed (a lost
record) where two samples share a k or a step exceeds b_nom/4 (the sample number itself
in doubt) keeps its stamps (the late-stamp repair and the turn-line screen decide, as
before) and is warned; where no two positions are left on the grid, the run is refused.
b̂ = Σ S_ks / Σ S_kk over every stretch's centred sums (the pooled least-squares
period), a_p = s̄_p − b̂·k̄_p over all of a position's stamps; every sample of a
reconstructed position is put at t̂_k = a_p + b̂·k.

**σ.** δb = the cluster-robust (sandwich) standard error of b̂ over positions,
δb² = P/(P−1)·Σ_p u_p² / (Σ_p S_kk)², u_p = S_ks − b̂·S_kk (each position's score about
b̂): positions are independent, the samples within one are not (the sawtooth), so the
pooled fit's own residual σ would understate it. δb/b is a common relative error of
every turn's rate from a logged angle (the rate is dψ/dk over b̂).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field, replace

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.fit.stamp_numbers import ORDER_BLOCK, Steps, in_order, stamps
from strapcal.fit.stamp_resolution import StampResolution
from strapcal.fit.stamp_stretches import Deviations, Stretches, deviations, stretches
from strapcal.readers import ServiceRawData
from strapcal.readers.samples import SampleChunk
from strapcal.service import ServiceFile

# Steps warned: beyond the step check's 3 quanta (`angle_steps`), as before the clock,
# below which late stamps were neither repaired nor warned
WARN_QUANTA = 3.0
FLOAT_GRID = 1e-6  # of b_nom: "on the grid" for a floating time field
# Below this many effective positions, (Σu²)²/Σu⁴, δb/b is itself uncertain by more than
# 1/√(2·10) ≈ 22 %: at a 10 ms field a few turns' rounding flips carry b̂ (1.4–4.8), and
# with k = 2 the gyro β's U covered 80–85 % over 40 runs (benchmarks/pc_stamps_coverage.py
# bib-t10ms 10:0:50 --seed 2); at 1 ms, 24–32. Its ν (`SampleClock.dof`) now sets k; the
# warning says why k is large.
FEW_POSITIONS = 10.0
# ... where δb/b matters: 0.1 ppm moves bib's gyro β σ (≈2e-6) by 0.3 %; a grid log with
# one stepped position rests on that one, at δb/b ~1e-18
FEW_SIGMA = 1e-7


@dataclass
class SampleClock:
    """The run's sample clock (module doc): the fitted period b̂ (s), its nominal 1/f_s,
    the relative standard error δb/b, the positions fitted, and the positions that keep
    their stamps (name → why), whose chunks pass unchanged."""

    period: float
    nominal: float
    relative_sigma: float
    positions: int
    kept: dict[str, str] = field(default_factory=dict)
    offsets: dict[str, float] = field(default_factory=dict)
    # position → (its stamps' steps off the grid, the largest in s): late stamps, a step
    # of the logging clock; each stretch between steps kept its own offset
    steps: dict[str, tuple[int, float]] = field(default_factory=dict)
    # (Σu²)²/Σu⁴ of the positions' scores: how many positions δb/b effectively rests on
    effective_positions: float = math.inf
    # the stamps' resolution q_e (s, strapcal.fit.stamp_resolution) and their field's q_t
    resolution: float = 0.0
    field_quantum: float = 0.0
    # positions numbered by their records' order where the step-by-step count was not
    # (`stamp_numbers.in_order`)
    ordered: frozenset[str] = frozenset()

    @property
    def dof(self) -> float:
        """ν of δb/b: the effective positions less the one period fitted, at least 1
        (∞ where the scores are all 0). The plug-in (Σu²)²/Σu⁴ understates the count
        of equal Gaussian scores about threefold (E u⁴ = 3σ⁴): conservative, it widens
        k, never narrows it."""
        if math.isinf(self.effective_positions):
            return math.inf
        return max(self.effective_positions - 1.0, 1.0)

    def few_warning(self) -> str | None:
        """The warning when δb/b ≥ FEW_SIGMA rests on fewer than FEW_POSITIONS effective
        positions, else None."""
        if self.effective_positions >= FEW_POSITIONS or self.relative_sigma < FEW_SIGMA:
            return None
        return (
            f"the sample clock's period rests on {self.effective_positions:.2g} effective "
            f"positions of {self.positions} (a few positions' stamp rounding carries it): "
            f"its σ δb/b = {self.relative_sigma:.3g} is itself uncertain (ν = {self.dof:.2g}), "
            f"so the coverage factor k of what it dominates (a gyro's β) is large (below "
            f"{FEW_POSITIONS:g}; a finer time field, or jitter that dithers the rounding, "
            f"spreads it)"
        )

    @property
    def coarse(self) -> bool:
        """Whether the stamps' resolution is coarser than their field's quantum."""
        return self.resolution > self.field_quantum * (1.0 + 1e-9)

    def resolution_warning(self) -> str | None:
        """The warning when the stamps' resolution is coarser than their field's."""
        if not self.coarse:
            return None
        q = self.field_quantum
        own = f"{1e3 * q:.4g} ms" if q > 0.0 else "resolution (a floating field)"
        return (
            f"the time stamps' resolution is {1e3 * self.resolution:.4g} ms, coarser than "
            f"their field's {own} (a PC clock's tick written into "
            f"it): steps off the device's sample grid up to that size are its rounding and "
            f"stay in the fit of the period, so they carry the device clock's drift"
        )

    def chunks(self, name: str, chunks: Iterable[SampleChunk]) -> Iterator[SampleChunk]:
        """`chunks` of position `name` with each time (s) on the device grid a_p + b̂·k."""
        if name not in self.offsets:
            yield from chunks
            return
        steps, a, k0 = Steps(self.nominal), self.offsets[name], 0
        for chunk in chunks:
            if len(chunk) == 0:
                yield chunk
                continue
            if name in self.ordered:
                k = np.arange(k0, k0 + len(chunk), dtype=np.int64)
                k0 += len(chunk)
            else:
                k = steps.next(chunk.time)
            yield replace(chunk, time=a + self.period * k)

    def warning(self, name: str, source: str) -> str | None:
        """The warning for position `name` (file `source`) if it keeps its stamps."""
        why = self.kept.get(name)
        if why is None:
            return None
        return (
            f"{source}: position {name}: {why}: its time stamps are kept (not put on "
            f"the device's sample grid fitted over {self.positions} positions, period "
            f"{self.period:.12g} s), so its turn rate carries their rounding and jitter"
        )

    def order_warning(self, sources: dict[str, str]) -> str | None:
        """The warning naming the positions numbered by their records' order, else None."""
        if not self.ordered:
            return None
        named = [f"{n} ({sources.get(n, n)})" for n in self.offsets if n in self.ordered]
        return (
            f"the time stamps of {len(named)} position(s) step by half a sample period or "
            f"more (late stamps, jitter, or a tick near the period): {_first_five(named)}"
            f"; their samples were numbered by the records' order, which each "
            f"position's stamps confirm (their medians over blocks of {ORDER_BLOCK} step by "
            f"under half a period: no record lost), and put on the grid fitted over "
            f"{self.positions} positions"
        )

    def steps_warning(self, sources: dict[str, str]) -> str | None:
        """One warning naming the positions (file `sources[name]`) whose stamps step off
        the grid, None without any: the steps are harmless to the rates (each stretch has
        its own offset) but say the log's clock was not steady."""
        if not self.steps:
            return None
        named = [
            f"{n} ({sources.get(n, n)}, {k} step{'s' if k > 1 else ''})"
            for n, (k, _) in self.steps.items()
        ]
        far = 1e3 * max(v for _, v in self.steps.values())
        return (
            f"the time stamps of {len(named)} position(s) step off the device's sample grid "
            f"by up to {far:.3g} ms (late stamps, or steps of the logging clock): "
            f"{_first_five(named)}; each stretch between steps was fitted "
            f"with its own offset and the times put on the grid (period "
            f"{self.period:.12g} s over {self.positions} positions), so no step reaches a rate"
        )


def _first_five(named: list[str]) -> str:
    """The first five of `named`, and how many more, for a warning."""
    more = f", and {len(named) - 5} more" if len(named) > 5 else ""
    return ", ".join(named[:5]) + more


def _has_stamps(service: ServiceFile) -> bool:
    iface = service.interface
    if iface.binary is None and iface.text is None:
        return False  # an interface under construction (tests): nothing logged
    return any(f.role == "timestamp" for f in iface.reading_fields())


def sample_clock(service: ServiceFile, raw: ServiceRawData, q_t: float) -> SampleClock | None:
    """The run's sample clock (module doc) from a first pass over every position's time
    stamps (s), q_t the time field's quantum (s, 0 floating); None where the stamps are
    a uniform grid already or the data log no time: then nothing changes."""
    if not _has_stamps(service):
        return None
    nominal = 1.0 / service.interface.sample_rate
    grid = max(0.5 * q_t, FLOAT_GRID * nominal)
    lines: dict[str, Stretches] = {}
    kept: dict[str, str] = {}
    stepped: dict[str, tuple[np.ndarray, np.ndarray, Deviations]] = {}
    resolution = StampResolution(q_t)
    uniform = True
    ordered: set[str] = set()
    sources: dict[str, str] = {}
    for samples in raw.positions:
        try:
            with np.errstate(all="ignore"):
                k, s = stamps(samples.chunks(), nominal)
        except StrapcalError:
            continue  # the main pass names it, in plan order
        if not len(k):
            continue
        name = samples.position
        uniform &= bool(np.all(np.abs(s - nominal * k) <= grid))
        sources[name] = samples.quality.source
        confirmed = in_order(s, nominal)
        if confirmed and not np.array_equal(k, np.arange(len(k))):
            k = np.arange(len(k), dtype=np.int64)
            ordered.add(name)
        dev = deviations(k, s, nominal, confirmed)
        if isinstance(dev, str):
            kept[name] = dev
            continue
        if resolution.add(dev.dev, dev.screen(q_t)):  # cut or not as the resolution says
            stepped[name] = (k, s, dev)
        else:
            lines[name] = stretches(k, s, dev, q_t)
    q_e = resolution.value()
    for name, (k, s, dev) in stepped.items():
        lines[name] = stretches(k, s, dev, q_e)
    lines = {p.position: lines[p.position] for p in raw.positions if p.position in lines}
    fitted = [v.line for v in lines.values() if v.line.skk > 0]
    skk = sum(v.skk for v in fitted)
    # One position gives b̂ no σ (its samples are not independent): it keeps its stamps.
    if uniform or len(fitted) < 2 or skk <= 0:
        if kept:  # each kept position's turn rate would carry its stamps' errors, unwarned
            name, why = next(iter(kept.items()))
            raise StrapcalError(
                sources[name],
                f"position {name}",
                f"{why}, and {len(kept)} position(s) keep their stamps with "
                f"{len(fitted)} on the device's sample grid: no sample clock can be fitted, "
                f"and every turn's rate would carry the stamps' rounding and jitter, which "
                f"no σ holds. Log the device's or the table's own time, or leave the time "
                f"column out of the interface (the samples' times are then k/f_s) and state "
                f"the device clock's <time-base-accuracy>",
            )
        return None
    b = sum(v.sks for v in fitted) / skk
    u = np.array([v.sks - b * v.skk for v in fitted])
    p = len(fitted)
    var = p / (p - 1) * float(u @ u) / skk**2  # sandwich
    u2 = float(u @ u)
    nu = u2**2 / float(np.sum(u**4)) if u2 > 0.0 else math.inf
    offsets = {name: v.line.s_mean - b * v.line.k_mean for name, v in lines.items()}
    steps = {n: v.steps for n, v in lines.items() if v.steps and v.steps[1] > WARN_QUANTA * q_e}
    ordered &= set(offsets)
    return SampleClock(
        b,
        nominal,
        float(np.sqrt(var)) / b,
        p,
        kept,
        offsets,
        steps,
        nu,
        q_e,
        q_t,
        frozenset(ordered),
    )
