#!/usr/bin/env python3
"""Reference results for `tests/calculus_reference.rs`, computed by SymPy (an independent engine).

Writes `calculus.json` next to this script: Taylor polynomials and Laurent series (`series(f, x,
a, n).removeO()`, whose `n` is MATLAB's `order`: the terms of degree below `n`), limits (two-sided,
one-sided and at ±oo), gradients, Hessians, divergences, curls, `coeffs`, `numden`, `rewrite`,
`vpa` digits (mpmath with 40 guard digits, rounded to nearest) and z-transforms (SymPy's sums
Σ f(n)·z⁻ⁿ, with the first twelve values of each sequence for the inverse).
Every input and result is written in symlab's ASCII input form (`parse_expr`): `**` powers,
`exp(1)` for e, `pi`, lower-case `heaviside`/`sign`/`abs`. A limit is written as `oo`, `-oo`,
`dne` (the one-sided limits differ, or the expression oscillates), or its value.

Run (from the repository root), with the versions pinned:

    python3 -m venv $CARGO_TARGET_DIR/venv
    $CARGO_TARGET_DIR/venv/bin/pip install sympy==1.13.3 mpmath==1.3.0
    $CARGO_TARGET_DIR/venv/bin/python crates/cas/tests/reference/calculus_reference.py

The output depends only on the SymPy version (recorded in the file): no randomness, no clock.
"""

import json
import pathlib

import mpmath
import sympy as sp

import reference_files

OUT = pathlib.Path(__file__).resolve().parent / "calculus.json"

x, y, z = sp.symbols("x y z", real=True)
a = sp.Symbol("a", positive=True)
NAMES = {
    "x": x,
    "y": y,
    "z": z,
    "a": a,
    "pi": sp.pi,
    "heaviside": sp.Heaviside,
    "sign": sp.sign,
    "abs": sp.Abs,
}


def read(text):
    return sp.sympify(text, locals=NAMES)


def show(expr):
    expr = sp.sympify(expr)
    if expr.has(sp.sinh, sp.cosh, sp.tanh):
        expr = expr.rewrite(sp.exp)
    return reference_files.InputFormPrinter().doprint(expr)


# ---- taylor: (name, f, point, order) ----
TAYLOR = [
    ("exp", "exp(x)", "0", 4),
    ("exp_8", "exp(x)", "0", 8),
    ("sin", "sin(x)", "0", 8),
    ("cos", "cos(x)", "0", 9),
    ("tan", "tan(x)", "0", 8),
    ("log1p", "log(1 + x)", "0", 6),
    ("sqrt1p", "sqrt(1 + x)", "0", 5),
    ("cbrt1p", "(1 + x)**(1/3)", "0", 4),
    ("atan", "atan(x)", "0", 8),
    ("geometric", "1/(1 - x)", "0", 6),
    ("lorentz", "1/(1 + x**2)", "0", 8),
    ("exp_sin", "exp(sin(x))", "0", 6),
    ("sin_exp", "sin(x)*exp(x)", "0", 6),
    ("cos_squared", "cos(x)**2", "0", 7),
    ("log_cos", "log(cos(x))", "0", 7),
    ("exp_over", "exp(x)/(1 + x)", "0", 5),
    ("sinh", "(exp(x) - exp(-x))/2", "0", 8),
    ("cosh", "(exp(x) + exp(-x))/2", "0", 8),
    ("atan_sin", "atan(sin(x))", "0", 6),
    ("sqrt_cos", "sqrt(cos(x))", "0", 5),
    ("tan_squared", "tan(x)**2", "0", 7),
    ("poly", "x**3 - 2*x + 5", "0", 5),
    ("log_at_1", "log(x)", "1", 5),
    ("exp_at_1", "exp(x)", "1", 4),
    ("sin_at_half_pi", "sin(x)", "pi/2", 6),
    ("cos_at_pi", "cos(x)", "pi", 5),
    ("inverse_at_2", "1/x", "2", 5),
    ("sqrt_at_4", "sqrt(x)", "4", 4),
    ("atan_at_1", "atan(x)", "1", 4),
    ("cube_at_minus_1", "x**3", "-1", 5),
    ("exp_square_at_1", "exp(x**2)", "1", 4),
    ("tan_at_quarter_pi", "tan(x)", "pi/4", 4),
    ("log_at_2", "log(x)", "2", 4),
    ("sinc", "sin(x)/x", "0", 7),
    ("one_minus_cos", "(1 - cos(x))/x**2", "0", 6),
    ("expm1_over_x", "(exp(x) - 1)/x", "0", 5),
    ("bernoulli", "x/(exp(x) - 1)", "0", 6),
    ("x_over_sin", "x/sin(x)", "0", 6),
    ("log1p_over_x", "log(1 + x)/x", "0", 5),
    ("sin_minus_x", "(sin(x) - x)/x**3", "0", 5),
    ("tan_over_x", "tan(x)/x", "0", 5),
    ("exp_ax", "exp(a*x)", "0", 5),
    ("sin_ax_over_x", "sin(a*x)/x", "0", 5),
    ("inverse_a_plus_x", "1/(a + x)", "0", 4),
    ("binomial_a", "(1 + x)**a", "0", 4),
    ("cos_ax", "cos(a*x)", "0", 6),
    ("abs_at_1", "abs(x)", "1", 3),
    ("heaviside_at_1", "heaviside(x)*x**2", "1", 3),
]

