"""The memory bank's database: engine set-up, checks and migration on open, the key/value store with the
revision counter, and the change log the search index follows.

A SQLite file that exists but is empty, is not a SQLite database or fails ``PRAGMA quick_check`` is refused
with :class:`BankFileError` instead of being treated as a new bank: the samples it held must not silently
disappear behind a fresh schema. The file is found from the URL as SQLAlchemy reads it, whatever the driver
spelling (``sqlite:///``, ``sqlite+pysqlite:///``, ...), so no spelling skips the check. Opened without
``upgrade`` (``leapad db check``), the database is read-only: a check never writes, not even to a missing file.
"""

from __future__ import annotations

import sqlite3
import uuid
from collections.abc import Callable, Iterable, Iterator
from contextlib import contextmanager
from pathlib import Path
from urllib.parse import quote

from sqlalchemy import Engine, create_engine, event, func, make_url, select, text
from sqlalchemy.dialects.postgresql import Insert as PgInsert
from sqlalchemy.dialects.postgresql import insert as pg_insert
from sqlalchemy.dialects.sqlite import Insert as SqliteInsert
from sqlalchemy.dialects.sqlite import insert as sqlite_insert
from sqlalchemy.engine.interfaces import DBAPIConnection
from sqlalchemy.exc import ArgumentError, DatabaseError
from sqlalchemy.orm import Session, sessionmaker
from sqlalchemy.pool import ConnectionPoolEntry

from leapad_service.errors import BankError
from leapad_service.memory.migrate import upgrade_database
from leapad_service.memory.models import BankMeta, ChangeRow


class BankFileError(BankError, RuntimeError):
    """The bank's database file exists but is empty, not SQLite, or damaged; the message says what to do."""


def sqlite_path(url: str) -> Path | None:
    """The file of a file-backed SQLite URL, any driver spelling (None for other databases and in-memory SQLite)."""
    try:
        parsed = make_url(url)
    except ArgumentError:
        return None
    database = parsed.database or ""
    if parsed.get_backend_name() != "sqlite" or not database or ":memory:" in database or "mode=memory" in database:
        return None
    if database.startswith("file:"):  # a SQLite URI (?uri=true): its path, without the URI's own options
        database = database.removeprefix("file:").split("?", 1)[0]
    return Path(database)


def absolute_url(url: str) -> str:
    """``url`` with a relative SQLite file made absolute (other URLs unchanged), for a process elsewhere."""
    path = sqlite_path(url)
    if path is None or path.is_absolute() or make_url(url).database != str(path):
        return url
    return make_url(url).set(database=str(path.absolute())).render_as_string(hide_password=False)


def check_sqlite_file(path: Path) -> None:
    """Refuse an existing file that is empty or not a SQLite database (a missing file is a new bank)."""
    if not path.exists():
        return
    size = path.stat().st_size
    advice = "restore it from a backup, or move it away to start an empty bank"
    if size == 0:
        raise BankFileError(f"memory bank {path} is an empty file (0 bytes), not a bank: {advice}")
    # Read the header through SQLite, never with open()/close(): closing any descriptor of the file drops every
    # POSIX lock this process holds on it, so a bank already open here would lose its shared lock, and another
    # process closing its last connection would then take itself for the last user and delete the WAL index
    # under us (seen as "disk I/O error" when reflection jobs opened the bank the workers were reading).
    # SQLite keeps a descriptor open while its other connections hold locks on the same file.
    try:
        con = sqlite3.connect(f"file:{quote(str(path))}?mode=rw", uri=True)
    except sqlite3.Error as exc:
        raise BankFileError(f"memory bank {path} cannot be opened: {exc}") from exc
    try:
        con.execute("PRAGMA schema_version").fetchone()
    except sqlite3.DatabaseError as exc:
        if "not a database" in str(exc):
            raise BankFileError(f"memory bank {path} is not a SQLite database ({size} bytes): {advice}") from exc
        raise BankFileError(f"memory bank {path} cannot be read: {exc}: restore it from a backup "
                            "(`leapad db check` tells what is wrong)") from exc
    finally:
        con.close()


def _sqlite_pragmas(engine: Engine) -> None:
    # WAL: readers never block the writer and vice versa
    @event.listens_for(engine, "connect")
    def _on_connect(dbapi_conn: DBAPIConnection, _record: ConnectionPoolEntry) -> None:
        cur = dbapi_conn.cursor()
        cur.execute("PRAGMA journal_mode=WAL")
        cur.execute("PRAGMA busy_timeout=30000")
        cur.execute("PRAGMA synchronous=NORMAL")
        cur.close()


def _read_only_engine(path: Path) -> Engine:
    # mode=ro: SQLite itself refuses every write, so checking a bank can never change it
    uri = f"file:{quote(str(path.absolute()))}?mode=ro"
    return create_engine("sqlite://", creator=lambda: sqlite3.connect(uri, uri=True, check_same_thread=False))


