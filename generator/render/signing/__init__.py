"""PAdES signatures on protocols: identities, the clock, the stamp, signing, verification."""

from strapcal.render.signing.identity import DEMO_MARK, make_demo_identity, read_passphrase
from strapcal.render.signing.pades import SignOutcome, sign_pdf
from strapcal.render.signing.verify import SignatureReport, verify_pdf

__all__ = [
    "DEMO_MARK",
    "SignOutcome",
    "SignatureReport",
    "make_demo_identity",
    "read_passphrase",
    "sign_pdf",
    "verify_pdf",
]
