"""Hostile inputs aimed at the checks ahead of the fit (issue 11, h74): time stamps NaN,
equal, decreasing or huge around a turn with a logged angle, late stamps on the first
(h86: a head, left out), second and last samples, on a chunk edge, two one sample
apart, in a static, angles that wrap, and NaN / inf / huge means reaching plausibility
and the unit mix-up rule.

    .venv/bin/python benchmarks/prefit_hostile.py [--chunk 50]

Each case edits bib's data (one CSV cell, `bib_179.csv` = the turn D33, `bib_001.csv` =
the static S000), reads it with `read_data` (chunks of `--chunk` samples: chunk edges
inside a position) and runs `collect` then `check_plausible` as `calibrate` does, every
warning an error. A case passes when it is refused by a StrapcalError naming the file and
a position or line, or accepted where the fault cannot harm the fit (a repaired isolated
stamp, its warning naming the sample). A traceback, a warning, a refusal without a file
or place, or an accepted fault that the rule does not cover, fails.

A step of the stamps under a quarter period (late stamps, bursts, a clock 4 or 9 ms ahead
from some sample on) no longer reaches the turn's rate: the times go on the device's
sample clock (strapcal.fit.sample_clock), each stretch between steps with its own offset.
Those cases ("warn") pass when accepted with a warning naming the position and with the
turn's rate that of the unedited data (to 1e-9); before, they tilted the rate (G3 β
18.6σ off at a 9 ms step), so they were refused. Since 2026-12-17 a late stamp over a
quarter period (50 ms) goes on the grid as well, where the position's end stamps
confirm its records' order as the samples' numbers (strapcal.fit.stamp_numbers), instead
of keeping the position's stamps for the late-stamp repair: 48 of 48 pass either way.
"""

from __future__ import annotations

import argparse
import functools
import shutil
import sys
import tempfile
import warnings
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from strapcal.errors import StrapcalError  # noqa: E402
from strapcal.fit.channels import specs_from_service  # noqa: E402
from strapcal.fit.collect import collect  # noqa: E402
from strapcal.fit.plausibility import check_plausible  # noqa: E402
from strapcal.readers import read_data  # noqa: E402
from strapcal.service.loader import load_service_file  # noqa: E402

BIB = ROOT / "examples" / "bib"
TURN, STATIC = "bib_179.csv", "bib_001.csv"
T, PSI = 0, 1  # columns: t_ms, psi_i_udeg
Rows = list[list[str]]


def _cell(row: int, col: int, value) -> Callable[[Rows], None]:
    def edit(rows: Rows) -> None:
        rows[row][col] = value(rows[row][col]) if callable(value) else value

    return edit


def _many(*edits) -> Callable[[Rows], None]:
    def edit(rows: Rows) -> None:
        for e in edits:
            e(rows)

    return edit


def _late(row: int, ms: int = 50) -> Callable[[Rows], None]:
    return _cell(row, T, lambda v: str(int(v) + ms))


def _jump(ms: int, at: int = 60) -> Callable[[Rows], None]:
    """The clock `ms` ahead from row `at` on (the middle), no record lost (planted
    time-jump-9q)."""

    def edit(rows: Rows) -> None:
        for r in rows[at:]:
            r[T] = str(int(r[T]) + ms)

    return edit


def _wrap(rows: Rows) -> None:
    """The angle logged modulo 360° from a 180° start (wraps mid-turn)."""
    for r in rows:
        r[PSI] = str((int(r[PSI]) + 180_000_000) % 360_000_000)


def _stale(rows: Rows) -> None:
    """One sample's angle the previous one's (a stale angle field)."""
    rows[60][PSI] = rows[59][PSI]


def _all(col: int, value: str) -> Callable[[Rows], None]:
    def edit(rows: Rows) -> None:
        for r in rows:
            r[col] = value

    return edit


