"""SymPy → C99 expressions for the generated apply code."""

from __future__ import annotations

import sympy
from strapcal.codegen.c.config import CConfig
from strapcal.codegen.literals import c_real
from sympy.codegen.ast import float32, real
from sympy.printing.c import C99CodePrinter
from sympy.printing.precedence import PRECEDENCE


class CPrinter(C99CodePrinter):
    """C99CodePrinter with the few changes the apply code needs."""

    def __init__(self, config: CConfig = CConfig()) -> None:
        settings: dict[str, object] = {}
        if config.scalar == "float":
            # SymPy's own switch: float math functions (sqrtf) and literal types.
            settings["type_aliases"] = {real: float32}
        super().__init__(settings)
        self.config = config

    def _print_Float(self, flt: sympy.Float) -> str:
        """Customization: literals exact in the scalar (strapcal.codegen.literals)."""
        return c_real(float(flt), self.config.scalar)

    def _print_Integer(self, expr: sympy.Integer) -> str:
        """Customization: a real literal (`2.0*x[0]`, not `2*x[0]`): no int operand
        in real arithmetic (MISRA C:2012 10.4); array indices print on their own."""
        return self._print_Float(sympy.Float(int(expr)))

    def _print_Rational(self, expr: sympy.Rational) -> str:
        """Customization: one literal rounded once, as the reference's float(p/q)."""
        return self._print_Float(sympy.Float(float(expr)))

    def _print_Pow(self, expr: sympy.Pow) -> str:
        """Customization: integer powers as repeated multiplication (exact for
        squares, and no `pow` call on the target), in parentheses because SymPy
        ranks a Pow above a product (`2/x**2` must not print as `2/x*x`)."""
        exp = expr.exp
        if exp.is_Integer and exp != 0 and abs(int(exp)) <= 8:
            base = self.parenthesize(expr.base, PRECEDENCE["Mul"])
            product = "*".join([base] * abs(int(exp)))
            if abs(int(exp)) > 1:
                product = f"({product})"
            if exp > 0:
                return product
            return f"{self._print_Float(sympy.Float(1.0))}/{product}"
        return super()._print_Pow(expr)

    def _print_Indexed(self, expr: sympy.Indexed) -> str:
        """Customization: tables are real C arrays (`J[i][j]`), not flattened."""
        index = [str(int(i)) if i.is_Integer else self._print(i) for i in expr.indices]
        return self._print(expr.base.label) + "".join(f"[{i}]" for i in index)

    def temporary(self, name: sympy.Symbol, expr: sympy.Expr) -> str:
        """A cse temporary as a const local: `const double t0 = x[0]*x[0];`."""
        return f"const {self.config.scalar} {self._print(name)} = {self._print(expr)};"

    def assignment(self, target: sympy.Expr, expr: sympy.Expr) -> str:
        """`target = expr;` (target an array element)."""
        return f"{self._print(target)} = {self._print(expr)};"

    def literal(self, value: float) -> str:
        """A real literal in the configured scalar (for the const tables)."""
        return self._print_Float(sympy.Float(value))
