"""The bundled examples' derivation caches shipped in the package
(strapcal.model.shipped): listed by SHA-256 in package code, installed into a user's
cache only when they match that list, never executed unchecked, and current (the
products a calibration of each example asks for, all of them shipped)."""

from __future__ import annotations

import builtins
import hashlib
import json
import os
import subprocess
import sys
from pathlib import Path

from conftest import EXAMPLES
from strapcal.model import derived
from strapcal.model.shipped import SHIPPED_DIR, SUFFIX, install_shipped
from strapcal.model.shipped_index import SHIPPED

KEY = "ab" * 32
EXAMPLES_SHIPPED = ("bib", "bdus-d", "bdus-v", "mpu6050-handheld")


def _never() -> str:
    raise AssertionError("derived although a valid shipped product was installed")


def _ship(tmp: Path, listed: bytes, on_disk: bytes) -> tuple[dict[str, str], Path]:
    src = tmp / "shipped"
    src.mkdir()
    (src / f"toy-{KEY}{SUFFIX}").write_bytes(on_disk)
    return {f"toy-{KEY}": hashlib.sha256(listed).hexdigest()}, src


def test_shipped_product_installed_and_used(tmp_path: Path) -> None:
    body = b"VALUE = 1\n"
    index, src = _ship(tmp_path, body, body)
    cache = tmp_path / "cache"
    assert install_shipped(cache, index, src) == [cache / f"toy-{KEY}.py"]
    assert install_shipped(cache, index, src) == []  # present: left alone
    derived.clear_memory()
    ns = derived.cached_namespace("toy", KEY, _never, cache, required=("VALUE",))
    assert ns["VALUE"] == 1


def test_tampered_shipped_product_refused_and_derived_again(tmp_path: Path) -> None:
    tampered = b"import builtins\nbuiltins.STRAPCAL_TAMPERED = True\nVALUE = 666\n"
    index, src = _ship(tmp_path, b"VALUE = 1\n", tampered)
    cache = tmp_path / "cache"
    assert install_shipped(cache, index, src) == []
    assert not (cache / f"toy-{KEY}.py").exists()
    derived.clear_memory()
    ns = derived.cached_namespace("toy", KEY, lambda: "VALUE = 2\n", cache, required=("VALUE",))
    assert ns["VALUE"] == 2
    assert not hasattr(builtins, "STRAPCAL_TAMPERED")


def test_every_shipped_file_matches_its_listing() -> None:
    on_disk = {p.name[: -len(SUFFIX)]: p for p in SHIPPED_DIR.glob(f"*{SUFFIX}")}
    assert set(on_disk) == set(SHIPPED) and SHIPPED
    for stem, path in on_disk.items():
        assert hashlib.sha256(path.read_bytes()).hexdigest() == SHIPPED[stem], stem


_CURRENT = """
import json, sys
from strapcal.analysis.warm import warm_cache
from strapcal.model.shipped import install_shipped
from strapcal.service.loader import load_service_file
installed = len(install_shipped())
derived_now, used = [], set()
for path in sys.argv[1:]:
    warmed = warm_cache(load_service_file(path))
    derived_now += [p.name for p, now in warmed.files if now]
    used |= {p.stem for p, _ in warmed.files}
print(json.dumps([installed, derived_now, sorted(used)]))
"""


def test_shipped_caches_are_current(tmp_path: Path) -> None:
    # A fresh interpreter: products memoised by earlier tests would not reach the cache.
    services = [str(EXAMPLES / x / "service.xml") for x in EXAMPLES_SHIPPED]
    out = subprocess.run(
        [sys.executable, "-c", _CURRENT, *services],
        env={**os.environ, "STRAPCAL_CACHE_DIR": str(tmp_path)},
        capture_output=True,
        text=True,
        timeout=300,
        check=True,
    ).stdout
    installed, derived_now, used = json.loads(out.splitlines()[-1])
    assert installed == len(SHIPPED)
    assert not derived_now, f"not shipped (run examples/ship_caches.py): {derived_now}"
    assert set(used) == set(SHIPPED), "stale shipped products: run examples/ship_caches.py"