# ---- series with negative powers: (name, f, point, order) ----
LAURENT = [
    ("csc", "1/sin(x)", "0", 4),
    ("cos_over_x", "cos(x)/x", "0", 4),
    ("partial", "1/(x*(1 + x))", "0", 3),
    ("exp_over_square", "exp(x)/x**2", "0", 3),
    ("cot", "1/tan(x)", "0", 4),
    ("bose", "1/(exp(x) - 1)", "0", 4),
    ("one_minus_cos_inverse", "1/(1 - cos(x))", "0", 3),
    ("pole_at_1", "1/(x**2 - 1)", "1", 2),
    ("double_pole", "1/(x - 2)**2 + x", "2", 2),
    ("log_shift_over", "log(1 + x)/x**3", "0", 2),
]

# ---- limits: (name, f, point, direction) with direction "+-" (two-sided), "+", "-" ----
LIMITS = [
    ("sinc", "sin(x)/x", "0", "+-"),
    ("one_minus_cos", "(1 - cos(x))/x**2", "0", "+-"),
    ("expm1", "(exp(x) - 1)/x", "0", "+-"),
    ("tan_over_x", "tan(x)/x", "0", "+-"),
    ("sin_cubic", "(sin(x) - x)/x**3", "0", "+-"),
    ("difference_quotient", "(x**2 - 1)/(x - 1)", "1", "+-"),
    ("continuous", "x**2 + 3", "2", "+-"),
    ("sqrt_quotient", "(sqrt(1 + x) - 1)/x", "0", "+-"),
    ("log1p_over_x", "log(1 + x)/x", "0", "+-"),
    ("x_sin_inverse", "x*sin(1/x)", "0", "+-"),
    ("inverse_square", "1/x**2", "0", "+-"),
    ("minus_inverse_square", "-1/x**2", "0", "+-"),
    ("inverse_two_sided", "1/x", "0", "+-"),
    ("inverse_right", "1/x", "0", "+"),
    ("inverse_left", "1/x", "0", "-"),
    ("x_to_x", "x**x", "0", "+"),
    ("x_log_x", "x*log(x)", "0", "+"),
    ("log_right", "log(x)", "0", "+"),
    ("exp_minus_inverse_right", "exp(-1/x)", "0", "+"),
    ("exp_minus_inverse_left", "exp(-1/x)", "0", "-"),
    ("heaviside_right", "heaviside(x)", "0", "+"),
    ("heaviside_left", "heaviside(x)", "0", "-"),
    ("abs_over_x_right", "abs(x)/x", "0", "+"),
    ("abs_over_x_left", "abs(x)/x", "0", "-"),
    ("sign_two_sided", "sign(x)", "0", "+-"),
    ("atan_inverse_right", "atan(1/x)", "0", "+"),
    ("atan_inverse_left", "atan(1/x)", "0", "-"),
    ("sqrt_right", "sqrt(x)", "0", "+"),
    ("pole_of_tan", "tan(x)", "pi/2", "-"),
    ("rational_at_oo", "(3*x**2 + x)/(x**2 - 5)", "oo", "-"),
    ("square_exp_at_oo", "x**2*exp(-x)", "oo", "-"),
    ("log_over_x_at_oo", "log(x)/x", "oo", "-"),
    ("exp_over_power_at_oo", "exp(x)/x**5", "oo", "-"),
    ("compound_interest", "(1 + 1/x)**x", "oo", "-"),
    ("compound_interest_2", "(1 + 2/x)**x", "oo", "-"),
    ("sin_over_x_at_oo", "sin(x)/x", "oo", "-"),
    ("sin_at_oo", "sin(x)", "oo", "-"),
    ("atan_at_oo", "atan(x)", "oo", "-"),
    ("sqrt_difference", "sqrt(x**2 + x) - x", "oo", "-"),
    ("x_sin_inverse_at_oo", "x*sin(1/x)", "oo", "-"),
    ("x_root_x", "x**(1/x)", "oo", "-"),
    ("square_ratio", "(x + 1)**2/x**2", "oo", "-"),
    ("rational_at_minus_oo", "(2*x + 1)/(x - 3)", "-oo", "+"),
    ("exp_at_minus_oo", "exp(x)", "-oo", "+"),
    ("cube_at_minus_oo", "x**3", "-oo", "+"),
    ("sin_ax_over_x", "sin(a*x)/x", "0", "+-"),
    ("expm1_ax", "(exp(a*x) - 1)/x", "0", "+-"),
    ("x_minus_log", "x - log(x)", "oo", "-"),
    ("bounded_times_vanishing", "x**2*sin(1/x)/sin(x)", "0", "+-"),
    ("exp_minus_power_at_oo", "exp(x) - x**10", "oo", "-"),
    ("x_over_exp_at_minus_oo", "x/exp(x)", "-oo", "+"),
    ("x_minus_sqrt_at_oo", "x - sqrt(x)", "oo", "-"),
    ("sin_inverse_two_sided", "sin(1/x)", "0", "+-"),
    ("tan_two_sided_at_half_pi", "tan(x)", "pi/2", "+-"),
    ("reciprocal_difference", "1/x - 1/sin(x)", "0", "+-"),
    ("power_base_b", "(2**x - 1)/x", "0", "+-"),
]

