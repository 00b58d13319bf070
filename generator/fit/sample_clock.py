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
every position equals b_nom·k (b_nom = 1/f_s, k below) to half the time field's
quantum (1e-6·b_nom for a floating field), nothing changes (the shipped examples; a
device that stamps with its own clock; data without a time field, whose time is k/f_s).
Else, per position: k_0 = 0, k_i = k_{i−1} + rint(Δs_i/b_nom) (a dropped sample jumps
by 2); its stamps' least-squares line s = a + b_p·k, residuals e, σ_e their robust σ;
samples with |e − med e| > q_t + 5σ_e (late stamps) are left out and the line refitted.
A position where two samples share a k or a stamp lies off its line by more than b_nom/4
keeps its stamps (the late-stamp repair and the turn-line screen decide, as before) and
is warned. b̂ = Σ_p S_ks / Σ_p S_kk over the positions' centred sums (the pooled
least-squares period, each position with its own a_p), and a_p = s̄_p − b̂·k̄_p; every
sample of a reconstructed position is put at t̂_k = a_p + b̂·k.

**σ.** δb = the cluster-robust (sandwich) standard error of b̂ over positions,
δb² = P/(P−1)·Σ_p u_p² / (Σ_p S_kk)², u_p = S_ks − b̂·S_kk (each position's score about
b̂): positions are independent, the samples within one are not (the sawtooth), so the
pooled fit's own residual σ would understate it. δb/b is a common relative error of
every turn's rate from a logged angle (the rate is dψ/dk over b̂).
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field, replace

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.readers import ServiceRawData
from strapcal.readers.samples import SampleChunk
from strapcal.service import ServiceFile

SCREEN_SIGMAS = 5.0  # a late stamp: off its position's line by > q_t + 5σ_e
OFF_GRID = 0.25  # of b_nom: a stamp this far off its line is no sample-clock stamp
FLOAT_GRID = 1e-6  # of b_nom: "on the grid" for a floating time field


@dataclass
class _Steps:
    """k of each stamp, chunk after chunk (module doc): the last stamp and its k."""

    nominal: float
    last: float | None = None
    k: int = -1

    def next(self, s: np.ndarray) -> np.ndarray:
        """k (int64) of the stamps s (s) following the ones seen."""
        prev = s[0] - self.nominal if self.last is None else self.last
        steps = np.rint(np.diff(s, prepend=prev) / self.nominal).astype(np.int64)
        k = self.k + np.cumsum(steps)
        self.last, self.k = float(s[-1]), int(k[-1])
        return k


@dataclass(frozen=True)
class _Line:
    """One position's centred sums over its kept stamps: n, k̄, s̄, S_kk, S_ks."""

    n: int
    k_mean: float
    s_mean: float
    skk: float
    sks: float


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

    def chunks(self, name: str, chunks: Iterable[SampleChunk]) -> Iterator[SampleChunk]:
        """`chunks` of position `name` with each time (s) on the device grid a_p + b̂·k."""
        if name not in self.offsets:
            yield from chunks
            return
        steps, a = _Steps(self.nominal), self.offsets[name]
        for chunk in chunks:
            if len(chunk) == 0:
                yield chunk
                continue
            yield replace(chunk, time=a + self.period * steps.next(chunk.time))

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


def _line(k: np.ndarray, s: np.ndarray) -> _Line:
    km, sm = float(k.mean()), float(s.mean())
    dk = k - km
    return _Line(len(k), km, sm, float(dk @ dk), float(dk @ (s - sm)))


def _position(k: np.ndarray, s: np.ndarray, q_t: float, nominal: float) -> _Line | str:
    """The robust line of one position's stamps (module doc), or why it keeps them."""
    if (np.diff(k) <= 0).any():
        return "two samples fall on one sample number of the device's clock"
    if len(k) < 3:
        return _line(k, s)
    first = _line(k, s)
    b = first.sks / first.skk if first.skk > 0 else nominal
    e = s - first.s_mean - b * (k - first.k_mean)
    e -= np.median(e)
    sigma = 1.4826 * float(np.median(np.abs(e)))
    keep = np.abs(e) <= q_t + SCREEN_SIGMAS * sigma
    if keep.sum() < max(3, len(k) // 2):
        keep[:] = True
    line = _line(k[keep], s[keep])
    b = line.sks / line.skk if line.skk > 0 else b
    off = np.abs(s - line.s_mean - b * (k - line.k_mean))
    if off.max() > OFF_GRID * nominal:
        i = int(np.argmax(off))
        return (
            f"sample {i + 1}'s stamp lies {1e3 * off[i]:.3g} ms off the line of the "
            f"position's stamps (limit {1e3 * OFF_GRID * nominal:.3g} ms, a quarter period)"
        )
    return line


def _stamps(chunks: Iterable[SampleChunk], nominal: float) -> tuple[np.ndarray, np.ndarray]:
    steps, ks, ss = _Steps(nominal), [], []
    for chunk in chunks:
        if len(chunk):
            ks.append(steps.next(chunk.time))
            ss.append(chunk.time)
    if not ks:
        return np.zeros(0, np.int64), np.zeros(0)
    return np.concatenate(ks), np.concatenate(ss)


def _has_stamps(service: ServiceFile) -> bool:
    iface = service.interface
    fields = iface.binary.fields if iface.binary else iface.text.columns if iface.text else ()
    return any(f.role == "timestamp" for f in fields)


def sample_clock(service: ServiceFile, raw: ServiceRawData, q_t: float) -> SampleClock | None:
    """The run's sample clock (module doc) from a first pass over every position's time
    stamps (s), q_t the time field's quantum (s, 0 floating); None where the stamps are
    a uniform grid already or the data log no time: then nothing changes."""
    if not _has_stamps(service):
        return None
    nominal = 1.0 / service.interface.sample_rate
    grid = max(0.5 * q_t, FLOAT_GRID * nominal)
    lines: dict[str, _Line] = {}
    kept: dict[str, str] = {}
    uniform = True
    for samples in raw.positions:
        try:
            with np.errstate(all="ignore"):
                k, s = _stamps(samples.chunks(), nominal)
        except StrapcalError:
            continue  # the main pass names it, in plan order
        if not len(k):
            continue
        uniform &= bool(np.all(np.abs(s - nominal * k) <= grid))
        got = _position(k, s, q_t, nominal)
        if isinstance(got, str):
            kept[samples.position] = got
        else:
            lines[samples.position] = got
    fitted = [v for v in lines.values() if v.skk > 0]
    skk = sum(v.skk for v in fitted)
    if uniform or not fitted or skk <= 0:
        return None
    b = sum(v.sks for v in fitted) / skk
    u = np.array([v.sks - b * v.skk for v in fitted])
    p = len(fitted)
    var = p / (p - 1) * float(u @ u) / skk**2 if p > 1 else float("inf")  # sandwich
    offsets = {name: v.s_mean - b * v.k_mean for name, v in lines.items()}
    return SampleClock(b, nominal, float(np.sqrt(var)) / b, p, kept, offsets)
