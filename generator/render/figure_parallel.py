"""The protocol's figures drawn on two cores: the missing ones split between this
process and a forked copy of it.

A results file never rendered needs its ten figures drawn, ≈ 2 s of matplotlib
in one process, which is most of the `protocol` command's wait. Each figure is a
pure function of its arguments (`strapcal.render.figure_cache`), so they can be
drawn in any order, anywhere: `drawn_ahead(build)` runs `build` once to learn
which figures it asks for (none drawn; the cached ones read), draws the missing
ones, half in a child process, and runs `build` again, which now gets every
figure's bytes at once.

The child is `os.fork()` of this process, taken after matplotlib and the drawing
code are loaded, so it starts in milliseconds and draws exactly what this process
would (the same code, fonts and settings: the bytes are those of a serial run, a
test compares them). Fork only where it is safe: Linux, and a process with a
single thread (no BLAS pool or other threads whose locks the copy would inherit;
strapcal pins BLAS to one thread), and only while a core is idle (load average;
STRAPCAL_FIGURE_PROCESSES=2 forks anyway, =1 never). Anywhere else, with one core
or with fewer than two figures to draw, everything is drawn here.
A figure the child could not draw (an error, a warning, the child gone) is drawn
again here, so its error reaches the user as in a serial run. The child reopens the
files it inherited for reading (`own_file_offsets`): fonts already open in this
process would otherwise share one file offset between the two.
"""

from __future__ import annotations

import contextlib
import gc
import importlib
import os
import signal
import stat
import struct
import sys
import threading
import warnings
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import BinaryIO, TypeVar

from strapcal.render import figure_cache

T = TypeVar("T")
_INDEX = struct.Struct("<i")  # job index sent to the child; -1 ends it
_REPLY = struct.Struct("<iQ")  # (0 drawn / 1 failed, length of the SVG that follows)
# Relative drawing cost (bib example, CPU per figure): the costly ones go first, so
# the two processes end together. Only the order depends on it, never a byte.
_COST = {
    "residual_panels": 3.0,
    "error_per_position": 2.5,
    "contributions_polar": 2.0,
    "noise_vs_averaging_time": 1.5,
    "error_vs_degree": 1.0,
}


@dataclass(frozen=True)
class _Job:
    name: str
    key: str
    draw: Callable[[], bytes]


@contextlib.contextmanager
def _routed(route: Callable[[str, str, Callable[[], bytes]], bytes]) -> Iterator[None]:
    previous = figure_cache.ROUTE
    figure_cache.ROUTE = route
    try:
        yield
    finally:
        figure_cache.ROUTE = previous


def drawn_ahead(build: Callable[[], T]) -> T:
    """`build()`'s value, with the figures it draws (functions decorated with
    `figure_cache.svg_cached`) drawn first, on two cores where possible.

    `build` is called twice and must be a pure function of its inputs: the first
    call's figure bytes are empty (it only tells which figures are needed)."""
    ready: dict[str, bytes] = {}
    jobs: dict[str, _Job] = {}
    disk = figure_cache.disk_cache_used()

    def plan(name: str, key: str, draw: Callable[[], bytes]) -> bytes:
        if key not in ready and key not in jobs:
            svg = figure_cache.read_cached(name, key) if disk else None
            if svg is None:
                jobs[key] = _Job(name, key, draw)
            else:
                ready[key] = svg
        return b""

    with _routed(plan):
        build()
    for job, svg in draw_all(list(jobs.values())) if jobs else ():
        if disk:
            figure_cache.store_figure(job.name, job.key, svg)
        ready[job.key] = svg

    def serve(name: str, key: str, draw: Callable[[], bytes]) -> bytes:
        svg = ready.get(key)
        return draw() if svg is None else svg  # not planned (an impure build): drawn here

    with _routed(serve):
        return build()


def _processes() -> int:
    """2 when a forked helper can draw (see the module docstring), else 1.

    STRAPCAL_FIGURE_PROCESSES=1 never forks, =2 forks whenever it is safe; unset,
    only when a core is idle (1-minute load average below the cores less one half):
    on a busy machine the child only waits for a core and costs ≈ 0.3 s more CPU
    (measured at load 4 on 2 cores: the serial run was faster)."""
    wanted = os.environ.get("STRAPCAL_FIGURE_PROCESSES", "").strip()
    if wanted == "1" or sys.platform != "linux" or not hasattr(os, "fork"):
        return 1
    try:
        cores = len(os.sched_getaffinity(0))
        threads = len(os.listdir("/proc/self/task"))
        idle = os.getloadavg()[0] < cores - 0.5
    except OSError:
        return 1
    return 2 if cores >= 2 and threads == 1 and (idle or wanted == "2") else 1


def draw_all(jobs: list[_Job]) -> list[tuple[_Job, bytes]]:
    """Each job with its SVG bytes (in the order of `jobs`); drawn here and, when
    `_processes()` allows, in a forked child at the same time."""
    order = sorted(range(len(jobs)), key=lambda i: -_COST.get(jobs[i].name, 1.0))
    done: dict[int, bytes] = {}
    if len(jobs) >= 2 and _processes() == 2:
        _draw_split(jobs, order, done)
    for i in order:  # all, or those the child did not draw
        if i not in done:
            done[i] = jobs[i].draw()
    return [(job, done[i]) for i, job in enumerate(jobs)]


