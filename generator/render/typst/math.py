"""A SymPy printer that writes expressions as Typst math (the inside of `$ ... $`).

Symbol names follow the paper: `alpha_X` → `alpha_X` (α with subscript X),
`mu_A1` → `mu_(A 1)`, `psi_O` → `psi_O`, `a_x^perp` → `a_x^⊥`; multi-letter
non-Greek names print upright (`"CZ"`). Products print with `dot` as in the
paper, quotients as `(a)/(b)`, matrices as `mat(delim: "[", ...)`, column vectors
as `vec(delim: "[", ...)`.
"""

from __future__ import annotations

import re
from typing import Any

import sympy
from sympy.printing.precedence import PRECEDENCE
from sympy.printing.str import StrPrinter

# Typst's names for Greek letters where they are not the English spelling, and
# modifier names for superscripts (the paper's a□, a⊗, a⊥ of eq. 8).
_GREEK = {
    "alpha",
    "beta",
    "gamma",
    "delta",
    "epsilon",
    "zeta",
    "eta",
    "theta",
    "iota",
    "kappa",
    "lambda",
    "mu",
    "nu",
    "xi",
    "omicron",
    "pi",
    "rho",
    "sigma",
    "tau",
    "upsilon",
    "phi",
    "chi",
    "psi",
    "omega",
}
_RENAMED = {
    "varepsilon": "epsilon",
    "lamda": "lambda",
    "varphi": "phi.alt",
    # the eq. 8 marks as characters: Typst renames its symbol names between versions
    "square": "□",
    "otimes": "⊗",
    "perp": "⊥",
    "prime": "prime",
}
_TOKEN = re.compile(r"[A-Za-z]+|\d+|.", re.S)
_FUNCTIONS = {
    "sin",
    "cos",
    "tan",
    "cot",
    "sec",
    "csc",
    "exp",
    "log",
    "ln",
    "sinh",
    "cosh",
    "tanh",
    "arcsin",
    "arccos",
    "arctan",
}
_SYMPY_TO_TYPST_FN = {"asin": "arcsin", "acos": "arccos", "atan": "arctan"}


def _word(token: str) -> str:
    """One token of a name: a Greek or modifier word, a letter, digits, or upright text."""
    low = token.lower()
    if low in _GREEK:
        return token[0] + low[1:] if token[0].isupper() else low  # `Omega`, `omega`
    if token in _RENAMED:
        return _RENAMED[token]
    if len(token) == 1 or token.isdigit():
        return token
    return f'"{token}"'  # several Latin letters: upright text, one word


def _script(part: str) -> str:
    """A subscript or superscript: `X` as is, `A1` as `(A 1)`, `Gi` as `(G i)`."""
    pieces: list[str] = []
    for tok in _TOKEN.findall(part):
        if tok.isalpha() and tok.lower() not in _GREEK and tok not in _RENAMED:
            pieces.extend(tok)  # "Gi" is G then i: each a letter of its own
        elif tok == ",":
            pieces.append(",")
        else:
            pieces.append(_word(tok))
    text = " ".join(pieces).replace(" ,", ",")
    return text if len(pieces) == 1 else f"({text})"


def symbol_name(name: str) -> str:
    """Typst math for a SymPy symbol name (`mu_A1` → `mu_(A 1)`)."""
    base, sup = (name.split("^", 1) + [""])[:2]
    head, *subs = base.split("_")
    out = _word(head) if head else '""'
    if subs:
        out += "_" + _script(",".join(subs))
    if sup:
        out += "^" + _script(sup)
    return out


