"""Fixed non-zero K-row terms (issue 12 item 4): `<fix term= value= unit=/>` in a
<channel-model> is read with its unit, refused with file and line when wrong; the
fit subtracts the fixed contribution, estimates the rest, and counts the degrees of
freedom of the estimated coefficients only. The fits here run on a design written in
this file and are checked against numpy's lstsq on the same design."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLES
from lxml import etree
from strapcal.cli.demo import example_file
from strapcal.errors import StrapcalError
from strapcal.fit.channels import ChannelSpec, fit_stream
from strapcal.service.loader import load_service_file
from strapcal.service.units import STANDARD_GRAVITY

NS = "urn:strapcal:service:1"
DEG = np.pi / 180.0


def _service(tmp: Path, model: str, example: str = "bdus-d") -> Path:
    """The example's service file with its <channel-model> elements replaced."""
    text = example_file(example, "service.xml").read_text("utf-8")
    text = re.sub(r"<channel-model .*?(/>|</channel-model>)", "", text, flags=re.S)
    text = text.replace("</averaging-time>", "</averaging-time>\n" + model, 1)
    path = tmp / "service.xml"
    path.write_text(text, "utf-8")
    return path


def _model(fixes: str, attrs: str = 'degree="3" nonlinear="w"', rest: bool = True) -> str:
    others = '<channel-model channels="G2 G3 G4" degree="3" nonlinear="w"/>' if rest else ""
    return f'<channel-model channels="G1" {attrs}>{fixes}</channel-model>{others}'


def test_fixed_terms_are_read_in_the_k_rows_unit(tmp_path: Path) -> None:
    fixes = (
        '<fix term="a_x" value="0.5" unit="reading/g"/>'
        '<fix term="w_z" value="2" unit="reading/(deg/s)"/>'
        '<fix term="1" value="-3.25" unit="reading"/>'
        '<fix term="w_x^3" value="12.5" unit="reading/(rad/s)^3"/>'
        '<fix term="a_y" value="7" unit="reading/(m/s^2)"/>'
        # a product's SI unit per factor or with one quantity's factors collected
        '<fix term="w_x^2*w_y" value="4.5" unit="reading/(rad/s)^3"/>'
        '<fix term="w_x*w_z" value="1.5" unit="reading/(rad/s)*(rad/s)"/>'
        '<fix term="w_y^2*w_z" value="2.5" unit="reading/(rad/s)^2*(rad/s)"/>'
    )
    sf = load_service_file(str(_service(tmp_path, _model(fixes))))
    got = dict(sf.model.for_channel("G1").fixed)
    assert got["a_x"] == pytest.approx(0.5 / STANDARD_GRAVITY, rel=1e-15)
    assert got["w_z"] == pytest.approx(2.0 / DEG, rel=1e-15)
    assert got["1"] == -3.25 and got["w_x^3"] == 12.5 and got["a_y"] == 7.0
    assert got["w_x^2*w_y"] == 4.5 and got["w_x*w_z"] == 1.5 and got["w_y^2*w_z"] == 2.5
    assert sf.model.for_channel("G2").fixed == ()


def _fix_line(path: Path, needle: str) -> int:
    return next(i for i, ln in enumerate(path.read_text().splitlines(), 1) if needle in ln)


@pytest.mark.parametrize(
    ("fixes", "attrs", "reason"),
    [
        ('<fix term="a_q" value="1" unit="reading/g"/>', None, "malformed feature term"),
        (
            '<fix term="a_x" value="1" unit="reading/g"/>',
            'degree="1" drop="a_x"',
            "both fixed and dropped",
        ),
        (
            '<fix term="a_x" value="1" unit="reading/g"/>'
            '<fix term="a_x" value="2" unit="reading/g"/>',
            None,
            "fixed twice",
        ),
        ('<fix term="a_x" value="1e999" unit="reading/g"/>', None, "not finite"),
        ('<fix term="a_x" value="0" unit="reading/g"/>', None, "drop instead"),
        ('<fix term="a_x" value="1" unit="reading/(deg/s)"/>', None, "unit of angular-rate"),
        ('<fix term="a_x" value="1" unit="g"/>', None, "reading/U"),
        ('<fix term="w_x^3" value="1" unit="reading/(deg/s)^3"/>', None, "its SI unit"),
        ('<fix term="w_x^2*w_y" value="1" unit="reading/(rad/s)^2"/>', None, "(rad/s)^3"),
        ('<fix term="1" value="1" unit="reading/g"/>', None, "takes unit 'reading'"),
    ],
)
def test_bad_fixed_terms_are_refused_at_their_line(
    tmp_path: Path, fixes: str, attrs: str | None, reason: str
) -> None:
    path = _service(
        tmp_path, _model(fixes.replace("/><", "/>\n<"), attrs or 'degree="3" nonlinear="w"')
    )
    with pytest.raises(StrapcalError) as err:
        load_service_file(str(path))
    # the last <fix> is the one at fault in every case
    line = max(i for i, ln in enumerate(path.read_text().splitlines(), 1) if "<fix " in ln)
    assert err.value.file == str(path) and f"line {line}" in err.value.where, err.value
    assert reason in str(err.value), err.value


def test_a_not_a_number_value_is_refused_by_the_schema_at_its_line(tmp_path: Path) -> None:
    path = _service(tmp_path, _model('\n<fix term="a_x" value="NaN" unit="reading/g"/>'))
    with pytest.raises(StrapcalError) as err:
        load_service_file(str(path))
    assert f"line {_fix_line(path, '<fix ')}" in err.value.where, err.value


