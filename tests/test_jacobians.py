"""Lambdified readings and Jacobians (strapcal.model.jacobians): values, derivatives, cache."""

from __future__ import annotations

import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from strapcal.errors import StrapcalError
from strapcal.model import jacobian_cache as C
from strapcal.model import jacobian_source as D
from strapcal.model import jacobians as J
from strapcal.model.kinematics import full_turn_average_inputs, input_vectors
from strapcal.service import AxisRotation, Position, Stand

PHI = math.radians(55.7558)
STAND = Stand("paper", PHI, 9.81552, 7.292115e-5)
ARM = Stand(
    "arm",
    PHI,
    9.81552,
    7.292115e-5,
    lever_arm=(0.03, -0.02, 0.05),
    sequence=(AxisRotation(1, "O"), AxisRotation(2, "M", -1), AxisRotation(1, "I")),
)
CHANNEL = np.array([0.01, 2e-6, 1e-5, -2e-5, 3e-5, 2.0, 0.95])  # μ β τ ρ ε αX αZ


def positions(n: int = 9) -> list[Position]:
    rng = np.random.default_rng(3)
    out = []
    for k in range(n):
        i, m, o = rng.uniform(-np.pi, np.pi, 3)
        rate = 0.0 if k % 3 == 0 else rng.uniform(-3, 3)
        kind = "static" if rate == 0.0 else "dynamic"
        dur = 10.0 if rate == 0.0 else 2 * np.pi / abs(rate)
        out.append(Position(k + 1, f"P{k}", kind, i, m, o, dur, rate=rate))
    return out


def numeric_reading(stand: Stand, kind: str, R: np.ndarray, ch: np.ndarray) -> np.ndarray:
    """n from the NumPy kinematics and eq. (6), independently of SymPy."""
    mu, beta, tau, rho, eps, ax, az = ch
    e = np.array([np.cos(az), -np.sin(az) * np.cos(ax), np.sin(az) * np.sin(ax)])
    p = np.array([-np.sin(az), -np.cos(az) * np.cos(ax), np.cos(az) * np.sin(ax)])
    q = np.array([0.0, np.sin(ax), np.cos(ax)])
    C = np.vstack([e, (-p - q) / np.sqrt(2), (-p + q) / np.sqrt(2)])
    a, w = R[:, 1:4], R[:, 4:7]
    u, other = (a, w) if kind == "accelerometer" else (w, a)
    return (u @ e - mu - (other @ C.T) @ np.array([tau, rho, eps])) / beta


@pytest.fixture(scope="module")
def cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("jac-cache")


@pytest.mark.parametrize("stand", [STAND, ARM])
@pytest.mark.parametrize("kind", ["accelerometer", "gyro"])
def test_reading_matches_numeric_kinematics(stand: Stand, kind: str, cache: Path) -> None:
    plan = positions()
    sv = J.StandValues.from_stand(stand, chi=1.0002)
    pa = J.PositionArrays.from_positions(plan)
    inst = J.model_jacobians(stand, kind, "instant", cache).reading(sv, CHANNEL, pa)
    turn = J.model_jacobians(stand, kind, "full-turn", cache).reading(sv, CHANNEL, pa)
    for k, pos in enumerate(plan):
        R = input_vectors(stand, pos, np.zeros(1), None, chi=1.0002)
        assert np.isclose(inst[k], numeric_reading(stand, kind, R, CHANNEL)[0], rtol=1e-11)
        if pos.kind == "static":  # the full-turn view is for turning positions
            continue
        Rt = full_turn_average_inputs(stand, pos, 1, chi=1.0002)
        assert np.isclose(turn[k], numeric_reading(stand, kind, Rt, CHANNEL)[0], rtol=1e-11)


def _central(f, x0: np.ndarray, k: int, h: float) -> np.ndarray:  # noqa: ANN001
    up, dn = x0.copy(), x0.copy()
    up[k] += h
    dn[k] -= h
    return (f(up) - f(dn)) / (2 * h)


