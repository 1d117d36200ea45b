"""Times the toolbox comparison's operations in SymPy: the same operations, on the same inputs,
that crates/cas/benches/toolbox.rs times in symlab (taylor, series, limit, hessian, a polynomial
system, a first-order linear ODE, partial fractions, an integral by parts, a 3x3 matrix
exponential, 50 digits of a constant, a Fourier pair both ways, the Laplace transform of a
piecewise ramp, gradient, divergence and curl, a z-transform, rewrite, numden, coeffs, and
separable, Bernoulli, exact and Euler-Cauchy ODEs, and a numeric root of a nonlinear system,
whose symlab side is crates/numeric/benches/vpasolve.rs). The inverse z-transform has no SymPy
call and is listed without a time.

Each call is timed cold: SymPy's cache is cleared before the inputs are built and again before
the one timed call; the time is the best of N repeats. Prints one JSON object per operation,
times in seconds.

Run by bench/compare_toolbox.sh; by hand: python3 bench/sympy_toolbox.py [--quick] [operation ...]
(with operation names, only those are timed).
"""

import json
import sys
import time

import sympy
from sympy import (Abs, Eq, Function, Heaviside, Matrix, N, Piecewise, Poly, Rational, apart, cos,
                   dsolve, exp, fourier_transform, fraction, hessian, integrate,
                   inverse_fourier_transform, laplace_transform, limit, log, nsolve, oo, pi, series,
                   sin, solve, sqrt, summation, symbols, tan, together)
from sympy.vector import CoordSys3D
from sympy.vector import curl as vector_curl
from sympy.vector import divergence as vector_divergence
from sympy.vector import gradient as vector_gradient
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


# SymPy's transforms use the ordinary frequency k (e^(-2 pi i k x)); the inputs are the same
# functions, with w = 2 pi k.
def fourier_two_sided_exponential():
    x, k = symbols("x k", real=True)
    return fourier_transform(exp(-2 * Abs(x)), x, k)


def ifourier_lorentzian():
    x, k = symbols("x k", real=True)
    return inverse_fourier_transform(4 / ((2 * pi * k) ** 2 + 4), k, x)


def piecewise_ramp_laplace():
    t, s = symbols("t s")
    ramp = Piecewise((0, t < 0), (t, t < 1), (1, True))
    return laplace_transform(ramp.rewrite(Heaviside), t, s, noconds=True)


def gradient_3():
    c = CoordSys3D("C")
    return vector_gradient(c.x**2 * c.y * sin(c.z))


def divergence_3():
    c = CoordSys3D("C")
    return vector_divergence(c.x * c.y * c.i + c.y * c.z * c.j + c.z * c.x * c.k)


def curl_3():
    c = CoordSys3D("C")
    return vector_curl(-c.y * c.z * c.i + c.x * c.z * c.j + c.x * c.y * c.k)


def ztrans_geometric_ramp():
    # The defining sum; SymPy has no z-transform of its own.
    n = symbols("n", integer=True, nonnegative=True)
    z = symbols("z", positive=True)
    return summation(n * Rational(1, 2) ** n * z ** (-n), (n, 0, oo)).rewrite(Piecewise)


def rewrite_tan_sin_cos():
    x = symbols("x")
    return (tan(x) ** 2).rewrite(sin)


def numden_sum():
    x = symbols("x")
    return fraction(together(1 / x + x / (x + 1)))


def coeffs_binomial():
    x = symbols("x")
    return Poly((x + 2) ** 5, x).all_coeffs()


def dsolve_separable():
    t = symbols("t")
    y = Function("y")
    return dsolve(Eq(y(t).diff(t), t * (1 + y(t) ** 2)), y(t), ics={y(0): 0})


def dsolve_bernoulli():
    t = symbols("t")
    y = Function("y")
    return dsolve(Eq(y(t).diff(t) + y(t), y(t) ** 2), y(t), ics={y(0): Rational(1, 2)})


def dsolve_exact():
    t = symbols("t")
    y = Function("y")
    ode = Eq(2 * t * y(t) + 1 + (t**2 + 2 * y(t)) * y(t).diff(t), 0)
    # Without the hint SymPy tries every class and takes minutes on this equation.
    return dsolve(ode, y(t), ics={y(1): 1}, hint="1st_exact")


def dsolve_euler_cauchy():
    t = symbols("t")
    y = Function("y")
    ode = Eq(t**2 * y(t).diff(t, 2) - 2 * t * y(t).diff(t) + 2 * y(t), 0)
    return dsolve(ode, y(t), ics={y(1): 1, y(t).diff(t).subs(t, 1): 0})


def vpasolve_circle_exponential():
    # nsolve is SymPy's counterpart of vpasolve: Newton's method (mpmath's findroot) with the
    # Jacobian derived symbolically, at 15 digits, with the root's residual verified.
    x, y = symbols("x y")
    return nsolve([x**2 + y**2 - 4, exp(x) + y - 1], [x, y], [1, -1.7])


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
    fourier_two_sided_exponential,
    ifourier_lorentzian,
    piecewise_ramp_laplace,
    gradient_3,
    divergence_3,
    curl_3,
    ztrans_geometric_ramp,
    rewrite_tan_sin_cos,
    numden_sum,
    coeffs_binomial,
    dsolve_separable,
    dsolve_bernoulli,
    dsolve_exact,
    dsolve_euler_cauchy,
    vpasolve_circle_exponential,
]

# Operations that SymPy has no call for: listed with no time, so the table shows a dash.
WITHOUT_COUNTERPART = ["iztrans_two_poles"]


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
    selected = [argument for argument in sys.argv[1:] if not argument.startswith("--")]
    for operation in OPERATIONS:
        if selected and operation.__name__ not in selected:
            continue
        print(json.dumps({
            "operation": operation.__name__,
            "sympy": sympy.__version__,
            "cold_s": best_cold(operation, repeats),
        }), flush=True)
    for name in WITHOUT_COUNTERPART:
        if selected and name not in selected:
            continue
        print(json.dumps({"operation": name, "sympy": sympy.__version__, "cold_s": None}), flush=True)


if __name__ == "__main__":
    main()
