"""C99 flight code in two artefacts: the device type's routine
(`<prefix>_routine.h/.c`) and one unit's table (`<prefix>_table.h/.c`, the
initializer, next to the blob `<prefix>_table.bin`)."""

from __future__ import annotations

import textwrap
from pathlib import Path

import numpy as np
from strapcal.atomic import write_bytes
from strapcal.codegen.c.deviations import DEVIATIONS
from strapcal.codegen.layout import wrapped
from strapcal.codegen.literals import c_real
from strapcal.codegen.names import c_comment_text
from strapcal.codegen.routine import (
    RoutineMeta,
    field_count,
    routine_preamble,
    routine_prefix,
    routine_shape,
    structural_model,
)
from strapcal.codegen.rows_cache import printed_rows_cached
from strapcal.codegen.table import (
    FORMAT_VERSION,
    TableId,
    TableValues,
    header_texts,
    real_fields,
)
from strapcal.codegen.templates import render
from strapcal.model.apply.structure import ApplyStructure, type_hash

REAL_BYTES = {"double": 8, "float": 4}


def routine_context(structure: ApplyStructure, meta: RoutineMeta, scalar: str) -> dict:
    """Everything the C routine templates read."""

    def lit(v: float) -> str:
        return c_real(v, scalar)

    name = routine_prefix(meta) + "_routine"
    ctx = routine_shape(structure, REAL_BYTES[scalar])
    fields = []
    for f in ctx["fields_raw"]:  # type: ignore[attr-defined]
        first = f"&table->{f.name}" + "[0]" * len(f.shape)
        fields.append(
            {
                "name": f.name,
                "shape": f.shape,
                "what": f.what,
                "first": first,
                "first_mut": first,
                "count": field_count(f),
            }
        )
    ctx.update(
        {
            "name": name,
            "NAME": name.upper(),
            "P": name.upper() + "_",
            "f": "f" if scalar == "float" else "",
            "real": scalar,
            "bits": "uint32_t" if scalar == "float" else "uint64_t",
            "zero": lit(0.0),
            "sqrt": "sqrt" + ("f" if scalar == "float" else ""),
            "channels": [c_comment_text(c) for c in structure.channels],
            "masks": [f"0x{m:X}" for m in structure.masks],
            "full_mask": f"0x{(1 << len(structure.channels)) - 1:X}u",
            "type_hash": [f"0x{b:02X}u" for b in ctx["type_hash_bytes"]],  # type: ignore[attr-defined]
            "output_range": [lit(v) for v in structure.output_range],
            "aux_range": [lit(v) for v in structure.auxiliary_range],
            "guard_box": [lit(v) for v in ctx["guard_values"]],  # type: ignore[attr-defined]
            "pivot_min": lit(ctx["pivot_min_value"]),  # type: ignore[arg-type]
            "rounding": lit(ctx["rounding_value"]),  # type: ignore[arg-type]
            "fields": fields,
            "routine": True,  # tables read through the table pointer
            "deviations": [(r, w, textwrap.wrap(why, 88)) for r, w, why in DEVIATIONS],
        }
    )
    if ctx["gauss_newton"]:
        ctx.update(printed_rows_cached(structural_model(structure), "c", scalar))
    return ctx


def emit_c_routine(
    structure: ApplyStructure, meta: RoutineMeta, out_dir: Path, scalar: str = "double"
) -> list[Path]:
    """Write `<prefix>_routine.h` and `.c` into `out_dir`; returns their paths."""
    ctx = routine_context(structure, meta, scalar)
    written = []
    for template, suffix in (("c/routine.h.j2", ".h"), ("c/routine.c.j2", ".c")):
        preamble = [c_comment_text(x) for x in routine_preamble(meta, structure, template)]
        path = out_dir / f"{ctx['name']}{suffix}"
        write_bytes(path, render(template, preamble=preamble, **ctx).encode("utf-8"))
        written.append(path)
    return written


def _byte_block(data: bytes, comment: str) -> list[str]:
    """A byte array's initializer, twelve bytes a line, under its comment."""
    out = [f"    {{ /* {comment} */"]
    for k in range(0, len(data), 12):
        chunk = ", ".join(f"0x{b:02X}u" for b in data[k : k + 12])
        out.append(f"        {chunk}{',' if k + 12 < len(data) else ''}")
    return out + ["    },"]


def _nested(values: np.ndarray, lit, comments: list[list[str]], indent: int) -> list[str]:
    """Initializer lines of a 1-D..3-D array, innermost rows on one line each,
    `comments[d][i]` naming index i of dimension d (the innermost entries get
    one comment each when the array is 1-D)."""
    pad = " " * indent
    if values.ndim == 1:
        return [
            f"{pad}{lit(v)}{',' if i < len(values) - 1 else ''} /* {comments[0][i]} */"
            for i, v in enumerate(values)
        ]
    if values.ndim == 2 and len(comments) > 2:  # per-entry comments ("G1: a_x")
        out = []
        for i, row in enumerate(values):
            out.append(pad + "{")
            for j, v in enumerate(row):
                sep = "," if j < len(row) - 1 else ""
                out.append(f"{pad}    {lit(v)}{sep} /* {comments[0][i]}: {comments[2][j]} */")
            out.append(pad + "}" + ("," if i < len(values) - 1 else ""))
        return out
    if values.ndim == 2:
        out = []
        for i, row in enumerate(values):
            line = "{ " + ", ".join(lit(v) for v in row) + " }"
            line += ("," if i < len(values) - 1 else "") + f" /* {comments[0][i]} */"
            out.append(pad + wrapped(line, indent))
        return out
    out = []
    for i, block in enumerate(values):
        out.append(f"{pad}{{ /* {comments[0][i]} */")
        out += _nested(block, lit, comments[1:], indent + 4)
        out.append(pad + "}" + ("," if i < len(values) - 1 else ""))
    return out


