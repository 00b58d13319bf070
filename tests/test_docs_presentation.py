"""The documentation's presentation: ω (not w) on both sides, K rows one per line,
no literal `k_j`, decimal commas in Russian, the SIMULATED mark on every page of
docs made from simulated results, and `docs SERVICE` with the stand requirements
`budget` computes."""

from __future__ import annotations

import re

import pytest
from conftest import EXAMPLES
from strapcal.render import i18n
from strapcal.render.docs.document import DocsInput, section_sources
from strapcal.render.typst.escape import markup
from strapcal.results import STAND_PARAMETERS, StandRequirement
from strapcal.results.read import load_results
from strapcal.service.loader import load_service_file


@pytest.fixture(scope="module")
def ru_sources() -> dict[str, str]:
    r = load_results(EXAMPLES / "bib" / "results.xml")
    assert r.simulated
    return section_sources(DocsInput(r, None), "ru", None)


def test_inputs_print_as_omega(ru_sources) -> None:
    model = ru_sources["model.typ"]
    assert 'vec(delim: "[", omega_x, omega_y, omega_z)' in model
    assert not re.search(r"\bw_[xyz]\b", model)


def test_k_rows_one_element_per_line(ru_sources) -> None:
    model = ru_sources["model.typ"]
    assert re.search(r"K_1 &= ", model) and 'vec(delim: "[", K_1' not in model


def test_no_literal_k_j(ru_sources) -> None:
    params = ru_sources["parameters.typ"]
    assert "$k_j$" in params and "k\\_j" not in params
    assert "k_j" not in i18n.word("unified-note", "ru") + i18n.word("unified-note", "en")


def test_russian_numbers_have_decimal_commas(ru_sources) -> None:
    params = ru_sources["parameters.typ"]
    cells = re.findall(r"\[(−?\d+[.,]\d+)", params)
    assert cells and all("," in c for c in cells), cells[:5]


def test_simulated_mark_on_every_docs_page(ru_sources) -> None:
    assert f"marks: [{markup(i18n.word('mark-simulated', 'ru'))}]" in ru_sources["docs.typ"]


def test_docs_of_a_service_file_have_the_stand_requirements() -> None:
    sf = load_service_file(str(EXAMPLES / "bdus-v" / "service.xml"))
    src = DocsInput(None, sf)
    assert "stand.typ" not in section_sources(src, "en", None)  # nothing computed them
    reqs = [StandRequirement(n, 3e-5, 1e-5, "G2", "beta") for n in STAND_PARAMETERS]
    out = section_sources(src, "en", None, lambda service: reqs if service is sf else [])
    stand = out["stand.typ"]
    assert '#include "stand.typ"' in out["docs.typ"]
    assert "$psi_M$" in stand and "G2" in stand and "ppm" in stand
    assert "SIMULATED" not in out["docs.typ"]  # a service file has no data to mark


def test_cli_docs_of_a_service_file_runs_the_budget(monkeypatch, tmp_path) -> None:
    import strapcal.analysis.stand_requirements as SR
    from strapcal.cli.app import main

    called = []
    reqs = [StandRequirement(n, 3e-5, 1e-5, "G2", "beta") for n in STAND_PARAMETERS]
    monkeypatch.setattr(SR, "nominal_analyses", lambda service: called.append(service) or [])
    monkeypatch.setattr(SR, "stand_requirements", lambda service, a, declared=None: reqs)
    service = str(EXAMPLES / "bdus-v" / "service.xml")
    assert main(["docs", service, "--out", str(tmp_path / "d"), "--lang", "ru"]) == 0
    assert called and (tmp_path / "d" / "stand.typ").exists()
