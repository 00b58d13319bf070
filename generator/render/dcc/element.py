"""Building DCC elements: the two namespaces and one element-maker for both."""

from __future__ import annotations

from lxml import etree

DCC = "https://ptb.de/dcc"
SI = "https://ptb.de/si"
_D, _S = f"{{{DCC}}}", f"{{{SI}}}"


def el(parent: etree._Element, tag: str, text: str | None = None) -> etree._Element:
    """A child `tag` of `parent`: "si:name" in the D-SI namespace, any other in the
    DCC's; `text` its text when given."""
    ns = _S if tag.startswith("si:") else _D
    e = etree.SubElement(parent, ns + tag.split(":", 1)[-1])
    if text is not None:
        e.text = text
    return e
