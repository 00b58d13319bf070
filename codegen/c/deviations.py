"""The MISRA C:2012 deviations of the generated C routine and table (cppcheck
2.10's MISRA add-on), each with the rule, where it occurs and why it stays;
they are listed in the routine's header so a reviewer sees them with the code
(tests/test_codegen_misra.py: the add-on reports no other rule)."""

from __future__ import annotations

# (rule, where, why)
DEVIATIONS: tuple[tuple[str, str, str], ...] = (
    (
        "12.1 (advisory)",
        "evaluate_rows",
        "the printed residual and Jacobian sums keep C's precedence of a product "
        "inside a sum, one product per term (parentheses on every term would "
        "double the length of the reviewed expressions)",
    ),
    (
        "15.5 (advisory)",
        "every function",
        "an early return of the status at the first failed check, before any "
        "output but zeros is written",
    ),
    (
        "8.9 (advisory)",
        "TYPE_HASH, TABLE_OF_MASK, RANGE, AUX_RANGE, GUARD",
        "the device type's constants stay at file scope, in one place at the top "
        "of the file where they are reviewed",
    ),
    (
        "8.7 (advisory)",
        "_check_table, _load_table",
        "public API: the caller's translation unit calls them",
    ),
    (
        "2.5 (advisory)",
        "the header's size macros (_AUXILIARY, _KROW_COUNT, ...)",
        "API for the caller, not needed inside the routine",
    ),
    (
        "2.3 (advisory)",
        "_REAL_WIDTH_CHECK",
        "a compile-time check that the real type has the table's width "
        "(an array of negative size does not compile)",
    ),
    (
        "21.15 (required)",
        "crc_reals, get_reals",
        "memcpy between a real and the unsigned integer of its IEEE-754 bits, of "
        "the same size: C99's defined way to read the bits (a union is not, 19.2)",
    ),
)
