"""The physical view of a linear K row and its Jacobian, derived once (SymPy) and
kept as NumPy source in the derivation cache (strapcal.model.derived).

Two views: "nominal", the misalignment about the channel's nominal axis
(`strapcal.model.symbolic.nominal_view`, arguments the K row then α_X0, α_Z0), and
"paper", the angles of eq. (7) (`inverse_view`, arguments the K row). The Jacobian is
with respect to the K row (K_SYMBOLS). Used by strapcal.model.physical.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence

from strapcal.model.derived import cached_namespace, derivation_key

# The modules whose code decides what the cached view holds.
VIEW_CODE = ("model/symbolic.py", "model/view_source.py")


def view_key(kind: str, names: Sequence[str], view: str = "nominal") -> str:
    """The cache key of the view of `kind` with parameters `names` (in that order)."""
    return derivation_key("view", (kind, view, repr(tuple(names))), VIEW_CODE)


def view_source(kind: str, names: Sequence[str], view: str = "nominal") -> str:
    """The module text: `values(*args)` (n,1) and `jacobian(*args)` (n,7) of the view."""
    import sympy as sp
    from strapcal.model import symbolic as S
    from strapcal.model.numpy_source import function_source, module_source

    if view == "nominal":
        exprs, args = S.nominal_view(kind), (*S.K_SYMBOLS, S.alpha_X0, S.alpha_Z0)
    else:
        exprs, args = S.inverse_view(kind), tuple(S.K_SYMBOLS)
    vec = sp.Matrix([exprs[n] for n in names])
    jac = vec.jacobian(sp.Matrix(S.K_SYMBOLS))
    return module_source(
        f"{view} view of a {kind} row",
        [function_source("values", args, vec), function_source("jacobian", args, jac)],
    )


def view_functions(
    kind: str,
    names: Sequence[str],
    cache_dir: str | os.PathLike[str] | None = None,
    view: str = "nominal",
) -> tuple[Callable[..., object], Callable[..., object]]:
    """(values, jacobian) of the view, each taking the 7 K values (reading units per SI)
    and, for the nominal view, the nominal α_X0, α_Z0 (rad)."""
    names = tuple(names)
    ns = cached_namespace(
        "view",
        view_key(kind, names, view),
        lambda: view_source(kind, names, view),
        cache_dir,
        ("values", "jacobian"),
    )
    return ns["values"], ns["jacobian"]