SCALARS = [
    "x**2*y + y*z",
    "sin(x)*cos(y)*z",
    "exp(x*y*z)",
    "log(x**2 + y**2 + 1)",
    "x*y/(1 + z**2)",
    "atan(y/x)",
    "sqrt(x**2 + y**2 + z**2)",
    "x**3 + y**3 + z**3 - 3*x*y*z",
    "exp(-x**2 - y**2)*z",
    "cos(x + 2*y - z)",
    "x*exp(y)*sin(z)",
    "(x - y)**2/(y**2 + 1)",
    "x**4*y - z**5",
    "tan(x)*y",
    "log(1 + x*y)*z**2",
    "x/y + y/z + z/x",
    "sin(x*y)*exp(z)",
    "abs(x)*y",
    "x**y",
    "x*y*exp(-z)",
    "1/(x**2 + y**2 + z**2 + 1)",
    "cos(x)**2 + sin(y)**2*z",
    "exp(x)*log(y + 2)*z",
    "x*y*z*(x + y + z)",
]

FIELDS = [
    ("x*y", "y*z", "z*x"),
    ("-y", "x", "0"),
    ("sin(y)", "cos(z)", "exp(x)"),
    ("x**2", "y**2", "z**2"),
    ("y*z", "x*z", "x*y"),
    ("exp(x)*y", "exp(y)*z", "exp(z)*x"),
    ("x/(y**2 + 1)", "log(1 + z**2)", "atan(x)"),
    ("z*sin(x)", "x*cos(y)", "y*tan(z)"),
    ("x**3*y", "-y**3*x", "z**4"),
    ("sqrt(x**2 + 1)", "y*z**2", "x*y*z"),
    ("exp(-x*y)", "sin(y*z)", "cos(z*x)"),
    ("x + y + z", "x*y*z", "x**2 - z**2"),
    ("log(x**2 + 1)*y", "z", "x*exp(z)"),
    ("y**2*z", "-x**2*z", "x*y"),
    ("1/(1 + x**2)", "1/(1 + y**2)", "1/(1 + z**2)"),
    ("x*exp(y*z)", "y*exp(z*x)", "z*exp(x*y)"),
    ("sin(x*y*z)", "0", "x"),
    ("y", "-x", "z**2"),
    ("x*y**2", "y*z**2", "z*x**2"),
    ("cos(y)*z", "sin(z)*x", "tan(x)*y"),
    ("x**2*y*z", "x*y**2*z", "x*y*z**2"),
    ("exp(x)", "exp(2*y)", "exp(3*z)"),
    ("atan(y)", "atan(z)", "atan(x)"),
    ("x - y", "y - z", "z - x"),
]

