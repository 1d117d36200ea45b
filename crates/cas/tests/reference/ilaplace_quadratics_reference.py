#!/usr/bin/env python3
"""Reference values for `tests/ilaplace_quadratics.rs`: inverse Laplace transforms of rational
functions with irreducible quadratic factors (A·s + B)/((s + a)² + b²)^k, alone and combined with
real poles, repeated poles and other quadratics, from two independent sources.

For each case the file holds SymPy's `inverse_laplace_transform` (in symlab's input form) and, at
each sample point, the value of the inverse found numerically by mpmath's `invertlaplace` (Talbot's
method, 30 significant digits) from the image alone. The Rust test compares symlab's result with
both at every point.

Run (from the repository root), with the versions pinned here:

    python3 -m venv /tmp/reference-venv
    /tmp/reference-venv/bin/pip install sympy==1.14.0 mpmath==1.3.0
    /tmp/reference-venv/bin/python crates/cas/tests/reference/ilaplace_quadratics_reference.py

The output depends only on those versions (recorded in the file): no randomness, no clock.
"""

import pathlib

import mpmath
import sympy as sp

import reference_files

OUT = pathlib.Path(__file__).resolve().parent

t = sp.Symbol("t", positive=True)
s = sp.Symbol("s")
a = sp.Symbol("a", positive=True)
b = sp.Symbol("b", positive=True)
omega = sp.Symbol("omega", positive=True)
PARAMETERS = {"a": a, "b": b, "omega": omega}

# Parameter values, one per sample point, kept away from values where two factors coincide.
SAMPLES = {
    "a": [0.7, 1.3, 0.45, 2.2],
    "b": [1.9, 0.6, 1.15, 3.1],
    "omega": [1.7, 0.8, 2.3, 1.25],
}
T_SAMPLES = [0.7, 0.35, 1.9, 3.4]

mpmath.mp.dps = 30
MAX_SYMPY_TEXT = 4000


def to_input(expr):
    return reference_files.input_form(expr, (sp.exp, sp.sin, sp.cos), refuse_pi=True)


def real_form(expr):
    """SymPy may answer with conjugate terms in I; expanded into real and imaginary parts, the
    I cancels (and no phase such as sin(2t + pi/4) appears, which `simplify` would make)."""
    expr = sp.expand(sp.expand_complex(expr) if expr.has(sp.I) else expr)
    assert not expr.has(sp.I), expr
    return expr


def case(name, image):
    f = real_form(sp.inverse_laplace_transform(image, s, t))
    assert not f.has(sp.InverseLaplaceTransform), name
    names = sorted({x.name for x in image.free_symbols if x.name in PARAMETERS})
    points = []
    for k, t_value in enumerate(T_SAMPLES):
        values = {n: SAMPLES[n][k] for n in names}
        numeric_image = sp.lambdify(
            s, image.subs({PARAMETERS[n]: sp.Rational(str(v)) for n, v in values.items()}), "mpmath"
        )
        talbot = mpmath.invertlaplace(numeric_image, mpmath.mpf(str(t_value)), method="talbot")
        sympy_value = f.subs({PARAMETERS[n]: sp.Rational(str(v)) for n, v in values.items()})
        sympy_value = sympy_value.subs(t, sp.Rational(str(t_value))).evalf(30)
        # The two sources must agree with each other before either is a reference.
        assert abs(sympy_value - sp.Float(str(talbot), 30)) < 1e-15 * max(1, abs(sympy_value)), (
            name,
            sympy_value,
            talbot,
        )
        points.append(dict(values, t=t_value, talbot=mpmath.nstr(talbot, 20)))
    sympy_text = to_input(f)
    # A result longer than this is left out (SymPy does not collect the conjugate terms of
    # some symbolic cases); those cases are compared with the Talbot values only.
    if len(sympy_text) > MAX_SYMPY_TEXT:
        sympy_text = None
    return {
        "name": name,
        "parameters": {n: "positive" for n in names},
        "input": to_input(image),
        "sympy": sympy_text,
        "points": points,
    }


Q = s**2 + 1
CASES = [
    # The quadratic alone, k = 1, 2, 3, with numerators A·s + B.
    case("damped_pair_cubed_linear_numerator", (s + 3) / ((s + 1) ** 2 + 4) ** 3),
    case("shifted_pair_squared", (3 * s + 2) / ((s + 2) ** 2 + 1) ** 2),
    case("unit_pair_cubed", s / Q**3),
    # A repeated quadratic with a simple real pole (the lab example and its relatives).
    case("unit_pair_squared_and_real_pole", 1 / (Q**2 * (s + 1))),
    case("unit_pair_squared_and_real_pole_s_numerator", s / (Q**2 * (s + 1))),
    case("unit_pair_cubed_and_real_pole", 1 / (Q**3 * (s + 1))),
    case("damped_pair_squared_and_real_pole", (s + 3) / ((s**2 + 2 * s + 2) ** 2 * (s + 1))),
    case("pair_squared_and_pole_at_zero", 1 / ((s**2 + 2 * s + 5) ** 2 * s)),
    # With repeated real poles.
    case("unit_pair_squared_and_double_pole", 1 / (Q**2 * (s + 2) ** 2)),
    case("unit_pair_squared_and_double_pole_at_zero", (s + 1) / (Q**2 * s**2)),
    case("unit_pair_cubed_and_double_pole", 1 / (Q**3 * (s + 1) ** 2)),
    # With other quadratics.
    case("two_pairs_one_squared", (2 * s + 1) / ((s**2 + 4) ** 2 * Q)),
    case("two_damped_pairs_one_squared", 1 / (((s + 1) ** 2 + 1) ** 2 * ((s + 2) ** 2 + 1))),
    case("two_pairs_both_squared", 1 / (Q**2 * (s**2 + 4) ** 2)),
    # Given multiplied out.
    case("expanded_pair_squared_and_real_pole", 1 / sp.expand(Q**2 * (s + 1))),
    case("expanded_damped_pair_squared_and_pole", (s + 2) / sp.expand((s**2 + 2 * s + 2) ** 2 * (s + 3))),
    # Symbolic a, b, omega (positive).
    case("symbolic_pair_squared_and_real_pole", 1 / ((s**2 + omega**2) ** 2 * (s + a))),
    case("symbolic_damped_pair_squared", (s + 2 * a) / ((s + a) ** 2 + b**2) ** 2),
    case("symbolic_damped_pair_squared_and_pole", 1 / (((s + a) ** 2 + b**2) ** 2 * (s + 1))),
]


reference_files.write_cases(
    OUT / "ilaplace_quadratics.json",
    "crates/cas/tests/reference/ilaplace_quadratics_reference.py",
    "Inverse Laplace transforms with irreducible quadratic factors: 'input' is the image of s, "
    "'sympy' SymPy's inverse of t; each point gives parameter values, t, and 'talbot', the "
    "inverse at t found numerically by mpmath's Talbot method (30 digits). 'sympy' is null where "
    "SymPy's result is longer than %d characters." % MAX_SYMPY_TEXT,
    CASES,
    versions={"mpmath_version": mpmath.__version__},
)
print("%d cases, SymPy %s, mpmath %s" % (len(CASES), sp.__version__, mpmath.__version__))
