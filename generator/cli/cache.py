"""`strapcal cache`: where the derivation cache lives; `--warm SERVICE` fills it."""

from __future__ import annotations

import argparse
import sys


def cache_command(args: argparse.Namespace) -> int:
    """Print the cache directory; with --warm, one line per product derived or verified."""
    from strapcal.model.derived import cache_directory

    print(f"cache: {cache_directory()}")
    if not args.warm:
        return 0
    from strapcal.analysis.warm import warm_cache
    from strapcal.model.shipped import install_shipped
    from strapcal.service.loader import load_service_file

    install_shipped()
    warmed = warm_cache(load_service_file(args.warm))
    for path, derived_now in warmed.files:
        print(f"{'derived' if derived_now else 'cached '} {path.name}")
    for note in warmed.notes:
        sys.stderr.write(f"strapcal: note: {note}\n")
    new = sum(1 for _, d in warmed.files if d)
    print(
        f"{len(warmed.files)} product(s): {new} derived, {len(warmed.files) - new} already cached"
    )
    return 0
