"""Same PDF, key, field and signing time → the same signed bytes.

pyHanko draws three things from outside its inputs when it signs: the second part
of the trailer /ID (os.urandom), the names of the stamp's resources
(uuid.uuid4) and the revision's /ModDate and XMP ModifyDate (the local clock, not
the signing clock). Here the ID and the names come from a SHA-256 of the input
PDF, the field and the signing time (unique per revision, as the PDF spec wants
of /ID), and the modification date is the signing time. RSA PKCS#1 v1.5, the
signature scheme of the keys strapcal makes, is itself deterministic.
"""

from __future__ import annotations

import contextlib
import dataclasses
import datetime as dt
import hashlib
import uuid
from collections.abc import Iterator
from types import ModuleType
from typing import Any

import pyhanko.pdf_utils.content
import pyhanko.pdf_utils.images
import pyhanko.stamp.base
from pyhanko.pdf_utils import generic
from pyhanko.pdf_utils.incremental_writer import IncrementalPdfFileWriter
from pyhanko.pdf_utils.metadata.model import DocumentMetadata

# The pyHanko modules that name resources with uuid.uuid4().
_UUID_USERS: tuple[ModuleType, ...] = (
    pyhanko.pdf_utils.content,
    pyhanko.pdf_utils.images,
    pyhanko.stamp.base,
)


def signing_seed(pdf: bytes, field_name: str, when: dt.datetime) -> bytes:
    """The seed of one signature's derived ID and names: SHA-256 of what it signs."""
    h = hashlib.sha256(pdf)
    h.update(field_name.encode("utf-8") + b"\0" + when.isoformat().encode("ascii"))
    return h.digest()


class _SeededUUID:
    """Stands in for the `uuid` module: uuid4() from a seeded counter, the rest as is."""

    def __init__(self, seed: bytes) -> None:
        self._seed, self._count = seed, 0

    def uuid4(self) -> uuid.UUID:
        self._count += 1
        digest = hashlib.sha256(self._seed + self._count.to_bytes(8, "big")).digest()
        return uuid.UUID(bytes=digest[:16], version=4)

    def __getattr__(self, name: str) -> Any:
        return getattr(uuid, name)


@dataclasses.dataclass
class _PinnedMeta(DocumentMetadata):
    """Document metadata whose "now" is the signing time (pyHanko sets "now" itself)."""

    pinned: dt.datetime | None = None

    def __setattr__(self, name: str, value: Any) -> None:
        if name == "last_modified" and value == "now" and self.pinned is not None:
            value = self.pinned
        object.__setattr__(self, name, value)


def deterministic_writer(data: Any, seed: bytes, when: dt.datetime) -> IncrementalPdfFileWriter:
    """An incremental writer over the PDF stream `data` with the derived /ID and the
    signing time as its modification date."""

    class _Writer(IncrementalPdfFileWriter):
        @classmethod
        def _handle_id(cls, prev: Any) -> generic.ArrayObject:
            ids = super()._handle_id(prev)
            derived = hashlib.sha256(b"id" + seed).digest()
            if "/ID" not in prev.trailer:
                ids[0] = generic.ByteStringObject(derived[16:])
            ids[1] = generic.ByteStringObject(derived[:16])
            return ids

    writer = _Writer(data)
    fields = {f.name: getattr(writer._meta, f.name) for f in dataclasses.fields(DocumentMetadata)}
    writer._meta = _PinnedMeta(**fields, pinned=when)
    return writer


@contextlib.contextmanager
def seeded_names(seed: bytes) -> Iterator[None]:
    """Within the block, pyHanko's resource names come from `seed` (restored after)."""
    shim = _SeededUUID(seed)
    saved = [(m, getattr(m, "uuid")) for m in _UUID_USERS]  # noqa: B009 - module attribute
    try:
        for m in _UUID_USERS:
            setattr(m, "uuid", shim)  # noqa: B010 - replaced for the block only
        yield
    finally:
        for m, original in saved:
            setattr(m, "uuid", original)  # noqa: B010
