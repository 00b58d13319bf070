"""Flight code in two artefacts: the C routine of a device type (from its
service file alone) with a unit's table loaded from the binary blob, against
the Python reference on the three examples; corrupted tables refused with
BAD_TABLE; the routine byte-identical across recalibrations; CRC-32C against
its standard vectors."""

from __future__ import annotations

import hashlib
import shutil
import struct
import subprocess
from pathlib import Path

import pytest
from strapcal.cli.app import main as cli_main
from strapcal.codegen.ada.routine_emit import emit_ada_routine, emit_ada_routine_test_main
from strapcal.codegen.c.routine_emit import emit_c_routine, emit_c_routine_test_main
from strapcal.codegen.crc32c import CHECK_VALUE, crc32c
from strapcal.codegen.flight import generate_routine, generate_table, service_structure
from strapcal.codegen.routine import routine_prefix
from strapcal.codegen.table import HEADER_BYTES, blob_length
from strapcal.errors import StrapcalError
from strapcal.model.apply.structure import type_hash
from test_codegen_examples import EXAMPLES, EXAMPLES_DIR, Example

C_FLAGS = ["-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror", "-O2"]
SANITIZE = ["-g", "-fsanitize=address,undefined", "-fno-sanitize-recover=all"]
TOLERANCE = {"double": 1e-12, "float": 1e-5}
ADA_FLAGS = ["-gnat2012", "-gnatwa", "-gnatwe", "-gnata", "-gnatVa"]
needs_gcc = pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not installed")
needs_gnat = pytest.mark.skipif(shutil.which("gnatmake") is None, reason="gnatmake not installed")


def test_crc32c_standard_vectors() -> None:
    """The check value and the four 32-byte vectors of RFC 3720 B.4."""
    assert crc32c(b"123456789") == CHECK_VALUE == 0xE3069283
    assert crc32c(bytes(32)) == 0x8A9136AA
    assert crc32c(b"\xff" * 32) == 0x62A8AB43
    assert crc32c(bytes(range(32))) == 0x46DD794E
    assert crc32c(bytes(range(31, -1, -1))) == 0x113FDB5C
    assert crc32c(b"56789", crc32c(b"1234")) == CHECK_VALUE  # continued


def _run(cmd: list[str], cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=180)


class Flight:
    """One example's routine (from its service file) and table (from its results)."""

    def __init__(self, name: str, work: Path) -> None:
        self.example = Example(name, work)
        self.name, self.work = name, work
        self.service = EXAMPLES_DIR / name / "service.xml"
        self.results = EXAMPLES_DIR / name / "results.xml"
        self.structure, self.meta = service_structure(self.service)
        self.built: dict[tuple[str, object], tuple[Path, Path]] = {}

    def build(self, scalar: str, extra: tuple[str, ...] = ()) -> tuple[Path, Path]:
        """(folder with the compiled `routine_test`, the unit's blob), once."""
        key = (scalar, bool(extra))
        if key not in self.built:
            self.built[key] = self._build(scalar, extra)
        return self.built[key]

    def _build(self, scalar: str, extra: tuple[str, ...]) -> tuple[Path, Path]:
        d = self.work / f"flight-{scalar}{'-san' if extra else ''}"
        d.mkdir(exist_ok=True)
        emit_c_routine(self.structure, self.meta, d, scalar)
        emit_c_routine_test_main(self.structure, self.meta, d, scalar, TOLERANCE[scalar])
        tables = generate_table(self.results, self.service, "c", d / "table", scalar)  # type: ignore[arg-type]
        sources = sorted(p.name for p in d.glob("*.c"))
        res = _run(["gcc", *C_FLAGS, *extra, *sources, "-o", "routine_test", "-lm"], d)
        assert res.returncode == 0, res.stderr
        table_c = next(p for p in tables if p.suffix == ".c")
        res = _run(["gcc", *C_FLAGS, "-I", str(d), "-c", str(table_c), "-o", "t.o"], d)
        assert res.returncode == 0, res.stderr  # the initializer compiles against the routine
        return d, next(p for p in tables if p.suffix == ".bin")

    def build_ada(self, scalar: str) -> tuple[Path, Path]:
        """(folder, main executable) of the Ada routine's test main, the table's
        aggregate package compiled too; the blob is the C build's (same bytes)."""
        key = (scalar, "ada")
        if key not in self.built:
            d = self.work / f"flight-ada-{scalar}"
            d.mkdir(exist_ok=True)
            emit_ada_routine(self.structure, self.meta, d, scalar)
            main = emit_ada_routine_test_main(
                self.structure, self.meta, d, scalar, TOLERANCE[scalar]
            )
            tables = generate_table(self.results, self.service, "ada", d, scalar)  # type: ignore[arg-type]
            res = _run(["gnatmake", "-q", *ADA_FLAGS, main.name], d)
            assert res.returncode == 0, res.stdout + res.stderr
            res = _run(["gcc", "-c", *ADA_FLAGS, tables[0].name], d)
            assert res.returncode == 0, res.stdout + res.stderr  # the aggregate compiles
            self.built[key] = (d, d / main.stem)
        return self.built[key]


