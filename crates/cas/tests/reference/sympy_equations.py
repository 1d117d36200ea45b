#!/usr/bin/env python3
"""Reference results for `tests/sympy_equations.rs`, computed by SymPy (an independent engine).

Writes, next to this script:

* `classified_odes.json`: first-order linear, Bernoulli, separable and exact equations and
  second-order Euler-Cauchy equations (and constant-coefficient equations with initial values
  away from 0), each an initial value problem y^(k)(t0) = v solved by `sympy.dsolve` and checked
  by `sympy.checkodesol`; the sample points are the t > 0 of a fixed list at which SymPy's
  solution is real and finite.
* `polynomial_systems.json`: polynomial systems over Q solved by `sympy.solve`; the real
  solutions, as 17-digit floats (SymPy's exact values evaluated with `N(..., 30)`).

Every expression is in symlab's ASCII input form (`parse_expr`): `**` powers, `y''(t)`.

Run (from the repository root; the versions are pinned so that the data do not move):

    python3 -m venv "$CARGO_TARGET_DIR/venv"
    "$CARGO_TARGET_DIR/venv/bin/pip" install sympy==1.14.0 mpmath==1.3.0
    "$CARGO_TARGET_DIR/venv/bin/python" crates/cas/tests/reference/sympy_equations.py

The output depends only on the SymPy version (recorded in both files): no randomness, no clock.
"""

import pathlib
import signal
import sys

import sympy as sp

import reference_files

OUT = pathlib.Path(__file__).resolve().parent
GENERATOR = "crates/cas/tests/reference/sympy_equations.py"

t = sp.Symbol("t", positive=True)
x, y_, z, w = sp.symbols("x y z w")
y = sp.Function("y")

T_SAMPLES = [0.15, 0.35, 0.6, 0.8, 1.2, 1.7, 2.75]


def to_input(expr):
    expr = sp.sympify(expr)
    if expr.has(sp.sinh, sp.cosh, sp.tanh, sp.coth):
        expr = expr.rewrite(sp.exp)
    if expr.has(sp.Piecewise, sp.Integral, sp.RootOf):
        raise ValueError("unevaluated or conditional result: %s" % expr)
    return reference_files.input_form(expr, (sp.exp, sp.sin, sp.cos, sp.tan, sp.log, sp.atan))


def D(k):
    return y(t).diff(t, k) if k else y(t)


def real_points(expr):
    points = []
    for value in T_SAMPLES:
        number = complex(sp.N(expr.subs(t, sp.Rational(str(value))), 30))
        if abs(number.imag) < 1e-12 and abs(number.real) < 1e8 and number.real == number.real:
            points.append({"t": value})
    return points


CASE_SECONDS = 90
SKIPPED = []


def limited(function):
    """Runs one case under a time limit; a case SymPy does not finish in time is left out
    and named on standard output (so the data never hold a half-computed reference)."""

    def run(name, *arguments):
        def expire(signum, frame):
            raise TimeoutError(name)

        signal.signal(signal.SIGALRM, expire)
        signal.alarm(CASE_SECONDS)
        try:
            result = function(name, *arguments)
        except TimeoutError:
            SKIPPED.append(name)
            print("left out (SymPy took over %d s): %s" % (CASE_SECONDS, name), flush=True)
            return None
        finally:
            signal.alarm(0)
        print("done: %s" % name, file=sys.stderr, flush=True)
        return result

    return run


@limited
def ode(name, symlab_class, lhs, rhs, point, initial):
    """`initial` lists y(point), y'(point), ... up to the order minus one."""
    equation = sp.Eq(lhs, rhs)
    ics = {}
    for k, value in enumerate(initial):
        ics[(y(t).diff(t, k) if k else y(t)).subs(t, point)] = value
    try:
        found = sp.dsolve(equation, y(t), ics=ics)
        solutions = found if isinstance(found, list) else [found]
    except NotImplementedError:
        # SymPy's own constant fitting gives up: fit C1 of each general solution here.
        general = sp.dsolve(equation, y(t))
        general = general if isinstance(general, list) else [general]
        solutions = []
        for candidate in general:
            conditions = [
                sp.Eq(candidate.rhs.diff(t, k).subs(t, point), value)
                for k, value in enumerate(initial)
            ]
            constants = sorted(candidate.free_symbols - {t}, key=str)
            for fit in sp.solve(conditions, constants, dict=True):
                solutions.append(sp.Eq(y(t), candidate.rhs.subs(fit)))
    explicit = []
    for solution in solutions:
        if solution.lhs == y(t) and not any(sp.simplify(solution.rhs - e.rhs) == 0 for e in explicit):
            explicit.append(solution)
    # Keep the branches that satisfy the equation (SymPy may add one that only does so in
    # absolute value, like sqrt(y) = |1 - t^2/4|): checkodesol, or the residual at the points.
    kept = []
    for solution in explicit:
        result = sp.simplify(solution.rhs)
        points = real_points(result)
        if len(points) < 3:
            continue
        if sp.checkodesol(equation, solution)[0]:
            kept.append((result, points))
            continue
        residual = (lhs - rhs).subs(y(t), result).doit()
        values = [complex(sp.N(residual.subs(t, sp.Rational(str(p["t"]))), 30)) for p in points]
        if all(abs(value) < 1e-20 for value in values):
            kept.append((result, points))
    assert len(kept) == 1, (name, explicit)
    result, points = kept[0]
    return {
        "name": name,
        "class": symlab_class,
        "equation": "%s = %s" % (to_input(lhs), to_input(rhs)),
        "point": to_input(point),
        "initial": [[k, to_input(v)] for k, v in enumerate(initial)],
        "sympy": to_input(result),
        "points": points,
    }


