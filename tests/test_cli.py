"""The command line: exit codes, one-paragraph errors without tracebacks, and
the commands of the chain on the examples."""

from __future__ import annotations

import subprocess
import sys

import pytest
from conftest import EXAMPLES
from strapcal.cli.app import main

BIB = str(EXAMPLES / "bib" / "service.xml")
BDUS_V = str(EXAMPLES / "bdus-v" / "service.xml")


def run(capsys, *args: str) -> tuple[int, str, str]:
    code = main(list(args))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_validate_ok(capsys):
    code, out, _ = run(capsys, "validate", BIB)
    assert code == 0 and "valid" in out and "210 positions" in out


def test_user_error_is_one_paragraph(capsys, tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_text("<service-file><device></service-file>")
    code, _, err = run(capsys, "validate", str(bad))
    assert code == 1
    assert "bad.xml" in err and "line 1" in err and "Traceback" not in err


def test_usage_error_exits_2(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["calibrate", BIB])  # --data and --out missing
    assert exc.value.code == 2


@pytest.mark.parametrize(
    "command",
    [
        "validate",
        "inspect",
        "plan",
        "simulate",
        "calibrate",
        "demo",
        "montecarlo",
        "budget",
        "protocol",
        "sign",
        "verify",
        "docs",
        "codegen",
    ],
)
def test_help_on_every_command(command, capsys):
    with pytest.raises(SystemExit) as exc:
        main([command, "--help"])
    assert exc.value.code == 0
    assert "usage: strapcal " + command in capsys.readouterr().out


def test_plan_program_csv(capsys):
    code, out, _ = run(capsys, "plan", BIB, "--format", "csv")
    assert code == 0
    lines = out.strip().splitlines()
    assert len([ln for ln in lines if ln[:1].isdigit()]) >= 210


def test_inspect_and_faults(capsys, tmp_path):
    truth = str(EXAMPLES / "bdus-v" / "truth.xml")
    data = tmp_path / "data"
    code, _, _ = run(
        capsys,
        "simulate",
        BDUS_V,
        "--truth",
        truth,
        "--out",
        str(data),
        "--seed",
        "3",
        "--fault",
        "bad-checksum=1",
    )
    assert code == 0
    code, out, err = run(capsys, "inspect", BDUS_V, "--data", str(data))
    # the short fast-rate positions (90 frames) are beyond the 1 % limit with one bad frame
    assert code == 1 and "bad crc" in out and "limit 1" in err
    total = out.strip().splitlines()[-1].split()
    assert total[0] == "total" and int(total[2]) == 128  # one bad frame per position

    bad = tmp_path / "bad"
    run(
        capsys,
        "simulate",
        BDUS_V,
        "--truth",
        truth,
        "--out",
        str(bad),
        "--seed",
        "3",
        "--fault",
        "bad-checksum=400",
    )
    code, _, err = run(
        capsys, "calibrate", BDUS_V, "--data", str(bad), "--out", str(tmp_path / "out"), "--quiet"
    )
    assert code == 1 and "checksum" in err and "pos001.bin" in err
    assert not (tmp_path / "out" / "results.xml").exists()


def test_console_script_runs():
    proc = subprocess.run(
        [sys.executable, "-m", "strapcal.cli.app", "validate", BDUS_V],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr


@pytest.mark.parametrize("module", ["strapcal", "strapcal.cli"])
def test_python_m_runs_the_commands_registered_late(module):
    # protocol is registered by strapcal.cli.render, imported after app's own commands.
    proc = subprocess.run(
        [sys.executable, "-m", module, "protocol", "--help"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith("usage: strapcal protocol")


def test_demo_runs_the_whole_chain(capsys, tmp_path):
    """What the README's first command does, on the smallest example."""
    out = tmp_path / "demo"
    code, text, err = run(capsys, "demo", "--example", "bdus-v", "--out", str(out), "--quiet")
    assert code == 0, err
    for name in (
        "results.xml",
        "protocol-en.pdf",
        "protocol-ru.pdf",
        "protocol-en-signed.pdf",
        "generated/c/bdus_v_apply.c",
        "generated/ada/bdus_v_apply.adb",
        "generated/flight-c/bdus_v_routine.c",
        "generated/flight-c/bdus_v_table.bin",
        "generated/flight-ada/bdus_v_routine.adb",
        "generated/flight-ada/bdus_v_table.ads",
        "docs/docs.pdf",
    ):
        assert (out / name).is_file(), name
    # The flight artefacts are the example's own (routine from the service file).
    shipped = EXAMPLES / "bdus-v" / "generated" / "flight-c" / "bdus_v_routine.c"
    assert (out / "generated/flight-c/bdus_v_routine.c").read_bytes() == shipped.read_bytes()
    keys = out / "demo-keys"
    code, text, _ = run(
        capsys,
        "verify",
        str(out / "protocol-en-signed.pdf"),
        "--trust",
        str(keys / "demo-engineer-ca.pem"),
        "--trust",
        str(keys / "demo-qa-ca.pem"),
    )
    assert code == 0 and "all signatures valid" in text


def test_an_unexpected_exception_is_one_line_not_a_traceback(monkeypatch, capsys) -> None:
    """A bug inside a command reaches the user as one line and exit 70 (EX_SOFTWARE);
    STRAPCAL_DEBUG=1 lets the traceback through for whoever fixes it."""
    import strapcal.cli.chain as chain

    def broken(args):
        raise ValueError("boom")

    monkeypatch.setattr(chain, "validate", broken)
    service = str(EXAMPLES / "bib" / "service.xml")
    monkeypatch.delenv("STRAPCAL_DEBUG", raising=False)
    assert main(["validate", service]) == 70
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "internal error in 'validate': ValueError: boom" in err
    monkeypatch.setenv("STRAPCAL_DEBUG", "1")
    with pytest.raises(ValueError, match="boom"):
        main(["validate", service])
