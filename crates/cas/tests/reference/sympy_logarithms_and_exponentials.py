#!/usr/bin/env python3
"""Reference results for `tests/logarithm_and_exponential_reference.rs`, computed by SymPy.

Writes `log_integrals.json` (antiderivatives of polynomials times powers of logarithms or times
an arctangent) and
`matrix_exponentials.json` (e^{At} for 3×3 to 5×5 matrices with complex pairs, repeated
eigenvalues, Jordan blocks and positive parameters) next to this script. Expressions are in
symlab's ASCII input form (`parse_expr`). Each case carries deterministic sample points at which
the Rust test compares symlab's result with SymPy's (antiderivatives through differences
F(x) − F(x₀), since they may differ by a constant).

Run (from the repository root):

    python3 -m venv /tmp/sympy-venv && /tmp/sympy-venv/bin/pip install sympy==1.13.3 mpmath==1.3.0
    /tmp/sympy-venv/bin/python crates/cas/tests/reference/sympy_logarithms_and_exponentials.py

The output depends only on the SymPy version (recorded in both files): no randomness, no clock.
"""

import pathlib

import sympy as sp

import reference_files

OUT = pathlib.Path(__file__).resolve().parent
GENERATOR = "crates/cas/tests/reference/sympy_logarithms_and_exponentials.py"

x = sp.Symbol("x", positive=True)
t = sp.Symbol("t", positive=True)
a = sp.Symbol("a", positive=True)
b = sp.Symbol("b", positive=True)
w = sp.Symbol("w", positive=True)
PARAMETERS = {"a": a, "b": b, "w": w}
SAMPLES = {"a": [0.7, 1.3, 2.2, 0.45], "b": [1.9, 0.6, 3.1, 1.15], "w": [1.7, 0.8, 2.9, 1.25]}
T_SAMPLES = [0.35, 1.2, 2.75, 0.8]
# x is sampled above 1.6, where every logarithm's argument below is positive.
X_BASE = 1.6
X_SAMPLES = [1.9, 2.45, 3.7, 5.2]


def to_input(expr):
    return reference_files.input_form(expr, (sp.exp, sp.sin, sp.cos, sp.log, sp.atan))


def parameters_of(*exprs):
    names = sorted({s.name for e in exprs for s in sp.sympify(e).free_symbols})
    return {name: "positive" for name in names if name in PARAMETERS}


def integral(name, integrand):
    antiderivative = sp.integrate(integrand, x)
    assert not antiderivative.has(sp.Integral), name
    assert sp.simplify(sp.diff(antiderivative, x) - integrand) == 0, name
    parameters = parameters_of(integrand)
    points = [
        dict({p: SAMPLES[p][k] for p in parameters}, x=X_SAMPLES[k]) for k in range(len(X_SAMPLES))
    ]
    return {
        "name": name,
        "parameters": parameters,
        "integrand": to_input(integrand),
        "sympy": to_input(antiderivative),
        "base_point": X_BASE,
        "points": points,
    }


def real_form(expr):
    """SymPy's Jordan-form exponential holds exp((μ ± iν)t); its imaginary parts cancel."""
    expr = sp.simplify(sp.expand_complex(sp.expand(expr)))
    assert not expr.has(sp.I), expr
    return expr


def exponential(name, rows):
    matrix = sp.Matrix(rows)
    result = (matrix * t).exp().applyfunc(real_form)
    # SymPy's answer must be e^{At} by the defining properties.
    assert sp.simplify(result.diff(t) - matrix * result) == sp.zeros(*matrix.shape), name
    assert sp.simplify(result.subs(t, 0)) == sp.eye(matrix.rows), name
    parameters = parameters_of(matrix)
    points = [
        dict({p: SAMPLES[p][k] for p in parameters}, t=T_SAMPLES[k]) for k in range(len(T_SAMPLES))
    ]
    return {
        "name": name,
        "parameters": parameters,
        "matrix": [[to_input(entry) for entry in matrix.row(i)] for i in range(matrix.rows)],
        "sympy": [[to_input(entry) for entry in result.row(i)] for i in range(result.rows)],
        "points": points,
    }


