"""Binary frames: find, validate and decode them in blocks of bounded size.

A frame is: sync word, the format's fields in order, then the checksum (over
frame bytes [checksum_from, checksum offset)) in the format's byte order. The
scanner follows the *chain* of frames (each frame starts where the previous one
ended), validating a whole window of frames with a few vectorised passes; only
where the chain breaks (a missing sync word) does it search forward for the next
sync word whose frame checks out (a resync). A frame with a good sync word but a
bad checksum is counted and skipped without leaving the chain.
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import numpy as np
from strapcal.readers import checksums
from strapcal.readers.quality import Tally
from strapcal.service import BinaryFormat, Field

_FIRST_WINDOW = 4096  # frames validated before the window grows


def field_dtype(f: Field, byte_order: str) -> np.dtype:
    """The NumPy dtype of one field in the given byte order ("little"/"big")."""
    return np.dtype(f.type).newbyteorder("<" if byte_order == "little" else ">")


def frame_dtype(fmt: BinaryFormat) -> np.dtype:
    """Structured dtype of one frame: "_sync", the fields, "_checksum" (if any)."""
    parts: list[tuple] = [("_sync", "u1", (len(fmt.sync),))]
    parts += [(f.name, field_dtype(f, fmt.byte_order)) for f in fmt.fields]
    if fmt.checksum != "none":
        parts.append(("_checksum", checksums.checksum_dtype(fmt.checksum, fmt.byte_order)))
    return np.dtype(parts)


def counter_modulo(fmt: BinaryFormat) -> int:
    """Wrap of the frame counter: the format's, else 2^(bits of the counter field)."""
    field = next((f for f in fmt.fields if f.role == "counter"), None)
    if field is None:
        return 0
    return fmt.counter_modulo or 2 ** (8 * np.dtype(field.type).itemsize)


