"""`strapcal codegen` on the shipped example results against the golden sources
in examples/X/generated/, the command's error paths, and the golden helper."""

from __future__ import annotations

import hashlib
import importlib.util
from pathlib import Path

import golden
import numpy as np
import pytest
from strapcal.cli.app import main
from strapcal.codegen.run import generate_code

EXAMPLES_DIR = Path(__file__).resolve().parents[1] / "examples"


def _regenerate_module():
    """examples/regenerate.py, for its list of variants (one source of truth)."""
    spec = importlib.util.spec_from_file_location("regenerate", EXAMPLES_DIR / "regenerate.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)  # type: ignore[union-attr]
    return module


REGENERATE = _regenerate_module()
CASES = [(x, *v) for x in REGENERATE.EXAMPLES for v in REGENERATE.variants(x)]


@pytest.mark.parametrize("example,folder,lang,scalar", CASES, ids=[f"{c[0]}-{c[1]}" for c in CASES])
def test_generated_code_matches_golden(
    example: str, folder: str, lang: str, scalar: str, tmp_path: Path
) -> None:
    results = EXAMPLES_DIR / example / "results.xml"
    generate_code(results, lang, tmp_path, scalar)  # type: ignore[arg-type]
    golden.compare_tree(EXAMPLES_DIR / example / "generated" / folder, tmp_path)


def test_float32_variant_is_single_precision() -> None:
    text = (EXAMPLES_DIR / "bib" / "generated" / "c-float32" / "bib_apply.c").read_text()
    assert "static const float PINV" in text and "double" not in text


@pytest.mark.parametrize("example", REGENERATE.EXAMPLES)
def test_preamble_traces_the_results_file(example: str) -> None:
    results = EXAMPLES_DIR / example / "results.xml"
    sha = hashlib.sha256(results.read_bytes()).hexdigest()
    # the baked folders; the flight routine names its device type instead
    # (tests/test_codegen_routine.py), its table the results file
    folders = [EXAMPLES_DIR / example / "generated" / v[0] for v in REGENERATE.variants(example)]
    for path in (p for folder in folders for p in folder.rglob("*")):
        if path.is_file():
            head = path.read_text().split("\n", 8)[:8]
            assert any(f"results file sha256: {sha}" in line for line in head), path


def test_cli_writes_and_lists_the_files(tmp_path: Path, capsys) -> None:
    results = str(EXAMPLES_DIR / "bdus-v" / "results.xml")
    assert main(["codegen", results, "--lang", "ada", "--out", str(tmp_path / "a")]) == 0
    listed = capsys.readouterr().out.split()
    assert [Path(p).name for p in listed] == ["bdus_v_apply.ads", "bdus_v_apply.adb"]
    assert main(["codegen", results, "--lang", "c", "--out", str(tmp_path / "b"), "--float32"]) == 0
    again = generate_code(results, "c", tmp_path / "c", "float")
    assert [p.read_bytes() for p in again] == [
        (tmp_path / "b" / p.name).read_bytes() for p in again
    ]


def test_cli_missing_and_corrupt_results(tmp_path: Path, capsys) -> None:
    assert main(["codegen", str(tmp_path / "none.xml"), "--lang", "c", "--out", str(tmp_path)]) == 1
    assert "none.xml" in capsys.readouterr().err
    text = (EXAMPLES_DIR / "bib" / "results.xml").read_bytes()
    broken = tmp_path / "broken.xml"
    broken.write_bytes(text[: len(text) // 2])
    assert main(["codegen", str(broken), "--lang", "c", "--out", str(tmp_path / "o")]) == 1
    err = capsys.readouterr().err
    assert "broken.xml" in err and "line" in err
    assert not (tmp_path / "o").exists()
    blocker = tmp_path / "file"
    blocker.write_text("")
    assert (
        main(
            [
                "codegen",
                str(EXAMPLES_DIR / "bib" / "results.xml"),
                "--lang",
                "c",
                "--out",
                str(blocker / "sub"),
            ]
        )
        == 1
    )
    assert "cannot write generated code" in capsys.readouterr().err


def _edit(tmp_path: Path, old: str, new: str) -> Path:
    text = (EXAMPLES_DIR / "bdus-d" / "results.xml").read_text()
    assert old in text
    path = tmp_path / "edited.xml"
    path.write_text(text.replace(old, new, 1))
    return path


def test_inconsistent_apply_model_is_a_user_error(tmp_path: Path, capsys) -> None:
    path = _edit(tmp_path, '<mask-table mask="15">', '<mask-table mask="99">')
    # --accept-edited: past the seal (test_results_trust.py), to codegen's own check
    args = ["codegen", str(path), "--lang", "c", "--out", str(tmp_path / "o")]
    assert main([*args, "--accept-edited"]) == 1
    err = capsys.readouterr().err
    assert "edited.xml" in err and "all-healthy mask 15" in err


def test_pinv_of_wrong_shape_is_named(tmp_path: Path, capsys) -> None:
    text = (EXAMPLES_DIR / "bdus-d" / "results.xml").read_text()
    start = text.index('<mask-table mask="7">')
    row = text.index("<row>", start)
    end = text.index("</row>", row) + len("</row>")
    path = tmp_path / "edited.xml"
    path.write_text(text[:row] + text[end:])
    args = ["codegen", str(path), "--lang", "ada", "--out", str(tmp_path / "o")]
    assert main([*args, "--accept-edited"]) == 1
    assert "mask-table 7" in capsys.readouterr().err


# ------------------------------------------------------------ the helper itself
def test_golden_helper_reports_a_diff(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.delenv(golden.UPDATE_ENV, raising=False)
    ref = tmp_path / "ref.txt"
    ref.write_text("one\ntwo\n")
    golden.compare_or_update(ref, "one\ntwo\n")
    with pytest.raises(AssertionError, match=r"(?s)-two.*\+three"):
        golden.compare_or_update(ref, "one\nthree\n")
    with pytest.raises(AssertionError, match="missing"):
        golden.compare_or_update(tmp_path / "absent.txt", "x")


def test_golden_helper_updates_a_tree(tmp_path: Path, monkeypatch) -> None:
    produced, ref = tmp_path / "produced", tmp_path / "ref"
    produced.mkdir()
    ref.mkdir()
    (produced / "a.c").write_text("new\n")
    (ref / "a.c").write_text("old\n")
    (ref / "stale.c").write_text("gone\n")
    monkeypatch.delenv(golden.UPDATE_ENV, raising=False)
    with pytest.raises(AssertionError, match="no longer produced: stale.c"):
        golden.compare_tree(ref, produced)
    monkeypatch.setenv(golden.UPDATE_ENV, "1")
    golden.compare_tree(ref, produced)
    assert sorted(p.name for p in ref.iterdir()) == ["a.c"]
    assert (ref / "a.c").read_text() == "new\n"
    monkeypatch.delenv(golden.UPDATE_ENV)
    golden.compare_tree(ref, produced)


def test_results_without_limits_are_a_user_error(tmp_path: Path, capsys) -> None:
    # A results file written before the limits existed: sealed, valid, without them.
    import dataclasses

    from strapcal.results.read import load_results
    from strapcal.results.write import write_results

    r = load_results(str(EXAMPLES_DIR / "bdus-d" / "results.xml"))
    path = tmp_path / "old.xml"
    write_results(
        dataclasses.replace(r, apply_model=dataclasses.replace(r.apply_model, limits=None)), path
    )
    assert "<limits" not in path.read_text()
    assert main(["codegen", str(path), "--lang", "c", "--out", str(tmp_path / "o")]) == 1
    assert "old.xml" in (err := capsys.readouterr().err) and "recalibrate" in err


def test_limits_come_from_the_fit_and_the_plan() -> None:
    """Independent of the derivation code: σ equals each fit's residual σ, the
    output range is twice the largest rate / acceleration norm the plan applies."""
    from strapcal.model.apply.limits import RANGE_MARGIN
    from strapcal.model.kinematics import input_vectors
    from strapcal.results.read import load_results
    from strapcal.service.loader import load_service_file

    for example in REGENERATE.EXAMPLES:
        r = load_results(EXAMPLES_DIR / example / "results.xml")
        service = load_service_file(str(EXAMPLES_DIR / example / "service.xml"))
        lim = r.apply_model.limits
        assert lim.residual_sigma == tuple(f.residual_sigma for f in r.fits)
        peak = {"a": 0.0, "w": 0.0}
        if service.plan.kind == "hand-held":
            peak = _hand_held_peaks(r, service, EXAMPLES_DIR / example / "data")
        for pos in service.plan.positions if service.plan.kind != "hand-held" else ():
            t = np.linspace(0.0, pos.duration, 101) if pos.kind != "static" else np.zeros(1)
            R = input_vectors(service.stand, pos, t, None, np.full(t.shape, 293.15))
            peak["a"] = max(peak["a"], np.linalg.norm(R[:, 1:4], axis=1).max())
            peak["w"] = max(peak["w"], np.linalg.norm(R[:, 4:7], axis=1).max())
        for name, value in zip(r.apply_model.unknowns, lim.output_range):
            assert value == pytest.approx(RANGE_MARGIN * max(peak[name[0]], 1.0), rel=1e-3)


def _hand_held_peaks(r, service, data) -> dict[str, float]:
    """A hand-held session commands no inputs: its range is the channels' full
    scale, 2^(bits-1) counts of each reading column times the nominal scale."""
    bits = {c.channel: int(c.type.removeprefix("int")) for c in service.interface.text.columns
            if c.role == "reading"}  # fmt: skip
    peak = {"a": 0.0, "w": 0.0}
    for c in service.device.channels:
        key = "a" if c.kind == "accelerometer" else "w"
        peak[key] = max(peak[key], 2.0 ** (bits[c.id] - 1) * c.scale)
    return peak
