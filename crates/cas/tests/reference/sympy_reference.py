#!/usr/bin/env python3
"""Reference results for `tests/sympy_reference.rs`, computed by SymPy (an independent engine).

Writes `laplace_pairs.json` (forward and inverse Laplace transforms) and `odes.json` (linear
constant-coefficient initial value problems) next to this script. Every expression is written in
symlab's ASCII input form (`parse_expr`): `**` powers, lower-case `heaviside(...)` and
`dirac(...)`, `y''(t)` for derivatives. Each case also carries deterministic sample points
(parameters in safe ranges, t > 0, s real and above every pole's real part) at which the Rust
test compares symlab's result with SymPy's.

Run (from the repository root):

    python3 -m venv /tmp/sympy-venv && /tmp/sympy-venv/bin/pip install sympy
    /tmp/sympy-venv/bin/python crates/cas/tests/reference/sympy_reference.py

The output depends only on the SymPy version (recorded in both files): no randomness, no clock.
"""

import pathlib

import sympy as sp

import reference_files

OUT = pathlib.Path(__file__).resolve().parent
GENERATOR = "crates/cas/tests/reference/sympy_reference.py"

# Forward transforms read f(t) with a plain t (SymPy would turn DiracDelta(t) into 0 for a
# positive t); inverse transforms and ODE solutions use a positive t, so that SymPy drops the
# factor Heaviside(t) that only says "for t > 0" (the Rust test compares at t > 0 only).
t_plain = sp.Symbol("t")
t = sp.Symbol("t", positive=True)
s = sp.Symbol("s")
a = sp.Symbol("a", positive=True)
b = sp.Symbol("b", positive=True)
omega = sp.Symbol("omega", positive=True)
T = sp.Symbol("T", positive=True)
y = sp.Function("y")

PARAMETERS = {"a": a, "b": b, "omega": omega, "T": T}

# Sample values, one column per sample point. Parameters stay in (0.3, 3.2); a ≠ b at every
# point; omega never equals 3 or 1 (no accidental resonance in the non-resonant cases); t > 0
# lies on both sides of every delay (T and 2).
SAMPLES = {
    "a": [0.7, 1.3, 0.45, 2.2, 1.05],
    "b": [1.9, 0.6, 1.15, 3.1, 0.35],
    "omega": [1.7, 0.8, 2.3, 1.25, 2.9],
    "T": [0.9, 1.6, 0.4, 2.3, 1.1],
}
T_SAMPLES = [0.35, 1.2, 2.75, 4.1, 0.8]
# s is the abscissa (largest real part of a pole at the point's parameters) plus these offsets.
S_OFFSETS = [0.5, 1.75, 3.0, 6.5, 1.1]

ALLOWED_FUNCTIONS = (sp.exp, sp.sin, sp.cos, sp.Heaviside, sp.DiracDelta, sp.log)


def to_input(expr):
    """The input form of a real SymPy result, after removing functions symlab does not parse."""
    expr = sp.sympify(expr)
    if expr.has(sp.sinh, sp.cosh, sp.tanh):
        expr = expr.rewrite(sp.exp)
    if expr.has(sp.Piecewise, sp.LaplaceTransform, sp.InverseLaplaceTransform):
        raise ValueError("unevaluated or conditional result: %s" % expr)
    return reference_files.input_form(expr, ALLOWED_FUNCTIONS, refuse_pi=True)


def real_form(expr):
    """SymPy sometimes answers with conjugate terms (I/(s + I)**3 − I/(s − I)**3); over a common
    denominator the I cancels."""
    if expr.has(sp.I):
        expr = sp.factor(sp.cancel(sp.together(sp.expand_complex(expr) if expr.has(t) else expr)))
    return expr


def parameters_of(*exprs):
    names = sorted({symbol.name for e in exprs for symbol in sp.sympify(e).free_symbols})
    return {name: "positive" for name in names if name in PARAMETERS}


def parameter_values(names, k):
    return {name: SAMPLES[name][k] for name in names}


def abscissa(image, values):
    """The largest real part of a pole of `image` (delay factors e^{−Ts} have none)."""
    numeric = sp.together(image.subs({PARAMETERS[n]: sp.Rational(str(v)) for n, v in values.items()}))
    denominator = sp.Mul(*[f for f in sp.Mul.make_args(sp.denom(numeric)) if not f.has(sp.exp)])
    if not denominator.has(s):
        return 0.0
    # The square-free part: nroots does not converge on repeated roots.
    poles = sp.Poly(denominator, s).sqf_part().nroots(n=30, maxsteps=200)
    return max([float(sp.re(p)) for p in poles] + [0.0])


