"""The demo's protocol and documentation: `demo_outputs` (called by demo_downstream).

The demo signs with throw-away identities made by `signing.make_demo_identity`
(certificates marked DEMO) and the fixed, public demo passphrase below: it
protects nothing and must never be used for a real key. The signatures carry the
clock's time, as every signature does (the demo certificates are valid 2020–2050).
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

from strapcal.render import i18n
from strapcal.render.docs.document import write_docs
from strapcal.render.protocol.document import dcc_path, write_protocol
from strapcal.render.protocol.sign import SignRequest, sign_protocol
from strapcal.render.signing import make_demo_identity

DEMO_PASSPHRASE = b"strapcal-demo"  # public, documented: demo keys only


def _sign_demo(unsigned: Path, signed: Path, keys: Path) -> list[Path]:
    """Engineer then QA sign (two incremental signatures); returns the CA certificates."""
    eng, eng_ca = make_demo_identity(keys, "Demo engineer", DEMO_PASSPHRASE)
    qa, qa_ca = make_demo_identity(keys, "Demo QA", DEMO_PASSPHRASE)
    sign_protocol(
        unsigned,
        signed,
        SignRequest(
            eng,
            DEMO_PASSPHRASE,
            "Calibration engineer (DEMO)",
            "Calibration performed (DEMO)",
            "",
            None,
        ),
    )
    sign_protocol(
        signed,
        signed,
        SignRequest(qa, DEMO_PASSPHRASE, "QA (DEMO)", "Protocol approved (DEMO)", "", None),
    )
    return [eng_ca, qa_ca]


def demo_outputs(results_path: Path, out: Path, quiet: bool) -> Iterator[str]:
    """Write out/protocol-{en,ru}.pdf, the signed out/protocol-en-signed.pdf and out/docs/.

    Yields one line per file or folder written. `out`/generated (the C and Ada
    of the code step, when it ran first) is hashed into the protocols.
    """
    code = out / "generated" if (out / "generated").is_dir() else None
    for lang in ("en", "ru"):
        path = out / f"protocol-{lang}.pdf"
        mark = i18n.word("demo-mark", lang)  # the same words as DEMO_MARK, in the language
        rendered = write_protocol(results_path, path, lang, code, demo=mark)
        yield f"protocol ({lang}): {path}"
        if rendered.dcc is not None:
            yield f"digital calibration certificate ({lang}): {dcc_path(path)}"
    signed = out / "protocol-en-signed.pdf"
    cas = _sign_demo(out / "protocol-en.pdf", signed, out / "demo-keys")
    trust = " ".join(f"--trust {c}" for c in cas)
    secret = DEMO_PASSPHRASE.decode()
    check = f"strapcal verify {signed} {trust}"
    yield f"signed (DEMO keys, passphrase {secret!r}): {signed}; check: {check}"
    write_docs(results_path, out / "docs", None)
    yield f"documentation: {out / 'docs'}"
