"""`strapcal inspect --plot`: the picture of a continuous log with the sections the
service file keeps (its <sections> layout of sample ranges) shaded and named, the same
picture `strapcal segment --plot` draws of the sections it found (cli.segment_plot)."""

from __future__ import annotations

from pathlib import Path

from strapcal.errors import StrapcalError
from strapcal.readers.continuous import Section
from strapcal.service import ServiceFile


def kept_sections(service: ServiceFile, n: int) -> list[Section]:
    """The layout's ranges as sections of a log of `n` samples, in sample order: a
    static position's range "static", any other "motion", and what no range covers a
    transition (position "")."""
    kind = {p.name: p.kind for p in service.plan.positions}
    out: list[Section] = []
    pos = 0
    for name, first, count in sorted(service.interface.layout.ranges, key=lambda r: r[1]):
        if first > pos:
            out.append(Section("motion", pos, first - pos))
        out.append(
            Section("static" if kind.get(name) == "static" else "motion", first, count, name)
        )
        pos = max(pos, first + count)
    if pos < n:
        out.append(Section("motion", pos, n - pos))
    return out


def require_ranges(service: ServiceFile, plot: str) -> None:
    """StrapcalError unless the layout is one log cut into sample ranges (what is drawn)."""
    lay = service.interface.layout
    if lay.kind != "sections" or not lay.ranges:
        raise StrapcalError(
            plot,
            "--plot",
            "draws a continuous log: the service file's layout must be <sections> of "
            "sample ranges (`strapcal segment --plot` draws a log before that)",
        )


def draw_kept(service: ServiceFile, data_dir: str, plot: str, follow_symlinks: bool) -> None:
    """Write the PNG `plot` of the log the layout names (in `data_dir`) with the layout's
    sections; a service file whose layout is no set of sample ranges is a StrapcalError."""
    from strapcal.cli.segment_plot import Signals, segment_png, write_plot
    from strapcal.readers.confine import confine
    from strapcal.readers.continuous import Settings, norms, read_log

    require_ranges(service, plot)
    lay = service.interface.layout
    log = confine(Path(data_dir), lay.file, service.path, follow_symlinks)
    N = read_log(service, log)
    rate, force = norms(service, N)
    fs = service.interface.sample_rate
    sections = kept_sections(service, N.shape[0])
    title = (
        f"{log.name}: {len(N)} samples at {fs:g} Hz, the service file's {len(lay.ranges)} ranges"
    )
    # The dashed line is the threshold `segment` detects statics with by default.
    png = segment_png(Signals(rate, force, fs, Settings().rate_threshold), sections, title)
    write_plot(plot, png, [service.path, str(log)])
