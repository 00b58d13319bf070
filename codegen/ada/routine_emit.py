"""Ada 2012 flight code in two artefacts: the device type's routine
(`<prefix>_routine.ads/.adb`) and one unit's table as an aggregate
(`<prefix>_table.ads`), next to the blob `<prefix>_table.bin`."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from strapcal.atomic import write_bytes
from strapcal.codegen.ada.emit import _aggregate
from strapcal.codegen.layout import wrapped
from strapcal.codegen.literals import ada_real
from strapcal.codegen.names import ada_comment_text, ada_name
from strapcal.codegen.routine import (
    RoutineMeta,
    routine_preamble,
    routine_prefix,
    routine_shape,
    structural_model,
)
from strapcal.codegen.rows_cache import printed_rows_cached
from strapcal.codegen.table import TableId, TableValues, header_texts, real_fields
from strapcal.codegen.templates import render
from strapcal.model.apply.structure import ApplyStructure, type_hash

REAL_BYTES = {"double": 8, "float": 4}
# Field → (Ada component name, its type); index variables I1.. per dimension.
ADA_FIELDS = {
    "PINV": ("Pinv", "Pinv_Tables"),
    "CHI2_MAX": ("Chi2_Max", "Mask_Vector"),
    "ISOLATION": ("Isolation", "Isolation_Matrix"),
    "SIGMA2": ("Sigma2", "Reading_Vector"),
    "READING_LIMIT": ("Reading_Limit", "Reading_Vector"),
    "K1": ("K1", "Reading_Vector"),
    "KAUX": ("K_Aux", "Auxiliary_Matrix"),
    "KLIN": ("K_Lin", "Linear_Matrix"),
    "SCALE": ("Scale", "Physical_Vector"),
    "STEP_TOLERANCE": ("Step_Tolerance", "Real"),
    "KROW": ("Krow", "Krow_Vector"),
}


def _field(name: str, shape: tuple[int, ...], what: str) -> dict[str, object]:
    ada, typ = ADA_FIELDS[name]
    idx = [f"I{k + 1}" for k in range(len(shape))]
    if name == "PINV":
        access = f"Table.{ada} ({idx[0]}) ({idx[1]}, {idx[2]})"
        zero = "(others => (others => (others => 0.0)))"
    elif len(shape) == 2:
        access = f"Table.{ada} ({idx[0]}, {idx[1]})"
        zero = "(others => (others => 0.0))"
    elif len(shape) == 1:
        access = f"Table.{ada} ({idx[0]})"
        zero = "(others => 0.0)"
    else:
        access, zero = f"Table.{ada}", "0.0"
    loops = [f"for {i} in 1 .. {n} loop" for i, n in zip(idx, shape)]
    return {
        "ada": ada,
        "ada_type": typ,
        "what": what,
        "access": access,
        "zero": zero,
        "loops": loops,
    }


def routine_context(structure: ApplyStructure, meta: RoutineMeta, scalar: str) -> dict:
    """Everything the Ada routine templates read."""

    def lit(v: float) -> str:
        return ada_real(v, scalar)

    ctx = routine_shape(structure, REAL_BYTES[scalar])
    unit = routine_prefix(meta) + "_routine"
    C = len(structure.channels)
    index: list[int] = list(ctx["table_of_mask"])  # type: ignore[call-overload]
    ctx.update(
        {
            "file": unit,
            "package": ada_name(unit),
            "real_type": "Float" if scalar == "float" else "Long_Float",
            "zero": lit(0.0),
            "bits": "Unsigned_32" if scalar == "float" else "Unsigned_64",
            "exponent_mask": "16#7F80_0000#" if scalar == "float" else "16#7FF0_0000_0000_0000#",
            "channels": [ada_comment_text(c) for c in structure.channels],
            "type_hash": ", ".join(
                f"{k + 1} => 16#{b:02X}#" for k, b in enumerate(type_hash(structure))
            ),
            "table_of_mask": ", ".join(f"{m} => {i + 1}" for m, i in enumerate(index) if i >= 0)
            + ", others => 0",
            "bits_aggregate": _aggregate([str(1 << c) for c in range(C)]),
            "output_range": [lit(v) for v in structure.output_range],
            "aux_range": [lit(v) for v in structure.auxiliary_range],
            "guard_box": _aggregate([lit(v) for v in ctx["guard_values"]]),  # type: ignore[attr-defined]
            "pivot_min": lit(ctx["pivot_min_value"]),  # type: ignore[arg-type]
            "rounding": lit(ctx["rounding_value"]),  # type: ignore[arg-type]
            "fields": [_field(f.name, f.shape, f.what) for f in real_fields(structure)],
            "routine": True,  # tables read from the Table parameter
        }
    )
    if ctx["gauss_newton"]:
        ctx.update(printed_rows_cached(structural_model(structure), "ada", scalar))
    return ctx


def emit_ada_routine(
    structure: ApplyStructure, meta: RoutineMeta, out_dir: Path, scalar: str = "double"
) -> list[Path]:
    """Write `<prefix>_routine.ads` and `.adb` into `out_dir`; returns their paths."""
    ctx = routine_context(structure, meta, scalar)
    written = []
    for ext in ("ads", "adb"):
        template = f"ada/routine.{ext}.j2"
        preamble = [ada_comment_text(x) for x in routine_preamble(meta, structure, template)]
        path = out_dir / f"{ctx['file']}.{ext}"
        write_bytes(path, render(template, preamble=preamble, **ctx).encode("utf-8"))
        written.append(path)
    return written


def _bytes_aggregate(data: bytes) -> str:
    return "(" + ", ".join(f"{k + 1} => 16#{b:02X}#" for k, b in enumerate(data)) + ")"


def _array_lines(v: np.ndarray, lit, names: list[list[str]], indent: int) -> list[str]:
    """A named aggregate of a 1-D or 2-D array, one entry a line with its comment."""
    pad = " " * indent
    out = []
    if v.ndim == 1:
        for i, x in enumerate(v):
            open_ = "(" if i == 0 else " "
            close = ")" if i == len(v) - 1 else ","
            out.append(f"{pad}{open_}{i + 1} => {lit(x)}{close}  --  {names[-1][i]}")
        return out
    for i, row in enumerate(v):
        for j, x in enumerate(row):
            head = ("(" if i == 0 else " ") + f"{i + 1} => (" if j == 0 else "      "
            tail = (")" + (")" if i == len(v) - 1 else ",")) if j == len(row) - 1 else ","
            out.append(f"{pad}{head}{j + 1} => {lit(x)}{tail}  --  {names[0][i]}: {names[1][j]}")
    return out


def table_aggregate(
    structure: ApplyStructure, values: TableValues, ident: TableId, crc: int, scalar: str
) -> list[str]:
    """The lines of the Unit_Table aggregate, every entry commented."""

    def lit(v: float) -> str:
        return ada_real(float(v), scalar)

    digest, serial, date = header_texts(ident, "results")
    s = structure
    ch = [ada_comment_text(c) for c in s.channels]
    masks = [f"mask 16#{m:X}#" for m in s.masks]
    names = {
        "CHI2_MAX": [masks],
        "ISOLATION": [masks, ch],
        "SIGMA2": [ch],
        "READING_LIMIT": [ch],
        "K1": [[f"{c}: 1" for c in ch]],
        "KAUX": [ch, list(s.auxiliary)],
        "KLIN": [ch, list(s.unknowns)],
        "SCALE": [list(s.unknowns)],
        "KROW": [[f"{ada_comment_text(c)}: {f}" for c, f in values.krow_names]],
    }
    text = ada_comment_text
    out = [
        "     (Magic          => Table_Magic,",
        "      Version        => Table_Version,",
        "      Real_Bytes     => Table_Real_Bytes,",
        "      --  device-type hash",
        wrapped(f"      Type_Hash      => {_bytes_aggregate(type_hash(s))},", 6, 2),
        "      --  results file sha256",
        wrapped(f"      Results_Sha256 => {_bytes_aggregate(digest)},", 6, 2),
        f"      --  serial: {text(ident.serial)}",
        wrapped(f"      Serial         => {_bytes_aggregate(serial)},", 6, 2),
        f"      --  date: {text(ident.date)}",
        wrapped(f"      Date           => {_bytes_aggregate(date)},", 6, 2),
        f"      Nonlinear_Rows => {values.nonlinear},",
        "      Usable         => "
        + _aggregate([str(u) for u in values.usable])
        + ",  --  per mask of the type",
    ]
    for f in real_fields(s):
        ada = ADA_FIELDS[f.name][0]
        v = np.asarray(values.reals[f.name], dtype=float)
        out.append(f"      --  {f.name}: {f.what}")
        if v.ndim == 0:
            out.append(f"      {ada:14} => {lit(float(v))},")
            continue
        out.append(f"      {ada:14} =>")
        if f.name == "PINV":
            for t, block in enumerate(v):
                out.append(f"        {'(' if t == 0 else ' '}{t + 1} =>  --  {masks[t]}")
                lines = _array_lines(block, lit, [list(s.unknowns), ch], 10)
                lines[-1] = lines[-1].replace(
                    ")  --", ")" + (")" if t == len(v) - 1 else ",") + "  --", 1
                )
                out += lines
        else:
            out += _array_lines(v, lit, names[f.name], 8)
        out[-1] = out[-1].replace("  --", ",  --", 1) if "  --" in out[-1] else out[-1] + ","
    out.append(f"      Crc32c         => 16#{crc:08X}#);")
    return out


def emit_ada_table(
    structure: ApplyStructure,
    values: TableValues,
    ident: TableId,
    routine: RoutineMeta,
    blob: bytes,
    out_dir: Path,
    scalar: str = "double",
) -> list[Path]:
    """Write `<prefix>_table.ads` (package `<Prefix>_Table`, constant
    `Unit_Table`) and `<prefix>_table.bin`; returns their paths."""
    prefix = routine_prefix(routine)
    crc = int.from_bytes(blob[-4:], "little")
    template = "ada/table.ads.j2"
    preamble = [
        ada_comment_text(x)
        for x in (
            f"generated by strapcal from {template} -- do not edit",
            f"calibration table of unit {ident.serial} ({routine.device_type})",
            f"results file sha256: {ident.results_sha256}",
            f"strapcal version: {routine.tool_version}",
        )
    ]
    ctx = {
        "routine": ada_name(prefix + "_routine"),
        "package": ada_name(prefix + "_table"),
        "lines": table_aggregate(structure, values, ident, crc, scalar),
    }
    path = out_dir / f"{prefix}_table.ads"
    write_bytes(path, render(template, preamble=preamble, **ctx).encode("utf-8"))
    bin_path = out_dir / f"{prefix}_table.bin"
    write_bytes(bin_path, blob)
    return [path, bin_path]


def emit_ada_routine_test_main(
    structure: ApplyStructure,
    meta: RoutineMeta,
    out_dir: Path,
    scalar: str = "double",
    tolerance: float = 1e-12,
) -> Path:
    """Write the procedure `<Package>_Test`: loads a table blob (second
    argument) and checks Apply against a vector file (first); with a third
    argument "expect-bad" it checks instead that the blob is refused."""
    ctx = routine_context(structure, meta, scalar)
    template = "ada/test_main.adb.j2"
    preamble = [ada_comment_text(x) for x in routine_preamble(meta, structure, template)]
    path = out_dir / f"{ctx['file']}_test.adb"
    text = render(template, preamble=preamble, tolerance=ada_real(tolerance), **ctx)
    write_bytes(path, text.encode("utf-8"))
    return path
