"""The bundled examples' derivation caches shipped in the package
(strapcal.model.shipped): listed by SHA-256 in package code, installed into a user's
cache only when they match that list, never executed unchecked, and current (the
products a calibration of each example asks for, all of them shipped)."""

from __future__ import annotations

import builtins
import hashlib
from pathlib import Path

import pytest
from conftest import EXAMPLES
from strapcal.model import derived
from strapcal.model.shipped import SHIPPED_DIR, SUFFIX, install_shipped
from strapcal.model.shipped_index import SHIPPED

KEY = "ab" * 32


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


def test_shipped_caches_are_current(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from strapcal.analysis.warm import warm_cache
    from strapcal.service.loader import load_service_file

    monkeypatch.setenv("STRAPCAL_CACHE_DIR", str(tmp_path))
    assert len(install_shipped()) == len(SHIPPED)
    used = set()
    for example in ("bib", "bdus-d", "bdus-v", "mpu6050-handheld"):
        warmed = warm_cache(load_service_file(str(EXAMPLES / example / "service.xml")))
        derived_now = [p.name for p, now in warmed.files if now]
        assert not derived_now, f"{example}: not shipped (run examples/ship_caches.py)"
        used |= {p.stem for p, _ in warmed.files}
    assert used == set(SHIPPED), "stale shipped products: run examples/ship_caches.py"
