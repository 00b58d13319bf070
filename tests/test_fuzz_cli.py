"""A bounded fuzz of the CLI (h34): Hypothesis draws an example, a file, a mutation
and a seed (`clifuzz_cases`), and runs the fast commands that read that file
in-process with warnings as errors (`clifuzz_run`). Each must exit 0 with valid
outputs or refuse with a message naming the file and the place — never a traceback,
an internal error, a warning, a stray temporary file or a changed output. The long
runs (calibrate, protocol, docs, thousands of cases) are `benchmarks/fuzz.py`.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

from clifuzz_cases import MUTATORS, apply_case
from clifuzz_run import run_judged
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

FAST = {  # the commands of each target that run in about a second
    "service": ("validate", "plan", "budget", "codegen-routine"),
    "data": ("inspect",),
    "results": ("codegen", "archive"),
    "results-resealed": ("codegen", "codegen-table"),
}
EXAMPLES = ("bib", "bdus-d", "bdus-v", "mpu6050-handheld")


@st.composite
def cases(draw):
    target = draw(st.sampled_from(sorted(FAST)))
    example = draw(st.sampled_from(EXAMPLES))
    kind = draw(st.sampled_from(sorted(MUTATORS[target])))
    return example, target, kind, draw(st.integers(0, 10_000))


@settings(
    max_examples=24,
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=[HealthCheck.too_slow],
)
@given(cases())
def test_mutated_inputs_are_refused_by_name_or_accepted(case) -> None:
    example, target, kind, seed = case
    with tempfile.TemporaryDirectory(prefix="strapcal-hfuzz-") as tmp:
        c, what = apply_case(example, target, kind, seed, Path(tmp) / "case")
        if not what:
            return
        for name in FAST[target]:
            o = run_judged(c, name)
            assert not o.problems, (case, what, name, o.problems, o.stderr[-800:])
            if name == "validate" and o.code != 0:
                break  # a refused service file is refused the same way by the others
