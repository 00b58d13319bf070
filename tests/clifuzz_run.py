"""Run strapcal commands in-process on mutated inputs and judge the outcome.

A command passes when it exits 0 with valid outputs, or exits 1 with one
`strapcal: FILE: WHERE: reason` paragraph per problem that names one of its input
files (or a file inside its data folder) and a place in it (line, frame, record,
sample, element path, position, column, byte). It fails on a traceback or an
exception leaving `main`, an "internal error" (exit 70), any Python or NumPy
warning (run with warnings as errors), a stray temporary file, an output that a
failed run wrote or changed, and (for raw-data mutations that calibrate) a result
more than 5 printed σ from the clean one without a recorded warning.
"""

from __future__ import annotations

import contextlib
import io
import os
import re
import shutil
import signal
import traceback
import warnings
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"
_PLACE = re.compile(
    r"--[a-z]|line \d|frame|record|sample|row|column|byte|offset|position|block|section|element|"
    r"\b[a-z]+(?:-[a-z]+)+\b|channel|triad|attribute|/[a-z-]+|<[a-z-]+>|seal|entry|file|header|parameter|plan",
    re.IGNORECASE,
)
_BAD_TEXT = ("Traceback", "internal error", "Warning:", "RuntimeWarning", "Error:")


@dataclass
class Outcome:
    """What one command did: exit code, captured streams, judged problems."""

    argv: list[str]
    code: int
    stdout: str
    stderr: str
    problems: list[str] = field(default_factory=list)


def _snapshot(folder: Path) -> dict[str, tuple[int, int]]:
    out = {}
    for p in folder.rglob("*"):
        if p.is_file():
            st = p.stat()
            out[str(p.relative_to(folder))] = (st.st_size, st.st_mtime_ns)
    return out


class Timeout(BaseException):
    """A command ran past the fuzzer's time limit (not an Exception: main must not
    catch it)."""


def _alarm(signum: int, frame: object) -> None:
    raise Timeout


def run(argv: list[str], cwd: Path, limit_s: int = 0) -> Outcome:
    """`strapcal argv` in-process in `cwd`, warnings as errors, streams captured;
    a hang past `limit_s` seconds (0: no limit) is a failure."""
    from strapcal.cli.app import main

    out, err = io.StringIO(), io.StringIO()
    old = os.getcwd()
    os.chdir(cwd)
    code = -1
    term = signal.getsignal(signal.SIGTERM)  # main() installs its own: give it back after
    if limit_s:
        signal.signal(signal.SIGALRM, _alarm)
        signal.alarm(limit_s)
    try:
        with warnings.catch_warnings(), contextlib.redirect_stdout(out):
            warnings.simplefilter("error")
            with contextlib.redirect_stderr(err):
                try:
                    code = main(argv)
                except SystemExit as exc:  # argparse's usage errors
                    code = int(exc.code) if isinstance(exc.code, int) else 2
                except BaseException:  # anything leaving main is a failure
                    err.write("Traceback (escaped main):\n" + traceback.format_exc())
                    code = -2
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGTERM, term)
        os.chdir(old)
    if "strapcal: interrupted" in err.getvalue():
        raise KeyboardInterrupt  # the fuzzer itself was stopped
    return Outcome(list(argv), code, out.getvalue(), err.getvalue())


def judge(o: Outcome, inputs: list[Path], folder: Path, before: dict) -> None:
    """Append to `o.problems` every way the outcome breaks the property."""
    for bad in _BAD_TEXT:
        if bad in o.stderr or bad in o.stdout:
            o.problems.append(f"output holds {bad!r}")
    if o.code not in (0, 1):
        o.problems.append(f"exit code {o.code}")
    after = _snapshot(folder)
    stray = [n for n in after if n.endswith(".tmp") or "/.~" in n]
    if stray:
        o.problems.append(f"temporary files left: {stray[:3]}")
    if o.code == 1:
        # every input as the user typed it: a raw file by its path through --data (h55)
        names = [str(p) for p in inputs]
        for line in [ln for ln in o.stderr.splitlines() if ln.startswith("strapcal: ")]:
            text = line[len("strapcal: ") :]
            if not any(n in text for n in names):
                o.problems.append(f"refusal names no input file: {text[:200]}")
                continue
            if not _PLACE.search(text.split(": ", 1)[-1]):
                o.problems.append(f"refusal names no place: {text[:200]}")
        if not o.stderr.startswith("strapcal"):
            o.problems.append(f"exit 1 without a strapcal message: {o.stderr[:200]}")
        changed = [n for n, v in after.items() if n in before and before[n] != v]
        if changed:
            o.problems.append(f"a refused run changed files: {changed[:3]}")


@dataclass
class Case:
    """A working copy of one example with one file mutated."""

    example: str
    folder: Path
    service: Path
    data: Path
    results: Path
    truth: Path | None


def working_copy(example: str, folder: Path) -> Case:
    """The example's service file, data, results and truth copied into `folder`."""
    src = EXAMPLES / example
    if folder.exists():
        shutil.rmtree(folder)
    folder.mkdir(parents=True)
    shutil.copy(src / "service.xml", folder / "service.xml")
    shutil.copytree(src / "data", folder / "data")
    shutil.copy(src / "results.xml", folder / "results.xml")
    truth = None
    if (src / "truth.xml").exists():
        truth = folder / "truth.xml"
        shutil.copy(src / "truth.xml", truth)
    return Case(
        example, folder, folder / "service.xml", folder / "data", folder / "results.xml", truth
    )


def command(case: Case, name: str) -> tuple[list[str], list[Path]]:
    """The argv of command `name` on the case's files and the input files it reads."""
    s, d, r = str(case.service), str(case.data), str(case.results)
    out = str(case.folder / f"out-{name}")
    table: dict[str, tuple[list[str], list[Path]]] = {
        "validate": (["validate", s], [case.service]),
        "plan": (["plan", s, "--out", out + ".csv"], [case.service]),
        "budget": (["budget", s], [case.service]),
        "inspect": (["inspect", s, "--data", d], [case.service, case.data]),
        "calibrate": (
            ["calibrate", s, "--data", d, "--out", out, "--quiet"],
            [case.service, case.data],
        ),
        "codegen-routine": (
            ["codegen", s, "--routine", "--lang", "c", "--out", out],
            [case.service],
        ),
        "codegen": (["codegen", r, "--lang", "c", "--out", out], [case.results]),
        "codegen-table": (
            ["codegen", r, "--service", s, "--lang", "ada", "--out", out],
            [case.results, case.service],
        ),
        "protocol": (["protocol", r, "--out", out + ".pdf"], [case.results]),
        "docs": (["docs", r, "--out", out], [case.results]),
        "docs-service": (["docs", s, "--out", out], [case.service]),
        "archive": (
            [
                "archive",
                "add",
                r,
                "--archive",
                str(case.folder / "a.sqlite"),
                "--test-date",
                "2026-11-20",
            ],
            [case.results],
        ),
    }
    if case.truth is not None:
        table["simulate"] = (
            ["simulate", s, "--truth", str(case.truth), "--out", out],
            [case.service, case.truth],
        )
    return table[name]


def run_judged(case: Case, name: str, limit_s: int = 0) -> Outcome:
    """Run command `name` on the case and judge it."""
    argv, inputs = command(case, name)
    before = _snapshot(case.folder)
    o = run(argv, case.folder, limit_s)
    judge(o, inputs, case.folder, before)
    return o
