"""The `strapcal codegen` command: C99 or Ada 2012 apply code from a results file."""

from __future__ import annotations

import argparse


def codegen_command(args: argparse.Namespace) -> int:
    """`strapcal codegen`: one line per file written."""
    from strapcal.codegen.run import Scalar, generate_code
    from strapcal.readers.confine import refuse_own_input
    from strapcal.results.trust import accept_edited

    accept_edited(args.accept_edited)
    refuse_own_input(args.out, [args.results])

    scalar: Scalar = "float" if args.float32 else "double"
    for path in generate_code(args.results, args.lang, args.out, scalar):
        print(path)
    return 0
