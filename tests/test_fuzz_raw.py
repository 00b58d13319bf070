"""Fixed-seed fuzzing of the three examples' raw formats (issue 15, item 8).

Each case damages one or two positions of an example's shipped data — truncation,
bit flips, an extreme number (binary: with its CRC recomputed), shuffled,
duplicated or dropped samples, two files swapped or one copied over another —
and reads and collects those positions alone (the readers' and the pass's checks),
splices them into the clean run and makes the checks against the plan on the
whole run, as `calibrate` does. A case passes if it ends in a StrapcalError naming
a file, or if the run recalibrated on the damaged data (`fuzz_refit`: the real
fit, physical view and canonical method) prints every parameter within 5 printed
σ of the shipped results. Any other
exception or a RuntimeWarning fails.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
from fuzz_refit import LIMIT, deviations, recalibrate, reference, splice
from fuzzkit import PAIR, SINGLE, Clean, clean, read_alone, write_subset
from strapcal.errors import StrapcalError

EXAMPLES = ("bib", "bdus-d", "bdus-v")
SEEDS_SINGLE = 14  # per kind and example: 6 kinds × 14 × 3 = 252 cases
SEEDS_PAIR = 9  # per kind and example: 2 kinds × 9 × 3 = 54 cases
CASES = [(ex, kind, s) for ex in EXAMPLES for kind in SINGLE for s in range(SEEDS_SINGLE)]
CASES += [(ex, kind, s) for ex in EXAMPLES for kind in PAIR for s in range(SEEDS_PAIR)]
_OUTCOME: dict[str, int] = {}
_WORST: list[float] = []  # the largest |Δ|/σ of each harmless case


def _body_split(data: bytes) -> tuple[bytes, bytes]:
    cut = data.index(b"--- data ---\n") + len(b"--- data ---\n")
    return data[:cut], data[cut:]


def _damage(c: Clean, kind: str, seed: int) -> dict[str, bytes]:
    rng = np.random.default_rng([15, seed, len(kind), EXAMPLES.index(_example(c))])
    names = list(c.files)
    if kind in SINGLE:
        name = names[int(rng.integers(0, len(names)))]
        return {name: SINGLE[kind](c, c.files[name], rng)}
    a, b = (names[int(i)] for i in rng.choice(len(names), size=2, replace=False))
    blocks = c.service.interface.layout.kind == "blocks"
    if kind == "copy":
        src = c.files[a]
        if blocks:
            return {a: c.files[a], b: _body_split(c.files[b])[0] + _body_split(src)[1]}
        return {a: c.files[a], b: src}
    if blocks:
        (ha, ba), (hb, bb) = _body_split(c.files[a]), _body_split(c.files[b])
        return {a: ha + bb, b: hb + ba}
    return {a: c.files[b], b: c.files[a]}


def _example(c: Clean) -> str:
    return next(ex for ex in EXAMPLES if clean(ex) is c)


@pytest.mark.parametrize(("example", "kind", "seed"), CASES)
def test_fuzzed_raw_data_is_refused_or_harmless(
    example: str, kind: str, seed: int, tmp_path: Path
) -> None:
    c = clean(example)
    files = _damage(c, kind, seed)
    if all(files[n] == c.files[n] for n in files):
        pytest.skip("the damage changed nothing")
    sf = write_subset(c, files, tmp_path)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no RuntimeWarning may reach the user
        ref = reference(example)
        try:
            damaged = read_alone(sf, tmp_path)
            # Spliced into the whole run: the plan checks, then the fit (which may
            # refuse the damaged data too, e.g. a plan it cannot solve).
            off = deviations(ref, recalibrate(ref, splice(ref, damaged)))
        except StrapcalError as err:
            assert err.file and err.reason and "Traceback" not in str(err), str(err)
            _OUTCOME["refused"] = _OUTCOME.get("refused", 0) + 1
            return
    worst = max(off, key=off.__getitem__)
    assert off[worst] <= LIMIT, f"accepted a silent change: {worst} off by {off[worst]:.3g} σ"
    _OUTCOME["harmless"] = _OUTCOME.get("harmless", 0) + 1
    _WORST.append(off[worst])


def test_the_fast_refit_is_the_real_estimator(tmp_path: Path) -> None:
    """Two undamaged positions read alone and spliced into the clean run: the refit
    prints the shipped results file's values exactly (K rows and parameters)."""
    for example in EXAMPLES:
        c, ref = clean(example), reference(example)
        names = list(c.files)[-2:]
        sf = write_subset(c, {n: c.files[n] for n in names}, tmp_path / example)
        refit = recalibrate(ref, splice(ref, read_alone(sf, tmp_path / example)))
        for new, shipped in zip(refit.fits, ref.results.fits):
            assert new.coefficients == shipped.coefficients
            assert [p.value for p in new.parameters] == [p.value for p in shipped.parameters]
        assert max(deviations(ref, refit).values()) == 0.0


def test_fuzz_case_count() -> None:
    """At least 300 cases; runs after them and prints how they ended."""
    assert len(CASES) >= 300
    worst = f", worst harmless case {max(_WORST):.3g} σ" if _WORST else ""
    print(f"\nfuzz outcomes over {len(CASES)} cases: {dict(sorted(_OUTCOME.items()))}{worst}")
