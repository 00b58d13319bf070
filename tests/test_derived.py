"""The derivation cache (strapcal.model.derived): verified before it runs, re-derived
when altered, and a warm calibration that never imports SymPy."""

from __future__ import annotations

import hashlib
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from strapcal.model import derived
from strapcal.model.physical import NAMES
from strapcal.model.view_source import view_functions, view_key

ROOT = Path(__file__).resolve().parent.parent
BIB = ROOT / "examples" / "bib"
K_ROW = np.array([0.1, 0.0, 0.0, 0.0, 0.9, 0.3, -0.2])
NOMINAL = (0.3, 1.2)  # α_X0, α_Z0 (rad) of the view about the nominal axis


def _fresh_view(cache: Path) -> tuple[Path, np.ndarray]:
    derived.clear_memory()
    values, _ = view_functions("gyro", NAMES["gyro"], cache)
    path = derived.cache_file("view", view_key("gyro", NAMES["gyro"]), cache)
    return path, np.asarray(values(*K_ROW, *NOMINAL), dtype=float).ravel()


def _tamper(path: Path, marker: Path, rehash: bool) -> None:
    """Append code that would leave `marker` if it ever ran; optionally fix the
    header's SHA-256 so only the HMAC can tell."""
    data = path.read_bytes()
    head, body = data.split(b"\n", 1)
    body += f"\nopen({str(marker)!r}, 'w').write('executed')\n".encode()
    if rehash:
        digest = hashlib.sha256(body).hexdigest().encode()
        head = re.sub(rb"sha256=[0-9a-f]{64}", b"sha256=" + digest, head)
    path.write_bytes(head + b"\n" + body)


@pytest.mark.parametrize("rehash", [False, True], ids=["sha256", "hmac"])
def test_altered_cache_file_is_rederived_never_executed(tmp_path: Path, rehash: bool) -> None:
    cache = tmp_path / "cache"
    path, first = _fresh_view(cache)
    assert path.read_bytes().startswith(b"# strapcal-derived view ")
    marker = tmp_path / "ran"
    _tamper(path, marker, rehash)
    path2, again = _fresh_view(cache)
    loaded = derived.loaded_products()
    assert path2 == path and loaded == [(path, True)]  # derived again, not loaded
    assert not marker.exists()
    assert b"executed" not in path.read_bytes()  # replaced by a fresh derivation
    np.testing.assert_array_equal(again, first)
    # The fresh file is trusted again: the next process-level load takes it from disk.
    _fresh_view(cache)
    assert derived.loaded_products() == [(path, False)]


def test_cache_without_a_trusted_secret_is_not_read(tmp_path: Path) -> None:
    cache = tmp_path / "cache"
    path, first = _fresh_view(cache)
    os.chmod(cache / ".secret", 0o644)  # readable by others: anyone could sign files
    path2, again = _fresh_view(cache)
    assert derived.loaded_products() == [(path, True)]
    np.testing.assert_array_equal(again, first)


def test_warm_calibrate_imports_no_sympy(tmp_path: Path) -> None:
    # The session's cache (the other tests fill it): `cache --warm` then only
    # verifies what is there and derives what is missing.
    env = dict(os.environ)
    env.pop("SOURCE_DATE_EPOCH", None)
    service = str(BIB / "service.xml")
    warm = subprocess.run(
        [sys.executable, "-m", "strapcal", "cache", "--warm", service],
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert warm.returncode == 0, warm.stderr
    assert "product(s)" in warm.stdout
    run = subprocess.run(
        [sys.executable, "-X", "importtime", "-m", "strapcal", "calibrate", service]
        + ["--data", str(BIB / "data"), "--out", str(tmp_path / "out"), "--quiet"],
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert run.returncode == 0, run.stderr[-2000:]
    modules = [line.rsplit("|", 1)[-1].strip() for line in run.stderr.splitlines()]
    assert "strapcal.analysis.pipeline" in modules  # the import log is there
    assert not [m for m in modules if m.split(".")[0] == "sympy"]
    assert (tmp_path / "out" / "results.xml").exists()