class TypstMathPrinter(StrPrinter):
    """Print SymPy expressions as Typst math source."""

    printmethod = "_typst"
    _default_settings = dict(StrPrinter._default_settings, mat_delim="[")

    def _print_Symbol(self, expr: sympy.Symbol) -> str:
        """Customizations: Greek names and sub/superscripts in Typst syntax."""
        return symbol_name(expr.name)

    _print_Dummy = _print_Symbol

    def _print_Integer(self, expr: sympy.Integer) -> str:
        return str(expr.p)

    def _print_Rational(self, expr: sympy.Rational) -> str:
        sign = "-" if expr.p < 0 else ""
        return f"{sign}({abs(expr.p)})/({expr.q})"

    def _print_Float(self, expr: sympy.Float) -> str:
        """Customizations: scientific notation as `m dot 10^(e)`."""
        text = format(float(expr), ".15g")
        if "e" not in text:
            return text
        mantissa, exp = text.split("e")
        return f"{mantissa} dot 10^({int(exp)})"

    def _print_Pow(self, expr: sympy.Pow, rational: bool = False) -> str:
        base, exp = expr.as_base_exp()
        if exp == sympy.S.Half:
            return f"sqrt({self._print(base)})"
        if exp.is_negative and exp.is_number:
            return f"(1)/({self._print(sympy.Pow(base, -exp, evaluate=False))})"
        b = self.parenthesize(base, PRECEDENCE["Pow"], strict=True)
        if base.is_Symbol and "^" in base.name:
            b = f"({b})"  # a name with its own superscript: keep the power apart
        return f"{b}^({self._print(exp)})" if not (exp.is_Integer and exp >= 0) else f"{b}^{exp}"

    def _print_Mul(self, expr: sympy.Mul) -> str:
        """Customizations: `dot` between factors; negative powers as a fraction."""
        coeff, rest = expr.as_coeff_Mul()
        factors = rest.as_ordered_factors()
        sign = "-" if coeff.is_negative else ""
        coeff = abs(coeff)
        num, den = [], []
        if coeff.is_Rational and coeff != 1:
            if coeff.p != 1:
                num.append(sympy.Integer(coeff.p))
            if coeff.q != 1:
                den.append(sympy.Integer(coeff.q))
        elif coeff != 1:
            num.append(coeff)
        for f in factors:
            b, e = f.as_base_exp()
            if e.is_number and e.is_negative:
                den.append(sympy.Pow(b, -e, evaluate=False) if e != -1 else b)
            else:
                num.append(f)
        top = self._product(num) if num else "1"
        if not den:
            return sign + top
        return f"{sign}({top})/({self._product(den)})"

    def _product(self, factors: list[Any]) -> str:
        """Factors joined by `dot`, each parenthesized below product precedence.

        A lone factor is printed bare: it sits in the fraction's own parentheses,
        which Typst drops, while a second pair would print.
        """
        if len(factors) == 1:
            return self._print(factors[0])
        parts = [self.parenthesize(f, PRECEDENCE["Mul"], strict=False) for f in factors]
        return " dot ".join(parts)

    def _print_Function(self, expr: sympy.Function) -> str:
        name = expr.func.__name__
        name = _SYMPY_TO_TYPST_FN.get(name, name)
        args = ", ".join(self._print(a) for a in expr.args)
        if name in _FUNCTIONS:
            return f"{name}({args})"
        return f"{symbol_name(name)}({args})" if len(name) == 1 else f'op("{name}")({args})'

    def _print_Abs(self, expr: sympy.Abs) -> str:
        return f"abs({self._print(expr.args[0])})"

    def _print_exp(self, expr: sympy.exp) -> str:
        return f"e^({self._print(expr.args[0])})"

    def _print_Derivative(self, expr: sympy.Derivative) -> str:
        """`(partial f)/(partial x)`; repeated variables as powers of partial."""
        den = " ".join(
            f"partial {self._print(v)}" + (f"^{n}" if n > 1 else "") for v, n in expr.variable_count
        )
        order = sum(n for _, n in expr.variable_count)
        top = "partial" + (f"^{order}" if order > 1 else "")
        return f"({top} {self._print(expr.expr)})/({den})"

    def _print_Relational(self, expr: sympy.core.relational.Relational) -> str:
        ops = {"==": "=", "!=": "!=", "<": "<", ">": ">", "<=": "<=", ">=": ">="}
        return f"{self._print(expr.lhs)} {ops[expr.rel_op]} {self._print(expr.rhs)}"

    def _print_MatrixBase(self, expr: sympy.MatrixBase) -> str:
        """`mat(...)` with rows split by `;`; a column vector as `vec(...)`."""
        delim = f'delim: "{self._settings["mat_delim"]}", '
        if expr.cols == 1 and expr.rows > 1:
            return f"vec({delim}{', '.join(self._print(x) for x in expr)})"
        rows = "; ".join(
            ", ".join(self._print(expr[i, j]) for j in range(expr.cols)) for i in range(expr.rows)
        )
        return f"mat({delim}{rows})"

    _print_ImmutableMatrix = _print_MutableDenseMatrix = _print_ImmutableDenseMatrix = (
        _print_MatrixBase
    )

    def _print_Transpose(self, expr: sympy.Transpose) -> str:
        return f"{self.parenthesize(expr.arg, PRECEDENCE['Pow'])}^T"

    def _print_Pi(self, expr: Any) -> str:
        return "pi"

    def _print_Exp1(self, expr: Any) -> str:
        return "e"

    def _print_Infinity(self, expr: Any) -> str:
        return "infinity"


def typst_math(expr: Any, **settings: Any) -> str:
    """Typst math source for a SymPy expression (no `$` delimiters)."""
    return TypstMathPrinter(settings).doprint(expr)


def typst_equation(lhs: Any, rhs: Any) -> str:
    """A display equation `$ lhs = rhs $` as Typst markup."""
    return f"$ {typst_math(lhs)} = {typst_math(rhs)} $"
