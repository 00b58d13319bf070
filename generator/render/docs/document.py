"""Documentation sections (Typst, and their PDF) from a results or a service file.

* model.typ — the measurement model, equations printed from SymPy
  (`strapcal.model.symbolic` → `strapcal.render.typst.math`): M, R_A0, R_G0, the inputs a, ω,
  e (eq. 7), C (eq. 8), each channel kind's reading and its K row (eq. 9), and
  for a results file the unified row of every channel over its fitted features;
* parameters.typ — from a results file the coefficient and parameter tables (and the
  bias length groups where a channel has them), from a service file the nominal
  parameters and tolerances;
* stand.typ — the stand requirements (results with a budget only);
* docs.typ — includes them; docs.pdf is its compilation.
A user template folder overrides any template of the same name. Same input →
same bytes (the date as in the protocol, or SOURCE_DATE_EPOCH, or no date at all).
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from strapcal.atomic import write_bytes
from strapcal.errors import StrapcalError
from strapcal.render import i18n
from strapcal.render.docs.content import equations, nominal_table, stand_of
from strapcal.render.marks import data_marks
from strapcal.render.protocol.analysis import requirements_table, stand_requirements_table
from strapcal.render.protocol.budget_groups import length_groups_table
from strapcal.render.protocol.conformity import parameter_table
from strapcal.render.protocol.document import protocol_date
from strapcal.render.protocol.format import Formatter
from strapcal.render.protocol.legend import legend_context, legend_table, reference_line
from strapcal.render.protocol.tables import coefficient_table
from strapcal.render.typst.compile import UNDATED, compile_pdf, library_source
from strapcal.render.typst.escape import TypstSafe, markup
from strapcal.render.typst.templates import render
from strapcal.results import Results, StandRequirement
from strapcal.results.trust import load_checked
from strapcal.results.write import NS
from strapcal.service import ServiceFile

SECTIONS = ("model", "parameters", "stand")


@dataclass(frozen=True)
class DocsInput:
    """What the documentation is made from: a results file or a service file."""

    results: Results | None
    service: ServiceFile | None

    @property
    def service_file(self) -> ServiceFile:
        """The service file, when the input is one (exactly one of the two is set)."""
        if self.service is None:
            raise ValueError("the documentation input is a results file")
        return self.service


def load_input(path: Path) -> DocsInput:
    """A results file (by its namespace) or else a service file."""
    try:
        head = Path(path).read_bytes()[:4096]
    except OSError as err:
        raise StrapcalError(str(path), "", f"cannot read: {err.strerror}") from None
    if NS.encode() in head:
        return DocsInput(load_checked(path), None)
    from strapcal.service.loader import load_service_file

    return DocsInput(None, load_service_file(str(path)))


def _date(src: DocsInput) -> Any:
    """The date of test of the results; for a service file SOURCE_DATE_EPOCH; else undated."""
    if src.results is not None:
        return protocol_date(src.results).when or UNDATED
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    return None if epoch is not None and epoch.strip().isdigit() else UNDATED


def _formatter(lang: str) -> Formatter:
    """The docs' number formatter: a decimal comma in Russian (GOST 8.417), as the protocol."""
    return Formatter(decimal="," if lang == "ru" else ".")


def _parameters_context(
    src: DocsInput, w: Callable[[str], TypstSafe], lang: str = "en"
) -> dict[str, Any]:
    """Tables of the parameters section: fitted (results) or nominal (service)."""
    f = _formatter(lang)
    if src.results is not None:
        r = src.results
        return {
            "channels": [
                {
                    "name": markup(fit.channel),
                    "kind": w(fit.kind),
                    "coefficients": coefficient_table(r, i, f, w),
                    "parameters": parameter_table(r, i, f, w),
                    # the protocol's budget table of this channel's bias length groups
                    "groups": length_groups_table(r, f, w, channel=i),
                }
                for i, fit in enumerate(r.fits)
            ],
            "nominal": None,
            "parts_note": r.budget is not None,  # the tables' dominant-part column
            "groups_note": any(fit.bias_length_groups for fit in r.fits),
        }
    return {
        "channels": [],
        "nominal": nominal_table(src.service_file, f, w),
        "parts_note": False,
        "groups_note": False,
    }


