"""The demo's steps after the results file: each reads only the results file."""

from __future__ import annotations

from pathlib import Path
from typing import Iterator

from .codegen_run import generate_code
from .render_demo import demo_outputs


def downstream(results_path: Path, out: Path, quiet: bool) -> Iterator[str]:
    """Generated C and Ada, then the protocol and the documentation sections."""
    for lang in ("c", "ada"):
        files = generate_code(results_path, lang, out / "generated" / lang)
        yield f"{lang} code: {', '.join(str(p) for p in files)}"
    yield from demo_outputs(results_path, out, quiet)