@pytest.mark.parametrize("view", ["instant", "full-turn"])
@pytest.mark.parametrize("kind", ["accelerometer", "gyro"])
def test_jacobians_match_central_differences(kind: str, view: str, cache: Path) -> None:
    jac = J.model_jacobians(ARM, kind, view, cache)
    plan = positions()
    pa = J.PositionArrays.from_positions(plan)
    s0 = np.array([ARM.g, ARM.earth_rate, 0.0, PHI, 0.0, 0.0, 0.0, 1.0])
    scale = np.array([10, 1e-4, 1, 1, 1, 1, 1, 1.0])

    def with_stand(s: np.ndarray) -> np.ndarray:
        arr = J.PositionArrays(pa.psi_i + s[4], pa.psi_m + s[5], pa.psi_o + s[6], pa.omega_c + s[2])
        return jac.reading(J.StandValues(s[0], s[1], s[3], s[7]), CHANNEL, arr)

    sv = J.StandValues(ARM.g, ARM.earth_rate, PHI, 1.0)
    Ds = jac.d_stand(sv, CHANNEL, pa)
    Dc = jac.d_channel(sv, CHANNEL, pa)
    assert Ds.shape == (len(plan), 8) and Dc.shape == (len(plan), 7)
    # Steps of 1e-3 of each scale: the accelerometer reading is ~1e7 LSB and its
    # Earth-rate parts are 1e-12 of it, so smaller steps drown in round-off.
    for k in range(8):
        fd = _central(with_stand, s0, k, 1e-3 * scale[k])
        assert np.allclose(Ds[:, k], fd, rtol=1e-6, atol=1e-6 * np.abs(fd).max() + 1e-300)
    cscale = np.array([1e-2, 2e-6, 1e-5, 1e-5, 1e-5, 1, 1])
    for k in range(7):
        fd = _central(lambda c: jac.reading(sv, c, pa), CHANNEL, k, 1e-4 * cscale[k])
        assert np.allclose(Dc[:, k], fd, rtol=1e-6, atol=1e-6 * np.abs(fd).max() + 1e-300)


def test_cache_is_reused_without_sympy(cache: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    first = J.model_jacobians(STAND, "gyro", "instant", cache)
    J.clear_memory()

    def no_derivation(*_args: object) -> str:
        raise AssertionError("derived again despite a warm cache")

    monkeypatch.setattr(J, "generate_source", no_derivation)
    again = J.model_jacobians(STAND, "gyro", "static", cache)  # alias of instant
    assert again.model_hash == first.model_hash
    assert Path(again.source_file).name == f"jac-{first.model_hash}.py"
    text = Path(again.source_file).read_text()
    assert "import numpy" in text and "pickle" not in text


def test_model_hash_tracks_content(cache: Path) -> None:
    keys = {
        C.model_key(st, kind, view)
        for st in (STAND, ARM)
        for kind in ("accelerometer", "gyro")
        for view in ("instant", "full-turn")
    }
    assert len(keys) == 8
    sf = Stand("x", PHI, 9.8, 7e-5, gravity_convention="specific-force")
    assert C.model_key(sf, "gyro") != C.model_key(STAND, "gyro")
    # Site values are inputs, not model content.
    assert C.model_key(Stand("y", 0.1, 9.7, 7e-5), "gyro") == C.model_key(STAND, "gyro")
    jac = J.model_jacobians(STAND, "accelerometer", "instant", cache)
    ns: dict = {}
    exec(Path(jac.source_file).read_text(), ns)
    exprs = D.model_expressions(STAND, "accelerometer", "instant")
    assert ns["EXPR_SHA256"] == D.expression_hash(exprs)


def test_corrupt_or_foreign_cache_file_is_rebuilt(tmp_path: Path) -> None:
    key = C.model_key(STAND, "accelerometer", "full-turn")
    path = tmp_path / f"jac-{key}.py"
    path.write_text("def reading(:\n")  # truncated / corrupt
    jac = J.model_jacobians(STAND, "accelerometer", "full-turn", tmp_path)
    assert "MODEL_HASH" in path.read_text()
    J.clear_memory()
    path.write_text(path.read_text().replace(key, "0" * 64))  # not this model
    J.model_jacobians(STAND, "accelerometer", "full-turn", tmp_path)
    assert key in path.read_text()
    assert jac.model_hash == key
    assert not [p for p in tmp_path.iterdir() if p.suffix == ".tmp"]


def test_env_cache_dir_and_bad_kind(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("STRAPCAL_CACHE_DIR", str(tmp_path / "env"))
    assert C.cache_directory() == tmp_path / "env"
    assert C.cache_directory(tmp_path) == tmp_path
    with pytest.raises(StrapcalError, match="temperature"):
        J.model_jacobians(STAND, "temperature")
    with pytest.raises(StrapcalError, match="view"):
        J.model_jacobians(STAND, "gyro", "sideways")


def test_concurrent_writers(tmp_path: Path) -> None:
    code = (
        "import sys, math; from strapcal.model.jacobians import model_jacobians; "
        "from strapcal.service import Stand; "
        "s = Stand('c', 1.0, 9.8, 7e-5, lever_arm=(0.0, 0.0, 0.01)); "
        "print(model_jacobians(s, 'accelerometer', 'full-turn', sys.argv[1]).model_hash)"
    )
    env = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1"}
    procs = [
        subprocess.Popen(
            [sys.executable, "-c", code, str(tmp_path)], stdout=subprocess.PIPE, text=True, env=env
        )
        for _ in range(2)
    ]
    hashes = {p.communicate(timeout=120)[0].strip() for p in procs}
    assert all(p.returncode == 0 for p in procs) and len(hashes) == 1
    files = [f for f in tmp_path.iterdir() if f.name != ".secret"]  # the cache's HMAC key
    assert [f.name for f in files] == [f"jac-{hashes.pop()}.py"]