# name: (file, edit of the data rows, "refuse" | "accept" | "either" | "warn")
CASES: dict[str, tuple[str, Callable[[Rows], None], str]] = {
    "t-nan": (TURN, _cell(60, T, "nan"), "refuse"),
    "t-inf": (TURN, _cell(60, T, "inf"), "refuse"),
    "t-equal": (TURN, _cell(60, T, lambda v: str(int(v) - 100)), "refuse"),
    "t-decreasing": (TURN, _cell(60, T, lambda v: str(int(v) - 150)), "refuse"),
    "t-huge": (TURN, _cell(60, T, "9" * 30), "refuse"),
    "t-1e300": (TURN, _cell(60, T, "1e300"), "refuse"),
    "t-huge-last": (TURN, _cell(-1, T, "1e300"), "refuse"),
    "psi-nan": (TURN, _cell(60, PSI, "nan"), "refuse"),
    "psi-huge": (TURN, _cell(60, PSI, "1e300"), "refuse"),
    "late-first": (TURN, _late(0), "accept"),  # a head: left out (h86)
    "late-first-two": (TURN, _many(_late(0, 40), _late(1, 20)), "accept"),
    "jump-9q-first-three": (TURN, _jump(9, 3), "accept"),  # a head: as a late stamp
    "jump-9q-first-five": (TURN, _jump(9, 5), "warn"),  # longer than MAX_BURST
    "late-second": (TURN, _late(1), "accept"),
    "late-third": (TURN, _late(2), "accept"),
    "late-last": (TURN, _late(-1), "accept"),  # a tail: left out (h83)
    "late-last-two": (TURN, _many(_late(-1), _late(-2, 30)), "accept"),
    "jump-9q-last-three": (TURN, _jump(9, -3), "accept"),  # a tail: as a late stamp
    "jump-9q-last-five": (TURN, _jump(9, -5), "warn"),  # longer than MAX_BURST
    "jump-9q-chunk-edge": (TURN, _jump(9, 70), "warn"),  # the chunk's last sample on
    "late-second-last": (TURN, _late(-2), "accept"),
    # at --chunk 50 D33 is read as chunks of 71 and 49 samples (the reader's blocks)
    "late-chunk-first": (TURN, _late(71), "accept"),
    "late-chunk-last": (TURN, _late(70), "accept"),  # decided with the next chunk (h83)
    "late-burst-chunk-edge": (TURN, _many(_late(69, 7), _late(70, 5), _late(71, 9)), "accept"),
    "late-chunk-second-last": (TURN, _late(69), "accept"),
    "late-two-apart": (TURN, _many(_late(60), _late(62)), "accept"),  # two bursts (h83)
    "late-two-far": (TURN, _many(_late(30), _late(90)), "accept"),
    "late-two-in-a-row": (TURN, _many(_late(60), _late(61)), "accept"),  # a burst (h83)
    "late-burst-4": (TURN, _many(*(_late(k, 3 + k % 5) for k in range(40, 44))), "accept"),
    "late-burst-5": (TURN, _many(*(_late(k, 6) for k in range(40, 45))), "warn"),
    "jump-and-back-8": (TURN, _many(*(_late(k, 9) for k in range(40, 48))), "warn"),
    "late-huge": (TURN, _late(60, 5000), "refuse"),
    "late-4q": (TURN, _late(60, 4), "accept"),
    "jump-9q": (TURN, _jump(9), "warn"),
    "jump-4q": (TURN, _jump(4), "warn"),
    "jump-2q": (TURN, _jump(2), "either"),  # below the limit: 3 q_t
    "early-to-equal": (TURN, _late(60, -100), "refuse"),
    "late-static": (STATIC, _late(60), "either"),  # a static's time reaches no input
    "wrap-turn": (TURN, _wrap, "accept"),
    "wrap-turn-late": (TURN, _many(_wrap, _late(60)), "accept"),
    "angle-frozen": (TURN, _all(PSI, "0"), "refuse"),
    "angle-stale-one": (TURN, _stale, "either"),
    "reading-1e300": (TURN, _all(2, "1e300"), "refuse"),
    "reading-nan-all": (TURN, _all(2, "nan"), "refuse"),
    "reading-inf-static": (STATIC, _all(6, "inf"), "refuse"),
    "reading-1e300-static": (STATIC, _all(6, "1e300"), "refuse"),
    "reading-zero-static": (STATIC, _all(6, "0"), "refuse"),
    "reading-1e200-gyro": (TURN, _all(8, "1e200"), "refuse"),
}


@functools.cache
def _clean_rates() -> dict[str, float]:
    """The turns' realised rates (rad/s) of bib's unedited data."""
    service = load_service_file(str(BIB / "service.xml"))
    raw = read_data(service, BIB / "data")
    return collect(service, raw, specs_from_service(service), quiet=True).realised_rate


def run_case(name: str, work: Path, chunk: int) -> str:
    """'' if the case passed, else what went wrong."""
    file, edit, want = CASES[name]
    data = work / name
    shutil.copytree(BIB / "data", data)
    lines = (data / file).read_text(encoding="utf-8").splitlines()
    rows = [ln.split(",") for ln in lines[1:]]
    edit(rows)
    (data / file).write_text(
        "\n".join([lines[0]] + [",".join(r) for r in rows]) + "\n", encoding="utf-8"
    )
    service = load_service_file(str(BIB / "service.xml"))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        try:
            raw = read_data(service, data, chunk_samples=chunk)
            got = collect(service, raw, specs_from_service(service), quiet=True)
            check_plausible(
                service, got.means, got.mean_inputs, {q.position: q.source for q in got.quality}
            )
        except StrapcalError as err:
            text = str(err)
            print(f"  {name}: refused: {text[:260]}")
            if not err.file or not err.where:
                return f"refusal without a file or a place: {text}"
            return "" if want in ("refuse", "either") else f"refused, expected accepted: {text}"
        except Exception as err:  # noqa: BLE001 - the point of the sweep
            return f"{type(err).__name__}: {err}"
    shown = "; ".join(w[:200] for w in raw.warnings) or "no warning"
    print(f"  {name}: accepted: {shown}")
    if want == "refuse":
        return f"accepted, expected refused ({shown})"
    if file == TURN and ("late" in name or want == "warn") and not raw.warnings:
        return "accepted without a warning"
    if want == "warn":
        rate, clean = got.realised_rate["D33"], _clean_rates()["D33"]
        if abs(rate / clean - 1.0) > 1e-9:
            return f"accepted with D33's rate {rate / clean - 1.0:.3g} off the unedited data's"
    return ""


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--chunk", type=int, default=50, help="read chunk (samples)")
    ap.add_argument("case", nargs="*", default=list(CASES))
    args = ap.parse_args()
    failed = 0
    with tempfile.TemporaryDirectory(prefix="strapcal-hostile-") as tmp:
        for name in args.case:
            problem = run_case(name, Path(tmp), args.chunk)
            if problem:
                failed += 1
                print(f"FAIL {name}: {problem}", flush=True)
    print(f"{len(args.case)} cases at chunk {args.chunk}, {failed} failing")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
