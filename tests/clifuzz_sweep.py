"""Systematic sweep of a service file's numbers: every numeric element (one per
element path, list items by their first) set to each extreme value in turn, then
`validate` and, when it accepts the file, the commands that use the plan and the
channels (`plan`, `budget`, `inspect`, `simulate`). Random mutation hits one such
value in a hundred; the sweep hits each."""

from __future__ import annotations

import re
import shutil
from collections.abc import Iterator
from pathlib import Path

from clifuzz_run import Outcome, run_judged, working_copy
from lxml import etree

EXTREMES = ("1e308", "-1e308", "4.9e-324", "0", "-0", "-1", "1e30", "1e-30", "1e9")
FOLLOW = ("plan", "budget", "inspect", "simulate")


def _numeric_paths(data: bytes) -> list[str]:
    root = etree.fromstring(data)
    tree = root.getroottree()
    seen: dict[str, str] = {}
    for e in root.iter(etree.Element):
        toks = (e.text or "").split()
        if len(e) or not toks or not all(re.fullmatch(r"[-+0-9.eE]+", t) for t in toks):
            continue
        path = tree.getpath(e)  # "/*/*[1]/*[2]": the key spells the element names
        names = [etree.QName(a).localname for a in reversed(list(e.iterancestors()))]
        key = "/".join([*names, etree.QName(e).localname, *sorted(e.attrib.values())[:1]])
        seen.setdefault(key, path)
    return list(seen.values())


def sweep(example: str, folder: Path, limit_s: int = 300) -> Iterator[tuple[str, str, Outcome]]:
    """(element path, value, outcome) of every command run by the sweep of `example`."""
    case = working_copy(example, folder)
    clean = case.service.read_bytes()
    for path in _numeric_paths(clean):
        for value in EXTREMES:
            # one working copy: the commands only read the data; their outputs go
            for out in folder.glob("out-*"):
                shutil.rmtree(out) if out.is_dir() else out.unlink()
            root = etree.fromstring(clean)
            el = root.getroottree().xpath(path)[0]
            toks = el.text.split()
            toks[0] = value
            el.text = " ".join(toks)
            case.service.write_bytes(etree.tostring(root, xml_declaration=True, encoding="UTF-8"))
            o = run_judged(case, "validate", limit_s)
            yield path, value, o
            if o.code != 0:
                continue
            for name in FOLLOW:
                if name == "simulate" and case.truth is None:
                    continue
                yield path, value, run_judged(case, name, limit_s)


# Strings every attribute is set to by the attribute sweep (h55): empty, doubled or
# too long, signs and extremes, a control or bidi character, a path, markup.
ATTRIBUTE_VALUES = (
    "",
    ",,",
    "x" * 300,
    "-1",
    "1e308",
    "0",
    "a b",
    "\u202eA1",
    "../../etc/passwd",
    "{index}{index}",
)
ATTRIBUTE_FOLLOW = ("plan", "budget", "codegen-routine", "inspect")


def _attribute_paths(data: bytes) -> list[tuple[str, str]]:
    root = etree.fromstring(data)
    tree = root.getroottree()
    seen: dict[str, tuple[str, str]] = {}
    for e in root.iter(etree.Element):
        names = [etree.QName(a).localname for a in reversed(list(e.iterancestors()))]
        for attr in e.attrib:
            key = "/".join([*names, etree.QName(e).localname, "@" + attr])
            seen.setdefault(key, (tree.getpath(e), attr))
    return list(seen.values())


def attribute_sweep(
    example: str, folder: Path, limit_s: int = 300
) -> Iterator[tuple[str, str, Outcome]]:
    """(element path @attribute, value, outcome) of every command of the attribute sweep:
    each attribute (one per element path and name) set to each of ATTRIBUTE_VALUES, then
    `validate` and, when it accepts the file, the commands that read the interface."""
    case = working_copy(example, folder)
    clean = case.service.read_bytes()
    for path, attr in _attribute_paths(clean):
        for value in ATTRIBUTE_VALUES:
            for out in folder.glob("out-*"):
                shutil.rmtree(out) if out.is_dir() else out.unlink()
            root = etree.fromstring(clean)
            root.getroottree().xpath(path)[0].set(attr, value)
            case.service.write_bytes(etree.tostring(root, xml_declaration=True, encoding="UTF-8"))
            o = run_judged(case, "validate", limit_s)
            yield f"{path}@{attr}", value, o
            if o.code != 0:
                continue
            for name in ATTRIBUTE_FOLLOW:
                yield f"{path}@{attr}", value, run_judged(case, name, limit_s)
