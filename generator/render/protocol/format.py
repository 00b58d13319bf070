"""The one number formatter of the protocol, and the trace of every value it printed.

A renderer never recomputes a number (STYLE: data flows one way), so every value
the protocol prints goes through `Formatter`, which escapes it for Typst and logs
where it came from: a path into `Results` such as `fits[0].parameters[1].value`,
or a small aggregate over such paths (`sum(header.plan[kind=static].duration)`,
`sqrt(fits[0].covariance[2][2])`). `resolve` evaluates a path against a Results,
so a test can check that each printed value is that field, formatted.
Display units are a fixed table of scale factors (rad → °, rad/s → °/h); the log
keeps the SI value and the scale.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from typing import Any

from strapcal.render.rounding import Place, rounded_text, rounding_place
from strapcal.render.typst.escape import TypstSafe, markup, number
from strapcal.results.decision import COVERAGE_FACTOR

_DEG = 180.0 / math.pi
_DEG_H = _DEG * 3600.0
# SI unit of a Results field → (printed unit, factor to multiply the SI value by).
DISPLAY_UNITS: dict[str, tuple[str, float]] = {
    "rad": ("°", _DEG),
    "rad/s": ("°/h", _DEG_H),
    "rad/s per reading unit": ("(°/h) per reading unit", _DEG_H),
    "rad/s/(m/s^2)": ("(°/h)/(m/s²)", _DEG_H),
    "(m/s^2)/(rad/s)": ("(m/s²)/(°/h)", 1.0 / _DEG_H),
    "m/s^2/(rad/s)": ("(m/s²)/(°/h)", 1.0 / _DEG_H),  # the same unit, one display
    "m/s^2": ("m/s²", 1.0),
    "m/s^2 per reading unit": ("(m/s²) per reading unit", 1.0),
    "rad/s:deg/h": ("°/h", _DEG_H),
    "rad/s:deg/s": ("°/s", _DEG),
    "rad:arcsec": ("″", _DEG * 3600.0),
    "rad/s/sqrtHz": ("(°/h)/√Hz", _DEG_H),
    "m/s^2/sqrtHz": ("(m/s²)/√Hz", 1.0),
    "K/sqrtHz": ("K/√Hz", 1.0),
    "relative": ("", 1.0),
    "relative:ppm": ("ppm", 1e6),
    "share:%": ("%", 100.0),  # a part's share of a variance, (σ_part/σ_total)²
    "s": ("s", 1.0),
    "m": ("m", 1.0),
    "reading units": ("reading units", 1.0),
    "": ("", 1.0),
}
# Display unit of each stand accuracy (STAND_PARAMETERS order): the table-rate
# accuracy is relative to Ω_c, so it prints in ppm, never in °/h.
STAND_DISPLAY_UNITS: tuple[str, ...] = (
    "m/s^2",
    "rad/s:deg/h",
    "relative:ppm",
    "rad:arcsec",
    "rad:arcsec",
    "rad:arcsec",
    "rad:arcsec",
    "",
)
DIGITS = 4
_SUPER = re.compile(r"#super\[([^\]]*)\]")


def display_unit(unit: str) -> tuple[str, float]:
    """The printed unit and the scale factor for an SI `unit` (unknown: as is, 1)."""
    return DISPLAY_UNITS.get(unit, (unit.replace("^2", "²"), 1.0))


def plain(text: str) -> str:
    """What pdftotext shows for a `number` string: superscripts inline, no escapes."""
    return _SUPER.sub(r"\1", text).replace("\\", "")


@dataclass(frozen=True)
class Formatted:
    """One printed value: its source path, SI value, display scale and the text."""

    source: str
    value: float
    scale: float
    digits: int
    text: str
    place: tuple[int, int] | None = None  # (decimals, exponent): rounded to an uncertainty
    decimal: str = "."  # the decimal sign printed ("," in Russian, GOST 8.417)


@dataclass(frozen=True)
class PrintedText:
    """One printed string from the results (or a hash of a file): source and text."""

    source: str
    text: str


@dataclass
class Formatter:
    """Formats and logs every value a protocol prints; `decimal` is the decimal sign
    (a comma for Russian: GOST 8.417, ESKD)."""

    numbers: list[Formatted] = field(default_factory=list)
    texts: list[PrintedText] = field(default_factory=list)
    decimal: str = "."

    def num(self, value: float, source: str, unit: str = "", digits: int = DIGITS) -> TypstSafe:
        """`value` (SI `unit`) in the display unit, `digits` significant digits, logged."""
        scale = display_unit(unit)[1]
        text = TypstSafe(number(float(value) * scale, digits).replace(".", self.decimal))
        self.numbers.append(
            Formatted(source, float(value), scale, digits, str(text), decimal=self.decimal)
        )
        return text

    def measured(
        self,
        value: float,
        u: float,
        source: str,
        unit: str = "",
        k: float = COVERAGE_FACTOR,
        sigma_field: str = "sigma",
    ) -> tuple[TypstSafe, TypstSafe]:
        """(value, U = k·u) in the display unit, rounded per GUM 7.2.6, both logged.

        `source` is the parameter's path: its `.value` and `.<sigma_field>` (u) are
        logged; U's scale includes k. Without a positive u the value prints with DIGITS.
        """
        scale = display_unit(unit)[1]
        place = rounding_place(k * float(u) * scale, float(value) * scale)
        if place is None:
            return self.num(value, f"{source}.value", unit), TypstSafe("\u2014")
        texts = []
        for x, src, sc in ((value, "value", scale), (u, sigma_field, k * scale)):
            text = _markup(rounded_text(float(x) * sc, place).replace(".", self.decimal))
            self.numbers.append(
                Formatted(
                    f"{source}.{src}",
                    float(x),
                    sc,
                    0,
                    text,
                    (place.decimals, place.exponent),
                    self.decimal,
                )
            )
            texts.append(text)
        return texts[0], texts[1]

    def count(self, value: int, source: str) -> TypstSafe:
        """An integer count (no unit), logged."""
        text = markup(str(int(value)))
        self.numbers.append(Formatted(source, float(value), 1.0, 0, str(int(value))))
        return text

    def text(self, value: str, source: str) -> TypstSafe:
        """A string from the results, markup-escaped, logged."""
        self.texts.append(PrintedText(source, str(value)))
        return markup(str(value))

    def printed(self) -> set[str]:
        """Every number as pdftotext shows it."""
        return {plain(f.text) for f in self.numbers}


def _markup(text: str) -> TypstSafe:
    """A `rounded_text` string as markup: the power of ten as a superscript."""
    if "·10^" not in text:
        return TypstSafe(text)
    mantissa, exp = text.split("·10^")
    exp = exp.replace("-", "\u2212")
    return TypstSafe(f"{mantissa}·10#super[{exp}]")


def format_again(f: Formatted, value: float) -> str:
    """The text `Formatter` prints for `value` with the scale and digits of `f`."""
    if f.place is not None:
        return str(_markup(rounded_text(value * f.scale, Place(*f.place)).replace(".", f.decimal)))
    if f.digits != 0:
        return str(number(value * f.scale, f.digits)).replace(".", f.decimal)
    return str(int(value)) if f.digits == 0 else str(number(value * f.scale, f.digits))


# ---------------------------------------------------------------- trace paths
_FUNC = re.compile(r"^(sum|min|max|count|len|sqrt|abs|share)\((.*)\)$")
_STEP = re.compile(r"\.?([A-Za-z_][A-Za-z0-9_]*)|\[(\*|-?\d+|[A-Za-z_]+=[^\]]*)\]")


def _values(obj: Any, path: str) -> list[Any]:
    """Every value a path with `[*]` or `[field=value]` selectors names."""
    current = [obj]
    pos = 0
    while pos < len(path):
        m = _STEP.match(path, pos)
        if not m:
            raise ValueError(f"bad trace path {path!r} at {pos}")
        pos = m.end()
        if m.group(1):
            current = [getattr(x, m.group(1)) for x in current]
        elif m.group(2) == "*":
            current = [y for x in current for y in x]
        elif "=" in m.group(2):
            key, want = m.group(2).split("=", 1)
            current = [y for x in current for y in x if str(getattr(y, key)) == want]
        else:
            current = [x[int(m.group(2))] for x in current]
    return current


def resolve(obj: Any, source: str) -> Any:
    """The value a trace `source` names in `obj` (a Results), aggregates evaluated;
    `a + b` is the sum of two traces (a total time of dwell plus settle);
    `share(a, b)` is (a/b)², a σ part's share of the variance b²."""
    if " + " in source:
        return sum(resolve(obj, part) for part in source.split(" + "))
    m = _FUNC.match(source)
    if not m:
        (value,) = _values(obj, source)
        return value
    fn, inner = m.groups()
    if fn == "share":
        part, total = inner.split(", ")
        return (float(resolve(obj, part)) / float(resolve(obj, total))) ** 2
    if fn in ("sqrt", "abs"):
        x = float(resolve(obj, inner))
        return math.sqrt(x) if fn == "sqrt" else abs(x)
    if fn == "len":
        return len(resolve(obj, inner))
    vals = _values(obj, inner)
    if fn == "count":
        return len(vals)
    if fn == "sum":
        return sum(vals)
    return min(vals) if fn == "min" else max(vals)
