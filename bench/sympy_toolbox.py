"""Times the toolbox comparison's operations in SymPy: the same operations, on the same inputs,
that crates/cas/benches/toolbox.rs times in symlab (taylor, series, limit, hessian, a polynomial
system, a first-order linear ODE, partial fractions, an integral by parts, a 3x3 matrix
exponential, 50 digits of a constant).

Each call is timed cold: SymPy's cache is cleared before the inputs are built and again before
the one timed call; the time is the best of N repeats. Prints one JSON object per operation,
times in seconds.

Run by bench/compare_toolbox.sh; by hand: python3 bench/sympy_toolbox.py [--quick]
"""

import json
import sys
import time

import sympy
from sympy import (Eq, Function, Matrix, N, apart, cos, dsolve, exp, hessian, integrate, limit,
                   log, pi, series, sin, solve, sqrt, symbols)
from sympy.core.cache import clear_cache


def taylor_exp_sin():
    x = symbols("x")
    return series(exp(x) * sin(x), x, 0, 8).removeO()


def series_laurent():
    x = symbols("x")
    return series(cos(x) / x, x, 0, 6)


def limit_removable():
    x = symbols("x")
    return limit((exp(x) - 1 - x) / x**2, x, 0)


def hessian_3():
    x, y, z = symbols("x y z")
    return hessian(x**3 * y**2 * z + sin(x * y), (x, y, z))


def solve_polynomial_system():
    x, y = symbols("x y")
    return solve([x**2 + y**2 - 5, x - y - 1], [x, y], dict=True)


def dsolve_first_order_linear():
    t = symbols("t")
    y = Function("y")
    return dsolve(Eq(t * y(t).diff(t) + y(t), t**2), y(t), ics={y(1): 1})


def partfrac_repeated():
    x = symbols("x")
    return apart(1 / ((x + 1) ** 2 * (x**2 + 1)), x)


def integrate_polynomial_log():
    x = symbols("x")
    return integrate(x**2 * log(x), x)


def expm_3x3_complex():
    t = symbols("t")
    a = Matrix([[-1, 2, 0], [-2, -1, 0], [0, 1, -1]])
    return (a * t).exp()


def vpa_50_digits():
    return N(exp(sqrt(2)) * pi, 50)


OPERATIONS = [
    taylor_exp_sin,
    series_laurent,
    limit_removable,
    hessian_3,
    solve_polynomial_system,
    dsolve_first_order_linear,
    partfrac_repeated,
    integrate_polynomial_log,
    expm_3x3_complex,
    vpa_50_digits,
]


def best_cold(operation, repeats):
    best = float("inf")
    for _ in range(repeats):
        clear_cache()
        start = time.perf_counter()
        operation()
        best = min(best, time.perf_counter() - start)
    return best


def main():
    repeats = 1 if "--quick" in sys.argv else 5
    for operation in OPERATIONS:
        print(json.dumps({
            "operation": operation.__name__,
            "sympy": sympy.__version__,
            "cold_s": best_cold(operation, repeats),
        }), flush=True)


if __name__ == "__main__":
    main()
