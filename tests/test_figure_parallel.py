"""Figures drawn on two cores: a forked child draws some, the bytes are those of a
serial run, and whatever the child could not draw is drawn by the parent."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest
from strapcal.render import figure_parallel as fp
from strapcal.render import figures

# The fork needs a single-threaded process, as the CLI is (strapcal pins BLAS to one
# thread before NumPy loads); this test process may have loaded NumPy first, so the
# forked cases run in a fresh interpreter that imports strapcal first.
SCRIPT = r"""
import json, os, sys, time, warnings
import strapcal
from strapcal.render import figure_parallel as fp

PARENT = os.getpid()
out = {"processes": fp._processes()}

def job(k, draw):
    return fp._Job("error_vs_degree", f"{k:064x}", draw)

def pid_job(k):
    def draw():
        time.sleep(0.05)  # long enough for both processes to take jobs
        return f"{k}:{os.getpid()}".encode()
    return job(k, draw)

jobs = [pid_job(k) for k in range(8)]
res = fp.draw_all(jobs)
out["order"] = [j is r for j, (r, _) in zip(jobs, res)]
out["drawn"] = [svg.decode() for _, svg in res]

def troubled(trouble):
    def draw():
        time.sleep(0.05)
        if os.getpid() != PARENT:
            if trouble == "error":
                raise ValueError("child only")
            if trouble == "warning":
                warnings.warn("child only", RuntimeWarning, stacklevel=1)
            if trouble == "exit":
                os._exit(3)  # the child vanishes mid-job
        return str(os.getpid()).encode()
    return draw

for trouble in ("error", "warning", "exit"):
    res = fp.draw_all([job(k, troubled(trouble)) for k in range(6)])
    out[trouble] = [svg.decode() for _, svg in res]

def bad():
    if os.getpid() == PARENT:
        raise ValueError("parent's figure is wrong")
    time.sleep(0.05)
    return b"x"

try:
    fp.draw_all([job(k, bad) for k in range(4)])
    out["raised"] = ""
except ValueError as err:
    out["raised"] = str(err)
try:
    os.waitpid(-1, os.WNOHANG)
    out["reaped"] = False
except ChildProcessError:
    out["reaped"] = True
out["parent"] = PARENT

# A file opened before the fork (as matplotlib's fonts are, FreeType reading them by
# seek + read): each process reads it at its own offset, never the other's.
import random, tempfile
data = bytes(i % 251 for i in range(1 << 20))
with tempfile.NamedTemporaryFile(delete=False) as tmp:
    tmp.write(data)
fh = open(tmp.name, "rb", buffering=0)

def reader(k):
    def draw():
        rnd = random.Random(k)
        bad = 0
        for _ in range(30000):
            at = rnd.randrange(0, len(data) - 64)
            fh.seek(at)
            bad += fh.read(64) != data[at : at + 64]
        return str(bad).encode()
    return job(k, draw)

out["misread"] = [int(svg) for _, svg in fp.draw_all([reader(k) for k in range(4)])]
fh.close()
os.unlink(tmp.name)

# Real figures: the same bytes drawn split as drawn in one process.
import numpy as np
from strapcal.render import figures

def build():
    tau = np.array([0.1, 1.0, 10.0])
    out = [figures.noise_vs_averaging_time(
        tau, [[3e-3, 1e-3, 3e-4]], [[2e-3, 1e-3, 9e-4]], ["ax"], "tau", "LSB", "s", "a", ",")]
    for k in range(3):
        ins = np.array([[1e-3, 2e-4, 3e-5 * (k + 1)]])
        out.append(figures.error_vs_degree(
            np.array([1, 2, 3]), ins, 2 * ins, ["ax"], "degree", "LSB", "in", "out"))
    return out

os.environ["STRAPCAL_NO_FIGURE_CACHE"] = "1"
serial = build()
split = fp.drawn_ahead(build)
out["same_bytes"] = split == serial and all(s.startswith(b"<?xml") for s in serial)
print(json.dumps(out))
"""


@pytest.fixture(scope="module")
def forked() -> dict:
    env = {**os.environ, "STRAPCAL_FIGURE_PROCESSES": "2"}  # fork also on a busy machine
    done = subprocess.run(
        [sys.executable, "-c", SCRIPT],
        capture_output=True,
        text=True,
        check=True,
        timeout=120,
        env=env,
    )
    assert done.stderr == ""  # no warning or traceback from either process
    out = json.loads(done.stdout)
    if out["processes"] != 2:
        pytest.skip("a forked helper needs Linux and two cores")
    return out


def test_the_child_draws_some_jobs_and_every_job_is_returned_in_order(forked) -> None:
    assert all(forked["order"])
    ks = [int(s.split(":")[0]) for s in forked["drawn"]]
    pids = {int(s.split(":")[1]) for s in forked["drawn"]}
    assert ks == list(range(8))
    assert forked["parent"] in pids and len(pids) == 2


@pytest.mark.parametrize("trouble", ["error", "warning", "exit"])
def test_what_the_child_cannot_draw_the_parent_draws(forked, trouble: str) -> None:
    assert forked[trouble] == [str(forked["parent"])] * 6


def test_an_error_here_reaches_the_caller_and_the_child_is_reaped(forked) -> None:
    assert forked["raised"] == "parent's figure is wrong"
    assert forked["reaped"]


def test_each_process_reads_a_shared_file_at_its_own_offset(forked) -> None:
    # Without `own_file_offsets` a few of the 120000 reads get the other's bytes.
    assert forked["misread"] == [0, 0, 0, 0]


def test_figures_drawn_split_have_the_bytes_of_a_serial_run(forked) -> None:
    assert forked["same_bytes"]


def _build(calls: list[int]) -> list[bytes]:
    calls.append(1)
    degrees = np.array([1, 2, 3])
    out = []
    for k in range(3):
        ins = np.array([[1e-3, 2e-4, 3e-5 * (k + 1)]])
        out.append(
            figures.error_vs_degree(degrees, ins, 2 * ins, ["ax"], "degree", "LSB", "in", "out")
        )
    out.append(out[0])
    return out


@pytest.mark.parametrize("processes", ["1", "2"])
def test_drawn_ahead_gives_the_serial_bytes(processes: str, monkeypatch, tmp_path) -> None:
    monkeypatch.setenv("STRAPCAL_NO_FIGURE_CACHE", "1")
    serial = _build([])
    monkeypatch.setenv("STRAPCAL_FIGURE_PROCESSES", processes)
    calls: list[int] = []
    assert fp.drawn_ahead(lambda: _build(calls)) == serial
    assert len(calls) == 2  # planned once, served once
    # With the disk cache: stored by the first call, read back by the next (nothing drawn).
    monkeypatch.delenv("STRAPCAL_NO_FIGURE_CACHE")
    monkeypatch.setenv("STRAPCAL_CACHE_DIR", str(tmp_path))
    assert fp.drawn_ahead(lambda: _build([])) == serial
    assert len(list((tmp_path / "figures").glob("*.svg"))) == 3
    monkeypatch.setattr(fp, "draw_all", lambda jobs: pytest.fail(f"{len(jobs)} drawn again"))
    assert fp.drawn_ahead(lambda: _build([])) == serial
