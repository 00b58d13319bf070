"""Escaping of data for Typst sources: markup text, string literals, numbers.

Everything a template puts into a Typst file passes through here first, so a
device name like `#read("x")` prints literally and never runs. Templates never
escape by hand: `install_filters` makes Jinja2 escape every `{{ }}` by default.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from typing import Any

# Characters with a meaning in Typst markup. `.` (enum markers "1.", "...") and
# `'` (smart quotes) are included so the printed text is the input, byte for
# byte; Typst accepts a backslash before any character.
_MARKUP_SPECIAL = frozenset("\\#$*_`<>@[]~\"/=-+.'")
# C0 controls other than newline and tab have no glyph; they would print as
# nothing or as tofu, so they become a visible replacement character.
_CONTROL = re.compile(r"[\x00-\x08\x0b\x0c\x0e-\x1f\x7f]")
_MINUS = "\u2212"


class TypstSafe(str):
    """A string that is already valid Typst source: the Jinja finalizer leaves it alone."""

    __slots__ = ()


def _clean(text: str) -> str:
    """Normalise line ends and replace control characters (no unit)."""
    text = text.replace("\r\n", "\n").replace("\r", "\n")
    return _CONTROL.sub("\ufffd", text)


def markup(text: str) -> TypstSafe:
    """Escape `text` for Typst markup so it prints literally.

    Newlines become forced line breaks (`\\` at the end of a line); tabs and runs
    of spaces collapse as in any Typst text. No unit.
    """
    out: list[str] = []
    for ch in _clean(str(text)):
        if ch in _MARKUP_SPECIAL:
            out.append("\\" + ch)
        elif ch == "\n":
            # A backslash before the newline is Typst's forced line break; a bare
            # newline would only be a space, and two would start a paragraph.
            out.append("\\\n")
        else:
            out.append(ch)
    return TypstSafe("".join(out))


def string(text: str) -> TypstSafe:
    """A Typst string literal `"..."` holding `text` exactly (for code-mode arguments)."""
    out: list[str] = ['"']
    for ch in _clean(str(text)):
        if ch == "\\":
            out.append("\\\\")
        elif ch == '"':
            out.append('\\"')
        elif ch == "\n":
            out.append("\\n")
        elif ch == "\t":
            out.append("\\t")
        else:
            out.append(ch)
    out.append('"')
    return TypstSafe("".join(out))


def _signed(mantissa: str) -> str:
    """Replace an ASCII hyphen sign by a true minus sign (U+2212)."""
    return _MINUS + mantissa[1:] if mantissa.startswith("-") else mantissa


def number(x: float, digits: int = 4) -> TypstSafe:
    """Format `x` with `digits` significant digits as Typst markup.

    Unit-free: the caller prints the unit. Magnitudes below 1e-3 or from 10**digits
    up are written as `m·10^e` (exponent as superscript); trailing zeros are kept
    so a table column has one precision. An exact zero (a term held at 0, −0.0
    included) prints as "0", unsigned: it has no digits to show. NaN prints as an
    em dash.
    """
    if digits < 1:
        raise ValueError(f"digits must be at least 1, got {digits}")
    x = float(x)
    if math.isnan(x):
        return TypstSafe("\u2014")
    if x == 0.0:  # no "−0.000" for a fixed or vanishing term
        return TypstSafe("0")
    if math.isinf(x):
        return TypstSafe(("" if x > 0 else _MINUS) + "∞")
    text = format(x, f"#.{digits}g")
    if "e" not in text:
        return TypstSafe(_signed(text.rstrip(".")))
    mantissa, exponent = text.split("e")
    exp = int(exponent)
    power = f"10#super[{_signed(str(exp))}]"
    return TypstSafe(f"{_signed(mantissa.rstrip('.'))}·{power}")


def finalize(value: Any) -> str:
    """Jinja2 `finalize` hook: escape every `{{ }}` value unless already Typst.

    Plain strings are markup-escaped, numbers formatted with `number`, None is
    refused (a missing value in a protocol is a bug, not an empty cell).
    """
    if isinstance(value, TypstSafe):
        return value
    if value is None:
        raise ValueError("a template printed None: the results lack a value")
    if isinstance(value, bool):
        return markup(str(value).lower())
    if isinstance(value, (int, float)):
        return number(value) if isinstance(value, float) else markup(str(value))
    return markup(str(value))


def raw(text: str) -> TypstSafe:
    """Mark Python-built Typst source (e.g. from `typst_math`) as safe to emit."""
    return TypstSafe(text)


def filters() -> dict[str, Callable[..., TypstSafe]]:
    """The Jinja2 filters: `markup`, `tstr` (string literal), `num`, `typst` (raw)."""
    return {"markup": markup, "tstr": string, "num": number, "typst": raw}


def install_filters(env: Any) -> None:
    """Make a Jinja2 Environment escape for Typst: set `finalize` and add the filters."""
    env.finalize = finalize
    env.filters.update(filters())
