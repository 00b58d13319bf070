"""The one Jinja environment for generated sources, cached.

StrictUndefined (a missing value is an error, never an empty string),
trim_blocks / lstrip_blocks (block tags leave no blank lines), and
keep_trailing_newline (files end with a newline). Templates are read from the
package `strapcal.templates` through importlib.resources, so an installed
wheel finds them as the repository does.
"""

from __future__ import annotations

from functools import lru_cache
from importlib import resources

import jinja2
from strapcal.codegen.layout import wrapped
from strapcal.codegen.names import ada_comment_text, c_comment_text


def _load(name: str) -> str:
    """Template text of `name` ("c/apply.c.j2"), relative to strapcal.templates."""
    node = resources.files("strapcal.templates")
    for part in name.split("/"):
        node = node / part
    return node.read_text(encoding="utf-8")


@lru_cache(maxsize=1)
def environment() -> jinja2.Environment:
    """The cached environment every emitter renders with."""
    env = jinja2.Environment(
        loader=jinja2.FunctionLoader(_load),
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
        autoescape=False,
    )
    env.filters["wrapped"] = wrapped  # long statements broken to <= 100 columns
    env.filters["c_comment"] = c_comment_text
    env.filters["ada_comment"] = ada_comment_text
    return env


def render(template: str, **context: object) -> str:
    """Render the template `template` with `context` (plus `template_name`)."""
    return environment().get_template(template).render(template_name=template, **context)
