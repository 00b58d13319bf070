"""One signed-header check for the derivation cache and the figure cache
(strapcal.model.derived.signed / verified, issue 16): the lines as documented, and a
file of one kind never passes for the other."""

from __future__ import annotations

import hashlib
import hmac

from strapcal.model.derived import DERIVED, _signed, signed, verified
from strapcal.render.figure_cache import FIGURE

SECRET = bytes(range(32))
KEY = "0123456789abcdef" * 4


def _mac(message: str) -> str:
    return hmac.new(SECRET, message.encode(), hashlib.sha256).hexdigest()


def test_lines_as_documented() -> None:
    body = b"X = 1\n"
    d = hashlib.sha256(body).hexdigest()
    mac = _mac("\0".join(("jac", KEY, d)))
    want = f"# strapcal-derived jac {KEY} sha256={d} mac={mac}\n"
    assert _signed("jac", KEY, "X = 1\n", SECRET) == want.encode() + body
    svg = b"<svg/>"
    d = hashlib.sha256(svg).hexdigest()
    mac = _mac("\0".join(("fig", "bars", KEY, d)))
    want = f"<!-- strapcal-figure bars {KEY} sha256={d} mac={mac} -->\n"
    assert signed(FIGURE, "bars", KEY, svg, SECRET) == want.encode() + svg


def test_only_the_right_kind_name_key_and_bytes_pass() -> None:
    for form in (DERIVED, FIGURE):
        data = signed(form, "p", KEY, b"body", SECRET)
        assert verified(form, data, "p", KEY, SECRET) == b"body"
        other = FIGURE if form is DERIVED else DERIVED
        assert verified(other, data, "p", KEY, SECRET) is None
        assert verified(form, data, "q", KEY, SECRET) is None
        assert verified(form, data, "p", KEY[::-1], SECRET) is None
        assert verified(form, data[:-1] + b"B", "p", KEY, SECRET) is None
        assert verified(form, data, "p", KEY, bytes(32)) is None
    # the same name, key and body under the figure's domain: another HMAC
    plain = signed(DERIVED, "p", KEY, b"body", SECRET)
    fig = signed(FIGURE, "p", KEY, b"body", SECRET)
    assert plain.split(b"mac=")[1][:64] != fig.split(b"mac=")[1][:64]
