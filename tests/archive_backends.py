"""The archive tests' database backends: a SQLite file, and a real PostgreSQL
cluster created in a temporary folder for the session (initdb/pg_ctl, as the
postgres user when run as root, Unix socket only) and removed after.

PostgreSQL is skipped with a reason when its binaries are missing, unless
STRAPCAL_REQUIRE_POSTGRESQL=1 (set by .ci/run), which makes a missing server a failure.

Under pytest-xdist each worker starts its own cluster (the fixture is session-scoped,
and a session is one worker), in its own mkdtemp folder and on its own port
(`cluster_port`): the port names the socket file and PostgreSQL's shared-memory key, so
two workers' servers never meet even if their folders did. The fixture lives in
conftest.py (one cluster per worker); imported into each test module it would be one
FixtureDef, and one cluster, per module.
"""

from __future__ import annotations

import contextlib
import glob
import itertools
import os
import pwd
import shutil
import subprocess
import tempfile
from collections.abc import Iterator
from pathlib import Path

import pytest

BACKENDS = ["sqlite", "postgresql"]
_counter = itertools.count(1)
# Clear of PostgreSQL's default 5432 (a system server's socket key); worker gwN adds N.
_BASE_PORT = 55432


def cluster_port() -> int:
    """This test process's PostgreSQL port: 55432 + N for pytest-xdist worker gwN
    (55432 when not run under xdist)."""
    worker = os.environ.get("PYTEST_XDIST_WORKER", "gw0")
    return _BASE_PORT + int(worker.removeprefix("gw") or 0)


def _pg_binary(name: str) -> str | None:
    found = shutil.which(name)
    if found:
        return found
    candidates = sorted(glob.glob(f"/usr/lib/postgresql/*/bin/{name}"))
    return candidates[-1] if candidates else None


class Unavailable(Exception):
    """PostgreSQL cannot be started here (the reason is the message)."""


@contextlib.contextmanager
def postgres_cluster() -> Iterator[Path]:
    """A PostgreSQL cluster in a temporary folder, listening on a Unix socket in
    that folder only; yields the folder; stopped and removed afterwards."""
    initdb, pg_ctl = _pg_binary("initdb"), _pg_binary("pg_ctl")
    if not initdb or not pg_ctl:
        raise Unavailable("initdb/pg_ctl not found")
    try:
        import psycopg  # noqa: F401
    except ImportError:
        raise Unavailable("the psycopg driver is not installed") from None
    prefix: list[str] = []
    owner = None
    if os.geteuid() == 0:  # initdb refuses root: run the cluster as postgres
        try:
            owner = pwd.getpwnam("postgres")
        except KeyError:
            raise Unavailable("running as root and there is no postgres user") from None
        prefix = ["runuser", "-u", "postgres", "--"]
    folder = Path(tempfile.mkdtemp(prefix="strapcal-pg-"))
    if owner is not None:
        os.chown(folder, owner.pw_uid, owner.pw_gid)
    data = folder / "data"
    opts = f"-k {folder} -p {cluster_port()} -c listen_addresses=''"
    opts += " -c fsync=off -c max_connections=50"
    try:
        try:
            subprocess.run(
                [*prefix, initdb, "-D", str(data), "-U", "postgres", "--auth=trust", "-E", "UTF8"],
                check=True,
                capture_output=True,
            )
            subprocess.run(
                [*prefix, pg_ctl, "-D", str(data), "-l", str(folder / "log"), "-w", "-o", opts,
                 "start"],
                check=True,
                capture_output=True,
            )  # fmt: skip
        except subprocess.CalledProcessError as exc:
            log = (folder / "log").read_text() if (folder / "log").exists() else ""
            raise RuntimeError(f"cannot start PostgreSQL: {exc.stderr.decode()} {log}") from None
        yield folder
    finally:
        subprocess.run(
            [*prefix, pg_ctl, "-D", str(data), "-m", "immediate", "-w", "stop"],
            capture_output=True,
        )
        shutil.rmtree(folder, ignore_errors=True)


@pytest.fixture(scope="session")
def postgres_server():
    """The socket folder of a PostgreSQL cluster running for the test session."""
    try:
        cluster = postgres_cluster()
        folder = cluster.__enter__()
    except Unavailable as why:
        if os.environ.get("STRAPCAL_REQUIRE_POSTGRESQL") == "1":
            pytest.fail(f"PostgreSQL required but {why}")
        pytest.skip(f"PostgreSQL not available: {why}")
    try:
        yield folder
    finally:
        cluster.__exit__(None, None, None)


def new_postgres_database(socket_folder: Path) -> str:
    """A fresh, empty database on the session's cluster; its SQLAlchemy URL."""
    import psycopg

    name = f"strapcal_test_{os.getpid()}_{next(_counter)}"
    port = cluster_port()
    with psycopg.connect(host=str(socket_folder), port=port, user="postgres",
                         dbname="postgres", autocommit=True) as conn:  # fmt: skip
        conn.execute(f'CREATE DATABASE "{name}"')
    return f"postgresql+psycopg://postgres@/{name}?host={socket_folder}&port={port}"


def archive_url_for(backend: str, request: pytest.FixtureRequest, folder: Path) -> str:
    """A URL of an empty archive on `backend` (a SQLite file in `folder`)."""
    if backend == "sqlite":
        return str(folder / "archive.sqlite")
    return new_postgres_database(request.getfixturevalue("postgres_server"))


@pytest.fixture(params=BACKENDS)
def archive_url(request, tmp_path):
    """An empty archive's URL, once per backend."""
    return archive_url_for(request.param, request, tmp_path)
