"""Where a protocol's figure drawing goes: per figure, CPU by phase and the work done.

    python benchmarks/figure_work.py [RESULTS.xml] [--lang en] [--repeats 3]

Draws every figure of the results file's protocol (default: the bib example) in
this process, no figure cache, `--repeats` times, and prints per figure the least
CPU seconds (process time) of building the axes and artists, of `tight_layout`
and of `savefig` (SVG), and counts that do not depend on the machine's load:
figure draws, tick updates, ticks created, text layouts, text measurements (font
set_text calls for a width) on the first, cold pass. CPU times under load are
inflated; the counts are what a change to the drawing code should be judged by
(with the CPU of both sides measured in turns).
"""

from __future__ import annotations

import argparse
import collections
import functools
import os
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
BIB = ROOT / "examples" / "bib" / "results.xml"
COUNTED = (
    ("matplotlib.figure", "Figure", "draw", "draws"),
    ("matplotlib.axis", "Axis", "_update_ticks", "tick updates"),
    ("matplotlib.axis", "Tick", "__init__", "ticks made"),
    ("matplotlib.text", "Text", "_get_layout", "text layouts"),
    ("matplotlib.textpath", "TextToPath", "get_text_width_height_descent", "measured"),
)
PHASES = (
    ("matplotlib.figure", "Figure", "tight_layout", "tight_layout"),
    ("matplotlib.figure", "Figure", "savefig", "savefig"),
)


def _wrap(module: str, cls: str, name: str, hook: Callable[[str, float], None], label: str) -> None:
    """Replace `module.cls.name` by a wrapper reporting (label, CPU seconds) to `hook`."""
    owner = getattr(sys.modules[module], cls)
    inner = getattr(owner, name)

    @functools.wraps(inner)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        start = time.process_time()
        try:
            return inner(*args, **kwargs)
        finally:
            hook(label, time.process_time() - start)

    setattr(owner, name, wrapper)


def figure_calls(results: Path, lang: str) -> list[tuple[str, Callable[[], bytes]]]:
    """(name, draw) of every figure the protocol of `results` in `lang` asks for."""
    from strapcal.render import figure_cache, i18n
    from strapcal.render.protocol import figures
    from strapcal.results.trust import checked_results

    r = checked_results(results.read_bytes(), str(results))
    calls: list[tuple[str, Callable[[], bytes]]] = []

    def plan(name: str, key: str, draw: Callable[[], bytes]) -> bytes:
        calls.append((name, draw))
        return b""

    figure_cache.ROUTE = plan
    try:
        word = lambda key: i18n.word(key, lang)  # noqa: E731
        for build in (
            figures.noise_figures,
            figures.budget_figures,
            figures.residual_figures,
            figures.degree_figures,
        ):
            build(r, word)
    finally:
        figure_cache.ROUTE = None
    return calls


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", nargs="?", type=Path, default=BIB)
    ap.add_argument("--lang", default="en")
    ap.add_argument("--repeats", type=int, default=3)
    opts = ap.parse_args()
    os.environ["STRAPCAL_NO_FIGURE_CACHE"] = "1"
    start = time.process_time()
    import strapcal.render.figure_residuals  # noqa: F401 - matplotlib and the drawing code
    import strapcal.render.figures  # noqa: F401

    print(f"import of matplotlib and the drawing code: {time.process_time() - start:.3f} s CPU")
    calls = figure_calls(opts.results, opts.lang)
    counts: collections.Counter[str] = collections.Counter()
    phases: collections.Counter[str] = collections.Counter()
    for module, cls, name, label in COUNTED:
        _wrap(module, cls, name, lambda lab, _s: counts.update([lab]), label)
    for module, cls, name, label in PHASES:
        _wrap(module, cls, name, lambda lab, s: phases.update({lab: s}), label)
    best: dict[int, dict[str, float]] = {}
    first: dict[int, collections.Counter[str]] = {}
    for rep in range(opts.repeats):
        for i, (_, draw) in enumerate(calls):
            counts.clear()
            phases.clear()
            t = time.process_time()
            draw()
            total = time.process_time() - t
            row = {"total": total, **phases}
            row["build"] = total - phases["tight_layout"] - phases["savefig"]
            if rep == 0:
                first[i] = collections.Counter(counts)
            best[i] = {k: min(v, best.get(i, row).get(k, v)) for k, v in row.items()}
    labels = [label for *_, label in COUNTED]
    print(
        f"{'figure':26s} {'total':>6s} {'build':>6s} {'tight':>6s} {'savefig':>7s}  "
        + " | ".join(labels)
    )
    sums: collections.Counter[str] = collections.Counter()
    for i, (name, _) in enumerate(calls):
        b = best[i]
        sums.update(b)
        sums.update(first[i])
        print(
            f"{name:26s} {b['total']:6.3f} {b['build']:6.3f} {b['tight_layout']:6.3f} "
            f"{b['savefig']:7.3f}  " + " | ".join(f"{first[i][k]:d}" for k in labels)
        )
    print(
        f"{'sum (least CPU, s)':26s} {sums['total']:6.3f} {sums['build']:6.3f} "
        f"{sums['tight_layout']:6.3f} {sums['savefig']:7.3f}  "
        + " | ".join(f"{sums[k]:d}" for k in labels)
    )


if __name__ == "__main__":
    main()
