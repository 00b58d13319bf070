"""The archive under concurrent writers and SIGKILLs, on SQLite and PostgreSQL: two
processes adding at once lose nothing (amending the same certificate included);
a process killed mid-add leaves the archive verifying clean with every completed
add in it and no half-written one. (20 kills: benchmarks/archive.py --kills.)"""

from __future__ import annotations

import hashlib
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import archive_fleet as af
import pytest
import strapcal.archive
from archive_backends import archive_url  # noqa: F401
from sqlalchemy import text
from strapcal.archive.verify import verify

KILLS = 3

# A writer: open the archive, say "ready", wait for the go file, add the files in
# turn printing "done PATH" after each commit. argv: url go-file [path[=certificate]]…
CHILD = r"""
import os, sys, time
import strapcal.archive
from strapcal.results.write import results_schema
url, go = sys.argv[1], sys.argv[2]
results_schema()  # built once per process (~1 s): before "ready", not inside a race
with strapcal.archive.open(url) as archive:
    print("ready", flush=True)
    while go != "-" and not os.path.exists(go):
        time.sleep(0.005)
    for arg in sys.argv[3:]:
        path, _, cert = arg.partition("=")
        archive.add(path, certificate=cert or None)
        print("done", arg, flush=True)
"""


def _start(url: str, go: Path | str, args: list[str]) -> subprocess.Popen:
    return subprocess.Popen(
        [sys.executable, "-c", CHILD, url, str(go), *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def _wait_ready(proc: subprocess.Popen) -> None:
    line = proc.stdout.readline()
    assert line == "ready\n", line + proc.stderr.read()


def _sha(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _rows(archive, table: str) -> int:
    with archive.engine.connect() as conn:
        return conn.execute(text(f"SELECT count(*) FROM {table}")).scalar_one()


def test_two_concurrent_writers_lose_nothing(archive_url, tmp_path):  # noqa: F811
    files = af.unit_copies(tmp_path, 13)
    common = files[0]
    certs = [tmp_path / "one.pdf", tmp_path / "two.pdf"]
    for i, cert in enumerate(certs):
        cert.write_bytes(b"%PDF-1.4\n" + bytes([65 + i]) * 100 + b"\n%%EOF\n")
    go = tmp_path / "go"
    with strapcal.archive.open(archive_url) as archive:  # the schema first, then the race
        archive.add(common)  # both writers then attach a first certificate to it at once
    procs = [
        _start(archive_url, go, [f"{common}={certs[k]}", *map(str, files[1 + 6 * k : 7 + 6 * k])])
        for k in range(2)
    ]
    for p in procs:
        _wait_ready(p)
    go.touch()
    for p in procs:
        out, err = p.communicate(timeout=300)
        assert p.returncode == 0, err
        assert out.count("done ") == 7
    with strapcal.archive.open(archive_url, create=False) as archive:
        assert verify(archive).problems == ()
        assert archive.count() == 13
        latest = archive.latest()
        assert sorted(r.results_sha256 for r in latest) == sorted(map(_sha, files))
        (rec,) = [r for r in latest if r.serial == "R001"]
        # Both certificates kept, one amending the other: an unbroken chain.
        first, second = rec.documents
        assert second.supersedes == first.id and [first.current, second.current] == [False, True]
        assert {first.sha256, second.sha256} == set(map(_sha, certs))


def test_sigkill_mid_add_leaves_the_archive_as_before(archive_url, tmp_path):  # noqa: F811
    files = af.unit_copies(tmp_path, 40)  # more than KILLS kills can get through
    pending = [str(f) for f in files]
    committed: set[str] = set()
    rng = random.Random(17)
    strapcal.archive.open(archive_url).close()
    for _ in range(KILLS):
        proc = _start(archive_url, "-", pending)
        _wait_ready(proc)
        first = proc.stdout.readline()  # one add through, then kill during the next ones
        assert first.startswith("done "), first + proc.stderr.read()
        time.sleep(rng.uniform(0.0, 0.02))  # mid-add, however fast the machine
        proc.send_signal(signal.SIGKILL)
        out, _ = proc.communicate(timeout=60)
        assert proc.returncode == -signal.SIGKILL
        lines = [first, *out.splitlines()]
        done = {line.split(" ", 1)[1].strip() for line in lines if line.startswith("done ")}
        committed |= done
        pending = [p for p in pending if p not in done]
    with strapcal.archive.open(archive_url, create=False) as archive:
        assert verify(archive).problems == ()
        stored = {r.results_sha256 for r in archive.latest()}
        # Every reported add is there; at most one more per kill (committed, then
        # killed before it could say so); nothing half-written.
        assert {_sha(Path(p)) for p in committed} <= stored
        assert len(stored) - len(committed) <= KILLS
        n = archive.count()
        assert _rows(archive, "blob") == n
        assert _rows(archive, "parameter") == af.parameter_count(files[0]) * n
        assert _rows(archive, "raw_file") == n
    assert len(committed) < len(files), "no kill landed during the adds"


@pytest.mark.parametrize("kind", ["blob", "record"])
def test_verify_cli_names_the_damage(archive_url, tmp_path, capsys, kind):  # noqa: F811
    from strapcal.cli.app import main

    (path,) = af.unit_copies(tmp_path, 1)
    assert main(["archive", "add", str(path), "--archive", archive_url]) == 0
    with strapcal.archive.open(archive_url) as archive, archive.engine.begin() as conn:
        if kind == "blob":
            conn.execute(text("UPDATE blob SET data = :d"), {"d": b"<results/>"})
        else:
            conn.execute(text("UPDATE calibration SET serial = 'X999'"))
    capsys.readouterr()
    assert main(["archive", "verify", "--archive", archive_url]) == 1
    out = capsys.readouterr().out
    assert "1 problem(s)" in out or "2 problem(s)" in out
    if kind == "blob":
        assert "blob 1: SHA-256 of the bytes differs" in out
    else:
        assert "calibration 1 (serial X999, 2025-06-01): serial is 'X999'" in out