class BankDatabase:
    """The engine and sessions of one bank, its key/value facts and its change log."""

    def __init__(self, url: str, *, upgrade: bool = True, check: bool = True) -> None:
        self.url = url
        self.file = sqlite_path(url)
        if self.file is not None:
            if check:
                check_sqlite_file(self.file)
            if upgrade:
                self.file.parent.mkdir(parents=True, exist_ok=True)
            elif not self.file.is_file():
                raise BankFileError(f"no memory bank at {self.file}: nothing to check (opening the bank creates it)")
        if self.file is not None and not upgrade:
            self.engine = _read_only_engine(self.file)
        else:
            self.engine = create_engine(url)
            if self.engine.dialect.name == "sqlite":
                _sqlite_pragmas(self.engine)
        self._sessions = sessionmaker(self.engine, expire_on_commit=False)
        try:
            if check and self.engine.dialect.name == "sqlite":
                problems = self.quick_check()
                if problems:
                    raise BankFileError(f"memory bank {self.file or url} failed SQLite's quick_check: "
                                        f"{'; '.join(problems[:5])} (run `leapad db check`; restore a backup)")
            if upgrade:
                upgrade_database(self.engine)
        except DatabaseError as exc:
            self.engine.dispose()
            raise BankFileError(f"memory bank {self.file or url} cannot be read: {exc.orig}: restore it from a "
                                "backup (`leapad db check` tells what is wrong)") from exc

    @contextmanager
    def session(self) -> Iterator[Session]:
        """A session in one transaction: committed when the block ends, rolled back on an exception."""
        with self._sessions.begin() as s:
            yield s

    def quick_check(self) -> list[str]:
        """SQLite's ``PRAGMA quick_check``: the problems found (empty when the file is sound)."""
        with self.engine.connect() as conn:
            rows = [r[0] for r in conn.execute(text("PRAGMA quick_check"))]
        return [] if rows == ["ok"] else rows

    def dispose(self) -> None:
        """Release the connections."""
        self.engine.dispose()

    # --- key/value -------------------------------------------------------------------------------------------
    @staticmethod
    def meta(session: Session, key: str) -> str | None:
        """A stored fact, None if never set."""
        row = session.get(BankMeta, key)
        return None if row is None else row.value

    @staticmethod
    def set_meta(session: Session, key: str, value: str) -> None:
        """Store a fact (an upsert: two processes writing a bank's first fact at once must not collide)."""
        dialect = session.get_bind().dialect.name
        # two Insert constructs, each with its own on_conflict_do_update
        inserts: dict[str, Callable[[type[BankMeta]], SqliteInsert | PgInsert]] = {"sqlite": sqlite_insert,
                                                                                  "postgresql": pg_insert}
        insert = inserts.get(dialect)
        if insert is None:
            row = session.get(BankMeta, key)
            if row is None:
                session.add(BankMeta(key=key, value=value))
            else:
                row.value = value
            return
        stmt = insert(BankMeta).values(key=key, value=value)
        session.execute(stmt.on_conflict_do_update(index_elements=[BankMeta.key], set_={"value": value}))
        for obj in [o for o in session.identity_map.values() if isinstance(o, BankMeta)]:
            session.expire(obj)  # loaded earlier in this session: stale now

    def bank_id(self) -> str:
        """A random id given to the bank once, so an index file made for another database is never reused."""
        with self.session() as s:
            value = self.meta(s, "bank_id")
            if value is None:
                value = uuid.uuid4().hex
                self.set_meta(s, "bank_id", value)
            return value

    def revision(self) -> int:
        """The database's write counter, bumped by every write."""
        with self.session() as s:
            return int(self.meta(s, "revision") or 0)

    def head(self) -> int:
        """The last entry of the change log (0 for a bank never written)."""
        with self.session() as s:
            return int(s.scalar(select(func.max(ChangeRow.seq))) or 0)

    # --- change log ------------------------------------------------------------------------------------------
    def log(self, session: Session, sample_ids: Iterable[int | None], op: str) -> int:
        """Bump the revision and append change-log entries in the writer's transaction (``None``: every sample
        changed); returns the new revision.

        The revision row is updated and flushed first: on PostgreSQL its row lock orders concurrent writers, so
        log entries are numbered in commit order and a reader never skips one that commits late.
        """
        revision = int(self.meta(session, "revision") or 0) + 1
        self.set_meta(session, "revision", str(revision))
        session.flush()
        session.add_all([ChangeRow(sample_id=i, op=op) for i in sample_ids])
        return revision

    def changes_since(self, seq: int) -> list[tuple[int, int | None]]:
        """(seq, sample id) of every change after ``seq``, in order."""
        with self.session() as s:
            return [(r.seq, r.sample_id) for r in
                    s.execute(select(ChangeRow.seq, ChangeRow.sample_id).where(ChangeRow.seq > seq)
                              .order_by(ChangeRow.seq))]
