"""The planted faults of `planted_faults.py`: each edits a run's records in place
(`tests/planted_edit.RunFiles`) and says what it planted, or returns None where it does
not apply."""

from __future__ import annotations

from planted_edit import RunFiles
from strapcal.service import ServiceFile


def _ids(sf: ServiceFile, kind: str) -> list[str]:
    return [c.id for c in sf.device.channels if c.kind == kind]


def _all(run: RunFiles, edit) -> None:
    """Apply `edit(record) -> record` to every data record of every position."""
    for p in run.where:
        run.set_records(p, [edit(r) if run.is_data(r) else r for r in run.records(p)])


def _swap(a: str, b: str):
    def fault(run: RunFiles, sf: ServiceFile) -> str | None:
        ch = {"acc": _ids(sf, "accelerometer"), "gyr": _ids(sf, "gyro")}
        x = ch[a[:3]][int(a[3])] if len(ch[a[:3]]) > int(a[3]) else None
        y = ch[b[:3]][int(b[3])] if len(ch[b[:3]]) > int(b[3]) else None
        if x is None or y is None:
            return None
        i, j = run.column(x), run.column(y)
        _all(run, lambda r: run.put(r, {i: run.get(r, j), j: run.get(r, i)}))
        return f"{x}↔{y}, every file"

    return fault


def _channel_edit(how: str, kind: str = "gyro", one: bool = False):
    """A channel's readings (reader's units: raw · scale + offset) edited in every
    position, or with `one` in the static where the channel reads most."""

    def fault(run: RunFiles, sf: ServiceFile) -> str | None:
        chans = _ids(sf, kind)
        if not chans:
            return None
        ch = chans[0]
        i = run.column(ch)
        if how == "sign" and not sf.interface.binary and "uint" in _type(run, i):
            return None  # an unsigned column cannot hold a flipped sign
        val = lambda r: run.get(r, i, reading=True)  # noqa: E731
        where = list(run.where)
        if one:
            st = _statics(sf)
            where = [max(st, key=lambda p: abs(_mean(run, p.name, val))).name]
        if how == "stuck":
            v = next(val(r) for r in run.records(where[0]) if run.is_data(r))
            edit = lambda r: run.put(r, {i: v}, reading=True)  # noqa: E731
            what = f"{ch} = {v:g}"
        elif how.startswith("clip"):
            peak = max(abs(val(r)) for p in run.where for r in run.records(p) if run.is_data(r))
            lim = int(how[4:]) / 100 * peak
            edit = lambda r: run.put(r, {i: max(-lim, min(lim, val(r)))}, reading=True)  # noqa: E731
            what = f"{ch} clipped at ±{lim:.6g} ({how[4:]} % of its peak {peak:.6g})"
        else:
            factor = {"sign": -1.0, "x1000": 1000.0, "d1000": 0.001}[how]
            edit = lambda r: run.put(r, {i: factor * val(r)}, reading=True)  # noqa: E731
            what = f"{ch} × {factor:g}"
        for p in where:
            run.set_records(p, [edit(r) if run.is_data(r) else r for r in run.records(p)])
        return what + (f", position {where[0]} only" if one else ", every file")

    return fault


def _type(run: RunFiles, col: int) -> str:
    return run.service.interface.text.columns[col].type


def _mean(run: RunFiles, position: str, val) -> float:
    recs = [r for r in run.records(position) if run.is_data(r)]
    return sum(val(r) for r in recs) / max(1, len(recs))


