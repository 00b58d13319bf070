"""Make the derivation caches the package ships for the bundled examples.

Warms an empty cache with every product a calibration of each example uses
(`strapcal cache --warm`), then writes each product's generated source, without its
signed header, to generator/model/shipped/<name>-<key>.derived and lists their
SHA-256 in generator/model/shipped_index.py (the trust root, see
strapcal.model.shipped). Run it after examples/regenerate.py whenever the derivation
code or the SymPy version changes (tests/test_shipped_caches.py says when):

    python examples/ship_caches.py
"""

from __future__ import annotations

import hashlib
import os
import shutil
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
OUT = ROOT / "generator" / "model" / "shipped"
INDEX = ROOT / "generator" / "model" / "shipped_index.py"
EXAMPLES = ("bib", "bdus-d", "bdus-v", "mpu6050-handheld")

HEAD = '''"""SHA-256 of each shipped derivation cache file (strapcal.model.shipped): the
trust root of the shipped caches. Written by examples/ship_caches.py; do not edit."""

SHIPPED: dict[str, str] = {
'''


def main() -> None:
    with tempfile.TemporaryDirectory(prefix="strapcal-ship-") as tmp:
        os.environ["STRAPCAL_CACHE_DIR"] = tmp
        from strapcal.analysis.warm import warm_cache
        from strapcal.service.loader import load_service_file

        files: dict[str, bytes] = {}
        for example in EXAMPLES:
            warmed = warm_cache(load_service_file(str(HERE / example / "service.xml")))
            for path, _ in warmed.files:
                data = path.read_bytes()
                files[path.stem] = data[data.index(b"\n") + 1 :]  # the source, no header
    shutil.rmtree(OUT, ignore_errors=True)
    OUT.mkdir(parents=True)
    lines = []
    for stem in sorted(files):
        (OUT / f"{stem}.derived").write_bytes(files[stem])
        digest = hashlib.sha256(files[stem]).hexdigest()
        lines.append(f'    "{stem}": (\n        "{digest}"\n    ),\n')  # ruff-formatted
    INDEX.write_text(HEAD + "".join(lines) + "}\n", encoding="utf-8")
    print(f"{len(files)} products in {OUT.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