COEFFS = [
    "16*x**2 + 19*x + 11",
    "x**3 - 2*x + 5",
    "a*x**3 + 2*x",
    "(x + 1)**4",
    "(x - y)**3",
    "x**2*y + 2*x*y**2 + y**3",
    "5",
    "x",
    "(a*x + 1)*(x - a)",
    "x**5 - x",
    "(2*x - 3)**2*(x + y)",
    "sin(y)*x**2 + cos(y)*x",
    "x**6 + 3*x**3 + 1",
    "(x**2 + a)**2",
    "y*x**4 - y**2*x**2 + y**3",
    "(x + 1)*(x + 2)*(x + 3)",
    "exp(y)*x + exp(2*y)",
    "x**2/4 - x/3 + 1/2",
    "(1 - x)**5",
    "a**2*x**2 + 2*a*x + 1",
]

NUMDEN = [
    "1/x + 1",
    "1/x + x/(x + 1)",
    "(x**2 - 1)/(x - 1)",
    "x/(x**2 + 2*x + 1) + 1/(x + 1)",
    "(a*x + 1)/(x*a)",
    "1/(x*y) + 1/(y*z)",
    "x/2 + y/3",
    "(x**2 + 2*x + 1)/(x**2 - 1)",
    "1/(x - 1) - 1/(x + 1)",
    "(x + y)**2/(x**2 - y**2)",
    "3/(6*x + 9)",
    "x",
    "1/(1 + 1/x)",
    "(x**3 - y**3)/(x - y)",
    "a/(a + x) + x/(a + x)",
]

REWRITE_SINCOS = [
    "tan(x)",
    "tan(2*x)",
    "exp(tan(x))",
    "tan(x)**2 + 1",
    "x*tan(y)",
    "tan(x)/x",
    "sin(x)*tan(x)",
    "tan(x + y)",
    "1/tan(x)",
    "tan(x)*tan(y)",
    "log(tan(x) + 2)",
    "tan(x**2)",
]

REWRITE_TAN = [
    "sin(x)",
    "cos(x)",
    "sin(2*x)",
    "sin(x) + cos(x)",
    "sin(x)*cos(y)",
    "cos(x)**2",
    "exp(sin(x))",
    "x*sin(x)",
    "sin(x)/cos(x)",
    "cos(x + y)",
    "sin(x)**2 + cos(x)**2",
    "sin(x/2)",
]


# ---- vpa: (name, expression, digits), evaluated by mpmath with 40 guard digits ----
VPA = [
    ("pi_30", "pi", 30),
    ("pi_100", "pi", 100),
    ("e_50", "exp(1)", 50),
    ("sqrt2_40", "sqrt(2)", 40),
    ("sqrt3_over_2", "sqrt(3)/2", 25),
    ("log2_30", "log(2)", 30),
    ("log10_20", "log(10)", 20),
    ("sin1_35", "sin(1)", 35),
    ("cos1_35", "cos(1)", 35),
    ("tan1_20", "tan(1)", 20),
    ("atan_half", "atan(1/2)", 30),
    ("golden", "(1 + sqrt(5))/2", 40),
    ("two_thirds", "2/3", 12),
    ("minus_seven_ninths", "-7/9", 15),
    ("exp_minus_100", "exp(-100)", 20),
    ("exp_100", "exp(100)", 20),
    ("pi_power_e", "pi**exp(1)", 30),
    ("e_power_pi", "exp(pi)", 30),
    ("root_cube_2", "2**(1/3)", 30),
    ("sin_pi_over_7", "sin(pi/7)", 30),
    ("gelfond_difference", "exp(pi) - pi", 25),
    ("ramanujan", "exp(pi*sqrt(163))", 40),
    ("small_difference", "sqrt(10001) - 100", 20),
    ("abs_negative", "abs(sin(4))", 20),
    ("sign_product", "sign(cos(2))*log(3)", 20),
    ("atan_sum", "atan(2) + atan(3)", 30),
    ("nested", "exp(sin(cos(1)))", 30),
    ("big_integer_ratio", "123456789012345678901/987654321", 25),
    ("power_fraction", "(3/7)**(5/2)", 30),
    ("log_ratio", "log(3)/log(2)", 30),
]