def _swap_files(same_face: bool):
    """Two statics' data exchanged (two files mislabelled): another face, or the
    same face at another heading."""

    def fault(run: RunFiles, sf: ServiceFile) -> str | None:
        st = _statics(sf)
        a = st[2] if sf.plan.kind == "hand-held" else st[0]
        pick = [p for p in st if p.name != a.name and (_face(sf, p) == _face(sf, a)) == same_face]
        if not pick:
            return None
        b = pick[0]
        ra, rb = run.records(a.name), run.records(b.name)
        if len(ra) != len(rb):  # sections: keep every range's length
            na, nb = len(ra), len(rb)
            ra, rb = (rb * (na // nb + 1))[:na], (ra * (nb // na + 1))[:nb]
            run.set_records(a.name, ra)
            run.set_records(b.name, rb)
        else:
            run.set_records(a.name, rb)
            run.set_records(b.name, ra)
        return f"{a.name} and {b.name} exchanged"

    return fault


def _statics(sf: ServiceFile) -> list:
    return [p for p in sf.plan.positions if p.kind == "static"]


def _replace(same_face: bool):
    def fault(run: RunFiles, sf: ServiceFile) -> str | None:
        st = _statics(sf)
        a = st[2] if sf.plan.kind == "hand-held" else st[0]  # hand-held: S1 is the rest
        pick = [p for p in st if p.name != a.name and (_face(sf, p) == _face(sf, a)) == same_face]
        if not pick:
            return None
        b = pick[0]
        mine, theirs = run.records(a.name), run.records(b.name)
        run.set_records(a.name, (theirs * (len(mine) // len(theirs) + 1))[: len(mine)])
        return f"{a.name} holds {b.name}'s data"

    return fault


def _face(sf: ServiceFile, p) -> tuple:
    from strapcal.service.table_angles import body_up

    return tuple(round(float(x), 6) for x in body_up(sf.stand, p))


def _reverse(run: RunFiles, sf: ServiceFile) -> str | None:
    moving = [p for p in sf.plan.positions if p.kind != "static"]
    if not moving:
        return None
    p = moving[1] if sf.plan.kind == "hand-held" else moving[0]
    run.set_records(p.name, run.records(p.name)[::-1])
    return f"{p.name} reversed in place"


def _reverse_file(run: RunFiles, sf: ServiceFile) -> str | None:
    if sf.interface.layout.kind != "sections":
        return None
    f, s, _, _ = run.where[sf.plan.positions[0].name]
    run.text[f][s].data.reverse()
    return f"{f}: every data row in reverse order"


def _truncate(run: RunFiles, sf: ServiceFile) -> str | None:
    p = sf.plan.positions[-1] if sf.interface.layout.kind == "sections" else _statics(sf)[0]
    recs = run.records(p.name)
    run.set_records(p.name, recs[: max(1, len(recs) // 10)])
    return f"{p.name} cut to {max(1, len(recs) // 10)} of {len(recs)} samples"


def _decimate(run: RunFiles, sf: ServiceFile) -> str | None:
    if sf.interface.layout.kind == "sections":
        f, s, _, _ = run.where[sf.plan.positions[0].name]
        seg = run.text[f][s]
        seg.data[:] = seg.data[::2]
        return f"{f}: every 2nd row dropped"
    for p in run.where:
        run.set_records(p, run.renumber(run.records(p)[::2]))
    return "every 2nd sample dropped in every file"


FAULTS = {
    "clean": lambda run, sf: "(rewritten, no edit)",
    "swap-acc": _swap("acc0", "acc1"),
    "swap-acc-yz": _swap("acc1", "acc2"),
    "swap-acc-gyro": _swap("acc0", "gyr0"),
    "swap-gyro": _swap("gyr0", "gyr1"),
    "sign": _channel_edit("sign"),
    "sign-acc": _channel_edit("sign", "accelerometer"),
    "sign-one": _channel_edit("sign", one=True),
    "x1000": _channel_edit("x1000"),
    "d1000": _channel_edit("d1000"),
    "d1000-acc": _channel_edit("d1000", "accelerometer"),
    "replace-face": _replace(same_face=False),
    "replace-heading": _replace(same_face=True),
    "exchange-face": _swap_files(same_face=False),
    "exchange-heading": _swap_files(same_face=True),
    "reverse": _reverse,
    "reverse-file": _reverse_file,
    "truncate": _truncate,
    "stuck": _channel_edit("stuck"),
    "stuck-one": _channel_edit("stuck", one=True),
    "clip60": _channel_edit("clip60"),
    "clip90": _channel_edit("clip90"),
    "clip97": _channel_edit("clip97"),
    "decimate": _decimate,
}
