"""What the reference scripts of this folder share: SymPy expressions printed in symlab's input
syntax, and reference files written one case per line.

A script imports it as `import reference_files` (it runs from this folder's scripts, which put
their own folder first on `sys.path`). Nothing here computes a reference value.
"""

import json
import platform

import sympy as sp
from sympy.printing.str import StrPrinter


class InputFormPrinter(StrPrinter):
    """SymPy's `str` with the spellings symlab's parser reads. A float or the imaginary unit in a
    result is an error (a reference value is exact and real); so is pi where `refuse_pi` is set."""

    def __init__(self, refuse_pi=False):
        super().__init__()
        self.refuse_pi = refuse_pi

    def _print_Heaviside(self, expr):
        return "heaviside(%s)" % self._print(expr.args[0])

    def _print_DiracDelta(self, expr):
        if len(expr.args) > 1:
            raise ValueError("derivative of the Dirac delta: %s" % expr)
        return "dirac(%s)" % self._print(expr.args[0])

    def _print_sign(self, expr):
        return "sign(%s)" % self._print(expr.args[0])

    def _print_Abs(self, expr):
        return "abs(%s)" % self._print(expr.args[0])

    def _print_Exp1(self, expr):
        return "exp(1)"

    def _print_Derivative(self, expr):
        function, *variables = expr.args
        order = sum(count for _, count in variables)
        return "%s%s(%s)" % (function.func.__name__, "'" * order, self._print(function.args[0]))

    def _print_Pi(self, expr):
        if self.refuse_pi:
            raise ValueError("pi in a reference result")
        return "pi"

    def _print_Float(self, expr):
        raise ValueError("float in a reference result: %s" % expr)

    def _print_ImaginaryUnit(self, expr):
        raise ValueError("I in a reference result")


def input_form(expr, allowed_functions, refuse_pi=False):
    """`expr` in symlab's input syntax; a known function other than `allowed_functions` (an
    undefined function such as y(t) is always allowed) is an error."""
    expr = sp.sympify(expr)
    for function in expr.atoms(sp.Function):
        if isinstance(function, sp.core.function.AppliedUndef):
            continue
        if not isinstance(function, allowed_functions):
            raise ValueError("unsupported function %s in %s" % (function.func, expr))
    return InputFormPrinter(refuse_pi=refuse_pi).doprint(expr)


def write_cases(path, generator, description, cases, versions=None):
    """Writes a reference file: its header (generator, the SymPy and Python versions, any other
    `versions`, the description) and its cases, one JSON object per line, so that a regenerated
    file diffs case by case. Case names must be unique."""
    names = [case["name"] for case in cases]
    assert len(set(names)) == len(names), "case names must be unique"
    document = {
        "generator": generator,
        "sympy_version": sp.__version__,
        **(versions or {}),
        "python_version": platform.python_version(),
        "description": description,
    }
    lines = [json.dumps(case, ensure_ascii=False) for case in cases]
    head = json.dumps(document, indent=1, ensure_ascii=False)[:-2]
    text = head + ',\n "cases": [\n  ' + ",\n  ".join(lines) + "\n ]\n}\n"
    json.loads(text)
    path.write_text(text)