@pytest.fixture(scope="module", params=EXAMPLES)
def flight(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> Flight:
    return Flight(request.param, tmp_path_factory.mktemp(f"flight-{request.param}"))


@needs_gcc
@pytest.mark.parametrize("scalar", ["double", "float"])
def test_routine_with_loaded_table_matches_reference(flight: Flight, scalar: str) -> None:
    """Every admissible mask and the hostile inputs, table from the blob."""
    d, blob = flight.build(scalar)
    ex = flight.example
    assert len(blob.read_bytes()) == blob_length(flight.structure, 8 if scalar == "double" else 4)
    for vectors, cases in ((ex.vectors, None), (ex.robust_file(scalar), ex.robust)):
        res = _run(["./routine_test", str(vectors), str(blob)], d)
        assert res.returncode == 0, res.stdout[-4000:] + res.stderr
        assert ex.expect_line(cases) in res.stdout


@needs_gnat
@pytest.mark.parametrize("scalar", ["double", "float"])
def test_ada_routine_with_loaded_table_matches_reference(flight: Flight, scalar: str) -> None:
    d, main = flight.build_ada(scalar)
    blob = d / f"{routine_prefix(flight.meta)}_table.bin"
    ex = flight.example
    for vectors, cases in ((ex.vectors, None), (ex.robust_file(scalar), ex.robust)):
        res = _run([str(main), str(vectors), str(blob)], d)
        assert res.returncode == 0, res.stdout[-4000:] + res.stderr
        assert ex.expect_line(cases) in " ".join(res.stdout.split())


@needs_gnat
def test_ada_corrupted_tables_give_bad_table(flight: Flight) -> None:
    d, main = flight.build_ada("double")
    blob = d / f"{routine_prefix(flight.meta)}_table.bin"
    for name, bad in corruptions(blob.read_bytes()).items():
        path = d / f"bad-{name.replace(' ', '-')}.bin"
        path.write_bytes(bad)
        res = _run([str(main), str(flight.example.vectors), str(path), "expect-bad"], d)
        assert res.returncode == 0 and "table refused: BAD_TABLE" in res.stdout, (name, res.stdout)
    res = _run([str(main), str(flight.example.vectors), str(blob), "expect-bad"], d)
    assert res.returncode == 1 and "table accepted" in res.stdout


@needs_gcc
def test_routine_under_sanitizers(flight: Flight, tmp_path: Path) -> None:
    (tmp_path / "p.c").write_text("int main(void) { return 0; }\n")
    if (
        _run(["gcc", *SANITIZE, "p.c", "-o", "p"], tmp_path).returncode
        or _run(["./p"], tmp_path).returncode
    ):
        pytest.skip("this gcc cannot build or run -fsanitize=address,undefined programs")
    d, blob = flight.build("double", tuple(SANITIZE))
    res = _run(["./routine_test", str(flight.example.robust_vectors), str(blob)], d)
    assert res.returncode == 0, res.stdout[-4000:] + res.stderr
    assert "runtime error" not in res.stderr and "Sanitizer" not in res.stderr


def _resealed(data: bytearray) -> bytes:
    """`data` with its CRC recomputed: only the field changed is wrong."""
    data[-4:] = struct.pack("<I", crc32c(bytes(data[:-4])))
    return bytes(data)


def corruptions(blob: bytes) -> dict[str, bytes]:
    """Blobs the routine must refuse: a flipped bit in the header, in a real,
    in the CRC; another device type (hash) and another format version (each
    with a correct CRC); a truncated blob; another real width."""
    out = {}
    for name, bit in (("header bit", 6 * 8 + 1), ("real bit", 8 * (len(blob) - 20) + 3)):
        b = bytearray(blob)
        b[bit // 8] ^= 1 << (bit % 8)
        out[name] = bytes(b)
    b = bytearray(blob)
    b[-1] ^= 0x80
    out["crc bit"] = bytes(b)
    b = bytearray(blob)
    b[8] ^= 0xFF
    out["other device type"] = _resealed(b)
    b = bytearray(blob)
    b[4:6] = struct.pack("<H", 2)
    out["other version"] = _resealed(b)
    b = bytearray(blob)
    b[HEADER_BYTES] = 2  # a usable flag that is neither 0 nor 1
    out["bad flag"] = _resealed(b)
    out["truncated"] = blob[:-8]
    return out


@needs_gcc
def test_corrupted_tables_give_bad_table(flight: Flight) -> None:
    d, blob = flight.build("double")
    data = blob.read_bytes()
    for name, bad in corruptions(data).items():
        path = d / f"bad-{name.replace(' ', '-')}.bin"
        path.write_bytes(bad)
        res = _run(["./routine_test", str(flight.example.vectors), str(path), "expect-bad"], d)
        assert res.returncode == 0 and "table refused: BAD_TABLE" in res.stdout, (name, res.stdout)
    # and the good blob is not refused in that mode (the check can fail)
    res = _run(["./routine_test", str(flight.example.vectors), str(blob), "expect-bad"], d)
    assert res.returncode == 1 and "table accepted" in res.stdout


@needs_gcc
def test_another_types_table_is_refused(flight: Flight, tmp_path: Path) -> None:
    """A real table of another example (its own CRC valid) is BAD_TABLE."""
    other = next(e for e in EXAMPLES if e != flight.name)
    d, _ = flight.build("double")
    paths = generate_table(
        EXAMPLES_DIR / other / "results.xml", EXAMPLES_DIR / other / "service.xml", "c", tmp_path
    )
    blob = next(p for p in paths if p.suffix == ".bin")
    res = _run(["./routine_test", str(flight.example.vectors), str(blob), "expect-bad"], d)
    assert res.returncode == 0 and "BAD_TABLE" in res.stdout


def test_table_needs_a_compatible_service_file(tmp_path: Path) -> None:
    with pytest.raises(StrapcalError, match="channels"):
        generate_table(
            EXAMPLES_DIR / "bdus-v" / "results.xml",
            EXAMPLES_DIR / "bib" / "service.xml",
            "c",
            tmp_path,
        )


def test_routine_lines_fit_and_carry_no_unit(tmp_path: Path) -> None:
    for name in EXAMPLES:
        paths = generate_routine(EXAMPLES_DIR / name / "service.xml", "c", tmp_path / name)
        for path in paths:
            text = path.read_text()
            assert all(len(line) <= 100 for line in text.splitlines()), path
            assert "serial" not in text.split("*/", 1)[0]  # the preamble names no unit


@pytest.fixture(scope="module")
def recalibrated(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A second calibration of bdus-v (simulated with seed 2), sealed to a file."""
    import strapcal
    from strapcal.service.loader import load_service_file
    from strapcal.simulate.files import simulate
    from strapcal.simulate.truth import load_truth

    root = tmp_path_factory.mktemp("recal")
    service = load_service_file(str(EXAMPLES_DIR / "bdus-v" / "service.xml"))
    truth = load_truth(str(EXAMPLES_DIR / "bdus-v" / "truth.xml"), service)
    simulate(service, truth, root / "data", seed=2)
    results = strapcal.calibrate(service, root / "data")
    strapcal.write_results(results, root / "results.xml")
    return root / "results.xml"


@needs_gcc
def test_recalibration_changes_only_the_table(recalibrated: Path, tmp_path: Path, capsys) -> None:
    """Two calibrations of one service file: routine byte-identical, tables
    different, and one compiled routine loads and uses both."""
    service = EXAMPLES_DIR / "bdus-v" / "service.xml"
    first = EXAMPLES_DIR / "bdus-v" / "results.xml"
    assert (
        hashlib.sha256(first.read_bytes()).digest()
        != hashlib.sha256(recalibrated.read_bytes()).digest()
    )
    outs = []
    for k, results in enumerate((first, recalibrated)):
        out = tmp_path / f"unit{k}"
        argv = [
            "codegen",
            str(results),
            "--service",
            str(service),
            "--lang",
            "c",
            "--out",
            str(out),
        ]
        assert cli_main(argv) == 0
        outs.append(out)
    capsys.readouterr()
    for name in ("bdus_v_routine.h", "bdus_v_routine.c"):
        assert (outs[0] / name).read_bytes() == (outs[1] / name).read_bytes()
    for name in ("bdus_v_table.c", "bdus_v_table.bin"):
        assert (outs[0] / name).read_bytes() != (outs[1] / name).read_bytes()
    structure, meta = service_structure(service)
    emit_c_routine_test_main(structure, meta, outs[0], "double", 1e-12)
    src = ["bdus_v_routine.c", "bdus_v_routine_test.c"]
    assert _run(["gcc", *C_FLAGS, *src, "-o", "t", "-lm"], outs[0]).returncode == 0
    for out in outs:  # both blobs load (a wrong one would exit 3, "table refused")
        res = _run(["./t", "/dev/null", str(out / "bdus_v_table.bin")], outs[0])
        assert "table refused" not in res.stdout and res.returncode == 2  # empty vector file


def test_cli_forms(tmp_path: Path, capsys) -> None:
    service = str(EXAMPLES_DIR / "bib" / "service.xml")
    results = str(EXAMPLES_DIR / "bib" / "results.xml")
    out = str(tmp_path / "o")
    assert cli_main(["codegen", service, "--routine", "--lang", "c", "--out", out]) == 0
    assert cli_main(["codegen", results, "--table", "--lang", "c", "--out", out]) == 2
    assert cli_main(["codegen", results, "--routine", "--baked", "--lang", "c", "--out", out]) == 2
    assert (
        cli_main(["codegen", results, "--table", "--service", service, "--lang", "c", "--out", out])
        == 0
    )
    written = capsys.readouterr().out.split()
    assert [Path(p).name for p in written] == [
        "bib_routine.h",
        "bib_routine.c",
        "bib_table.h",
        "bib_table.c",
        "bib_table.bin",
    ]


@pytest.mark.parametrize("example", EXAMPLES)
@pytest.mark.parametrize(
    "folder,lang,scalar", [("flight-c", "c", "double"), ("flight-ada", "ada", "double")]
)
def test_flight_code_matches_golden(
    example: str, folder: str, lang: str, scalar: str, tmp_path: Path
) -> None:
    """examples/X/generated/flight-*/ (examples/regenerate.py) byte for byte."""
    import golden

    service = EXAMPLES_DIR / example / "service.xml"
    generate_table(
        EXAMPLES_DIR / example / "results.xml", service, lang, tmp_path, scalar, with_routine=True
    )  # type: ignore[arg-type]
    golden.compare_tree(EXAMPLES_DIR / example / "generated" / folder, tmp_path)


@pytest.mark.parametrize("example", EXAMPLES)
def test_flight_preambles_trace_type_and_unit(example: str) -> None:
    """The shipped routine names the device-type hash and no results file; the
    table's sources name the results file they came from."""
    results = EXAMPLES_DIR / example / "results.xml"
    sha = hashlib.sha256(results.read_bytes()).hexdigest()
    structure, _ = service_structure(EXAMPLES_DIR / example / "service.xml")
    for folder in ("flight-c", "flight-ada"):
        for path in sorted((EXAMPLES_DIR / example / "generated" / folder).iterdir()):
            if path.suffix == ".bin":
                assert path.read_bytes()[40:72] == bytes.fromhex(sha)  # header field
                continue
            head = "\n".join(path.read_text().split("\n", 8)[:8])
            if "_routine" in path.name:
                assert type_hash(structure).hex() in head and sha not in path.read_text()
            else:
                assert f"results file sha256: {sha}" in head, path
