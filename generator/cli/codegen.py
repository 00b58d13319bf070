"""The `strapcal codegen` command: C99 or Ada 2012 apply code.

Three forms: `--routine` (FILE is the service file: the device type's apply
routine, the same for every unit), `--table --service SERVICE` (FILE is a
results file: the unit's calibration table, initializer and binary blob), and
the baked single-file form (`--baked`, the default without `--service`);
`--service SERVICE` alone writes both routine and table.
"""

from __future__ import annotations

import argparse
import sys


def codegen_command(args: argparse.Namespace) -> int:
    """`strapcal codegen`: one line per file written."""
    from strapcal.codegen.run import Scalar
    from strapcal.readers.confine import refuse_own_input
    from strapcal.results.trust import accept_edited

    accept_edited(args.accept_edited)
    forms = [f for f in ("routine", "table", "baked") if getattr(args, f, False)]
    service = getattr(args, "service", None)
    if len(forms) > 1 or (args.table and not service) or (service and (args.routine or args.baked)):
        print(
            "strapcal codegen: error: choose one of --routine (FILE is the service file), "
            "--table --service SERVICE, --service SERVICE (routine and table) or --baked",
            file=sys.stderr,
        )
        return 2
    inputs = [args.results] + ([service] if service else [])
    refuse_own_input(args.out, inputs)
    scalar: Scalar = "float" if args.float32 else "double"
    written = []
    if args.routine:
        from strapcal.codegen.flight import generate_routine

        written = generate_routine(args.results, args.lang, args.out, scalar)
    elif service:
        from strapcal.codegen.flight import generate_table

        written = generate_table(
            args.results, service, args.lang, args.out, scalar, with_routine=not args.table
        )
    else:
        from strapcal.codegen.run import generate_code

        written = generate_code(args.results, args.lang, args.out, scalar)
    for path in written:
        print(path)
    return 0
