"""Time stamps as a logging PC writes them: the true sample instant, plus jitter, rounded
to the PC time field's quantum.

The simulator's own stamps lie on the exact sample grid k/f_s, and an exact grid whose
period is a whole number of quanta (bib: 100 ms at a 1 ms field) is unchanged by the
field's rounding: no simulated run showed what rounding and jitter do to a turn's rate.
A real log differs in three ways, each stated here so a benchmark can draw it:

* the device samples on its own clock, off the PC's by a relative `clock` error
  (a crystal's tens of ppm), so the instants drift through the quantum;
* each stamp is the PC's reading at the moment the sample arrives: a constant delay
  (the phase φ, uniform in one quantum per position: where the grid falls in the
  quantum is arbitrary) and a Gaussian jitter of σ `jitter` per sample;
* the PC's time has a resolution `quantum` q_t (a millisecond field, or a coarser OS
  tick written into it): the stamp is rounded to it.

    t_k   = φ + (k/f_s)·(1 + clock)        true instant of sample k, PC time (s)
    stamp = q_t·rint((t_k + σ_j·z_k)/q_t)  z_k ~ N(0, 1)

The angle and the readings are taken at t_k; only the log's time is the stamp. The
rounding error is uniform in ±q_t/2 (σ q_t/√12) only where jitter or the clock drift
spreads t_k over the quantum; on a commensurate grid without either it is one constant
per position (a time offset the turn's slope does not see).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class PcStamps:
    """A PC log's stamps (module doc): `quantum` q_t s (> 0), `jitter` σ_j s (≥ 0),
    `clock` the device clock's relative rate error against the PC's (dimensionless)."""

    quantum: float
    jitter: float = 0.0
    clock: float = 0.0

    def __post_init__(self) -> None:
        if not (self.quantum > 0.0 and self.jitter >= 0.0 and abs(self.clock) < 1e-2):
            raise ValueError(f"PC stamps need q_t > 0, σ_j ≥ 0 and |clock| < 1 %: {self}")

    def draw(self, t: np.ndarray, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
        """(true instants s, logged stamps s) of samples on the exact grid `t` (s from the
        position's start), drawn from `rng` (module doc)."""
        phase = rng.uniform(0.0, self.quantum)
        true = phase + t * (1.0 + self.clock)
        jitter = self.jitter * rng.standard_normal(t.shape[0])
        return true, self.quantum * np.rint((true + jitter) / self.quantum)


def stamp_rng(seed: int, position_index: int) -> np.random.Generator:
    """The stamps' own generator for a position: apart from the noise's and the time
    ticks' (`strapcal.simulate.files`), so drawing stamps changes no other number."""
    return np.random.default_rng([seed, position_index, 20_000])