def _legend(src: DocsInput, lang: str, w: Callable[[str], TypstSafe]) -> dict[str, Any]:
    """The symbols legend and the full reference (fitted or nominal parameters)."""
    if src.results is not None:
        # the model section prints M(ψ) and ω(Ω_c, χ) for every session: keep their symbols
        return legend_context(src.results, lang, w, rate_table=True)
    chans = src.service_file.device.channels
    names = ["mu", "beta", "alpha_x", "alpha_z"]
    names += [t.parameter for ch in chans for t in ch.tolerances]
    return {
        "table": legend_table(names, [ch.kind for ch in chans], w).typst,
        "note": w("reference-note"),
        "reference": reference_line(lang),
    }


def _stand_table(src: DocsInput, w: Callable[[str], TypstSafe], lang: str, requirements: Any):
    """The stand requirements table: the results' budget, or for a service file the
    requirements `requirements(service)` computes (the `budget` command's); None without."""
    if src.results is not None:
        b = src.results.budget
        if b is None or not b.stand_requirements:
            return None
        return stand_requirements_table(src.results, _formatter(lang), w)
    if requirements is None:
        return None
    reqs = requirements(src.service_file)
    return requirements_table(reqs, "stand requirements", _formatter(lang), w) if reqs else None


def section_sources(
    src: DocsInput,
    lang: str,
    templates: Path | None,
    requirements: Callable[[ServiceFile], Sequence[StandRequirement]] | None = None,
) -> dict[str, str]:
    """The Typst source of each section file and of docs.typ (name → text).

    `requirements` computes the stand requirements of a service file (the caller's
    analysis; the renderers never run one); a results file brings its own.
    """
    w = lambda key: markup(i18n.word(key, lang))  # noqa: E731 - escaped word lookup
    words = i18n.words(lang)
    stand = stand_of(src)
    device = src.results.header.device if src.results else src.service_file.device
    out = {
        "model.typ": render(
            "docs/model.typ.j2",
            templates,
            w=words,
            equations=equations(stand, src, w),
            legend=_legend(src, lang, w),
        )
    }
    out["parameters.typ"] = render(
        "docs/parameters.typ.j2", templates, w=words, **_parameters_context(src, w, lang)
    )
    sections = ["model.typ", "parameters.typ"]
    stand = _stand_table(src, w, lang, requirements)
    if stand is not None:
        out["stand.typ"] = render("docs/stand.typ.j2", templates, w=words, table=stand)
        sections.append("stand.typ")
    # What the results file records about its data (SIMULATED, EDITED) on every page.
    marks = data_marks(src.results) if src.results is not None else ()
    out["docs.typ"] = render(
        "docs/docs.typ.j2",
        templates,
        w=words,
        sections=sections,
        marks=TypstSafe(" #linebreak() ".join(str(w(k)) for k in marks)),
        lib_words=TypstSafe(i18n.lib_words(lang)),
        device_type=markup(device.type),
        serial=markup(device.serial),
        model=markup(device.model),
    )
    return out


def write_docs(
    path: Path,
    out: Path,
    lang: str | None = None,
    templates: Path | None = None,
    requirements: Callable[[ServiceFile], Sequence[StandRequirement]] | None = None,
) -> list[Path]:
    """Write the section files, lib.typ and docs.pdf into `out`; returns the paths written.
    `requirements`: see `section_sources`."""
    src = load_input(Path(path))
    lang = lang or (
        src.results.header.protocol.language if src.results else src.service_file.protocol.language
    )
    sources = section_sources(src, lang, templates, requirements)
    files = {name: text.encode("utf-8") for name, text in sources.items() if name != "docs.typ"}
    pdf = compile_pdf(sources["docs.typ"], files=files, date=_date(src))
    out = Path(out)
    written = []
    for name, data in [("lib.typ", library_source())] + [
        (n, t.encode("utf-8")) for n, t in sources.items()
    ]:
        write_bytes(out / name, data)
        written.append(out / name)
    write_bytes(out / "docs.pdf", pdf)
    return written + [out / "docs.pdf"]