def own_file_offsets() -> None:
    """Give this (forked) process its own offset in every regular file it inherited
    open for reading, at the same position. A forked child shares the parent's open
    file descriptions, so their offsets: FreeType reads a font by seek then read,
    and with both processes drawing, one's seek moved the other's read (a glyph came
    out empty, a text's extent wrong). Each such descriptor is replaced (`dup2`) by
    a fresh `open` of the same file."""
    for name in os.listdir("/proc/self/fd"):
        fd = int(name)
        try:
            with open(f"/proc/self/fdinfo/{fd}", encoding="ascii") as info:
                flags = next(int(line.split()[1], 8) for line in info if line.startswith("flags:"))
            target = os.readlink(f"/proc/self/fd/{fd}")
            if flags & os.O_ACCMODE != os.O_RDONLY or not stat.S_ISREG(os.fstat(fd).st_mode):
                continue
            own = os.open(target, os.O_RDONLY)
        except (OSError, StopIteration, ValueError):
            continue  # gone, not a file, or not reopenable (deleted): left as it is
        try:
            if os.path.samestat(os.fstat(own), os.fstat(fd)):
                os.lseek(own, os.lseek(fd, 0, os.SEEK_CUR), os.SEEK_SET)
                os.dup2(own, fd, inheritable=os.get_inheritable(fd))
        finally:
            os.close(own)


def _read_exactly(stream: BinaryIO, size: int) -> bytes | None:
    data = stream.read(size)
    return data if data is not None and len(data) == size else None


def _child(jobs: list[_Job], orders: BinaryIO, replies: BinaryIO) -> None:
    """The forked helper: draw the jobs whose indices arrive until -1 or end of input."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent handles Ctrl-C, then closes
    warnings.simplefilter("error")  # a warning: the parent draws it again, and shows it
    while (raw := _read_exactly(orders, _INDEX.size)) is not None:
        (i,) = _INDEX.unpack(raw)
        if i < 0:
            return
        try:
            svg = jobs[i].draw()
        except BaseException:  # noqa: BLE001 - reported as failed, redrawn by the parent
            replies.write(_REPLY.pack(1, 0))
        else:
            replies.write(_REPLY.pack(0, len(svg)) + svg)
        replies.flush()


def _draw_split(jobs: list[_Job], order: list[int], done: dict[int, bytes]) -> None:
    """Draw the jobs of `order` here and in a forked child, each taking the next one
    left; fill `done` with the SVGs (a job the child failed stays out of it)."""
    for module in sorted(figure_cache.LAZY_MODULES):  # loaded once, for both processes
        importlib.import_module(module)
    to_child_r, to_child_w = os.pipe()
    from_child_r, from_child_w = os.pipe()
    sys.stdout.flush()  # nothing buffered is written twice
    sys.stderr.flush()
    # The collector would write to every object's header in both processes, copying
    # nearly every page of the shared heap: frozen objects are left alone.
    gc.freeze()
    pid = os.fork()
    if pid == 0:  # the child: never returns into the caller's code
        code = 0
        try:
            os.close(to_child_w)
            os.close(from_child_r)
            own_file_offsets()
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, 1)
            os.dup2(devnull, 2)
            with os.fdopen(to_child_r, "rb") as orders, os.fdopen(from_child_w, "wb") as replies:
                _child(jobs, orders, replies)
        except BaseException:  # noqa: BLE001 - the parent redraws what is missing
            code = 1
        finally:
            os._exit(code)
    os.close(to_child_r)
    os.close(from_child_w)
    queue = list(order)
    lock = threading.Lock()

    def take() -> int | None:
        with lock:
            return queue.pop(0) if queue else None

    def feed(orders: BinaryIO, replies: BinaryIO) -> None:
        # A thread of this process hands the child one job at a time; it waits in
        # `read`, which releases the GIL while this process draws.
        while (i := take()) is not None:
            try:
                orders.write(_INDEX.pack(i))
                orders.flush()
            except OSError:
                with lock:
                    queue.insert(0, i)
                return
            head = _read_exactly(replies, _REPLY.size)
            if head is None:  # the child is gone: this process draws the rest
                with lock:
                    queue.insert(0, i)
                return
            failed, size = _REPLY.unpack(head)
            svg = _read_exactly(replies, size) if not failed else None
            if svg is not None:
                done[i] = svg
            elif not failed:
                with lock:
                    queue.insert(0, i)
                return

    to_child = os.fdopen(to_child_w, "wb")
    from_child = os.fdopen(from_child_r, "rb")
    feeder = threading.Thread(target=feed, args=(to_child, from_child), daemon=True)
    try:
        feeder.start()
        while (i := take()) is not None:
            done[i] = jobs[i].draw()
    finally:
        with lock:  # on an error here: the child ends after the job it has
            queue.clear()
        if feeder.ident is not None:
            feeder.join()
        with contextlib.suppress(OSError):
            to_child.write(_INDEX.pack(-1))
            to_child.flush()
        for stream in (to_child, from_child):
            with contextlib.suppress(OSError):
                stream.close()
        os.waitpid(pid, 0)
        gc.unfreeze()
