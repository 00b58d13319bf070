"""The seal of a results file: SHA-256 over its canonical content, written last.

Canonical content: the document without the root's `seal` attribute, whitespace-only
text dropped, in exclusive XML canonical form (C14N: attribute order, quoting and
namespace declarations fixed). Any edit of a value, however it is spelt, changes
it; re-indenting the file does not. The seal shows that a file was changed after
strapcal wrote it. It is not a signature: anyone can recompute it. The signed
protocol PDF is what proves who approved what.
"""

from __future__ import annotations

import copy
import hashlib

from lxml import etree

SEAL = "seal"


def canonical_content(root: etree._Element) -> bytes:
    """The canonical bytes of `root` without its seal (exclusive C14N, no comments)."""
    el = copy.deepcopy(root)
    el.attrib.pop(SEAL, None)
    for node in el.iter():
        if node.text is not None and not node.text.strip():
            node.text = None
        if node.tail is not None and not node.tail.strip():
            node.tail = None
    el.tail = None
    return etree.tostring(el, method="c14n", exclusive=True, with_comments=False)


def seal_of(root: etree._Element) -> str:
    """SHA-256 (hex) of the canonical content of `root`."""
    return hashlib.sha256(canonical_content(root)).hexdigest()


def apply_seal(root: etree._Element) -> None:
    """Set the root's seal attribute over everything else (call it last)."""
    root.set(SEAL, seal_of(root))


def seal_problem(root: etree._Element) -> str | None:
    """None if `root` carries a seal that matches its content, else what is wrong."""
    stored = root.get(SEAL)
    if stored is None:
        return "the file carries no seal (not written by strapcal, or edited)"
    if stored != seal_of(root):
        return "its seal does not match its content: the file was edited after it was written"
    return None