def t_points(parameters):
    return [dict(parameter_values(parameters, k), t=T_SAMPLES[k]) for k in range(len(T_SAMPLES))]


def forward(name, f):
    f = f.subs(t, t_plain)
    image = sp.laplace_transform(f, t_plain, s, noconds=True)
    image = real_form(sp.simplify(image))
    parameters = parameters_of(f, image)
    points = []
    for k, offset in enumerate(S_OFFSETS):
        values = parameter_values(parameters, k)
        points.append(dict(values, s=round(abscissa(image, values) + offset, 6)))
    return {
        "name": name,
        "direction": "forward",
        "parameters": parameters,
        "input": to_input(f),
        "sympy": to_input(image),
        "points": points,
    }


def inverse(name, image):
    f = real_form(sp.inverse_laplace_transform(image, s, t))
    parameters = parameters_of(image, f)
    return {
        "name": name,
        "direction": "inverse",
        "parameters": parameters,
        "input": to_input(image),
        "sympy": to_input(f),
        "points": t_points(parameters),
    }


def ode(name, lhs, rhs, initial):
    """`initial` lists y(0), y'(0), … up to the equation's order minus one."""
    equation = sp.Eq(lhs, rhs)
    ics = {y(t).diff(t, k).subs(t, 0) if k else y(0): v for k, v in enumerate(initial)}
    solution = sp.dsolve(equation, y(t), ics=ics)
    result = solution.rhs
    # SymPy checks its own answer; a reference that fails its own check is not a reference.
    assert sp.checkodesol(equation, solution)[0], name
    parameters = parameters_of(lhs, rhs, result, *initial)
    return {
        "name": name,
        "parameters": parameters,
        "equation": "%s = %s" % (to_input(lhs), to_input(rhs)),
        "initial": [[k, to_input(v)] for k, v in enumerate(initial)],
        "sympy": to_input(result),
        "points": t_points(parameters),
    }


def D(k):
    return y(t).diff(t, k) if k else y(t)


H = sp.Heaviside
R = sp.Rational

