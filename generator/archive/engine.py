"""Where the archive lives and how to connect: URL resolution, the SQLite settings
that make concurrent writers safe, and the Alembic upgrade run on every open.

SQLite (the default, one file) runs in WAL mode with a busy timeout, and every
transaction starts with BEGIN IMMEDIATE: a writer takes the write lock up front,
so two processes never deadlock upgrading a read lock (which a busy timeout
cannot resolve) and a second writer simply waits. PostgreSQL is reached by URL;
its schema upgrades, and its adds, are serialised by transaction-level advisory
locks.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

from alembic import command
from alembic.config import Config
from sqlalchemy import Engine, create_engine, event, text
from sqlalchemy.engine import Connection, make_url
from sqlalchemy.exc import ArgumentError, DBAPIError, NoSuchModuleError
from strapcal.errors import StrapcalError

ENV_VAR = "STRAPCAL_ARCHIVE"
DEFAULT_FILE = "strapcal-archive.sqlite"
BUSY_TIMEOUT_S = 60.0  # how long a writer waits for another writer's transaction
_PG_LOCK = 0x5354_5243  # advisory lock id serialising schema upgrades ("STRC")
WRITE_LOCK = 0x5354_5244  # advisory lock id serialising adds on PostgreSQL


def one_line(exc: object) -> str:
    """A driver's message on one line (the CLI prints errors on one line)."""
    return " ".join(str(exc).split())


def resolve_url(archive: str | os.PathLike[str] | None = None) -> str:
    """The SQLAlchemy URL of the archive: `archive` (a URL or a SQLite file path),
    else $STRAPCAL_ARCHIVE, else ./strapcal-archive.sqlite. A bare `postgresql://`
    gets the psycopg (v3) driver."""
    value = str(archive) if archive else os.environ.get(ENV_VAR) or DEFAULT_FILE
    if "://" not in value:
        return "sqlite:///" + str(Path(value).expanduser().resolve())
    if value.startswith("postgresql://") or value.startswith("postgres://"):
        value = "postgresql+psycopg://" + value.split("://", 1)[1]
    return value


def sqlite_path(url: str) -> Path | None:
    """The database file of a SQLite URL (None: not SQLite or in memory)."""
    parsed = make_url(url)
    if parsed.get_backend_name() != "sqlite" or not parsed.database:
        return None
    if parsed.database == ":memory:":
        return None
    return Path(parsed.database)


def _sqlite_connect(dbapi_connection: Any, _record: Any) -> None:
    # Autocommit at the driver level: the "begin" hook below emits BEGIN itself.
    dbapi_connection.isolation_level = None
    cur = dbapi_connection.cursor()
    cur.execute(f"PRAGMA busy_timeout={int(BUSY_TIMEOUT_S * 1000)}")
    cur.execute("PRAGMA journal_mode=WAL")
    cur.execute("PRAGMA synchronous=FULL")  # a committed add survives a power cut
    cur.execute("PRAGMA foreign_keys=ON")
    cur.close()


def _sqlite_begin(conn: Connection) -> None:
    conn.exec_driver_sql("BEGIN IMMEDIATE")


def make_engine(url: str, create: bool) -> Engine:
    """An engine for `url`; StrapcalError when the archive does not exist and
    `create` is False, or the URL names no usable database driver."""
    path = sqlite_path(url)
    if path is not None:
        if not create and not path.exists():
            raise StrapcalError(str(path), "", "no archive here (add a calibration first)")
        if not path.parent.is_dir():
            raise StrapcalError(str(path), "", "the archive's folder does not exist")
    try:
        if path is not None or url.startswith("sqlite"):
            engine = create_engine(url, connect_args={"timeout": BUSY_TIMEOUT_S})
            event.listen(engine, "connect", _sqlite_connect)
            event.listen(engine, "begin", _sqlite_begin)
        else:
            engine = create_engine(url, pool_pre_ping=True)
    except (ArgumentError, NoSuchModuleError, ImportError) as exc:
        raise StrapcalError(url, "", f"not a usable archive URL: {one_line(exc)}") from None
    return engine


def _alembic_config(conn: Connection) -> Config:
    cfg = Config()
    cfg.set_main_option("script_location", "strapcal.archive:migrations")
    cfg.attributes["connection"] = conn
    return cfg


def upgrade(engine: Engine, label: str) -> None:
    """Bring the schema to the newest migration, in one transaction (a first open
    creates it). `label` names the archive in errors."""
    migrate(engine, label, lambda cfg: command.upgrade(cfg, "head"))


def migrate(engine: Engine, label: str, run: Callable[[Config], None]) -> None:
    """`run` the Alembic command given the archive's config, in one transaction.

    On SQLite the foreign keys are off while migrations run (a migration that
    rebuilds a referenced table would otherwise fail on its drop; the switch works
    only outside a transaction) and every reference is checked before the commit."""
    try:
        with engine.connect() as conn:
            sqlite = conn.dialect.name == "sqlite"
            raw = conn.connection.dbapi_connection
            if sqlite and raw is not None:
                raw.execute("PRAGMA foreign_keys=OFF")  # before BEGIN: no transaction yet
            try:
                with conn.begin():
                    if conn.dialect.name == "postgresql":
                        conn.execute(text("SELECT pg_advisory_xact_lock(:k)"), {"k": _PG_LOCK})
                    run(_alembic_config(conn))
                    if sqlite:
                        _foreign_keys_hold(conn, label)
            finally:
                if sqlite and raw is not None:
                    raw.execute("PRAGMA foreign_keys=ON")
    except DBAPIError as exc:
        raise StrapcalError(label, "", f"cannot open the archive: {one_line(exc.orig)}") from None


def _foreign_keys_hold(conn: Connection, label: str) -> None:
    """Refuse (and so roll back) a migration that left a dangling reference."""
    broken = conn.exec_driver_sql("PRAGMA foreign_key_check").fetchall()
    if broken:
        raise StrapcalError(label, "", f"a schema upgrade broke references: {broken[:3]}")


def head_revision() -> str:
    """The newest migration shipped with this version of strapcal."""
    from alembic.script import ScriptDirectory

    cfg = Config()
    cfg.set_main_option("script_location", "strapcal.archive:migrations")
    head = ScriptDirectory.from_config(cfg).get_current_head()
    assert head is not None
    return head