def vpa_case(name, text, digits):
    mpmath.mp.dps = digits + 40
    value = mpmath.mpmathify(sp.N(read(text), digits + 40))
    sign = "-" if value < 0 else ""
    value = abs(value)
    exponent = int(mpmath.floor(mpmath.log10(value)))
    mantissa = value / mpmath.mpf(10) ** exponent
    scaled = int(mpmath.nint(mantissa * mpmath.mpf(10) ** (digits - 1)))
    if scaled >= 10**digits:
        scaled //= 10
        exponent += 1
    text_digits = str(scaled)
    body = text_digits[0] + ("." + text_digits[1:] if digits > 1 else "")
    return {"name": name, "f": text, "digits": digits, "expected": "%s%se%d" % (sign, body, exponent)}


# ---- z-transforms: (name, sequence f(n)); F(z) = Σ f(n) z^-n by SymPy's summation, and for a
# sequence r^n·cos(ωn) or r^n·sin(ωn) as the real or imaginary part of the geometric sum
# z/(z − r·e^(iω)) ----
ZTRANS = [
    ("one", "1"),
    ("ramp", "n"),
    ("square", "n**2"),
    ("cube", "n**3"),
    ("geometric_3", "3**n"),
    ("geometric_half", "(1/2)**n"),
    ("alternating", "(-1)**n"),
    ("ramp_geometric", "n*(1/2)**n"),
    ("exp_decay", "exp(-2*n)"),
    ("ramp_exp", "n*exp(n)"),
    ("sum_of_geometric", "2**n + 3**n"),
    ("affine", "5 - n"),
    ("square_geometric", "n**2*2**n"),
    ("scaled_geometric", "4*(-1/3)**n"),
    ("combination", "1 + n + (1/2)**n"),
    ("geometric_minus_2", "(-2)**n*n"),
]
ZTRANS_TRIG = [
    ("sin_1", "1", "sin", "1"),
    ("cos_2", "1", "cos", "2"),
    ("damped_cos", "1/2", "cos", "1"),
    ("damped_sin", "1/3", "sin", "2"),
    ("sin_half_pi", "1", "sin", "pi/2"),
    ("cos_third_pi", "1", "cos", "pi/3"),
    ("growing_cos", "2", "cos", "pi/4"),
    ("sin_third_pi_half", "1/2", "sin", "pi/3"),
]

n_index = sp.Symbol("n", integer=True, nonnegative=True)
z_real = sp.Symbol("z", positive=True)


def ztrans_case(name, text):
    f = sp.sympify(text, locals={"n": n_index})
    image = 0
    for term in sp.Add.make_args(sp.expand(f)):
        coefficient, rest = term.as_coeff_Mul()
        part = sp.summation(rest * z_real ** (-n_index), (n_index, 0, sp.oo))
        if isinstance(part, sp.Piecewise):
            part = part.args[0][0]
        part = coefficient * part
        if part.has(sp.Sum):
            raise ValueError("SymPy did not sum %s" % text)
        image += part
    image = sp.factor(sp.simplify(image))
    values = [show(f.subs(n_index, k)) for k in range(12)]
    return {"name": name, "f": text, "expected": show(image), "values": values}


