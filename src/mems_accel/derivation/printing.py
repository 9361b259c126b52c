"""LaTeX for the report, in the order and grouping a physicist writes.

SymPy prints a sum in its own canonical order and expands what it can.  Here an equation is
written the way the report shows it, as an unevaluated expression, and :func:`presented`
proves it equal to the derived expression (the difference simplifies to zero) before
printing it, so the report's form is checked against the derivation, never typed.
"""

import sympy as sm
from sympy.core.function import AppliedUndef
from sympy.printing.latex import LatexPrinter

HALF = sm.UnevaluatedExpr(sm.S.Half)  # printed as a leading ½, not folded into a fraction


def add(*terms):
    """A sum kept in the order given."""
    return sm.Add(*terms, evaluate=False)


def mul(*factors):
    """A product kept in the order given."""
    return sm.Mul(*factors, evaluate=False)


def sq(x):
    """x², with x kept as written."""
    return sm.Pow(x, 2, evaluate=False)


def neg(x):
    """−x, printed as a minus sign before x (the product printer brackets a sum)."""
    return sm.Mul(-1, x, evaluate=False)


def over(x, y):
    """x/y as a fraction, both kept as written."""
    return sm.Mul(x, sm.Pow(y, -1, evaluate=False), evaluate=False)


class ReportPrinter(LatexPrinter):
    """Terms in the order built; ∂U/∂q₁ for derivatives of an unspecified function."""

    def __init__(self, settings=None):
        super().__init__({"order": "none", **(settings or {})})

    def _print_Derivative(self, expr):
        fn = expr.expr
        if isinstance(fn, AppliedUndef) and len(expr.variables) == 1:
            name = self._print(sm.Symbol(fn.func.__name__))
            return rf"\frac{{\partial {name}}}{{\partial {self._print(expr.variables[0])}}}"
        return super()._print_Derivative(expr)


class InlinePrinter(ReportPrinter):
    """For math inside a sentence or a table cell: fractions on the line (a/b, ½), never
    built up, whose small numerator and denominator would crowd the lines around them."""

    def _print_Rational(self, expr):
        if expr == sm.S.Half:
            return "½"
        return f"{expr.p}/{expr.q}" if expr.q != 1 else str(expr.p)

    def _print_Mul(self, expr):
        num, den = sm.fraction(expr, exact=True)
        if den == 1 or expr.is_Rational:
            return super()._print_Mul(expr)
        negative = sm.Mul.make_args(num)[0].could_extract_minus_sign()
        sign, num = ("- ", -num) if negative else ("", num)
        top = self._print(num)
        top = rf"\left({top}\right)" if isinstance(num, sm.Add) else top
        bottom = self._print(den)
        if isinstance(den, (sm.Add, sm.Mul)):
            bottom = rf"\left({bottom}\right)"
        return f"{sign}{top}/{bottom}"


def latex(expr):
    return ReportPrinter().doprint(expr)


def inline(expr):
    """LaTeX for math in running text or a table cell (see :class:`InlinePrinter`)."""
    return InlinePrinter().doprint(expr)


def equal(a, b):
    """True when `a` − `b` simplifies to zero (unevaluated parts evaluated first)."""
    diff = sm.sympify(a).doit() - sm.sympify(b).doit()
    entries = list(diff) if isinstance(diff, sm.MatrixBase) else [diff]
    # Cheap first: most forms differ from the derivation only by expansion or cancellation.
    return all(sm.expand(x) == 0 or sm.cancel(x) == 0 or sm.simplify(x) == 0 for x in entries)


def presented(lhs, form, derived):
    """``lhs = form`` in LaTeX, once `form` is proved equal to `derived`; raises otherwise."""
    if not equal(form, derived):
        raise AssertionError(
            f"the printed form of {lhs} differs from the derivation: {form} vs {derived}"
        )
    return latex(lhs) + " = " + latex(form)


def equation(lhs, rhs, residual):
    """``lhs = rhs`` in LaTeX, once lhs − rhs is proved equal to the derived `residual`."""
    if not equal(sm.sympify(lhs).doit() - sm.sympify(rhs).doit(), residual):
        raise AssertionError(f"the printed equation {lhs} = {rhs} differs from the derivation")
    return latex(lhs) + " = " + latex(rhs)


def checked(form, derived, printer=latex):
    """`form` in LaTeX, once proved equal to `derived` (for forms printed inside a sentence).

    `printer` is :func:`latex`, or :func:`inline` for a table cell.
    """
    if not equal(form, derived):
        raise AssertionError(f"the printed form {form} differs from the derivation {derived}")
    return printer(form)
