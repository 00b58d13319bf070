"""The documentation's reading equations (eq. 6 per kind) printed once, then cached.

`strapcal.render.docs.content` derives β·n term by term with SymPy (`simplify` of
each input's coefficient): about 9 s of CPU per documentation, most of the demo's
SymPy time, for text that depends only on the channel kind and on the code that
derives and prints it. The printed Typst math is kept in the derivation cache
(`strapcal.model.derived`: key from the kind and the syntax trees of that code,
file checked by SHA-256 and HMAC before it is read), as a module holding one tuple
of strings.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from strapcal.model.derived import cached_namespace, derivation_key

# The modules whose code decides the printed terms.
TERMS_CODE = (
    "model/symbolic.py",
    "render/docs/content.py",
    "render/docs/reading_terms.py",
    "render/typst/math.py",
)


def printed_reading_terms(kind: str, derive: Callable[[str], Sequence[str]]) -> list[str]:
    """The printed terms of `kind`'s reading equation: from the cache, else `derive()`
    (`derive(kind)`, SymPy) and stored."""
    key = derivation_key("docs-reading", (kind,), TERMS_CODE)

    def source() -> str:
        terms = tuple(str(t) for t in derive(kind))
        return f"TERMS = {terms!r}\n"

    space = cached_namespace("docs-reading", key, source, required=("TERMS",))
    return list(space["TERMS"])
