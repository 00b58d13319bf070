"""From files to flight code in two artefacts: the routine of a device type
from its service file, and a unit's calibration table from its results file
(checked against the service file's apply structure).

The routine is made from the service file alone (`apply_structure`), so two
calibrations of one device type give byte-identical routines; the table
carries everything unit-specific and names the routine it belongs to by the
device-type hash.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path
from typing import Literal

from strapcal.codegen.routine import RoutineMeta
from strapcal.codegen.table import TableId, TableValues, encode_table, table_values
from strapcal.errors import StrapcalError
from strapcal.model.apply.build import apply_structure
from strapcal.model.apply.structure import ApplyStructure
from strapcal.results import Results
from strapcal.service.loader import load_service_file
from strapcal.version import __version__

Language = Literal["c", "ada"]
Scalar = Literal["double", "float"]
REAL_BYTES = {"double": 8, "float": 4}


def service_structure(service_path: str | os.PathLike[str]) -> tuple[ApplyStructure, RoutineMeta]:
    """The apply structure and routine record of the service file at `service_path`."""
    service = load_service_file(str(service_path))
    meta = RoutineMeta(service.device.id, service.device.type, __version__)
    return apply_structure(service), meta


def _emit_routine(
    structure: ApplyStructure, meta: RoutineMeta, lang: Language, out: Path, scalar: Scalar
) -> list[Path]:
    if lang == "c":
        from strapcal.codegen.c.routine_emit import emit_c_routine

        return emit_c_routine(structure, meta, out, scalar)
    from strapcal.codegen.ada.routine_emit import emit_ada_routine

    return emit_ada_routine(structure, meta, out, scalar)


def generate_routine(
    service_path: str | os.PathLike[str],
    lang: Language,
    out_dir: str | os.PathLike[str],
    scalar: Scalar = "double",
) -> list[Path]:
    """Write the apply routine of the service file's device type in `lang` into
    `out_dir`; returns the paths written. Same service structure → same bytes."""
    structure, meta = service_structure(service_path)
    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
        return _emit_routine(structure, meta, lang, out, scalar)
    except OSError as exc:
        raise StrapcalError(str(out_dir), "", f"cannot write the routine: {exc.strerror}") from exc


def table_id(results: Results, results_sha256: str) -> TableId:
    """Serial, results SHA-256 and the results' date (the data's test date,
    else what the results were dated from)."""
    h = results.header
    dated = h.created_from.startswith("SOURCE_DATE_EPOCH ")
    date = h.test_date or (h.created_from.removeprefix("SOURCE_DATE_EPOCH ") if dated else "")
    return TableId(h.device.serial, results_sha256, date[:32] or "undated")


def _prepare_table(
    results_path: str | os.PathLike[str], service_path: str | os.PathLike[str], scalar: Scalar
) -> tuple[ApplyStructure, RoutineMeta, TableValues, TableId, bytes]:
    """Everything a table needs, checked (nothing is written yet)."""
    from strapcal.codegen.run import read_for_code

    name = str(results_path)
    data, results = read_for_code(results_path)
    structure, meta = service_structure(service_path)
    try:
        values = table_values(structure, results.apply_model, name)
    except StrapcalError as err:
        raise StrapcalError(
            name, err.where, f"{err.reason} (the device type of {service_path})"
        ) from None
    ident = table_id(results, hashlib.sha256(data).hexdigest())
    blob = encode_table(structure, values, ident, REAL_BYTES[scalar], name)
    return structure, meta, values, ident, blob


def generate_table(
    results_path: str | os.PathLike[str],
    service_path: str | os.PathLike[str],
    lang: Language,
    out_dir: str | os.PathLike[str],
    scalar: Scalar = "double",
    *,
    with_routine: bool = False,
) -> list[Path]:
    """Write the calibration table of the unit of `results_path` for the routine
    of `service_path`'s device type: the initializer in `lang` and the blob
    `<prefix>_table.bin` (reals of the routine's `scalar`); with `with_routine`
    the routine first. Everything is checked before anything is written.
    Returns the paths written."""
    structure, meta, values, ident, blob = _prepare_table(results_path, service_path, scalar)
    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
        written = _emit_routine(structure, meta, lang, out, scalar) if with_routine else []
        if lang == "c":
            from strapcal.codegen.c.routine_emit import emit_c_table

            return written + emit_c_table(structure, values, ident, meta, blob, out, scalar)
        from strapcal.codegen.ada.routine_emit import emit_ada_table

        return written + emit_ada_table(structure, values, ident, meta, blob, out, scalar)
    except OSError as exc:
        raise StrapcalError(str(out_dir), "", f"cannot write the table: {exc.strerror}") from exc
