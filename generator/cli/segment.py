"""Sub-command `segment`: split a continuous log into the plan's sections and write
them as a service-file fragment (a <sections> layout) to review and paste."""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import TYPE_CHECKING

from strapcal.cli.command import command

if TYPE_CHECKING:  # the readers load only when the command runs (every start imports this)
    import numpy as np
    from strapcal.readers.continuous import Section, Settings
    from strapcal.service import ServiceFile


def _args(p: argparse.ArgumentParser) -> None:
    p.add_argument("service", help="the service file (XML)")
    p.add_argument("--data", required=True, help="the continuous log (one file)")
    p.add_argument("--out", help="the fragment to write (default: print only)")
    p.add_argument("--rate-threshold", type=float, default=3.0, help="static below, deg/s")
    p.add_argument("--min-static", type=float, default=1.0, help="shortest static, s")
    p.add_argument("--min-motion", type=float, default=0.2, help="shortest motion, s")
    p.add_argument("--plot", metavar="FILE.png", help="also draw the signals and sections (PNG)")


def fragment(file_name: str, sections: list[Section], fs: float) -> str:
    """The <sections> layout of the matched sections (XML text); a comment gives the
    dwell each rotation position needs (its section's length)."""
    # Here, not at the top: saxutils imports urllib.request (and http, ssl, email),
    # ≈30 ms of CPU at every command start, since every start imports this module.
    from xml.sax.saxutils import quoteattr

    lines = [f"<sections file={quoteattr(file_name)}>"]
    for s in sections:
        t0, t1 = s.first / fs, (s.first + s.count) / fs
        if s.position:
            lines.append(
                f'  <range position={quoteattr(s.position)} first="{s.first}" '
                f'count="{s.count}"/>  <!-- {s.kind} {t0:.2f}-{t1:.2f} s -->'
            )
        else:
            lines.append(f"  <!-- transition: samples {s.first}..{s.first + s.count - 1} -->")
    lines.append("</sections>")
    rot = [s for s in sections if s.kind == "motion" and s.position]
    if rot:
        lines.append("<!-- dwell of each rotation = its section: ")
        lines += [f"     {s.position}: {s.count / fs:g} s" for s in rot]
        lines.append("-->")
    return "\n".join(lines) + "\n"


@command("segment", "find the sections of a continuous log and write them as a fragment", _args)
def _segment(args: argparse.Namespace) -> int:
    from strapcal.atomic import write_bytes
    from strapcal.readers.continuous import Settings, detect, match, read_log
    from strapcal.service.loader import load_service_file

    if args.plot:
        from strapcal.cli.segment_plot import check_plot_path

        check_plot_path(args.plot, [args.service, args.data, args.out])
    if args.out:
        from strapcal.cli.out_paths import file_out
        from strapcal.readers.confine import refuse_own_input

        refuse_own_input(args.out, [args.service, args.data], "fragment")
        file_out(args.out, (b"<sections",), "<sections> fragment")
    sf = load_service_file(args.service)
    settings = Settings(
        rate_threshold=math.radians(args.rate_threshold),
        min_static=args.min_static,
        min_motion=args.min_motion,
    )
    N = read_log(sf, args.data)
    sections = match(sf, N, detect(sf, N, settings), settings)
    text = fragment(Path(args.data).name, sections, sf.interface.sample_rate)
    print(text, end="")
    if args.out:
        write_bytes(args.out, text.encode("utf-8"))
    if args.plot:
        _plot(args, sf, N, sections, settings)
    return 0


def _plot(
    args: argparse.Namespace, sf: ServiceFile, N: np.ndarray, sections: list, st: Settings
) -> None:
    from strapcal.cli.segment_plot import Signals, segment_png, write_plot
    from strapcal.readers.continuous import norms

    rate, force = norms(sf, N)
    fs = sf.interface.sample_rate
    title = f"{Path(args.data).name}: {len(N)} samples at {fs:g} Hz, {len(sections)} sections"
    png = segment_png(Signals(rate, force, fs, st.rate_threshold), sections, title)
    write_plot(args.plot, png, [args.service, args.data, args.out])
