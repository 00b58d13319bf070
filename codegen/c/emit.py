"""C99 apply sources: `<prefix>_apply.h` and `<prefix>_apply.c`."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from strapcal.atomic import write_bytes
from strapcal.codegen import (
    CodeMeta,
    Tables,
    preamble_lines,
    prefix,
    rounding,
    shape_context,
    tables,
)
from strapcal.codegen.c.config import CConfig
from strapcal.codegen.literals import c_real
from strapcal.codegen.names import c_comment_text
from strapcal.codegen.rows_cache import printed_rows_cached
from strapcal.codegen.templates import render
from strapcal.model.apply.limits import GUARD, ROUNDING_ULPS
from strapcal.model.apply.spec import ApplyModel


def _numbers(t: Tables, lit: Callable[[float], str], scalar: str) -> dict[str, object]:
    return {
        "K_lin": [[lit(v) for v in row] for row in t.K_lin],
        "reading_limit": [lit(v) for v in t.reading_limit],
        "sigma2": [lit(v) for v in t.sigma2],
        "chi2": [lit(v) for v in t.chi2],
        "isolation": [[lit(v) for v in row] for row in t.isolation],
        "output_range": [lit(v) for v in t.output_range],
        "aux_range": [lit(v) for v in t.aux_range],
        "guard_box": [lit(v) for v in t.guard_box],
        "step_tolerance": lit(t.step_tolerance),
        "pivot_min": lit(t.pivot_min),
        "rounding": lit(rounding(scalar)),
        "rounding_ulps": f"{ROUNDING_ULPS:g}",
        "guard": f"{GUARD:g}",
        "pinv": [[[lit(v) for v in row] for row in table] for table in t.pinv],
        "table_of_mask": list(t.table_of_mask),
        "K1": [lit(v) for v in t.K1],
        "K_aux": [[lit(v) for v in row] for row in t.K_aux],
        "scales": [lit(v) for v in t.scales],
        "nonlinear": f"0x{t.nonlinear:X}u",
        "full_mask": f"0x{(1 << len(t.K1)) - 1:X}u",
    }


def context(model: ApplyModel, meta: CodeMeta, config: CConfig) -> dict[str, object]:
    """Everything the C templates read."""

    def lit(v: float) -> str:
        return c_real(v, config.scalar)

    t = tables(model)
    name = prefix(meta) + "_apply"
    ctx = shape_context(model, t)
    ctx.update(
        {
            "name": name,
            "NAME": name.upper(),
            "P": name.upper() + "_",
            "f": config.math_suffix,
            "real": config.scalar,
            "zero": lit(0.0),
            "sqrt": "sqrt" + config.math_suffix,
            "channels": [c_comment_text(c) for c in model.channels],
            "masks": [f"0x{m:X}" for m in t.masks],
            "routine": False,  # the baked form: tables as static arrays
        }
    )
    # CPrinter.literal's text, without the printer: SymPy loads only for nonlinear rows
    ctx.update(_numbers(t, lambda v: c_real(v, config.scalar), config.scalar))
    if ctx["gauss_newton"]:  # SymPy only for nonlinear rows not printed before
        ctx.update(printed_rows_cached(model, "c", config.scalar))
    return ctx


def _preamble(meta: CodeMeta, template: str) -> list[str]:
    return [c_comment_text(line) for line in preamble_lines(meta, template)]


def emit_c(model: ApplyModel, meta: CodeMeta, out_dir: Path, scalar: str = "double") -> list[Path]:
    """Write `<prefix>_apply.h` and `.c` into `out_dir`; returns their paths."""
    ctx = context(model, meta, CConfig(scalar))  # type: ignore[arg-type]
    written = []
    for template, suffix in (("c/apply.h.j2", ".h"), ("c/apply.c.j2", ".c")):
        path = out_dir / f"{ctx['name']}{suffix}"
        text = render(template, preamble=_preamble(meta, template), **ctx)
        write_bytes(path, text.encode("utf-8"))
        written.append(path)
    return written


def emit_c_test_main(
    model: ApplyModel,
    meta: CodeMeta,
    out_dir: Path,
    scalar: str = "double",
    tolerance: float = 1e-12,
) -> Path:
    """Write `<prefix>_apply_test.c`, a main that checks the generated function
    against a vector file (argv[1]); exit status 0 when every case agrees."""
    ctx = context(model, meta, CConfig(scalar))  # type: ignore[arg-type]
    template = "c/test_main.c.j2"
    path = out_dir / f"{ctx['name']}_test.c"
    text = render(
        template,
        preamble=_preamble(meta, template),
        tolerance=repr(tolerance),
        **ctx,
    )
    write_bytes(path, text.encode("utf-8"))
    return path