@limited
def system(name, equations, unknowns):
    found = sp.solve(equations, unknowns, dict=True)
    real = []
    complex_count = 0
    for solution in found:
        assert set(solution) == set(unknowns), (name, solution)
        values = [complex(sp.N(solution[u], 30)) for u in unknowns]
        if all(abs(v.imag) < 1e-20 for v in values):
            real.append([float(v.real) for v in values])
        else:
            complex_count += 1
    real.sort()
    return {
        "name": name,
        "equations": ["%s = %s" % (to_input(e.lhs), to_input(e.rhs)) for e in equations],
        "unknowns": [str(u) for u in unknowns],
        "real_solutions": real,
        "complex_solutions": complex_count,
    }


R = sp.Rational
E = sp.Eq

ODE_CASES = [
    # First-order linear with variable coefficients.
    ode("linear_t_y_prime_plus_y", "Linear", t * D(1) + D(0), 0, 1, [2]),
    ode("linear_integrating_factor_t", "Linear", D(1) + D(0) / t, t, 1, [1]),
    ode("linear_gaussian_factor", "Linear", D(1) + 2 * t * D(0), t, 0, [1]),
    ode("linear_t_squared_factor", "Linear", t * D(1) + 2 * D(0), t**2, 1, [0]),
    ode("linear_reciprocal_factor", "Linear", D(1) - D(0) / t, t**2, 1, [1]),
    ode("linear_cubic_exponent_factor", "Linear", D(1) + 3 * t**2 * D(0), t**2, 0, [2]),
    ode("linear_rational_coefficient", "Linear", (1 + t**2) * D(1) + 2 * t * D(0), 1, 0, [0]),
    ode("linear_sine_forcing", "Linear", t * D(1) - D(0), t**2 * sp.sin(t), 1, [0]),
    ode("linear_logarithm_in_solution", "Linear", t * D(1) - D(0), t, 1, [1]),
    ode("linear_shifted_factor", "Linear", D(1) + D(0) / (t + 1), 1, 0, [0]),
    ode("linear_exponential_forcing", "Linear", t**2 * D(1) + 2 * t * D(0), sp.exp(t), 1, [sp.E]),
    ode("linear_cosine_coefficient", "Linear", D(1) - sp.cos(t) * D(0), 0, 0, [1]),
    ode("linear_symbolic_free_forcing", "Linear", t * D(1) + 3 * D(0), 5 * t**2, 1, [2]),
    # Bernoulli.
    ode("bernoulli_logistic", "Bernoulli", D(1), D(0) - D(0) ** 2, 0, [R(1, 2)]),
    ode("bernoulli_cubic", "Bernoulli", D(1), D(0) - D(0) ** 3, 0, [R(1, 2)]),
    ode("bernoulli_variable_coefficients", "Bernoulli", D(1) + D(0) / t, t * D(0) ** 2, 1, [1]),
    ode("bernoulli_t_cubed", "Bernoulli", D(1) + D(0), t * D(0) ** 3, 0, [1]),
    ode("bernoulli_square_power", "Bernoulli", D(1) - 2 * D(0) / t, -(t**2) * D(0) ** 2, 1, [1]),
    ode("bernoulli_exponential", "Bernoulli", D(1) + D(0), sp.exp(t) * D(0) ** 2, 0, [R(1, 2)]),
    ode("bernoulli_square_root", "Bernoulli", D(1), D(0) / 2 + sp.sqrt(D(0)) / 2, 0, [1]),
    ode("bernoulli_logistic_in_t", "Bernoulli", D(1), t * D(0) * (2 - D(0)), 0, [1]),
    ode("bernoulli_negative_power", "Bernoulli", 2 * t * D(0) * D(1) + D(0) ** 2, -2 * t, 1, [1]),
    # Separable.
    ode("separable_t_y_squared", "Separable", D(1), t * D(0) ** 2, 0, [1]),
    ode("separable_circle_positive", "Separable", D(0) * D(1), t, 0, [2]),
    ode("separable_circle_negative", "Separable", D(0) * D(1), t, 0, [-2]),
    ode("separable_tangent", "Separable", D(1), 1 + D(0) ** 2, 0, [0]),
    ode("separable_tanh", "Separable", D(1), D(0) ** 2 - 1, 0, [0]),
    ode("separable_cube_root", "Separable", D(0) ** 2 * D(1), sp.exp(t), 0, [2]),
    ode("separable_shifted_square", "Separable", (D(0) + 1) * D(1), t, 0, [1]),
    ode("separable_tangent_of_square", "Separable", D(1), 2 * t * (1 + D(0) ** 2), 0, [0]),
    ode("separable_square_root", "Separable", D(1), t * sp.sqrt(D(0)), 0, [1]),
    ode("separable_cubic_radicand", "Separable", 2 * D(0) * D(1), 3 * t**2, 0, [1]),
    ode("separable_exponential_of_difference", "Separable", D(1), sp.exp(t) * sp.exp(-D(0)), 0, [0]),
    # Exact.
    ode("exact_quadratic_potential", "Exact", 2 * t + D(0) + (t + 2 * D(0)) * D(1), 0, 0, [1]),
    # Euler-Cauchy.
    ode("euler_cauchy_distinct_roots", "EulerCauchy", t**2 * D(2) - 2 * D(0), 0, 1, [1, 0]),
    ode("euler_cauchy_double_root", "EulerCauchy", t**2 * D(2) + 3 * t * D(1) + D(0), 0, 1, [1, 0]),
    ode("euler_cauchy_complex_roots", "EulerCauchy", t**2 * D(2) + t * D(1) + D(0), 0, 1, [1, 1]),
    ode("euler_cauchy_forced", "EulerCauchy", t**2 * D(2) - 2 * D(0), t, 1, [0, 0]),
    ode("euler_cauchy_resonant_forcing", "EulerCauchy", t**2 * D(2) + t * D(1) - 4 * D(0), t**2, 1, [0, 0]),
    ode("euler_cauchy_double_root_two", "EulerCauchy", t**2 * D(2) - 3 * t * D(1) + 4 * D(0), 0, 1, [1, 0]),
    ode("euler_cauchy_logarithm_forcing", "EulerCauchy", t**2 * D(2) + t * D(1) + 4 * D(0), sp.log(t), 1, [0, 0]),
    ode("euler_cauchy_half_integer_root", "EulerCauchy", 2 * t**2 * D(2) + 3 * t * D(1) - D(0), 0, 1, [1, 0]),
    ode("euler_cauchy_damped_complex", "EulerCauchy", t**2 * D(2) + 5 * t * D(1) + 13 * D(0), 0, 1, [1, 0]),
    ode("euler_cauchy_double_root_cubic_forcing", "EulerCauchy", t**2 * D(2) - t * D(1) + D(0), t**3, 1, [1, 1]),
    ode("euler_cauchy_divided_form", "EulerCauchy", D(2) + D(1) / t - D(0) / t**2, 0, 1, [2, 0]),
    # Constant coefficients with initial values away from 0.
    ode("constant_coefficients_at_one", "ConstantCoefficients", D(1) + 2 * D(0), 0, 1, [3]),
    ode("constant_coefficients_oscillator_at_one", "ConstantCoefficients", D(2) + D(0), 0, 1, [0, 1]),
]

