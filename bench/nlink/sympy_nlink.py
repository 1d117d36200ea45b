"""The n-link pendulum on a cart with sympy.physics.mechanics, for the n-link suite.

Usage: python sympy_nlink.py N [derive | size]

`derive` stops after the first line; `size` adds a third line with the `count_ops` of the
accelerations (slow for large results).

Builds the model of `symlab_mechanics::pendulum_on_cart` (force on the cart, independent link
parameters, joint friction on the relative rates) with SymPy's frames, points, bodies and
`LagrangesMethod`, the friction as torque pairs on the links a joint connects — the derivation
of crates/mechanics/reference/pendulum_on_cart.py, imported from there. Prints two JSON lines, flushed one by one so
that a time limit on the second keeps the first:
- `derive`: seconds for building the model and `form_lagranges_equations()`, with M and f
  (M·q̈ = f) at the shared pseudo-random state;
- `solve`: seconds for the above plus `M.LUsolve(f)` (what `LagrangesMethod.rhs()` does), then
  `solve_values` with the accelerations at that state.
The cache is cleared before the timed work, so every call is cold.
"""

import json
import math
import pathlib
import sys
import time

import sympy as sp
import sympy.physics.mechanics as me

from state import shared_values

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "crates" / "mechanics" / "reference"))
from pendulum_on_cart import derive as derive_reference  # noqa: E402


def build(n):
    """The Lagrange equations of the n-link model: (coordinates, M, f), by the derivation of the
    reference script (one model for the reference data and the benchmark)."""
    coordinates, _parameters, mass, forcing = derive_reference(n)
    return coordinates, mass, forcing


def substitution(n, coordinates):
    """The shared values as a SymPy replacement map, velocities included."""
    t = me.dynamicsymbols._t
    values = shared_values(n)
    replacements = {}
    for name, value in values.items():
        if name.startswith("dot:"):
            coordinate = next(q for q in coordinates if q.func.__name__ == name[4:])
            replacements[coordinate.diff(t)] = sp.Float(value, 17)
        elif any(q.func.__name__ == name for q in coordinates):
            coordinate = next(q for q in coordinates if q.func.__name__ == name)
            replacements[coordinate] = sp.Float(value, 17)
        else:
            replacements[sp.Symbol(name)] = sp.Float(value, 17)
    return replacements


def numbers(matrix, replacements):
    """The float values of a matrix's entries at the state, row by row, by one walk over the
    expression graph that evaluates each distinct subexpression once (`xreplace` and `evalf`
    would walk the written-out tree, which LUsolve's results make huge)."""
    memo = {}

    def value(expression):
        known = memo.get(expression)
        if known is not None:
            return known
        if expression in replacements:
            result = float(replacements[expression])
        elif expression.is_Number:
            result = float(expression)
        elif expression.is_Add:
            result = sum(value(argument) for argument in expression.args)
        elif expression.is_Mul:
            result = 1.0
            for argument in expression.args:
                result *= value(argument)
        elif expression.is_Pow:
            result = value(expression.base) ** value(expression.exp)
        elif isinstance(expression, sp.sin):
            result = math.sin(value(expression.args[0]))
        elif isinstance(expression, sp.cos):
            result = math.cos(value(expression.args[0]))
        else:
            result = float(expression.xreplace(replacements).evalf(17))
        memo[expression] = result
        return result

    return [value(entry) for entry in matrix]


def main():
    n = int(sys.argv[1])
    sp.core.cache.clear_cache()
    start = time.perf_counter()
    coordinates, mass, forcing = build(n)
    derive_seconds = time.perf_counter() - start
    replacements = substitution(n, coordinates)
    record = {"tool": "sympy", "version": sp.__version__, "n": n, "stage": "derive",
              "seconds": derive_seconds, "mass": numbers(mass, replacements),
              "forcing": numbers(forcing, replacements)}
    print(json.dumps(record), flush=True)
    if sys.argv[2:] == ["derive"]:
        return

    sp.core.cache.clear_cache()
    start = time.perf_counter()
    accelerations = mass.LUsolve(forcing)
    solve_seconds = time.perf_counter() - start
    # The time first: evaluating a large result at the state may run into the time limit.
    print(json.dumps({"tool": "sympy", "n": n, "stage": "solve",
                      "seconds": derive_seconds + solve_seconds}), flush=True)
    print(json.dumps({"tool": "sympy", "n": n, "stage": "solve_values",
                      "accelerations": numbers(accelerations, replacements)}), flush=True)
    if sys.argv[2:] != ["size"]:
        return
    operations = sum(sp.count_ops(entry) for entry in accelerations)
    print(json.dumps({"tool": "sympy", "n": n, "stage": "size", "operations_tree": operations}),
          flush=True)


if __name__ == "__main__":
    main()
