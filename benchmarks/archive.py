"""The archive at 10,000 stored calibrations: `add` and `history` against a bare
INSERT / SELECT of the same rows in the same run; and (--kills N) N SIGKILLs
during `archive add` followed by `archive verify`.

The fill uses the archive's own storage code (`insert.store_incoming`, one transaction
per 500 calibrations) on copies of the small bdus-d results file that differ in
serial and date, without re-parsing each (parsing is what `add` measures).
Timed per calibration, one transaction each, same durability settings:
  add      `Archive.add` (reads and validates the file, then stores): the whole cost
  store    the storing part of `add` alone (ORM, one transaction)
  INSERT   the same blob, calibration and 28 parameter rows by plain SQL
  history  `Archive.history(serial)` (4 calibrations, 112 parameters, records built)
  SELECT   the same rows by two plain SQL SELECTs

Run: .venv/bin/python benchmarks/archive.py [--n 10000] [--postgresql] [--kills 20]
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import datetime as dt
import random
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

import archive_fleet as af  # noqa: E402
import strapcal.archive  # noqa: E402
from archive_backends import new_postgres_database, postgres_cluster  # noqa: E402
from sqlalchemy import bindparam, text  # noqa: E402
from sqlalchemy.orm import Session  # noqa: E402
from strapcal.archive.ingest import Incoming, StoredFile, prepare, sha256  # noqa: E402
from strapcal.archive.insert import store_incoming  # noqa: E402
from strapcal.archive.verify import verify  # noqa: E402

SERIAL = "0001"  # the serial in the bdus-d results file


def _variant(base: Incoming, i: int) -> Incoming:
    serial = f"B{i // 4:05d}"
    data = base.results_file.data.replace(
        f'serial="{SERIAL}"'.encode(), f'serial="{serial}"'.encode()
    )
    data = data.replace(b"test-date=", f'bench-variant="{i}" test-date='.encode(), 0)
    device = dataclasses.replace(base.results.header.device, serial=serial)
    header = dataclasses.replace(base.results.header, device=device)
    return dataclasses.replace(
        base,
        results=dataclasses.replace(base.results, header=header),
        results_file=StoredFile("results", f"bench-{i}", data + f"<!-- {i} -->".encode(), ""),
        test_date=dt.date(2020, 1, 1) + dt.timedelta(days=365 * (i % 4)),
    )


def _sealed(inc: Incoming) -> Incoming:
    return dataclasses.replace(
        inc,
        results_file=dataclasses.replace(inc.results_file, sha256=sha256(inc.results_file.data)),
    )


def _fill(archive, base: Incoming, n: int) -> float:
    t0 = time.perf_counter()
    for start in range(0, n, 500):
        with Session(archive.engine) as s, s.begin():
            for i in range(start, min(n, start + 500)):
                store_incoming(s, _sealed(_variant(base, i)), None)
    return time.perf_counter() - t0


def _bare_insert(archive, inc: Incoming) -> None:
    r = inc.results
    with archive.engine.begin() as conn:
        blob = conn.execute(
            text("INSERT INTO blob (sha256, size, data) VALUES (:s, :n, :d) RETURNING id"),
            {
                "s": inc.results_file.sha256,
                "n": len(inc.results_file.data),
                "d": inc.results_file.data,
            },
        ).scalar_one()
        cal = conn.execute(
            text(
                "INSERT INTO calibration (results_blob_id, results_sha256, device_type, device_id,"
                " model, serial, test_date, stand, operator, passed, service_sha256, model_hash,"
                " tool_version, recorded_at) VALUES (:b, :s, :t, :i, :m, :se, :d, :st, :o, :p,"
                " :sv, :mh, :tv, :r) RETURNING id"
            ),
            {"b": blob, "s": inc.results_file.sha256, "t": r.header.device.type,
             "i": r.header.device.id, "m": r.header.device.model, "se": r.header.device.serial,
             "d": inc.test_date, "st": r.header.stand.name, "o": r.header.protocol.operator,
             "p": r.verdict.passed, "sv": r.header.service_file.sha256,
             "mh": r.header.model_hash, "tv": r.header.tool_version,
             "r": dt.datetime(2026, 1, 1)},
        ).scalar_one()  # fmt: skip
        conn.execute(
            text(
                "INSERT INTO parameter (calibration_id, channel, name, value, sigma, unit, nominal,"
                " tolerance, passed) VALUES (:c, :ch, :n, :v, :s, :u, :no, :t, :p)"
            ),
            [{"c": cal, "ch": f.channel, "n": p.name, "v": p.value, "s": p.sigma, "u": p.unit,
              "no": p.nominal, "t": p.tolerance, "p": p.passed}
             for f in r.fits for p in f.parameters],
        )  # fmt: skip


def _bare_select(archive, serial: str) -> int:
    with archive.engine.connect() as conn:
        cals = conn.execute(
            text("SELECT * FROM calibration WHERE serial = :s ORDER BY test_date, id"),
            {"s": serial},
        ).all()
        ids = [c.id for c in cals]
        rows = conn.execute(
            text("SELECT * FROM parameter WHERE calibration_id IN :ids ORDER BY id").bindparams(
                bindparam("ids", expanding=True)
            ),
            {"ids": ids},
        ).all()
    return len(rows)


def _ms(seconds: float, count: int) -> str:
    return f"{1000 * seconds / count:8.2f} ms"


def bench(url: str, n: int, folder: Path) -> None:
    small = af.small_copy(af.BASE, folder / "base.xml")
    base = prepare(small)
    extra = af.unit_copies(folder, 20, prefix="N")
    with strapcal.archive.open(url) as archive:
        fill = _fill(archive, base, n)
        print(f"  fill {n} calibrations: {fill:.1f} s ({_ms(fill, n)} each, 500 per transaction)")
        assert archive.count() == n
        t0 = time.perf_counter()
        for path in extra:
            archive.add(path)
        t_add = time.perf_counter() - t0
        stores = [_sealed(_variant(base, n + 100 + i)) for i in range(20)]
        t0 = time.perf_counter()
        for inc in stores:
            with Session(archive.engine) as s, s.begin():
                store_incoming(s, inc, None)
        t_store = time.perf_counter() - t0
        bare = [_sealed(_variant(base, n + 200 + i)) for i in range(20)]
        t0 = time.perf_counter()
        for inc in bare:
            _bare_insert(archive, inc)
        t_insert = time.perf_counter() - t0
        serials = [f"B{random.Random(i).randrange(n // 4):05d}" for i in range(50)]
        t0 = time.perf_counter()
        for s in serials:
            assert len(archive.history(s)) == 4
        t_hist = time.perf_counter() - t0
        t0 = time.perf_counter()
        for s in serials:
            assert _bare_select(archive, s) == 4 * 28
        t_sel = time.perf_counter() - t0
        print(f"  at {archive.count()} calibrations, per calibration / per unit:")
        print(f"    add      {_ms(t_add, 20)}   (load_results + store)")
        print(f"    store    {_ms(t_store, 20)}   ratio to INSERT {t_store / t_insert:5.2f}")
        print(f"    INSERT   {_ms(t_insert, 20)}")
        print(f"    history  {_ms(t_hist, 50)}   ratio to SELECT {t_hist / t_sel:5.2f}")
        print(f"    SELECT   {_ms(t_sel, 50)}")


CHILD = r"""
import sys, strapcal.archive
from strapcal.results.write import results_schema
results_schema()
with strapcal.archive.open(sys.argv[1]) as archive:
    print("ready", flush=True)
    for path in sys.argv[2:]:
        archive.add(path)
        print("done", path, flush=True)
