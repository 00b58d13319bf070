"""The `strapcal codegen` command: C99 or Ada 2012 apply code from a results file."""

from __future__ import annotations

import argparse

from strapcal.cli.command import command


def _codegen_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("results", help="the results file (results.xml of `strapcal calibrate`)")
    p.add_argument("--lang", required=True, choices=("c", "ada"), help="target language")
    p.add_argument("--out", required=True, help="directory for the generated sources")
    p.add_argument(
        "--float32", action="store_true", help="32-bit floating point instead of 64-bit (double)"
    )


@command("codegen", "generate C or Ada code that applies the calibration on board", _codegen_args)
def _codegen(args: argparse.Namespace) -> int:
    from strapcal.codegen.run import Scalar, generate_code

    scalar: Scalar = "float" if args.float32 else "double"
    for path in generate_code(args.results, args.lang, args.out, scalar):
        print(path)
    return 0
