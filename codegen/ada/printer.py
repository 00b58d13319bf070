"""SymPy → Ada 2012 expressions for the generated apply code.

SymPy has no Ada printer; this one follows FCodePrinter's use of the
CodePrinter hooks (`_get_statement`, `_get_comment`, `_declare_number_const`,
`_format_code`, `_get_loop_opening_ending`) with Ada's rules: 1-based arrays
`X (1)`, `**` only with an Integer exponent, every real literal with a point
and an exponent (`1.0E-05`: Ada has no implicit Integer → Real conversion),
`--` comments, case-insensitive reserved words.
"""

from __future__ import annotations

import re
from typing import Any

import sympy
from strapcal.codegen.ada.config import AdaConfig
from strapcal.codegen.literals import ada_real
from strapcal.codegen.names import ADA_RESERVED, ada_comment_text, ada_name, identifier
from sympy.printing.codeprinter import CodePrinter
from sympy.printing.precedence import PRECEDENCE

_BARE_MUL = re.compile(r"(?<![\s*])\*(?![\s*])")
_BARE_DIV = re.compile(r"(?<!\s)/(?!\s)")


class AdaPrinter(CodePrinter):
    """Ada 2012 code printer (expressions and simple statements)."""

    printmethod = "_adacode"
    language = "Ada"
    reserved_words = set(ADA_RESERVED)
    _default_settings: dict[str, Any] = {**CodePrinter._default_settings, "strict": True}
    known_functions = {
        "sqrt": "Sqrt",
        "sin": "Sin",
        "cos": "Cos",
        "tan": "Tan",
        "exp": "Exp",
        "log": "Log",
        "atan": "Arctan",
    }

    def __init__(self, config: AdaConfig = AdaConfig()) -> None:
        super().__init__({})
        self.config = config

    # -- the CodePrinter hooks ------------------------------------------------
    def _rate_index_position(self, p: int) -> int:
        return -p * 5  # Ada arrays are row-major like C: last index innermost

    def _get_statement(self, codestring: str) -> str:
        return f"{codestring};"

    def _get_comment(self, text: str) -> str:
        return f"-- {ada_comment_text(text)}"

    def _declare_number_const(self, name: str, value: Any) -> str:
        """A named number: `Pi : constant := 3.1415926535897931E+00;`."""
        return f"{ada_name(str(name))} : constant := {ada_real(float(value))};"

    def _format_code(self, lines: list[str]) -> list[str]:
        """Indent by 3 per open `loop`/`then`/`begin`/`declare` block."""
        out, level = [], 0
        for line in (ln.strip() for ln in lines):
            if line.startswith(("end ", "end;", "else", "elsif", "begin")):
                level -= 1
            out.append("   " * level + line if line else "")
            if line.endswith((" loop", " then", "begin", "declare", "else")):
                level += 1
        return out

    def _get_loop_opening_ending(self, indices: Any) -> tuple[list[str], list[str]]:
        opening, closing = [], []
        for i in indices:
            lo, hi = int(i.lower) + 1, int(i.upper) + 1  # 1-based like Fortran
            opening.append(f"for {self._print(i.label)} in {lo} .. {hi} loop")
            closing.append("end loop;")
        return opening, closing

    # -- expressions ------------------------------------------------------------
    def _print_Float(self, flt: sympy.Float) -> str:
        """Customization: Ada real literal, exact in the configured scalar."""
        return ada_real(float(flt), self.config.scalar)

    def _print_Integer(self, expr: sympy.Integer) -> str:
        """Customization: a real literal — in a real expression Ada rejects `2`."""
        return ada_real(float(expr), self.config.scalar)

    def _print_Rational(self, expr: sympy.Rational) -> str:
        """Customization: one literal rounded once, as the reference's float(p/q)."""
        return ada_real(float(expr), self.config.scalar)

    def _print_Pow(self, expr: sympy.Pow) -> str:
        """`**` with an Integer exponent only; x**(1/2) → Sqrt; others refused."""
        exp = expr.exp
        if exp.is_Integer:
            base = self.parenthesize(expr.base, PRECEDENCE["Pow"], strict=True)
            power = base if abs(int(exp)) == 1 else f"{base} ** {abs(int(exp))}"
            return power if exp > 0 else f"{ada_real(1.0)} / {power}"
        if exp == sympy.Rational(1, 2):
            return f"Sqrt ({self._print(expr.base)})"
        raise ValueError(f"Ada printer: no `**` for the non-integer exponent in {expr}")

    def _print_Mul(self, expr: sympy.Mul) -> str:
        """Customization: spaces around `*` and `/` (Ada style, -gnatyt); the
        operands are printed already, so only this level's bare operators match."""
        text = super()._print_Mul(expr)
        return _BARE_DIV.sub(" / ", _BARE_MUL.sub(" * ", text))

    def _print_Indexed(self, expr: sympy.Indexed) -> str:
        """1-based: SymPy's x[0] is Ada's X (1)."""
        idx = ", ".join(
            str(int(i) + 1) if i.is_Integer else f"{self._print(i)} + 1" for i in expr.indices
        )
        return f"{self._print(expr.base.label)} ({idx})"

    def _print_Symbol(self, expr: sympy.Symbol) -> str:
        """Mixed case identifier; Ada's reserved words are case-insensitive."""
        name = ada_name(identifier(expr.name, fallback="v"))
        return name + "_V" if name.lower() in ADA_RESERVED else name

    def _print_Function(self, expr: sympy.Function) -> str:
        """`Sqrt (X)`: Ada style puts a space before the argument list."""
        name = self.known_functions.get(expr.func.__name__)
        if name is None:
            return self._print_not_supported(expr)
        return f"{name} ({', '.join(self._print(a) for a in expr.args)})"

    # -- statements the emitter uses ---------------------------------------------
    def temporary(self, name: sympy.Symbol, expr: sympy.Expr) -> str:
        """A cse temporary: `T0 : constant Real := X (1) ** 2;`."""
        return f"{self._print(name)} : constant Real := {self._print(expr)};"

    def assignment(self, target: sympy.Expr, expr: sympy.Expr) -> str:
        """`Target := Expr;`."""
        return f"{self._print(target)} := {self._print(expr)};"

    def literal(self, value: float) -> str:
        """A real literal in the configured scalar (for the constant tables)."""
        return ada_real(value, self.config.scalar)