LAPLACE_CASES = [
    # Forward: polynomials and t^n e^{at}.
    forward("constant", sp.Integer(3)),
    forward("cubic_polynomial", t**3 - 2 * t + 5),
    forward("t_squared_decay", t**2 * sp.exp(-3 * t)),
    forward("t_cubed_growth", t**3 * sp.exp(2 * t)),
    forward("t_decay_symbolic_rate", t * sp.exp(-a * t)),
    forward("sum_of_exponentials_and_ramp", 3 * sp.exp(-t) - 2 * sp.exp(-4 * t) + t),
    # Forward: oscillations with symbolic frequencies, damped and multiplied by t.
    forward("sine_symbolic_frequency", sp.sin(omega * t)),
    forward("cosine_symbolic_frequency", sp.cos(omega * t)),
    forward("sine_and_cosine_sum", sp.sin(3 * omega * t) + 5 * sp.cos(2 * t)),
    forward("damped_sine_symbolic", sp.exp(-a * t) * sp.sin(omega * t)),
    forward("damped_cosine_symbolic", sp.exp(-a * t) * sp.cos(omega * t)),
    forward("growing_cosine", sp.exp(2 * t) * sp.cos(3 * t)),
    forward("t_sine_symbolic", t * sp.sin(omega * t)),
    forward("t_cosine", t * sp.cos(2 * t)),
    forward("t_squared_sine", t**2 * sp.sin(t)),
    forward("t_damped_cosine_symbolic", t * sp.exp(-a * t) * sp.cos(omega * t)),
    forward("lab_sheet_1_5", sp.cos(3 * omega * t) + t**3 * sp.exp(-a * t)),
    forward("sine_squared", sp.sin(t) ** 2),
    # Forward: delays and impulses.
    forward("step_delayed_symbolic", H(t - T)),
    forward("ramp_delayed_symbolic", H(t - T) * (t - T)),
    forward("step_times_t_squared", H(t - T) * t**2),
    forward("step_times_decay", H(t - T) * sp.exp(-a * t)),
    forward("step_times_sine", H(t - 2) * sp.sin(t)),
    forward("step_times_shifted_sine_symbolic", H(t - T) * sp.sin(omega * (t - T))),
    forward("dirac_at_zero", sp.DiracDelta(t_plain)),  # DiracDelta(t) would be 0 for t > 0
    forward("dirac_delayed_symbolic", 4 * sp.DiracDelta(t - T)),
    # Inverse: distinct real poles.
    inverse("two_real_poles", 1 / (s * (s + 1))),
    inverse("three_real_poles", (2 * s + 3) / ((s + 1) * (s + 2) * (s + 3))),
    inverse("expanded_cubic_denominator", (3 * s + 1) / (s**3 + 6 * s**2 + 11 * s + 6)),
    inverse("symmetric_real_poles", 1 / (s**2 - 4)),
    inverse("symbolic_real_poles", 1 / ((s + a) * (s + b))),
    inverse("pole_at_zero_and_symbolic", 1 / (s * (s + a))),
    # Inverse: repeated poles.
    inverse("triple_pole", 1 / (s + 1) ** 3),
    inverse("two_double_poles", (s + 2) / (s**2 * (s + 1) ** 2)),
    inverse("double_pole_symbolic", 1 / (s - a) ** 2),
    inverse("double_pole_at_zero_and_symbolic", 1 / (s**2 * (s + a))),
    inverse("double_complex_pair", 1 / (s**2 + 1) ** 2),
    # Inverse: complex pairs with symbolic parameters, and mixed denominators.
    inverse("sine_image_symbolic", 1 / (s**2 + omega**2)),
    inverse("cosine_image_symbolic", s / (s**2 + omega**2)),
    inverse("damped_sine_image_symbolic", 1 / ((s + a) ** 2 + omega**2)),
    inverse("damped_cosine_image_symbolic", (s + a) / ((s + a) ** 2 + omega**2)),
    inverse("lab_sheet_1_6", omega / ((s + a) ** 2 + omega**4) + 7 / s),
    inverse("complex_pair_numeric", 1 / (s**2 + 2 * s + 5)),
    inverse("pole_at_zero_and_unit_pair", 1 / (s * (s**2 + 1))),
    inverse("real_pole_and_pair", (s**2 + 2) / ((s + 1) * (s**2 + 4))),
    inverse("real_pole_and_pair_symbolic", 1 / ((s + a) * (s**2 + omega**2))),
    inverse("quartic_real_and_imaginary", 1 / (s**4 - 1)),
    # Inverse: denominators of degree >= 3 with symbolic coefficients, given multiplied out, so
    # that they must be factored over Q(parameters) first.
    inverse("expanded_cubic_two_symbolic_poles", 1 / sp.expand(s * (s + a) * (s + b))),
    inverse("expanded_real_pole_and_symbolic_pair", (s + 1) / sp.expand((s + a) * (s**2 + omega**2))),
    inverse("expanded_three_symbolic_poles", (s + 2) / sp.expand((s + a) * (s + b) * (s + 2 * a))),
    inverse("expanded_double_symbolic_pole", 1 / sp.expand((s + a) ** 2 * (s + b))),
    inverse("expanded_real_pole_and_damped_pair", s / sp.expand((s + b) * (s**2 + 2 * a * s + a**2 + omega**2))),
    inverse("expanded_parameter_root_needs_search", 1 / sp.expand((s + 2 * a) * (s**2 + s + a**2 + 1))),
    inverse("expanded_quintic_symbolic", (2 * s + 3) / sp.expand(s**2 * (s + a) * (s**2 + omega**2))),
    # Inverse: delays.
    inverse("delayed_step", sp.exp(-T * s) / s),
    inverse("delayed_double_pole", sp.exp(-2 * s) / (s + 1) ** 2),
    inverse("delayed_sine_symbolic", sp.exp(-T * s) * omega / (s**2 + omega**2)),
    inverse("delay_plus_undelayed", (1 - sp.exp(-T * s)) / (s * (s + 1))),
]

