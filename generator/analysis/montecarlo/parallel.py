"""The Monte Carlo runs over processes, in item order whatever the process count."""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor
from typing import Any

from strapcal.progress import Progress

_WORKER: dict[str, Any] = {}


def _init_worker(ctx: Any, task: Callable[[Any, Any], Any]) -> None:
    _WORKER["ctx"], _WORKER["task"] = ctx, task


def _call(item: Any) -> Any:
    return _WORKER["task"](_WORKER["ctx"], item)


def parallel_map(
    task: Callable[[Any, Any], Any],
    ctx: Any,
    items: Sequence[Any],
    jobs: int | None = None,
    label: str = "monte carlo",
    quiet: bool = True,
) -> Iterator[Any]:
    """`task(ctx, item)` for each item, in item order, over `jobs` processes (default
    os.cpu_count(); 1: in this process). `task` must be a module-level function.
    `ctx` is sent once per process, not once per item."""
    jobs = max(1, jobs or os.cpu_count() or 1)
    bar = Progress(label, len(items), quiet)
    if jobs == 1 or len(items) <= 1:
        for item in items:
            yield task(ctx, item)
            bar.step()
        return
    chunk = max(1, len(items) // (4 * jobs))
    with ProcessPoolExecutor(jobs, initializer=_init_worker, initargs=(ctx, task)) as pool:
        for out in pool.map(_call, items, chunksize=chunk):
            yield out
            bar.step()
