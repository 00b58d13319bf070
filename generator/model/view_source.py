"""The physical view of a linear K row and its Jacobian, derived once (SymPy) and
kept as NumPy source in the derivation cache (strapcal.model.derived).

The expressions are those of `strapcal.model.symbolic.inverse_view` (SPEC §3); the
Jacobian is with respect to the K row (K_SYMBOLS). Used by strapcal.model.physical.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence

from strapcal.model.derived import cached_namespace, derivation_key

# The modules whose code decides what the cached view holds.
VIEW_CODE = ("model/symbolic.py", "model/view_source.py")


def view_key(kind: str, names: Sequence[str]) -> str:
    """The cache key of the view of `kind` with parameters `names` (in that order)."""
    return derivation_key("view", (kind, repr(tuple(names))), VIEW_CODE)


def view_source(kind: str, names: Sequence[str]) -> str:
    """The module text: `values(*K)` (n,1) and `jacobian(*K)` (n,7) of the view."""
    import sympy as sp
    from strapcal.model import symbolic as S
    from strapcal.model.numpy_source import function_source, module_source

    exprs = S.inverse_view(kind)
    vec = sp.Matrix([exprs[n] for n in names])
    jac = vec.jacobian(sp.Matrix(S.K_SYMBOLS))
    return module_source(
        f"physical view of a {kind} row",
        [
            function_source("values", S.K_SYMBOLS, vec),
            function_source("jacobian", S.K_SYMBOLS, jac),
        ],
    )


def view_functions(
    kind: str, names: Sequence[str], cache_dir: str | os.PathLike[str] | None = None
) -> tuple[Callable[..., object], Callable[..., object]]:
    """(values, jacobian) of the view, each taking the 7 K values (reading units per SI)."""
    names = tuple(names)
    ns = cached_namespace(
        "view",
        view_key(kind, names),
        lambda: view_source(kind, names),
        cache_dir,
        ("values", "jacobian"),
    )
    return ns["values"], ns["jacobian"]