def test_a_term_the_model_does_not_hold_is_refused(tmp_path: Path) -> None:
    # degree 3 in w holds no a_x^2; degree 1 holds no w_x^3
    for fix, attrs in (
        ('<fix term="a_x^2" value="1" unit="reading/(m/s^2)^2"/>', 'degree="3" nonlinear="w"'),
        ('<fix term="w_x^3" value="1" unit="reading/(rad/s)^3"/>', 'degree="1"'),
    ):
        path = _service(tmp_path, _model(fix, attrs))
        with pytest.raises(StrapcalError) as err:
            load_service_file(str(path))
        line = _fix_line(path, 'channels="G1"')
        assert f"line {line}" in err.value.where and "does not hold it" in str(err.value)


def test_a_hand_held_plan_with_fixed_terms_is_refused(tmp_path: Path) -> None:
    text = (EXAMPLES / "mpu6050-handheld" / "service.xml").read_text("utf-8")
    tree = etree.fromstring(text.encode())
    cm = tree.find(f".//{{{NS}}}channel-model")
    assert cm is not None, "the hand-held example has a channel-model"
    fx = etree.SubElement(cm, f"{{{NS}}}fix", term="1", value="3", unit="reading")
    fx.tail = "\n"
    path = tmp_path / "service.xml"
    path.write_bytes(etree.tostring(tree, xml_declaration=True, encoding="UTF-8"))
    with pytest.raises(StrapcalError, match="hand-held plan cannot fix terms"):
        load_service_file(str(path))


# ---------------------------------------------------------------- the fit, by hand
NAMES = ("1", "a_x", "a_y", "a_z", "w_x", "w_y", "w_z", "w_x^2", "w_x*w_y", "w_z^2")


def _design(rng: np.random.Generator, positions: int = 30, n: int = 40):
    """Chunks (position, R, φ): each position holds one input vector (its first
    differences are the noise alone), and the features of NAMES written out here
    (not through strapcal.service.features)."""
    out = []
    for p in range(positions):
        a = np.tile(rng.normal(0.0, 6.0, 3), (n, 1))
        w = np.tile(rng.normal(0.0, 1.0, 3), (n, 1))
        R = np.column_stack([np.ones(n), a, w])
        X = np.column_stack([np.ones(n), a, w, w[:, 0] ** 2, w[:, 0] * w[:, 1], w[:, 2] ** 2])
        out.append((f"P{p}", R, X))
    return out


K_TRUE = np.array([3.0, 0.02, -0.05, 0.01, 2.0e5, -4.0e3, 1.5e3, 40.0, -25.0, 12.0])


def _spec(fixed: tuple[tuple[str, float], ...]) -> ChannelSpec:
    return ChannelSpec(
        "G1", "gyro", degree=2, max_degree=2, terms=("w_x^2", "w_x*w_y", "w_z^2"), fixed=fixed
    )


def _fit(design, N_of, fixed):
    chunks = [(name, R, N_of(X)[:, None]) for name, R, X in design]
    return fit_stream(chunks, [_spec(fixed)])[0]


def test_a_fixed_term_at_the_truth_recovers_every_coefficient() -> None:
    design = _design(np.random.default_rng(5))
    fixed = (("a_x", K_TRUE[1]), ("w_x*w_y", K_TRUE[8]))
    fit = _fit(design, lambda X: X @ K_TRUE, fixed)
    assert fit.features == NAMES and fit.fixed == ("a_x", "w_x*w_y")
    assert np.all(np.abs(fit.coefficients - K_TRUE) <= 1e-9 * np.abs(K_TRUE)), fit.coefficients
    for j in (1, 8):  # σ 0: zero rows and columns, exactly
        assert fit.coefficients[j] == K_TRUE[j]
        assert not np.any(fit.covariance[j]) and not np.any(fit.covariance[:, j])
        assert fit.inverse is not None and not np.any(fit.inverse[j])


def test_a_wrong_fixed_term_biases_the_others_as_least_squares_predicts() -> None:
    """The fixed a_x is off by Δ: the estimated coefficients move by exactly what
    numpy's lstsq gives on the same design with N − v·φ_ax; noise included, the
    residual σ² is RSS/(n − estimated coefficients)."""
    rng = np.random.default_rng(9)
    design = _design(rng)
    noise = {name: rng.normal(0.0, 0.7, R.shape[0]) for name, R, _ in design}
    wrong = K_TRUE[1] + 0.25
    fit = _fit(design, lambda X: X @ K_TRUE + noise[_which(design, X)], (("a_x", wrong),))
    X = np.vstack([X for _, _, X in design])
    N = X @ K_TRUE + np.concatenate([noise[name] for name, _, _ in design])
    est = [j for j in range(len(NAMES)) if j != 1]
    ref, rss, rank, _ = np.linalg.lstsq(X[:, est], N - wrong * X[:, 1], rcond=None)
    assert rank == len(est)
    scale = np.abs(X).max(axis=0)[est]
    assert np.all(np.abs(fit.coefficients[est] - ref) * scale <= 1e-9 * np.abs(ref * scale).max())
    assert np.all(np.diag(fit.covariance)[est] > 0) and not np.any(fit.covariance[1])
    # the bias is real and not small: the a_x error leaks into the correlated terms
    assert np.max(np.abs(ref - K_TRUE[est]) / np.sqrt(np.diag(fit.covariance)[est])) > 3
    n = X.shape[0]
    assert fit.dof == n - len(est) and fit.rank == len(est)
    assert fit.sigma**2 == pytest.approx(float(rss[0]) / (n - len(est)), rel=1e-9)
    free = _fit(design, lambda X: X @ K_TRUE + noise[_which(design, X)], ())
    assert free.dof == fit.dof - 1  # one more estimated coefficient, one fewer dof


def _which(design, X: np.ndarray) -> str:
    return next(name for name, _, Xp in design if Xp is X)