ODE_CASES = [
    # First order.
    ode("first_order_decay", D(1) + 2 * D(0), 0, [3]),
    ode("first_order_ramp_forcing", D(1) - 3 * D(0), t, [1]),
    ode("first_order_resonance_symbolic", D(1) + a * D(0), sp.exp(-a * t), [0]),
    ode("first_order_sine_symbolic", D(1) + D(0), sp.sin(omega * t), [1]),
    # Second order: distinct real, repeated, complex roots.
    ode("distinct_real_homogeneous", D(2) + 3 * D(1) + 2 * D(0), 0, [1, 0]),
    ode("distinct_real_quadratic_forcing", D(2) + 3 * D(1) + 2 * D(0), t**2, [0, 1]),
    ode("real_root_resonance", D(2) - D(0), sp.exp(t), [1, 0]),
    ode("zero_root_resonance", D(2) + D(1), 1, [0, 0]),
    ode("repeated_root_double_resonance", D(2) - 2 * D(1) + D(0), sp.exp(t), [1, 1]),
    ode("repeated_root_symbolic", D(2) + 2 * a * D(1) + a**2 * D(0), 0, [1, 0]),
    ode("repeated_root_t_exp_forcing", D(2) + 4 * D(1) + 4 * D(0), t * sp.exp(-2 * t), [0, 0]),
    ode("complex_roots_homogeneous", D(2) + 2 * D(1) + 5 * D(0), 0, [1, 0]),
    ode("complex_roots_symbolic_damping", D(2) + 2 * a * D(1) + (a**2 + omega**2) * D(0), 0, [1, 1]),
    ode("undamped_symbolic", D(2) + omega**2 * D(0), 0, [1, 0]),
    ode("resonance_sine", D(2) + 4 * D(0), sp.sin(2 * t), [0, 0]),
    ode("resonance_symbolic_frequency", D(2) + omega**2 * D(0), sp.cos(omega * t), [0, 0]),
    ode("nonresonant_symbolic_frequency", D(2) + 9 * D(0), 3 * sp.cos(omega * t), [1, 0]),
    ode("t_exp_forcing_on_unit_pair", D(2) + D(0), t * sp.exp(t), [0, 0]),
    ode("damped_sine_forcing", D(2) + 2 * D(1) + 2 * D(0), sp.exp(-t) * sp.sin(t), [0, 1]),
    ode("symbolic_forcing_and_initial_values", D(2) + omega**2 * D(0), b * sp.sin(a * t), [b, a]),
    ode("half_mass_spring_constant_forcing", R(1, 2) * D(2) + 3 * D(1) + 4 * D(0), 5, [1, -1]),
    # Third order.
    ode("third_order_distinct_real", D(3) - 6 * D(2) + 11 * D(1) - 6 * D(0), sp.exp(4 * t), [0, 0, 0]),
    ode("third_order_zero_root_resonance", D(3) - D(1), t, [1, 0, 0]),
    ode("triple_root_triple_resonance", D(3) + 3 * D(2) + 3 * D(1) + D(0), sp.exp(-t), [0, 1, 0]),
    ode("third_order_real_and_pair", D(3) + D(2) + 4 * D(1) + 4 * D(0), sp.exp(-t), [1, 0, 0]),
    ode("third_order_resonance_on_pair", D(3) + D(1), sp.sin(t), [0, 0, 1]),
    # Fourth order.
    ode("fourth_order_real_and_imaginary", D(4) - D(0), 0, [1, 0, 0, 0]),
    ode("fourth_order_repeated_pair", D(4) + 2 * D(2) + D(0), sp.cos(2 * t), [0, 0, 0, 0]),
    ode("fourth_order_resonance", D(4) + 5 * D(2) + 4 * D(0), sp.cos(t), [1, 0, 0, 0]),
]


reference_files.write_cases(
    OUT / "laplace_pairs.json",
    GENERATOR,
    "Laplace pairs: 'forward' maps the time function 'input' of t to 'sympy' of s, 'inverse' "
    "maps the image 'input' of s to 'sympy' of t (compared at t > 0 only). Parameters are "
    "positive symbols.",
    LAPLACE_CASES,
)
reference_files.write_cases(
    OUT / "odes.json",
    GENERATOR,
    "Initial value problems: 'equation' for y(t) with 'initial' = [[k, y^(k)(0)], ...]; "
    "'sympy' is SymPy's solution (checked by checkodesol). Parameters are positive symbols.",
    ODE_CASES,
)
print("%d Laplace pairs, %d ODEs, SymPy %s" % (len(LAPLACE_CASES), len(ODE_CASES), sp.__version__))
