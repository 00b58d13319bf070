"""A position's read chunks with an undecided tail carried into the next chunk.

The chunk's samples reach the accumulator as soon as the chunk is read (`collect`), so
a stamp error whose steps run past a chunk's end (a late stamp on its last sample, a
burst across the edge) cannot be repaired once the next chunk shows the steps after it.
`late_stamps.repair_chunk` says how many of a chunk's samples are decided; the rest
(its last `stamp_bursts.MAX_BURST` samples, or from the first window of a cluster of
off steps that may go on, at most `stamp_bursts.HOLD_MAX` steps) are held here and put
ahead of the next chunk, so that every decision sees the steps it needs; until the
position's shared step limit is estimated (`stamp_limit`: its first REF_STEPS steps),
every sample read is held, so that the limit is the same whatever the read chunks. The
raw chunks' tick steps are counted as read, so their sample-weighted mean is that of
the reader's chunks whatever is carried.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import replace

import numpy as np
from strapcal.readers.samples import SampleChunk


def _part(c: SampleChunk, at: slice) -> SampleChunk:
    def cut(a: np.ndarray | None) -> np.ndarray | None:
        return None if a is None else a[at]

    return replace(
        c,
        readings=c.readings[at],
        time=c.time[at],
        table_angle=cut(c.table_angle),
        temperature=cut(c.temperature),
    )


def _join(a: SampleChunk, b: SampleChunk) -> SampleChunk:
    def cat(x: np.ndarray | None, y: np.ndarray | None) -> np.ndarray | None:
        return None if x is None or y is None else np.concatenate([x, y])

    return replace(
        b,
        readings=np.concatenate([a.readings, b.readings]),
        time=np.concatenate([a.time, b.time]),
        table_angle=cat(a.table_angle, b.table_angle),
        temperature=cat(a.temperature, b.temperature),
    )


class Carry:
    """Iterate (chunk, final) over `chunks`, each with the samples `hold` kept back from
    the one before ahead of it; `final` for the chunk that ends the position. `steps`
    receives (tick step, samples) of every chunk as read."""

    def __init__(self, chunks: Iterable[SampleChunk], steps: list[tuple[np.ndarray, int]]):
        self._chunks = chunks
        self._steps = steps
        self._held: SampleChunk | None = None

    def __iter__(self) -> Iterator[tuple[SampleChunk, bool]]:
        it = iter(self._chunks)
        nxt = next(it, None)
        while nxt is not None:
            cur, nxt = nxt, next(it, None)
            if cur.tick_step is not None and len(cur):
                self._steps.append((cur.tick_step, len(cur)))
            if self._held is not None:
                cur, self._held = _join(self._held, cur), None
            yield cur, nxt is None

    def hold(
        self,
        chunk: SampleChunk,
        cut: int,
        time: np.ndarray,
        angle: np.ndarray,
        keep: np.ndarray | None,
    ) -> tuple[SampleChunk, np.ndarray, np.ndarray, np.ndarray | None]:
        """The first `cut` samples of `chunk` and of its (repaired) `time` (s), unwrapped
        `angle` (rad) and fit mask `keep`; the rest of `chunk`, as read, goes ahead of
        the next chunk."""
        if cut >= len(chunk):
            return chunk, time, angle, keep
        self._held = _part(chunk, slice(cut, None))
        return (
            _part(chunk, slice(0, cut)),
            time[:cut],
            angle[:cut],
            keep if keep is None else keep[:cut],
        )