class FrameScanner:
    """Walks a byte stream of frames block by block, keeping counts in `tally`."""

    def __init__(self, fmt: BinaryFormat, tally: Tally, begin: int) -> None:
        self.fmt = fmt
        self.dtype = frame_dtype(fmt)
        self.L = self.dtype.itemsize
        self.cs_at = self.L - checksums.checksum_size(fmt.checksum)
        self.sync = np.frombuffer(fmt.sync, np.uint8)
        self.tally = tally
        self.expected = begin  # file offset where the next frame should start
        self.pending = 0  # bad frames since the last good one
        self.counter = next((f.name for f in fmt.fields if f.role == "counter"), None)
        self.modulo = counter_modulo(fmt)
        self.last_count: int | None = None
        self.last_slot = -1

    def _ok(self, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        sync_ok = np.ones(rows.shape[0], bool)
        for i, s in enumerate(self.sync):
            sync_ok &= rows[:, i] == s
        ok = sync_ok & checksums.valid(
            self.fmt.checksum, rows, self.fmt.checksum_from, self.cs_at, self.fmt.byte_order
        )
        return sync_ok, ok

    def feed(
        self, u8: np.ndarray, abs0: int, final: bool
    ) -> tuple[list[tuple[int, int, int]], int]:
        """Scan buffer `u8` (file offset `abs0`): good runs and where to carry from.

        A run is (offset in u8, frames, bad frames just before it). Bytes from
        the returned carry offset on are an incomplete frame (or a possible
        partial sync word) to be prepended to the next block.
        """
        runs: list[tuple[int, int, int]] = []
        cur, window = 0, _FIRST_WINDOW
        while (n := (u8.size - cur) // self.L) > 0:
            m = min(n, window)
            sync_ok, ok = self._ok(u8[cur : cur + m * self.L].reshape(m, self.L))
            lost = np.flatnonzero(~sync_ok)
            k = int(lost[0]) if lost.size else m
            # A bad last row is decided by the row after it: a corrupted frame
            # (next one syncs) or garbage that merely starts with the sync word.
            held = k == m and not ok[k - 1] and (m < n or not final)
            take = k - 1 if held else k
            self._emit(ok[:take], cur, abs0, runs)
            cur += take * self.L
            if held and m == n:
                return runs, cur
            if k == m:
                window *= 2
                continue
            frm = cur + 1 if k == 0 or ok[k - 1] else cur - self.L + 1
            found = self._find(u8, frm)
            if found is None:
                return runs, self._no_sync(u8, frm, abs0, final)
            cur, complete = found
            if not complete:
                return runs, cur
            window = _FIRST_WINDOW
        return runs, cur

    def _no_sync(self, u8: np.ndarray, frm: int, abs0: int, final: bool) -> int:
        """No sync word from `frm` on: keep a possible partial sync, or at the end skip all."""
        if not final:
            return max(frm, u8.size - self.sync.size + 1)
        self.tally.quality.resyncs += 1
        self.tally.note("resync", f"byte {abs0 + frm}")
        return u8.size

    def _emit(self, ok: np.ndarray, cur: int, abs0: int, runs: list[tuple[int, int, int]]) -> None:
        """Book the chain frames `ok` (good / bad checksum) starting at `cur`."""
        k = ok.size
        if k == 0:
            return
        q = self.tally.quality
        if abs0 + cur != self.expected:
            q.resyncs += 1
            self.tally.note("resync", f"byte {self.expected}")
        before, prev = q.frames, 0
        q.frames += k
        for b in np.flatnonzero(~ok).tolist():
            self._run(runs, cur + prev * self.L, b - prev)
            self.pending += 1
            q.bad_checksums += 1
            self.tally.note(
                "bad_checksum", f"frame {before + b + 1} at byte {abs0 + cur + b * self.L}"
            )
            prev = b + 1
        self._run(runs, cur + prev * self.L, k - prev)
        self.expected = abs0 + cur + k * self.L

    def _run(self, runs: list[tuple[int, int, int]], at: int, count: int) -> None:
        if count <= 0:
            return
        if runs and self.pending == 0 and runs[-1][0] + runs[-1][1] * self.L == at:
            a, c, p = runs[-1]
            runs[-1] = (a, c + count, p)
        else:
            runs.append((at, count, self.pending))
        self.pending = 0

    def _find(self, u8: np.ndarray, frm: int) -> tuple[int, bool] | None:
        """Next sync word at or after `frm` whose frame checks out.

        (offset, True) for a valid complete frame; (offset, False) for a sync
        word whose frame runs past the buffer end; None if there is no sync word.
        """
        k, L, size = self.sync.size, self.L, u8.size
        a, span = frm, 64 * L
        while a <= size - k:
            b = min(size, a + span + k - 1)
            cand = self._candidates(u8[a:b]) + a
            full = cand[cand + L <= size]
            if full.size:
                _, ok = self._ok(u8[full[:, None] + np.arange(L)])
                if self.fmt.checksum == "none":
                    ok &= self._next_sync(u8, full)
                good = np.flatnonzero(ok)
                if good.size:
                    return int(full[good[0]]), True
            if full.size < cand.size:
                return int(cand[full.size]), False
            a, span = b - k + 1, span * 2
        return None

    def _candidates(self, seg: np.ndarray) -> np.ndarray:
        k = self.sync.size
        hit = seg[: seg.size - k + 1] == self.sync[0]
        for i in range(1, k):
            hit &= seg[i : seg.size - k + 1 + i] == self.sync[i]
        return np.flatnonzero(hit)

    def _next_sync(self, u8: np.ndarray, starts: np.ndarray) -> np.ndarray:
        """Without a checksum, a candidate is believed if the next frame also syncs."""
        nxt = starts + self.L
        inside = nxt + self.sync.size <= u8.size
        ok = np.ones(starts.size, bool)
        for i, s in enumerate(self.sync):
            ok[inside] &= u8[nxt[inside] + i] == s
        return ok

    def frames(
        self, u8: np.ndarray, runs: list[tuple[int, int, int]], abs0: int
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Good frames of `runs` as a structured array, their slots and file offsets."""
        views = [np.ndarray((c,), dtype=self.dtype, buffer=u8, offset=a) for a, c, _ in runs]
        arr = views[0] if len(views) == 1 else np.concatenate(views)
        inc = np.ones(arr.shape[0], np.int64)
        offs = np.concatenate([abs0 + a + self.L * np.arange(c) for a, c, _ in runs])
        pos = 0
        for _, c, pre in runs:
            inc[pos] += pre
            pos += c
        return arr, self._slots(arr, inc, offs), offs

    def _slots(self, arr: np.ndarray, inc: np.ndarray, offs: np.ndarray) -> np.ndarray:
        """Sample slot of each frame: by the counter where there is one, counting gaps."""
        if self.counter is None:
            step = inc
        else:
            cnt = arr[self.counter].astype(np.int64)
            prev = np.empty_like(cnt)
            prev[1:] = cnt[:-1]
            prev[0] = cnt[0] - inc[0] if self.last_count is None else self.last_count
            step = (cnt - prev) % self.modulo
            # fewer counts than slots: the "bad frames" in between were garbage
            gaps = np.flatnonzero((step != inc) & ~((step > 0) & (step < inc)))
            if gaps.size:
                q = self.tally.quality
                q.counter_gaps += int(gaps.size)
                q.missing_frames += int(np.maximum(step[gaps] - inc[gaps], 0).sum())
                self.tally.note("counter_gap", f"byte {int(offs[gaps[0]])}")
            self.last_count = int(cnt[-1])
        slots = self.last_slot + np.cumsum(step)
        self.last_slot = int(slots[-1])
        return slots


def iter_frames(
    path: Path, begin: int, end: int | None, fmt: BinaryFormat, chunk_frames: int, tally: Tally
) -> Iterator[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """Good frames of bytes [begin, end) of `path`, block by block.

    Yields (structured frames, sample slots, file offsets); the frames are a view
    of the read buffer, valid until the next item is requested. Memory is one
    block of `chunk_frames` frames plus one frame of carry.
    """
    scanner = FrameScanner(fmt, tally, begin)
    size = max(chunk_frames, 1) * scanner.L
    buf = bytearray(size + 2 * scanner.L)  # carry: a held frame + a partial one
    carry, abs0 = 0, begin
    with open(path, "rb") as f:
        f.seek(begin)
        remaining = (end - begin) if end is not None else None
        while True:
            want = size if remaining is None else min(size, remaining)
            got = f.readinto(memoryview(buf)[carry : carry + want]) if want else 0
            if remaining is not None:
                remaining -= got
            final = got < want or remaining == 0
            u8 = np.frombuffer(buf, np.uint8, count=carry + got)
            runs, keep = scanner.feed(u8, abs0, final)
            if runs:
                yield scanner.frames(u8, runs, abs0)
            tail = carry + got - keep
            buf[:tail] = buf[keep : carry + got]
            abs0, carry = abs0 + keep, tail
            if final:
                break
    if carry:
        tally.quality.truncated_bytes += carry
        tally.note("truncated", f"byte {abs0}")
