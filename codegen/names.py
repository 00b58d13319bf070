"""Identifiers and comments from service-file strings, safe in C and in Ada.

A device id becomes the file and symbol prefix; device type, serial and hashes
go into comments. Neither may break out of its place: identifiers are reduced to
[a-z0-9_] with the rules of both languages (Ada: a letter first, no doubled or
trailing underscore, not a reserved word), comment text loses newlines and the
sequences that would end or nest a comment.
"""

from __future__ import annotations

import re
import unicodedata

C_RESERVED: frozenset[str] = frozenset(
    """
auto break case char const continue default do double else enum extern float for
goto if inline int long register restrict return short signed sizeof static struct
switch typedef union unsigned void volatile while _Bool _Complex _Imaginary
""".split()
)

ADA_RESERVED: frozenset[str] = frozenset(
    """
abort abs abstract accept access aliased all and array at begin body case constant
declare delay delta digits do else elsif end entry exception exit for function
generic goto if in interface is limited loop mod new not null of or others out
overriding package pragma private procedure protected raise range record rem
renames requeue return reverse select separate some subtype synchronized tagged
task terminate then type until use when while with xor
""".split()
)


def identifier(text: str, fallback: str = "device") -> str:
    """`text` as a lower-case identifier valid in C and Ada (package name rules).

    Accents are dropped (NFKD), every other character outside [a-z0-9] becomes
    "_", runs of "_" collapse, a leading digit gets the prefix "dev_", and a
    reserved word of either language gets the suffix "_unit".
    """
    ascii_text = unicodedata.normalize("NFKD", text).encode("ascii", "ignore").decode()
    name = re.sub(r"[^a-z0-9]+", "_", ascii_text.lower()).strip("_")
    if not name:
        name = fallback
    if name[0].isdigit():
        name = "dev_" + name
    if name in C_RESERVED or name in ADA_RESERVED:
        name += "_unit"
    return name


def ada_name(identifier_text: str) -> str:
    """An identifier in Ada's mixed case: "imu6_apply" → "Imu6_Apply"."""
    return "_".join(part[:1].upper() + part[1:] for part in identifier_text.split("_"))


def _one_line(text: str) -> str:
    """Control characters (newline, tab, …) become spaces: a comment line stays one line."""
    return "".join(" " if unicodedata.category(ch).startswith("C") else ch for ch in text)


def c_comment_text(text: str) -> str:
    """`text` safe inside a C block comment: no "*/" to end it, no "/*" to nest
    (-Wcomment), no "??" trigraph, on one line."""
    text = _one_line(text)
    text = text.replace("*/", "* /").replace("/*", "/ *")
    while "??" in text:
        text = text.replace("??", "? ?")
    return text


def ada_comment_text(text: str) -> str:
    """`text` safe after "--" in Ada: one line, non-ASCII as GNAT brackets
    notation ["hhhh"] (a source may be read as Latin-1, where UTF-8 bytes
    0x80-0x9F are control characters)."""
    text = _one_line(text)
    return "".join(ch if ord(ch) < 128 else f'["{ord(ch):04X}"]' for ch in text)