SYSTEM_CASES = [
    system("circle_and_line", [E(x**2 + y_**2, 5), E(x - y_, 1)], [x, y_]),
    system("circle_and_parabola_not_in_shape_position", [E(x**2 + y_**2, 1), E(y_, x**2 - 1)], [x, y_]),
    system("two_squares", [E(x**2, 1), E(y_**2, 4)], [x, y_]),
    system("circle_and_diagonal", [E(x**2 + y_**2, 4), E(x, y_)], [x, y_]),
    system("parabola_and_circle_with_complex_pair", [E(y_, x**2), E(x**2 + y_**2, 2)], [x, y_]),
    system("elementary_symmetric_functions", [E(x + y_ + z, 6), E(x * y_ + y_ * z + z * x, 11), E(x * y_ * z, 6)], [x, y_, z]),
    system("plastic_number", [E(x, y_), E(y_**3, y_ + 1)], [x, y_]),
    system("circle_and_hyperbola", [E(x**2 + y_**2, 25), E(x * y_, 12)], [x, y_]),
    system("difference_of_squares", [E(x**2 - y_**2, 3), E(x + y_, 3)], [x, y_]),
    system("nested_radicals", [E(x**2 + 2 * y_**2, 6), E(x**2 - y_, 1)], [x, y_]),
    system("product_and_sum", [E(x * y_, 2), E(x + y_, 3)], [x, y_]),
    system("sphere_and_planes", [E(x**2 + y_**2 + z**2, 14), E(x + y_, 3), E(z, 2 * x)], [x, y_, z]),
    system("real_cube_root_of_eight", [E(x**3, 8), E(y_, x + 1)], [x, y_]),
    system("two_square_roots", [E(x**2, 2), E(y_**2, 3)], [x, y_]),
    system("circle_and_chord", [E(x**2 + y_**2, 1), E(x + y_, 1)], [x, y_]),
    system("cubic_and_diagonal", [E(y_, x**3 - x), E(y_, x)], [x, y_]),
    system("tangent_circles", [E(x**2 - 2 * x + y_**2, 0), E(x**2 + y_**2, 4)], [x, y_]),
    system("biquadratic", [E(x**4 - 5 * x**2 + 4, 0), E(y_, x**2)], [x, y_]),
    system("golden_quartic", [E(x * y_, 1), E(x**2 + y_**2, 3)], [x, y_]),
    system("two_parabolas_quartic", [E(x**2 + y_, 3), E(x + y_**2, 5)], [x, y_]),
    system("plane_pair_and_sphere_sign", [E(x + y_ + z, 3), E(x - y_, 0), E(z**2, 1)], [x, y_, z]),
    system("square_and_difference", [E(x**2 + y_**2, 2), E(x**2 - y_**2, 0)], [x, y_]),
    system("real_cube_root_of_four", [E(x**2 * y_, 4), E(x, y_)], [x, y_]),
    system("ellipse_like_and_line", [E(x**2 + x * y_ + y_**2, 7), E(x + y_, 3)], [x, y_]),
    system("tangent_line_double_point", [E((x - 1) ** 2 + (y_ - 2) ** 2, 5), E(x + 2 * y_, 0)], [x, y_]),
    system("four_unknowns_chain", [E(x * y_, 1), E(y_ * z, 1), E(z * w, 1), E(w, 2)], [x, y_, z, w]),
    system("sphere_and_hyperbola", [E(x**2 + y_**2 + z**2, 3), E(x * y_, 1), E(z, 1)], [x, y_, z]),
    system("no_real_solution", [E(x**2 + y_**2, -1), E(x, 0)], [x, y_]),
    system("product_zero", [E(x * y_, 0), E(x + y_, 1)], [x, y_]),
    system("cusp_and_diagonal", [E(y_**2, x**3), E(y_, x)], [x, y_]),
    system("swapped_parabolas", [E(x**2, y_ + 1), E(y_**2, x + 1)], [x, y_]),
    system("rational_coefficients", [E(x / 2 + y_ / 3, 1), E(x**2, y_)], [x, y_]),
    system("three_quadrics", [E(x**2 + y_**2, 2), E(y_**2 + z**2, 2), E(x**2 + z**2, 2)], [x, y_, z]),
    system("shifted_circle_and_axis", [E((x - 3) ** 2 + y_**2, 9), E(y_, x)], [x, y_]),
]


reference_files.write_cases(
    OUT / "classified_odes.json",
    GENERATOR,
    "Initial value problems y^(k)(point) = v for y(t) by class ('class' is the class symlab is "
    "expected to solve it as); 'sympy' is SymPy's solution (checked by checkodesol), compared at "
    "'points' where it is real.",
    [case for case in ODE_CASES if case is not None],
)
reference_files.write_cases(
    OUT / "polynomial_systems.json",
    GENERATOR,
    "Polynomial systems over Q; 'real_solutions' are SymPy's real solutions (sorted, as floats "
    "from 30-digit evaluation), 'complex_solutions' the number of non-real ones.",
    [case for case in SYSTEM_CASES if case is not None],
)
print(
    "%d ODEs, %d systems, SymPy %s; left out: %s"
    % (
        len([case for case in ODE_CASES if case]),
        len([case for case in SYSTEM_CASES if case]),
        sp.__version__,
        ", ".join(SKIPPED) or "none",
    )
)
