"""cppcheck's MISRA C:2012 add-on on the generated C routine and table of the
three examples: every rule it reports is in the routine header's deviation
list (`strapcal.codegen.c.deviations`), and the list names nothing it does not
need."""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest
from strapcal.codegen.c.deviations import DEVIATIONS
from strapcal.codegen.flight import generate_routine, generate_table

EXAMPLES_DIR = Path(__file__).resolve().parents[1] / "examples"
EXAMPLES = ("bib", "bdus-d", "bdus-v")


def _misra(folder: Path) -> set[str]:
    """The MISRA rules cppcheck reports on the .c files of `folder`."""
    sources = sorted(p.name for p in folder.glob("*.c"))
    res = subprocess.run(
        ["cppcheck", "--addon=misra", "--std=c99", "-q", "--template={id}", *sources],
        cwd=folder,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert "Bailing out" not in res.stderr and "addon" not in res.stderr.lower(), res.stderr
    return set(re.findall(r"misra-c2012-(\d+\.\d+)", res.stderr + res.stdout))


@pytest.mark.skipif(shutil.which("cppcheck") is None, reason="cppcheck not installed")
def test_misra_clean_but_for_the_listed_deviations(tmp_path: Path) -> None:
    listed = {rule.split()[0] for rule, _, _ in DEVIATIONS}
    seen: set[str] = set()
    for name in EXAMPLES:
        d = tmp_path / name
        service = EXAMPLES_DIR / name / "service.xml"
        routine = generate_routine(service, "c", d)
        generate_table(EXAMPLES_DIR / name / "results.xml", service, "c", d)
        reported = _misra(d)
        assert reported <= listed, f"{name}: not in the deviation list: {reported - listed}"
        header = routine[0].read_text()
        assert all(f"Rule {rule} -- {where}" in header for rule, where, _ in DEVIATIONS)
        seen |= reported
    assert seen == listed  # no deviation listed that the code does not need