def companion(characteristic):
    """The companion matrix whose characteristic polynomial is `characteristic(s)` (monic)."""
    s = sp.Symbol("s")
    poly = sp.Poly(sp.expand(characteristic(s)), s)
    n = poly.degree()
    rows = [[1 if j == i + 1 else 0 for j in range(n)] for i in range(n - 1)]
    rows.append([-poly.coeff_monomial(s**k) for k in range(n)])
    return rows


R = sp.Rational

INTEGRAL_CASES = [
    integral("logarithm", sp.log(x)),
    integral("x_log", x * sp.log(x)),
    integral("polynomial_log", (3 * x**2 - x + 5) * sp.log(x)),
    integral("log_squared", sp.log(x) ** 2),
    integral("x_cubed_log_cubed", x**3 * sp.log(x) ** 3),
    integral("log_over_x", sp.log(x) / x),
    integral("log_over_x_cubed", sp.log(x) / x**3),
    integral("scaled_argument", x * sp.log(2 * x)),
    integral("shifted_argument", sp.log(x + 1)),
    integral("polynomial_shifted_log_squared", (x**2 + 1) * sp.log(2 * x - 3) ** 2),
    integral("symbolic_argument", x * sp.log(a * x + b)),
    integral("symbolic_coefficient", b * x**2 * sp.log(a * x) ** 2),
    integral("log_over_its_argument", sp.log(x + 1) / (x + 1)),
    integral("log_squared_over_argument_squared", sp.log(2 * x + 3) ** 2 / (2 * x + 3) ** 2),
    integral("polynomial_over_the_argument", x**2 * sp.log(x + 1) / (x + 1)),
    integral("arctangent", sp.atan(x)),
    integral("polynomial_arctangent", (x**2 - 3 * x + 2) * sp.atan(x)),
    integral("symbolic_arctangent", b * x**2 * sp.atan(a * x + b)),
    integral("rational_coefficients", (R(1, 2) * x - R(2, 3)) * sp.log(3 * x + R(1, 2))),
]

EXPONENTIAL_CASES = [
    exponential("real_pole_and_complex_pair", companion(lambda s: (s + 1) * (s**2 + 2 * s + 5))),
    exponential("jordan_block_3", [[2, 1, 0], [0, 2, 1], [0, 0, 2]]),
    exponential("double_real_eigenvalue_defective", companion(lambda s: (s + 1) ** 2 * (s + 2))),
    exponential("double_real_eigenvalue_diagonalisable", [[1, 1, 1], [1, 1, 1], [1, 1, 1]]),
    exponential("distinct_real_dense", [[1, 2, 0], [2, 1, 0], [1, 1, 3]]),
    exponential("repeated_complex_pair_4", companion(lambda s: (s**2 + 1) ** 2)),
    exponential("two_oscillators_4", [[0, 1, 0, 0], [-2, 0, 1, 0], [0, 0, 0, 1], [1, 0, -2, 0]]),
    exponential("nilpotent_4", [[0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [0, 0, 0, 0]]),
    exponential("damped_pair_and_double_pole_4", companion(lambda s: (s**2 + 2 * s + 2) * (s + 3) ** 2)),
    exponential("repeated_pair_and_real_pole_5", companion(lambda s: (s**2 + 1) ** 2 * (s + 1))),
    exponential("symbolic_jordan_block", [[-a, 1, 0], [0, -a, 1], [0, 0, -a]]),
    exponential("symbolic_rotation_and_decay", [[-a, w, 0], [-w, -a, 0], [1, 0, -b]]),
]


reference_files.write_cases(
    OUT / "log_integrals.json",
    GENERATOR,
    "Antiderivatives: 'sympy' is SymPy's integral of 'integrand' in x (checked by "
    "differentiating back); compare F(x) − F(base_point) at each point. Parameters are "
    "positive symbols.",
    INTEGRAL_CASES,
)
reference_files.write_cases(
    OUT / "matrix_exponentials.json",
    GENERATOR,
    "Matrix exponentials: 'sympy' is SymPy's exp(A*t) for the matrix A, in real form, checked "
    "by d/dt e^(At) = A e^(At) and e^(A*0) = I. Parameters are positive symbols, t > 0.",
    EXPONENTIAL_CASES,
)
print(
    "%d integrals, %d matrix exponentials, SymPy %s"
    % (len(INTEGRAL_CASES), len(EXPONENTIAL_CASES), sp.__version__)
)