def ztrans_trig_case(name, radius, kind, omega):
    r, w = sp.sympify(radius), read(omega)
    geometric = z_real / (z_real - r * sp.exp(sp.I * w))
    part = sp.re if kind == "cos" else sp.im
    image = sp.factor(sp.simplify(part(sp.expand_complex(geometric))))
    text = "(%s)**n*%s(%s*n)" % (radius, kind, omega)
    f = sp.sympify(text, locals={"n": n_index, "pi": sp.pi})
    values = [show(sp.simplify(f.subs(n_index, k))) for k in range(12)]
    return {"name": name, "f": text, "expected": show(image), "values": values}


def taylor_case(name, f, point, order):
    expr, a0 = read(f), read(point)
    result = sp.series(expr, x, a0, order).removeO()
    return {"name": name, "f": f, "point": point, "order": order, "expected": show(result)}


def limit_value(expr, point, direction):
    p = sp.oo if point == "oo" else (-sp.oo if point == "-oo" else read(point))
    if direction == "+-" and p not in (sp.oo, -sp.oo):
        right = sp.limit(expr, x, p, "+")
        left = sp.limit(expr, x, p, "-")
        if right != left:
            return "dne"
        value = right
    else:
        value = sp.limit(expr, x, p, direction)
    if isinstance(value, sp.AccumBounds):
        return "dne"
    if value == sp.oo:
        return "oo"
    if value == -sp.oo:
        return "-oo"
    if value == sp.zoo or value.has(sp.nan):
        return "dne"
    return show(sp.simplify(value))


def curl(field):
    f = [read(component) for component in field]
    return [
        show(sp.diff(f[2], y) - sp.diff(f[1], z)),
        show(sp.diff(f[0], z) - sp.diff(f[2], x)),
        show(sp.diff(f[1], x) - sp.diff(f[0], y)),
    ]


def main():
    variables = [x, y, z]
    document = {
        "sympy_version": sp.__version__,
        "mpmath_version": mpmath.__version__,
        "taylor": [taylor_case(*case) for case in TAYLOR],
        "series": [taylor_case(*case) for case in LAURENT],
        "limit": [
            {"name": name, "f": f, "point": point, "direction": direction,
             "expected": limit_value(read(f), point, direction)}
            for name, f, point, direction in LIMITS
        ],
        "gradient": [
            {"name": "gradient_%d" % k, "f": f,
             "expected": [show(sp.diff(read(f), v)) for v in variables]}
            for k, f in enumerate(SCALARS)
        ],
        "hessian": [
            {"name": "hessian_%d" % k, "f": f,
             "expected": [[show(sp.diff(read(f), u, v)) for v in variables] for u in variables]}
            for k, f in enumerate(SCALARS)
        ],
        "divergence": [
            {"name": "divergence_%d" % k, "field": list(field),
             "expected": show(sum(sp.diff(read(c), v) for c, v in zip(field, variables)))}
            for k, field in enumerate(FIELDS)
        ],
        "curl": [
            {"name": "curl_%d" % k, "field": list(field), "expected": curl(field)}
            for k, field in enumerate(FIELDS)
        ],
        "coeffs": [
            {"name": "coeffs_%d" % k, "p": p,
             "expected": [show(c) for c in reversed(sp.Poly(read(p), x).coeffs())],
             "degrees": [m[0] for m in reversed(sp.Poly(read(p), x).monoms())]}
            for k, p in enumerate(COEFFS)
        ],
        "numden": [
            {"name": "numden_%d" % k, "f": f,
             "expected": [show(part) for part in sp.fraction(sp.cancel(sp.together(read(f))))]}
            for k, f in enumerate(NUMDEN)
        ],
        "rewrite_sincos": [
            {"name": "sincos_%d" % k, "f": f, "expected": show(read(f).rewrite("sincos"))}
            for k, f in enumerate(REWRITE_SINCOS)
        ],
        "vpa": [vpa_case(*case) for case in VPA],
        "ztrans": [ztrans_case(*case) for case in ZTRANS]
        + [ztrans_trig_case(*case) for case in ZTRANS_TRIG],
        "rewrite_tan": [
            {"name": "tan_%d" % k, "f": f, "expected": show(read(f).rewrite(sp.tan))}
            for k, f in enumerate(REWRITE_TAN)
        ],
    }
    OUT.write_text(json.dumps(document, indent=1, ensure_ascii=False) + "\n")
    print("wrote", OUT)


if __name__ == "__main__":
    main()