"""


def kills(url: str, count: int, folder: Path) -> None:
    files = [str(p) for p in af.unit_copies(folder, 4 * count, prefix="K")]
    pending, committed = list(files), set()
    rng = random.Random(20)
    strapcal.archive.open(url).close()
    for _ in range(count):
        proc = subprocess.Popen([sys.executable, "-c", CHILD, url, *pending],
                                stdout=subprocess.PIPE, text=True)  # fmt: skip
        assert proc.stdout.readline() == "ready\n"
        first = proc.stdout.readline()
        time.sleep(rng.uniform(0.0, 0.15))
        proc.send_signal(signal.SIGKILL)
        out, _ = proc.communicate()
        done = {
            ln.split(" ", 1)[1].strip()
            for ln in [first, *out.splitlines()]
            if ln.startswith("done ")
        }
        committed |= done
        pending = [p for p in pending if p not in done]
    with strapcal.archive.open(url, create=False) as archive:
        report = verify(archive)
        stored = {r.results_sha256 for r in archive.latest()}
        want = {sha256(Path(p).read_bytes()) for p in committed}
        with archive.engine.connect() as conn:
            params = conn.execute(text("SELECT count(*) FROM parameter")).scalar_one()
        print(f"  {count} SIGKILLs: {len(committed)} adds reported done, {len(stored)} stored, "
              f"all reported present: {want <= stored}, parameter rows {params} = 28 x "
              f"{archive.count()}: {params == 28 * archive.count()}, "
              f"verify problems: {len(report.problems)}")  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=10_000)
    ap.add_argument("--postgresql", action="store_true", help="also on a temporary PostgreSQL")
    ap.add_argument("--kills", type=int, default=0)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        backends = [("SQLite", lambda: str(folder / f"bench-{time.monotonic_ns()}.sqlite"))]
        with contextlib.ExitStack() as stack:
            if args.postgresql:
                sock = stack.enter_context(postgres_cluster())
                backends.append(("PostgreSQL", lambda: new_postgres_database(sock)))
            for name, make in backends:
                print(f"{name}:")
                bench(make(), args.n, folder)
                if args.kills:
                    kills(make(), args.kills, folder)


if __name__ == "__main__":
    main()