def table_initializer(
    structure: ApplyStructure, values: TableValues, ident: TableId, crc: int, scalar: str
) -> list[str]:
    """The body lines of the table's C initializer, every entry commented."""

    def lit(v: float) -> str:
        return c_real(float(v), scalar)

    digest, serial, date = header_texts(ident, "results")
    s = structure
    ch = [c_comment_text(c) for c in s.channels]
    masks = [f"mask 0x{m:X}" for m in s.masks]
    names = {
        "PINV": [masks, list(s.unknowns)],
        "CHI2_MAX": [masks],
        "ISOLATION": [masks],
        "SIGMA2": [ch],
        "READING_LIMIT": [ch],
        "K1": [[f"{c}: 1" for c in ch]],
        "KAUX": [ch, [], list(s.auxiliary)],
        "KLIN": [ch, [], list(s.unknowns)],
        "SCALE": [list(s.unknowns)],
        "KROW": [[f"{c_comment_text(c)}: {f}" for c, f in values.krow_names]],
    }
    text = c_comment_text
    out = [
        '    0x42544353u, /* magic "SCTB" */',
        f"    {FORMAT_VERSION}u, /* format version */",
        f"    {REAL_BYTES[scalar]}u, /* bytes per real */",
    ]
    out += _byte_block(type_hash(s), "device-type hash")
    out += _byte_block(digest, "results file sha256")
    out += _byte_block(serial, f"serial: {text(ident.serial)}")
    out += _byte_block(date, f"date: {text(ident.date)}")
    out += [
        f"    0x{values.nonlinear:X}u, /* nonlinear rows */",
        wrapped(
            "    { " + ", ".join(f"{u}u" for u in values.usable) + " }, /* usable per mask */", 4
        ),
    ]
    for f in real_fields(s):
        v = np.asarray(values.reals[f.name], dtype=float)
        out.append(f"    /* {f.name}: {f.what} */")
        if v.ndim == 0:
            out.append(f"    {lit(float(v))},")
            continue
        out.append("    {")
        out += _nested(v, lit, names[f.name], 8)
        out.append("    },")
    out.append(f"    0x{crc:08X}u /* CRC-32C */")
    return out


def emit_c_table(
    structure: ApplyStructure,
    values: TableValues,
    ident: TableId,
    routine: RoutineMeta,
    blob: bytes,
    out_dir: Path,
    scalar: str = "double",
) -> list[Path]:
    """Write `<prefix>_table.h`, `<prefix>_table.c` (the initializer of
    `<prefix>_unit_table`) and `<prefix>_table.bin` (the blob); returns their paths."""
    prefix = routine_prefix(routine)
    crc = int.from_bytes(blob[-4:], "little")
    lines = table_initializer(structure, values, ident, crc, scalar)
    ctx = {
        "name": prefix + "_routine",
        "table": prefix + "_unit_table",
        "TABLE": (prefix + "_table_h").upper(),
        "lines": lines,
        "serial": c_comment_text(ident.serial),
        "results_sha256": ident.results_sha256,
    }
    written = []
    for template, suffix in (("c/table.h.j2", ".h"), ("c/table.c.j2", ".c")):
        preamble = [
            c_comment_text(x)
            for x in (
                f"generated by strapcal from {template} -- do not edit",
                f"calibration table of unit {ident.serial} ({routine.device_type})",
                f"results file sha256: {ident.results_sha256}",
                f"strapcal version: {routine.tool_version}",
            )
        ]
        path = out_dir / f"{prefix}_table{suffix}"
        write_bytes(path, render(template, preamble=preamble, **ctx).encode("utf-8"))
        written.append(path)
    path = out_dir / f"{prefix}_table.bin"
    write_bytes(path, blob)
    return written + [path]


def emit_c_routine_test_main(
    structure: ApplyStructure,
    meta: RoutineMeta,
    out_dir: Path,
    scalar: str = "double",
    tolerance: float = 1e-12,
) -> Path:
    """Write `<prefix>_routine_test.c`: a main that loads a table blob (argv[2])
    and checks the routine against a vector file (argv[1]); with argv[3]
    "expect-bad" it checks instead that the blob is refused (BAD_TABLE)."""
    ctx = routine_context(structure, meta, scalar)
    template = "c/test_main.c.j2"
    preamble = [c_comment_text(x) for x in routine_preamble(meta, structure, template)]
    path = out_dir / f"{ctx['name']}_test.c"
    text = render(template, preamble=preamble, tolerance=repr(tolerance), **ctx)
    write_bytes(path, text.encode("utf-8"))
    return path
