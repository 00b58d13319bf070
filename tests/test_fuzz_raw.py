"""Fixed-seed fuzzing of the three examples' raw formats (issue 15, item 8).

Each case damages one or two positions of an example's shipped data — truncation,
bit flips, an extreme number (binary: with its CRC recomputed), shuffled,
duplicated or dropped samples, two files swapped or one copied over another —
and runs the checks `calibrate` makes before its fit on those positions. A case
passes if it ends in a StrapcalError, or if the damaged positions' mean readings
stay within 5σ of the clean ones. Any other exception or a RuntimeWarning fails.
Swaps the data cannot tell apart before the fit (two static positions of a
gyro-only unit see nearly the same Earth rate) are counted, not failed: the
post-fit residual check owns them.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
from fuzzkit import PAIR, SINGLE, Clean, clean, prefit, write_subset
from strapcal.errors import StrapcalError

EXAMPLES = ("bib", "bdus-d", "bdus-v")
SEEDS_SINGLE = 14  # per kind and example: 6 kinds × 14 × 3 = 252 cases
SEEDS_PAIR = 9  # per kind and example: 2 kinds × 9 × 3 = 54 cases
CASES = [(ex, kind, s) for ex in EXAMPLES for kind in SINGLE for s in range(SEEDS_SINGLE)]
CASES += [(ex, kind, s) for ex in EXAMPLES for kind in PAIR for s in range(SEEDS_PAIR)]
_OUTCOME: dict[str, int] = {}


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


def _static_gyro_only(c: Clean, names: list[str]) -> bool:
    kinds = {ch.kind for ch in c.service.device.channels}
    static = all(c.service.plan.positions[_idx(c, n)].kind == "static" for n in names)
    return "accelerometer" not in kinds and static


def _idx(c: Clean, name: str) -> int:
    return next(i for i, p in enumerate(c.service.plan.positions) if p.name == name)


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
        try:
            means = prefit(sf, tmp_path)
        except StrapcalError as err:
            assert str(err) and "Traceback" not in str(err)
            _OUTCOME["refused"] = _OUTCOME.get("refused", 0) + 1
            return
    off = {
        n: float(np.max(np.abs(means[n] - c.mean[n]) / np.maximum(c.sem[n], 1e-300))) for n in files
    }
    if kind == "swap" and _static_gyro_only(c, list(files)):
        _OUTCOME["left to the post-fit check"] = _OUTCOME.get("left to the post-fit check", 0) + 1
        return
    assert max(off.values()) <= 5.0, f"accepted a silent change: {off}"
    _OUTCOME["harmless"] = _OUTCOME.get("harmless", 0) + 1


def test_fuzz_case_count() -> None:
    """At least 300 cases; runs after them and prints how they ended."""
    assert len(CASES) >= 300
    print(f"\nfuzz outcomes over {len(CASES)} cases: {dict(sorted(_OUTCOME.items()))}")
