"""Which printed free-text fields hold a character no font of the protocol has.

Typst draws such a character as the .notdef box without a warning, and
`compile.missing_glyphs` can only count the boxes in the finished PDF. Here the
distinct characters of every logged free-text field (`Formatter.texts`) are set
once in a probe document with the protocol's body font and Typst's font fallback;
only when a box appears is each character probed alone, so the error names the
field and the character instead of "1 glyph(s) missing".
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

import typst
from strapcal.errors import StrapcalError
from strapcal.render.typst.compile import UNDATED, _prepared, missing_glyphs

# The body font of lib.typ (its fallback covers the others, as in the protocol).
_PREAMBLE = '#set text(font: "Libertinus Serif", size: 10pt)\n'


def _probe(chars: Sequence[str]) -> int:
    """Boxes drawn for `chars` set one after another (each as a Typst string escape)."""
    body = " ".join(f'#"\\u{{{ord(c):x}}}"' for c in chars)
    with _prepared(_PREAMBLE + body + "\n", None, None, UNDATED) as (main, _):
        pdf = typst.compile(str(main), root=str(main.parent), ignore_system_fonts=True)
    return missing_glyphs(pdf)


def missing_characters(chars: Iterable[str]) -> list[str]:
    """The characters of `chars` that no font draws (sorted; whitespace ignored)."""
    distinct = sorted({c for c in chars if not c.isspace() and c.isprintable()})
    if not distinct or _probe(distinct) == 0:
        return []
    return [c for c in distinct if _probe([c])]


def check_printed_glyphs(texts: Iterable[tuple[str, str]], file: str) -> None:
    """Raise StrapcalError naming the first field (source path) of `texts` — pairs
    (source, printed text) — that holds a character no font of the protocol has."""
    pairs = list(texts)
    missing = set(missing_characters(c for _, text in pairs for c in text))
    if not missing:
        return
    for source, text in pairs:
        bad = sorted({c for c in text if c in missing})
        if bad:
            codes = ", ".join(f"{c!r} (U+{ord(c):04X})" for c in bad)
            raise StrapcalError(
                file,
                source,
                f"the text {text!r} holds {codes}, which no font of the protocol has "
                "(it would print as an empty box): change the field",
            )
