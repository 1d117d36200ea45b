#!/usr/bin/env python3
"""Random problems with reference values for `tests/differential.rs`.

Draws seeded random problems of each class and writes one JSON file per class next to this
script. Every expression is written in symlab's ASCII input form (`parse_expr`: `^` powers,
lower-case `heaviside(...)`, `dirac(...)`, `y''(t)` for derivatives). Reference values are
numbers at sample points, computed independently of any symbolic answer:

- laplace: F(s) from the closed-form table evaluated in mpmath, checked against numeric
  quadrature of the integral from 0 to infinity of e^(-st) f(t).
- ilaplace: f(t) as the sum of the residues of F(s) e^(st) (poles from SymPy, Taylor
  coefficients in mpmath), checked against mpmath's Talbot inversion.
- dsolve: y(t) as the inverse transform of Y(s) = (G(s) + initial terms)/p(s), by the same two
  numeric routes as ilaplace.
- integrate: the integrand at sample points and the definite integral over an interval by
  mpmath quadrature; non-elementary integrands are marked as ones that must be declined.
- linsolve: the kind of solution set (ranks from SymPy), and for a unique solution its values
  at sample parameter values by mpmath's LU solver.
- eig: the eigenvalues with multiplicities (roots of SymPy's exact characteristic polynomial,
  to 30 digits) and the geometric multiplicities of the rational ones.
- expm: e^(At) at two times by mpmath's Padé approximant, checked by its Taylor series.
- limit: SymPy's limit (two-sided as the agreement of both one-sided ones, or at ±∞),
  checked where it is finite by mpmath at 10^-30 from the point (or at ±10^30).
- taylor: the Taylor polynomial's values at order + 1 points, from mpmath's numeric
  derivatives checked against SymPy's exact ones.
- fourier: F(w) at sample frequencies by Gauss-Legendre quadrature (two rules that must agree).
- ifourier: f(x) of known pairs, the transform from SymPy, checked by quadrature.
- ode_classes: y(t) by scipy's DOP853 Runge-Kutta integrator, checked by LSODA.
- polynomial_system: the real solutions from SymPy's solve, checked by substitution.

Each class has its own generator function and its own seed, so adding a class leaves the data
of the others unchanged. Run from the repository root (about three minutes of CPU):

    python3 -m venv venv
    venv/bin/pip install sympy==1.14.0 mpmath==1.3.0 numpy==2.4.6 scipy==1.17.1
    venv/bin/python crates/cas/tests/differential/generate.py

The output depends only on the seeds and the SymPy and mpmath versions (recorded in every
file; the ode_classes file also records scipy's and numpy's): no clock, no unseeded randomness.
"""

import json
import math
import pathlib
import random
import sys

import mpmath as mp
import numpy
import scipy
import sympy as sp
from scipy.integrate import solve_ivp

OUT = pathlib.Path(__file__).resolve().parent
# The printer of symlab's input syntax, shared with the reference scripts.
sys.path.insert(0, str(OUT.parent / "reference"))
import reference_files  # noqa: E402

mp.mp.dps = 30

t = sp.Symbol("t")
s = sp.Symbol("s")
x = sp.Symbol("x")
k_param = sp.Symbol("k")
R = sp.Rational

# The cases per class: at least 300 each.
CASES_PER_CLASS = 320


def to_input(expr):
    text = reference_files.InputFormPrinter().doprint(sp.sympify(expr))
    return text.replace("**", "^")


def number(value):
    """A real mpmath value as a JSON number (f64 is plenty for the test's tolerances)."""
    value = mp.mpf(value) if not isinstance(value, mp.mpc) else value
    if isinstance(value, mp.mpc):
        if abs(value.imag) > mp.mpf(10) ** -20 * max(1, abs(value.real)):
            raise ValueError("complex reference value %s" % value)
        value = value.real
    return float(value)


def relative_difference(a, b):
    return abs(a - b) / max(1, abs(b))


def small_rational(rng, allow_zero=False):
    while True:
        value = R(rng.randint(-6, 6), rng.choice([1, 1, 1, 2, 3]))
        if allow_zero or value != 0:
            return value


# ---------------------------------------------------------------------------------------------
# Inverse transforms of rational functions, shared by ilaplace and dsolve.


def poles_of(denominator):
    """The poles of a rational function's denominator: {root (mpc): multiplicity}."""
    found = sp.roots(sp.Poly(denominator, s))
    if sum(found.values()) != sp.degree(denominator, s):
        raise ValueError("roots not found for %s" % denominator)
    return [(mp.mpc(sp.N(sp.re(r), 40), sp.N(sp.im(r), 40)), m) for r, m in found.items()]


def inverse_by_residues(numerator, denominator, times):
    """f(t) = Σ Res[N/D · e^{st}] at the poles, each from the Taylor coefficients of
    G = (s − p)^m N/D at p."""
    poles = poles_of(denominator)
    lead = mp.mpf(sp.Poly(denominator, s).LC())
    n_coefficients = [mp.mpf(c) for c in sp.Poly(numerator, s).all_coeffs()]

    def numerator_at(z):
        return mp.polyval(n_coefficients, z)

    values = []
    for time_value in times:
        total = mp.mpc(0)
        for index, (p, m) in enumerate(poles):
            others = [(q, mq) for j, (q, mq) in enumerate(poles) if j != index]

            def g(z, others=others):
                value = numerator_at(z) / lead
                for q, mq in others:
                    value /= (z - q) ** mq
                return value

            coefficients = mp.taylor(g, p, m - 1)
            for j in range(m):
                power = m - 1 - j
                total += coefficients[j] * time_value**power / mp.factorial(power) * mp.exp(p * time_value)
        values.append(total)
    return values


def inverse_by_talbot(image, times, shift):
    """Talbot's method on F(s + shift), times e^{shift·t}: the shift moves every pole into the
    left half-plane, where the method's contour assumes them."""
    function = sp.lambdify(s, image, "mpmath")
    return [
        mp.exp(shift * time_value) * mp.invertlaplace(lambda z: function(z + shift), time_value, method="talbot")
        for time_value in times
    ]


def inverse_values(image, times, delay=0):
    """f(t) for the rational image (times e^{−delay·s}), by residues, checked by Talbot."""
    numerator, denominator = sp.fraction(sp.cancel(sp.together(image)))
    shifted = [time_value - delay for time_value in times]
    positive = [shift for shift in shifted if shift > 0]
    by_residues = inverse_by_residues(numerator, denominator, positive)
    shift = max([p.real for p, _ in poles_of(denominator)] + [0]) + 1
    # One point per case is checked (at lower precision: Talbot's method dominates the time).
    with mp.workdps(20):
        by_talbot = inverse_by_talbot(numerator / denominator, positive[-1:], shift)
    for residue_value, talbot_value in zip(by_residues[-1:], by_talbot):
        if relative_difference(residue_value, talbot_value) > 1e-12:
            raise AssertionError("residues %s and Talbot %s disagree for %s" % (residue_value, talbot_value, image))
    values = iter(by_residues)
    return [number(next(values)) if shift > 0 else 0.0 for shift in shifted]


# ---------------------------------------------------------------------------------------------
# laplace


def random_exp_trig_term(rng, variable, shift=0):
    """c·uⁿ·e^{a·u}·(cos|sin|1)(b·u) with u = variable − shift, as (sympy expr, parameters)."""
    c = small_rational(rng)
    n = rng.choice([0, 0, 0, 1, 1, 2, 3])
    a = rng.choice([0, 0, -1, -2, -3, 1, 2, R(-1, 2)])
    kind = rng.choice(["none", "cos", "sin", "cos", "sin"])
    b = rng.randint(1, 4)
    u = variable - shift
    expr = c * u**n * sp.exp(a * u)
    if kind == "cos":
        expr *= sp.cos(b * u)
    elif kind == "sin":
        expr *= sp.sin(b * u)
    return expr, (c, n, a, kind, b)


def transform_of_term(parameters, s_value, shift=0):
    """L{c·(t+shift)ⁿ e^{a(t+shift)} cos/sin(b(t+shift))}(s): the table, with the binomial
    expansion for the shift."""
    c, n, a, kind, b = parameters
    z = mp.mpc(a, b if kind != "none" else 0)
    total = mp.mpc(0)
    for j in range(n + 1):
        total += mp.binomial(n, j) * mp.mpf(shift) ** (n - j) * mp.factorial(j) / (s_value - z) ** (j + 1)
    total *= mp.exp(z * shift)
    if kind == "sin":
        value = total.imag
    else:
        value = total.real
    return mp.mpf(c) * value


def term_value(parameters, u):
    c, n, a, kind, b = parameters
    value = mp.mpf(c) * u**n * mp.exp(mp.mpf(a) * u)
    if kind == "cos":
        value *= mp.cos(b * u)
    elif kind == "sin":
        value *= mp.sin(b * u)
    return value


def laplace_case(rng, index):
    pieces = []  # (kind, parameters, T, shifted)
    expr = 0
    for _ in range(rng.randint(1, 3)):
        term, parameters = random_exp_trig_term(rng, t)
        pieces.append(("plain", parameters, 0, False))
        expr += term
    extra = rng.random()
    if extra < 0.35:
        delay = rng.choice([1, 2, R(1, 2), R(3, 2), 3])
        shifted = rng.random() < 0.6
        term, parameters = random_exp_trig_term(rng, t, delay if shifted else 0)
        pieces.append(("step", parameters, delay, shifted))
        expr += sp.Heaviside(t - delay) * term
    elif extra < 0.55:
        delay = rng.choice([1, 2, R(1, 2), R(5, 2)])
        c = small_rational(rng)
        pieces.append(("impulse", c, delay, False))
        expr += c * sp.DiracDelta(t - delay)
    abscissa = max([float(p[1][2]) for p in pieces if p[0] != "impulse"] + [0])
    s_values = [mp.mpf(abscissa) + offset for offset in (mp.mpf("1.25"), mp.mpf("2.5"), mp.mpf("4.75"))]

    def image(s_value):
        total = mp.mpf(0)
        for kind, parameters, delay, shifted in pieces:
            if kind == "plain":
                total += transform_of_term(parameters, s_value)
            elif kind == "step":
                # L{H(t − T) g(t)} = e^{−sT} L{g(t + T)}; a shifted g is g(t) = h(t − T).
                inner = transform_of_term(parameters, s_value, 0 if shifted else delay)
                total += mp.exp(-s_value * delay) * inner
            else:
                total += mp.mpf(parameters) * mp.exp(-s_value * delay)
        return total

    def time_function(u):
        total = mp.mpf(0)
        for kind, parameters, delay, shifted in pieces:
            if kind == "plain":
                total += term_value(parameters, u)
            elif kind == "step" and u > delay:
                total += term_value(parameters, u - delay if shifted else u)
        return total

    delays = sorted({float(p[2]) for p in pieces if p[0] == "step"})
    values = []
    for s_value in s_values:
        values.append([number(s_value), number(image(s_value))])
    # Quadrature checks the table at one point per case (at lower precision, for time).
    with mp.workdps(20):
        s_value = s_values[1]
        quadrature = mp.quad(lambda u: mp.exp(-s_value * u) * time_function(u), [0] + delays + [mp.inf])
        quadrature += sum(mp.mpf(p[1]) * mp.exp(-s_value * p[2]) for p in pieces if p[0] == "impulse")
    if relative_difference(image(s_value), quadrature) > 1e-10:
        raise AssertionError("table %s and quadrature %s disagree for %s" % (image(s_value), quadrature, expr))
    return {"name": "laplace-%03d" % index, "input": to_input(expr), "points": values}


# ---------------------------------------------------------------------------------------------
# ilaplace


def random_pole_factors(rng, max_degree):
    """Factors (s − r)^m and ((s − α)² + β²)^m of a denominator, total degree ≤ max_degree."""
    factors = []
    degree = 0
    used = set()
    for _ in range(rng.randint(1, 3)):
        if rng.random() < 0.5:
            r = rng.choice([0, -1, -2, -3, -4, 1, 2, R(-1, 2), R(1, 2), R(-3, 2)])
            base = s - r
            base_degree = 1
        else:
            alpha = rng.choice([0, -1, -2, -3, 1, R(-1, 2)])
            beta = rng.choice([1, 2, 3, R(1, 2)]) if alpha != R(-1, 2) else rng.choice([1, sp.sqrt(3) / 2])
            base = sp.expand((s - alpha) ** 2 + beta**2)
            base_degree = 2
        if base in used:
            continue
        m = rng.choice([1, 1, 2, 2, 3])
        while m > 1 and degree + base_degree * m > max_degree:
            m -= 1
        if degree + base_degree * m > max_degree:
            continue
        used.add(base)
        factors.append((base, m))
        degree += base_degree * m
    return factors


def random_proper_rational(rng, max_degree):
    factors = random_pole_factors(rng, max_degree)
    denominator = sp.Mul(*[base**m for base, m in factors])
    degree = sp.degree(denominator, s)
    numerator = 0
    while numerator == 0:
        numerator = sum(rng.randint(-5, 5) * s**j for j in range(rng.randint(0, degree - 1) + 1))
    scale = rng.choice([1, 1, 1, 2, 3])
    return numerator, denominator, scale


def ilaplace_case(rng, index):
    numerator, denominator, scale = random_proper_rational(rng, 7)
    form = rng.random()
    if form < 0.5:
        image = numerator / (scale * denominator)
        text = "(%s)/(%s)" % (to_input(numerator), to_input(scale * denominator)) if scale != 1 else "(%s)/(%s)" % (to_input(numerator), to_input(denominator))
    elif form < 0.8:
        image = numerator / sp.expand(scale * denominator)
        text = "(%s)/(%s)" % (to_input(numerator), to_input(sp.expand(scale * denominator)))
    else:
        second_numerator, second_denominator, _ = random_proper_rational(rng, 3)
        image = numerator / denominator + second_numerator / second_denominator
        text = "(%s)/(%s) + (%s)/(%s)" % (
            to_input(numerator),
            to_input(denominator),
            to_input(second_numerator),
            to_input(second_denominator),
        )
    delay = 0
    if rng.random() < 0.1:
        delay = rng.choice([1, 2, R(1, 2)])
        text = "exp(-%s*s)*(%s)" % (to_input(delay), text)
    times = [mp.mpf("0.35"), mp.mpf("1.3"), mp.mpf("2.65")]
    values = inverse_values(image, times, delay)
    return {
        "name": "ilaplace-%03d" % index,
        "input": text,
        "points": [[number(time_value), value] for time_value, value in zip(times, values)],
    }


# ---------------------------------------------------------------------------------------------
# dsolve


def y_derivative(order):
    return "y%s(t)" % ("'" * order)


def dsolve_case(rng, index):
    order = rng.choice([1, 2, 2, 3, 3, 4])
    roots = []  # complex exponents of the homogeneous solutions, with multiplicity
    factors = []
    degree = 0
    while degree < order:
        if order - degree >= 2 and rng.random() < 0.45:
            alpha = rng.choice([0, -1, -2, 1, R(-1, 2)])
            beta = rng.choice([1, 2, 3])
            factors.append(sp.expand((s - alpha) ** 2 + beta**2))
            roots.append((alpha, beta))
            degree += 2
        else:
            r = rng.choice([0, -1, -2, -3, 1, 2, R(-1, 2)])
            factors.append(s - r)
            roots.append((r, 0))
            degree += 1
    lead = rng.choice([1, 1, 1, 2, 3])
    polynomial = sp.Poly(sp.expand(lead * sp.Mul(*factors)), s)
    coefficients = list(reversed(polynomial.all_coeffs()))  # a_0 … a_order
    lhs = " + ".join(
        y_derivative(k)
        if coefficient == 1
        else "%s*%s" % (to_input(coefficient) if coefficient > 0 else "(%s)" % to_input(coefficient), y_derivative(k))
        for k, coefficient in reversed(list(enumerate(coefficients)))
        if coefficient != 0
    )
    forcing = 0
    forcing_image = 0
    for _ in range(rng.choice([0, 1, 1, 2])):
        c = small_rational(rng)
        n = rng.choice([0, 0, 1])
        if rng.random() < 0.4:
            a, b = rng.choice(roots)  # resonance
        else:
            a = rng.choice([0, -1, 1, -2, R(1, 2)])
            b = rng.choice([0, 0, 1, 2, 4])
        kind = "cos" if b == 0 else rng.choice(["cos", "sin"])
        z_plus = s - a - sp.I * b
        z_minus = s - a + sp.I * b
        if kind == "cos":
            term = c * t**n * sp.exp(a * t) * (sp.cos(b * t) if b != 0 else 1)
            image = c * sp.factorial(n) * (1 / z_plus ** (n + 1) + 1 / z_minus ** (n + 1)) / 2
        else:
            term = c * t**n * sp.exp(a * t) * sp.sin(b * t)
            image = c * sp.factorial(n) * (1 / z_plus ** (n + 1) - 1 / z_minus ** (n + 1)) / (2 * sp.I)
        forcing += term
        forcing_image += sp.cancel(sp.expand(sp.together(image)))
    initial = [rng.randint(-3, 3) for _ in range(order)]
    # L{Σ a_k y^(k)} = p(s) Y − Σ_k a_k Σ_{j<k} s^{k−1−j} y^(j)(0).
    initial_terms = sum(
        coefficients[k] * sum(s ** (k - 1 - j) * initial[j] for j in range(k)) for k in range(order + 1)
    )
    image = sp.cancel(sp.together((forcing_image + initial_terms) / polynomial.as_expr()))
    times = [mp.mpf("0.4"), mp.mpf("1.3"), mp.mpf("2.2")]
    if image == 0:
        values = [0.0 for _ in times]
    else:
        values = inverse_values(image, times)
    return {
        "name": "dsolve-%03d" % index,
        "equation": "%s = %s" % (lhs, to_input(forcing)),
        "initial": [[j, str(v)] for j, v in enumerate(initial)],
        "points": [[number(time_value), value] for time_value, value in zip(times, values)],
    }


# ---------------------------------------------------------------------------------------------
# integrate


def random_exp_trig_integrand(rng):
    expr = 0
    for _ in range(rng.randint(1, 3)):
        c = small_rational(rng)
        n = rng.choice([0, 0, 1, 1, 2, 3])
        a = rng.choice([0, 0, 1, -1, 2, R(1, 2), -3])
        term = c * x**n * sp.exp(a * x)
        for _ in range(rng.choice([0, 1, 1, 2])):
            b = rng.randint(1, 3)
            term *= rng.choice([sp.sin, sp.cos])(b * x)
        expr += term
    return expr, []


def random_rational_integrand(rng):
    factors = []
    poles = []
    for _ in range(rng.randint(1, 3)):
        if rng.random() < 0.55:
            r = rng.choice([0, -1, -2, 1, 2, 3, R(1, 2)])
            base = x - r
            poles.append(r)
        else:
            alpha = rng.choice([0, -1, 1, 2])
            beta = rng.choice([1, 2, 3])
            base = sp.expand((x - alpha) ** 2 + beta**2)
        if any(base == f for f, _ in factors):
            continue
        factors.append((base, rng.choice([1, 1, 2])))
    denominator = sp.Mul(*[b**m for b, m in factors])
    degree = sp.degree(denominator, x) + rng.choice([-1, -1, 0, 1])
    numerator = 0
    while numerator == 0:
        numerator = sum(rng.randint(-4, 4) * x**j for j in range(max(degree, 0) + 1))
    if rng.random() < 0.5:
        denominator = sp.expand(denominator)
    return sp.Mul(numerator, sp.Pow(denominator, -1), evaluate=False), poles


def random_other_elementary_integrand(rng):
    """Elementary integrals outside the two supported classes; symlab may decline them."""
    a = rng.randint(1, 3)
    c = small_rational(rng)
    choices = [
        (c * sp.log(a * x), []),
        (c * x * sp.log(x), []),
        (c * x**2 * sp.log(a * x), []),
        (c * sp.sqrt(x), []),
        (c / sp.sqrt(x + a), []),
        (c * sp.tan(x), [-3 * sp.pi / 2, -sp.pi / 2, sp.pi / 2, 3 * sp.pi / 2]),
        (c / (x**3 + a), [-sp.root(a, 3)]),
        (c * sp.exp(x) / (1 + sp.exp(x)), []),
        (c * sp.atan(x), []),
        (c * x * sp.exp(a * x**2), []),
    ]
    return rng.choice(choices)


def random_nonelementary_integrand(rng):
    """Integrands without an elementary antiderivative (Liouville): erf, Ei, li, Si, Fresnel."""
    a = rng.choice([1, 2, 3, -1, -2, R(1, 2)])
    b = rng.choice([1, 2, 3])
    c = small_rational(rng)
    choice = rng.choice(
        [
            sp.exp(a * x**2),
            x**2 * sp.exp(a * x**2),
            sp.sin(b * x) / x,
            sp.cos(b * x) / x,
            sp.exp(a * x) / (x + b),
            1 / sp.log(b * x),
            sp.sin(b * x**2),
            sp.cos(b * x**2),
            sp.exp(x) * sp.log(x),
            sp.exp(-(x**2)) + x,
        ]
    )
    poles = [-b] if choice.has(x + b) else ([R(1, b)] if choice.has(1 / sp.log(b * x)) else [])
    return c * choice, poles


def integration_interval(rng, poles, positive_domain, function):
    """[x1, x2] avoiding the real poles (and x ≤ 0 where the integrand needs x > 0), on which
    the integrand is real and moderate at 21 evenly spaced points."""
    candidates = [(R(1, 4), R(3, 4)), (R(1, 3), R(2, 3)), (R(13, 10), R(17, 10)), (R(21, 10), R(27, 10)),
                  (R(-3, 4), R(-1, 4)), (R(-17, 10), R(-13, 10)), (R(31, 10), R(37, 10)), (R(-27, 10), R(-23, 10))]
    rng.shuffle(candidates)
    for low, high in candidates:
        if positive_domain and low <= 0:
            continue
        if not all(not (low - R(1, 10) <= float(p) <= high + R(1, 10)) for p in poles):
            continue
        try:
            samples = [function(mp.mpf(low + (high - low) * R(j, 20))) for j in range(21)]
        except (ValueError, ZeroDivisionError):
            continue
        if all(not isinstance(v, mp.mpc) and abs(v) < 1000 for v in samples):
            return low, high
    raise ValueError("no interval avoids %s" % poles)


def integrate_case(rng, index):
    draw = rng.random()
    if draw < 0.4:
        integrand, poles = random_exp_trig_integrand(rng)
        kind = "elementary"
    elif draw < 0.72:
        integrand, poles = random_rational_integrand(rng)
        kind = "elementary"
    elif draw < 0.82:
        integrand, poles = random_other_elementary_integrand(rng)
        kind = "elementary"
    else:
        integrand, poles = random_nonelementary_integrand(rng)
        kind = "nonelementary"
    positive_domain = integrand.has(sp.log) or integrand.has(sp.sqrt(x))
    function = sp.lambdify(x, integrand, "mpmath")
    low, high = integration_interval(rng, poles, positive_domain, function)
    sample_points = [low + (high - low) * R(j, 4) for j in (1, 2, 3)]
    definite = mp.quad(function, [mp.mpf(low), mp.mpf(high)])
    # A second quadrature rule checks the first.
    second = mp.quad(function, [mp.mpf(low), mp.mpf(high)], method="gauss-legendre")
    if relative_difference(definite, second) > 1e-12:
        raise AssertionError("quadratures disagree for %s" % integrand)
    return {
        "name": "integrate-%03d" % index,
        "integrand": to_input(integrand),
        "kind": kind,
        "interval": [str(low), str(high)],
        "definite": number(definite),
        "points": [[number(mp.mpf(p)), number(function(mp.mpf(p)))] for p in sample_points],
    }


# ---------------------------------------------------------------------------------------------
# linsolve


def random_integer_matrix(rng, rows, cols, symbolic):
    def entry():
        value = rng.randint(-4, 4)
        if symbolic and rng.random() < 0.3:
            value += rng.choice([1, -1, 2]) * k_param
        return value

    return sp.Matrix(rows, cols, lambda i, j: entry())


def linsolve_case(rng, index):
    kind = rng.choice(["unique", "unique", "infinite", "none"])
    symbolic = rng.random() < 0.4
    while True:
        n = rng.randint(2, 4)
        if kind == "unique":
            m = n + rng.choice([0, 0, 0, 1])
            a = random_integer_matrix(rng, m, n, symbolic)
            rank = n
        else:
            m = rng.randint(2, 4)
            rank = rng.randint(1, min(m, n) - (1 if m <= n else 0))
            if rank >= n:
                continue
            a = random_integer_matrix(rng, m, rank, symbolic) * random_integer_matrix(rng, rank, n, False)
        x0 = sp.Matrix(n, 1, lambda i, j: rng.randint(-3, 3) + (k_param if symbolic and rng.random() < 0.3 else 0))
        b = a * x0
        if kind == "none":
            b = b + sp.Matrix(m, 1, lambda i, j: rng.randint(-2, 2))
        a = a.applyfunc(sp.expand)
        b = b.applyfunc(sp.expand)
        # Generic ranks: at a random rational k, the rank is the generic one with probability 1
        # (it can only drop at finitely many k); a second point confirms.
        ranks = set()
        for k_value in (R(37, 11), R(-53, 17)):
            ranks.add((a.subs(k_param, k_value).rank(), a.row_join(b).subs(k_param, k_value).rank()))
        if len(ranks) != 1:
            continue
        rank_a, rank_augmented = ranks.pop()
        expected = "none" if rank_augmented > rank_a else ("unique" if rank_a == n else "infinite")
        if expected != kind or (kind == "unique" and m > n and rank_a != n):
            continue
        break
    points = []
    if symbolic and (a.has(k_param) or b.has(k_param)):
        k_values = [R(3, 7), R(-5, 3), R(11, 4)]
    else:
        k_values = [None]
    for k_value in k_values:
        a_value = a.subs(k_param, k_value) if k_value is not None else a
        b_value = b.subs(k_param, k_value) if k_value is not None else b
        point = {"k": float(k_value)} if k_value is not None else {}
        if kind == "unique":
            if a_value.rank() != n:
                raise AssertionError("sample point on a singular value of k")
            square = (a_value.T * a_value) if m > n else a_value
            rhs = (a_value.T * b_value) if m > n else b_value
            solution = mp.lu_solve(mp.matrix(square.tolist()), mp.matrix(rhs.tolist()))
            point["x"] = [number(v) for v in solution]
        points.append(point)
    return {
        "name": "linsolve-%03d" % index,
        "a": [[to_input(e) for e in a.row(i)] for i in range(a.rows)],
        "b": [to_input(e) for e in b],
        "kind": kind,
        "rank_a": int(rank_a),
        "rank_augmented": int(rank_augmented),
        "points": points,
    }


# ---------------------------------------------------------------------------------------------
# eig


def random_unimodular(rng, n):
    p = sp.eye(n)
    for _ in range(rng.randint(1, 3) * n):
        i, j = rng.sample(range(n), 2)
        p = p * sp.Matrix(n, n, lambda r, c: 1 if r == c else (rng.choice([1, -1, 2]) if (r, c) == (i, j) else 0))
    return p


def random_eigen_matrix(rng):
    """An integer matrix P·J·P⁻¹ (P unimodular, J of 1×1 blocks, companion blocks of
    quadratics and 2×2 Jordan blocks), or now and then a plain random integer matrix."""
    while True:
        n = rng.choice([2, 2, 3, 3, 4])
        if rng.random() < 0.15:
            a = sp.Matrix(n, n, lambda i, j: rng.randint(-3, 3))
        else:
            blocks = []
            size = 0
            while size < n:
                draw = rng.random()
                if n - size >= 2 and draw < 0.45:
                    p, q = rng.randint(-4, 4), rng.randint(-4, 6)
                    blocks.append(sp.Matrix([[0, -q], [1, -p]]))
                    size += 2
                elif n - size >= 2 and draw < 0.55:
                    lam = rng.randint(-3, 3)
                    blocks.append(sp.Matrix([[lam, 1], [0, lam]]))
                    size += 2
                else:
                    blocks.append(sp.Matrix([[rng.randint(-3, 3)]]))
                    size += 1
            p_matrix = random_unimodular(rng, n)
            a = p_matrix * sp.diag(*blocks) * p_matrix.inv()
        if max(abs(e) for e in a) <= 40:
            return a


def eig_case(rng, index):
    a = random_eigen_matrix(rng)
    n = a.rows
    lam = sp.Symbol("lambda")
    charpoly = a.charpoly(lam)
    factors = sp.factor_list(charpoly.as_expr())[1]
    exact = all(sp.degree(f, lam) <= 2 for f, _ in factors)
    eigenvalues = []
    for f, m in factors:
        polynomial = sp.Poly(f, lam)
        if polynomial.degree() <= 2:
            values = [(root, mp.mpc(sp.N(sp.re(root), 30), sp.N(sp.im(root), 30))) for root in sp.roots(polynomial)]
        else:
            # An irreducible factor has simple roots, which mpmath finds to full precision.
            coefficients = [mp.mpf(c) for c in polynomial.all_coeffs()]
            values = [(None, mp.mpc(v)) for v in mp.polyroots(coefficients, maxsteps=200, extraprec=60)]
        for root, value in values:
            geometric = None
            if root is not None and root.is_Rational:
                geometric = int(n - (a - root * sp.eye(n)).rank())
            eigenvalues.append(
                {"re": float(value.real), "im": float(value.imag), "multiplicity": int(m), "geometric": geometric}
            )
    eigenvalues.sort(key=lambda e: (e["re"], e["im"]))
    return {
        "name": "eig-%03d" % index,
        "matrix": [[str(e) for e in a.row(i)] for i in range(n)],
        "exact": exact,
        "eigenvalues": eigenvalues,
    }


# ---------------------------------------------------------------------------------------------
# expm


def expm_case(rng, index):
    a = random_eigen_matrix(rng)
    # Keep e^{At} moderate at the sample times: the spectral radius bounds the growth.
    times = [mp.mpf("0.3"), mp.mpf("0.85")]
    values = []
    for time_value in times:
        exponential = mp.expm(mp.matrix(a.tolist()) * time_value)
        # The series for e^{At} checks the default Padé route.
        check = mp.expm(mp.matrix(a.tolist()) * time_value, method="taylor")
        if mp.mnorm(exponential - check, 1) > mp.mpf(10) ** -20 * max(1, mp.mnorm(exponential, 1)):
            raise AssertionError("Padé and Taylor disagree for %s" % a)
        values.append([number(time_value), [[number(exponential[i, j]) for j in range(a.cols)] for i in range(a.rows)]])
    return {
        "name": "expm-%03d" % index,
        "matrix": [[str(e) for e in a.row(i)] for i in range(a.rows)],
        "points": values,
    }


# ---------------------------------------------------------------------------------------------
# limit


def random_limit_problem(rng):
    """One summand with a known kind of limit, as (expr, point, approach)."""
    a = rng.choice([1, 2, 3, -1, -2, R(1, 2)])
    b = rng.choice([1, 2, 3, R(1, 3)])
    c = small_rational(rng)
    draw = rng.randrange(12)
    if draw == 0:
        return c * sp.sin(a * x) / (b * x), 0, "both"
    if draw == 1:
        return c * (1 - sp.cos(a * x)) / x**2, 0, "both"
    if draw == 2:
        return c * (sp.exp(a * x) - 1) / x, 0, "both"
    if draw == 3:
        return c * (sp.exp(a * x) - 1 - a * x) / x**2, 0, "both"
    if draw == 4:
        return c * sp.log(1 + a * x) / x, 0, "both"
    if draw == 5:
        return c * sp.tan(a * x) / sp.sin(b * x), 0, "both"
    if draw == 6:
        # A removable singularity of a rational function at a root r of both parts.
        r = rng.choice([0, 1, -1, 2, R(1, 2)])
        numerator = (x - r) * sum(rng.randint(-3, 3) * x**j for j in range(rng.randint(1, 3)))
        denominator = (x - r) * (x - r - rng.choice([1, 2, -1]))
        if sp.expand(numerator) == 0:
            numerator = x - r
        return c * sp.expand(numerator) / sp.expand(denominator), r, "both"
    if draw == 7:
        # A ratio of polynomials at +∞ or −∞: leading coefficients, 0 or ±∞.
        p_degree, q_degree = rng.randint(0, 3), rng.randint(1, 3)
        numerator = sum(rng.randint(-3, 3) * x**j for j in range(p_degree)) + rng.choice([1, -2, 3]) * x**p_degree
        denominator = sum(rng.randint(-3, 3) * x**j for j in range(q_degree)) + rng.choice([1, 2, -1]) * x**q_degree
        return c * numerator / denominator, rng.choice([sp.oo, -sp.oo]), None
    if draw == 8:
        return c * x ** rng.randint(1, 3) * sp.exp(-abs(a) * x), sp.oo, None
    if draw == 9:
        return c * x * sp.log(x), 0, "right"
    if draw == 10:
        return c / (x - a), a, rng.choice(["right", "left", "both"])
    return c * (sp.cos(a * x) - 1) / sp.sin(b * x), 0, "both"


def sympy_limit(expr, point, approach):
    if approach is None:
        return sp.limit(expr, x, point)
    if approach == "both":
        right = sp.limit(expr, x, point, "+")
        left = sp.limit(expr, x, point, "-")
        return right if right == left else None
    return sp.limit(expr, x, point, "+" if approach == "right" else "-")


def numeric_limit(expr, point, approach):
    """f at 10^-30 from the point on the approach's side (or at ±10^30), in 120-digit
    arithmetic: close enough for the limits drawn here, whose approach is at worst like
    x·log(x)."""
    function = sp.lambdify(x, expr, "mpmath")
    with mp.workdps(120):
        if approach is None:
            return +function(mp.mpf(10) ** 30 * (1 if point == sp.oo else -1))
        step = mp.mpf(10) ** -30 * (1 if approach == "right" else -1)
        return +function(mp.mpf(point) + step)


def limit_case(rng, index):
    expr, point, approach = random_limit_problem(rng)
    if approach in ("both", "right", "left") and rng.random() < 0.4:
        # A second summand, continuous at the point, adds its value.
        expr = expr + small_rational(rng) * rng.choice([sp.exp(x), sp.cos(x), x**2 + 1])
    value = sympy_limit(expr, point, approach)
    if value is None:
        expected = "dne"
    elif value == sp.oo:
        expected = "oo"
    elif value == -sp.oo:
        expected = "-oo"
    elif value.is_finite and value.is_real:
        expected = number(mp.mpf(sp.N(value, 30)))
        # mpmath's evaluation near the point checks SymPy's value (both sides for "both").
        for side in (["right", "left"] if approach == "both" else [approach]):
            numeric = numeric_limit(expr, point, side)
            if relative_difference(numeric, mp.mpf(sp.N(value, 30))) > 1e-8:
                raise AssertionError("SymPy %s and mpmath %s disagree for %s" % (value, numeric, expr))
    else:
        raise ValueError("unexpected limit %s of %s" % (value, expr))
    return {
        "name": "limit-%03d" % index,
        "input": to_input(expr),
        "point": "oo" if point == sp.oo else ("-oo" if point == -sp.oo else to_input(point)),
        "approach": approach or "infinity",
        "limit": expected,
    }


# ---------------------------------------------------------------------------------------------
# taylor


def random_analytic_factor(rng, point):
    a = rng.choice([1, 2, -1, 3, R(1, 2), -2])
    choices = [sp.exp(a * x), sp.sin(a * x), sp.cos(a * x), 1 / (1 - a * x), x**2 + a * x, sp.exp(a * x) - 1]
    if point == 0:
        choices.append(sp.log(1 + a * x / 3))
        choices.append(sp.sqrt(1 + a * x / 3))
    else:
        choices.append(sp.log(x))
    return rng.choice(choices)


def taylor_case(rng, index):
    point = rng.choice([0, 0, 0, 1, 2, R(1, 2)])
    while True:
        expr = 0
        for _ in range(rng.randint(1, 2)):
            term = small_rational(rng) * random_analytic_factor(rng, point)
            if rng.random() < 0.5:
                term *= random_analytic_factor(rng, point)
            expr += term
        function = sp.lambdify(x, expr, "mpmath")
        try:
            if all(abs(function(mp.mpf(point) + h)) < 1e6 for h in (R(-1, 4), 0, R(1, 4))):
                break
        except (ValueError, ZeroDivisionError):
            pass
    order = rng.randint(2, 7)
    coefficients = mp.taylor(function, mp.mpf(point), order - 1)
    # SymPy's exact derivatives check mpmath's numeric ones.
    derivative = expr
    for k, coefficient in enumerate(coefficients):
        if k > 0:
            derivative = sp.diff(derivative, x)
        reference = sp.lambdify(x, derivative, "mpmath")(mp.mpf(point)) / mp.factorial(k)
        if abs(coefficient - reference) > mp.mpf(10) ** -15 * max(1, abs(reference)):
            raise AssertionError("taylor coefficient %d of %s: %s vs %s" % (k, expr, coefficient, reference))
    offsets = [mp.mpf(h) for h in ("-0.3", "0.2", "0.45", "-0.15", "0.6", "-0.55", "0.35", "0.1")][: order + 1]
    return {
        "name": "taylor-%03d" % index,
        "input": to_input(expr),
        "point": to_input(point),
        "order": order,
        "points": [[number(mp.mpf(point) + h), number(mp.polyval(coefficients[::-1], h))] for h in offsets],
    }


# ---------------------------------------------------------------------------------------------
# fourier and ifourier (MATLAB's convention F(w) = integral of f(x) e^(-i w x) dx)


w_real = sp.Symbol("w", real=True)
FOURIER_FREQUENCIES = [mp.mpf("0.6"), mp.mpf("1.7"), mp.mpf("3.1")]


def heaviside_value(u, *_):
    return 1 if u > 0 else (0 if u < 0 else mp.mpf(1) / 2)


def gauss_legendre_rule(points):
    """Nodes and weights of the Gauss-Legendre rule with `points` nodes on [−1, 1] (Newton's
    iteration on the Legendre polynomial from the Chebyshev guesses)."""
    nodes, weights = [], []
    for i in range(1, points + 1):
        z = math.cos(math.pi * (i - 0.25) / (points + 0.5))
        for _ in range(100):
            p1, p2 = 1.0, 0.0
            for j in range(1, points + 1):
                p1, p2 = ((2 * j - 1) * z * p1 - (j - 1) * p2) / j, p1
            derivative = points * (z * p1 - p2) / (z * z - 1)
            step = p1 / derivative
            z -= step
            if abs(step) < 1e-16:
                break
        nodes.append(z)
        weights.append(2 / ((1 - z * z) * derivative * derivative))
    return nodes, weights


GAUSS_RULES = {points: gauss_legendre_rule(points) for points in (20, 30)}


def fourier_integral(function, breakpoints, omega, points):
    """(Re, Im) of the integral of function(u)·e^(−iωu) over [−64, 64] by the Gauss-Legendre
    rule with `points` nodes on each piece of length at most 1 between the breakpoints (every
    signal here decays at least like e^(−|u|/2), so the rest of the line is below 1e-12)."""
    nodes, weights = GAUSS_RULES[points]
    cuts = sorted(set([float(p) for p in breakpoints] + [k / 1.0 for k in range(-64, 65)]))
    real = imaginary = 0.0
    for low, high in zip(cuts, cuts[1:]):
        half, middle = (high - low) / 2, (high + low) / 2
        for node, weight in zip(nodes, weights):
            u = middle + half * node
            value = weight * half * function(u)
            real += value * math.cos(omega * u)
            imaginary -= value * math.sin(omega * u)
    return real, imaginary


def random_fourier_term(rng):
    """One term of a signal in x: (sympy expr, numeric function or None, breakpoints, impulse)."""
    kind = rng.choice(["two-sided", "causal", "causal", "anticausal", "pulse", "gaussian", "impulse"])
    c = small_rational(rng)
    a = rng.choice([1, 2, R(1, 2), R(3, 2)])
    b = rng.randint(1, 3)
    if kind == "two-sided":
        x0 = rng.choice([0, 0, 0, 1, R(-1, 2)])
        oscillation = rng.choice([None, None, "cos"])
        expr = c * sp.exp(-a * sp.Abs(x - x0)) * (sp.cos(b * x) if oscillation else 1)
        return expr, [x0], None
    if kind in ("causal", "anticausal"):
        n = rng.choice([0, 0, 1, 2])
        oscillation = rng.choice([None, None, "cos", "sin"])
        shift = rng.choice([0, 0, 1, -1, R(1, 2)])
        if kind == "causal":
            u = x - shift
            step = sp.Heaviside(x - shift)
        else:
            u = shift - x
            step = sp.Heaviside(shift - x)
        expr = c * u**n * sp.exp(-a * u) * step
        if oscillation == "cos":
            expr *= sp.cos(b * u)
        elif oscillation == "sin":
            expr *= sp.sin(b * u)
        return expr, [shift], None
    if kind == "pulse":
        low = rng.choice([-2, -1, 0, R(1, 2)])
        high = low + rng.choice([1, 2, R(3, 2)])
        ramp = x if rng.random() < 0.3 else 1
        expr = c * ramp * (sp.Heaviside(x - low) - sp.Heaviside(x - high))
        return expr, [low, high], None
    if kind == "gaussian":
        x0 = rng.choice([0, 0, 1, R(-1, 2)])
        power = rng.choice([0, 0, 1])
        expr = c * x**power * sp.exp(-a * (x - x0) ** 2)
        return expr, [], None
    shift = rng.choice([0, 1, -1, R(3, 2)])
    return c * sp.DiracDelta(x - shift), [], (c, shift)


def fourier_case(rng, index):
    smooth = 0
    impulses = []
    breakpoints = set()
    text_terms = []
    for _ in range(rng.randint(1, 3)):
        expr, points, impulse = random_fourier_term(rng)
        text_terms.append(expr)
        if impulse is None:
            smooth += expr
            breakpoints.update(points)
        else:
            impulses.append(impulse)
    signal = sp.Add(*text_terms)
    function = sp.lambdify(x, smooth, modules=[{"Heaviside": heaviside_value}, "math"])
    points = []
    for omega in FOURIER_FREQUENCIES:
        values = []
        # Two Gauss-Legendre rules (30 and 20 nodes a piece) must agree.
        for points_per_piece in (30, 20):
            real, imaginary = fourier_integral(function, breakpoints, float(omega), points_per_piece)
            for c, shift in impulses:
                real += mp.mpf(c) * mp.cos(omega * shift)
                imaginary -= mp.mpf(c) * mp.sin(omega * shift)
            values.append((real, imaginary))
        (re1, im1), (re2, im2) = values[0], values[-1]
        if relative_difference(re1, re2) > 1e-10 or relative_difference(im1, im2) > 1e-10:
            # The two quadratures disagree: the draw is replaced, not recorded.
            return fourier_case(rng, index)
        points.append([number(omega), number(re1), number(im1)])
    return {
        "name": "fourier-%03d" % index,
        "input": to_input(signal),
        "points": points,
    }


def causal_image(c, n, a, oscillation, b, s_value):
    """L{c·τⁿ·e^{−aτ}·osc(bτ)}(s) for a sympy (possibly complex) s."""
    if oscillation is None:
        return c * sp.factorial(n) / (s_value + a) ** (n + 1)
    plus = 1 / (s_value + a - sp.I * b) ** (n + 1)
    minus = 1 / (s_value + a + sp.I * b) ** (n + 1)
    if oscillation == "cos":
        return c * sp.factorial(n) * (plus + minus) / 2
    return c * sp.factorial(n) * (plus - minus) / (2 * sp.I)


def real_and_imaginary(value):
    """The real and imaginary parts of a rational function of the real w (exact)."""
    numerator, denominator = sp.fraction(sp.cancel(sp.together(value)))
    conjugate = sp.expand(sp.conjugate(denominator))
    top = sp.expand(numerator * conjugate)
    bottom = sp.expand(denominator * conjugate)
    re_top, im_top = top.as_real_imag()
    return sp.cancel(re_top / bottom), sp.cancel(im_top / bottom)


def ifourier_case(rng, index):
    transform = 0
    gaussian_real = 0
    signal_parts = []  # functions of a float u
    for _ in range(rng.randint(1, 2)):
        kind = rng.choice(["causal", "causal", "anticausal", "two-sided", "gaussian"])
        c = small_rational(rng)
        a = rng.choice([1, 2, R(1, 2), 3])
        b = rng.randint(1, 3)
        n = rng.choice([0, 0, 1])
        oscillation = rng.choice([None, None, "cos", "sin"])
        if kind == "gaussian":
            k = rng.choice([1, R(1, 4), 2])
            gaussian_real += c * sp.exp(-k * w_real**2)
            signal_parts.append(lambda u, c=c, k=k: mp.mpf(c) / (2 * mp.sqrt(mp.pi * k)) * mp.exp(-u**2 / (4 * mp.mpf(k))))
            continue

        def g(u, c=c, n=n, a=a, oscillation=oscillation, b=b):
            value = mp.mpf(c) * u**n * mp.exp(-mp.mpf(a) * u)
            if oscillation == "cos":
                value *= mp.cos(b * u)
            elif oscillation == "sin":
                value *= mp.sin(b * u)
            return value

        if kind in ("causal", "two-sided"):
            transform += causal_image(c, n, a, oscillation, b, sp.I * w_real)
            signal_parts.append(lambda u, g=g: g(u) if u > 0 else 0)
        if kind in ("anticausal", "two-sided"):
            # h(x) = g(−x)·u(−x) has the transform G(−iω).
            transform += causal_image(c, n, a, oscillation, b, -sp.I * w_real)
            signal_parts.append(lambda u, g=g: g(-u) if u < 0 else 0)
    real, imaginary = (0, 0) if transform == 0 else real_and_imaginary(transform)
    real = real + gaussian_real

    def signal(u):
        return sum(part(u) for part in signal_parts)

    # The pair is checked by quadrature of the forward transform at one frequency.
    omega = mp.mpf("1.1")
    forward_re, forward_im = fourier_integral(lambda u: float(signal(u)), [0], float(omega), 30)
    given_re = sp.lambdify(w_real, real, "mpmath")(omega)
    given_im = sp.lambdify(w_real, imaginary, "mpmath")(omega)
    if relative_difference(forward_re, given_re) > 1e-10 or relative_difference(forward_im, given_im) > 1e-10:
        raise AssertionError("the pair disagrees for %s: %s %s against %s %s" % (transform, forward_re, forward_im, given_re, given_im))
    times = [mp.mpf(value) for value in ("-1.3", "-0.4", "0.7", "1.9")]
    return {
        "name": "ifourier-%03d" % index,
        "real": to_input(real),
        "imaginary": to_input(imaginary),
        "points": [[number(u), number(signal(u))] for u in times],
    }


# ---------------------------------------------------------------------------------------------
# ODE classes: first order (linear, separable, Bernoulli, exact) and Euler–Cauchy


Y0, Y1, Y2 = sp.symbols("YY0 YY1 YY2")
ODE_OFFSETS = [mp.mpf(value) for value in ("0.2", "0.45", "0.7")]


def ode_text(difference):
    text = to_input(sp.expand(difference))
    return text.replace("YY2", "y''(t)").replace("YY1", "y'(t)").replace("YY0", "y(t)") + " = 0"


def random_first_order(rng, family):
    """(difference in t, YY0, YY1 = 0; t0; y0)."""
    c = small_rational(rng)
    k = rng.choice([1, 2, 3, -1, -2])
    if family == "linear":
        q = c * t ** rng.choice([0, 1, 2, 3])
        if rng.random() < 0.5:
            return t * Y1 + k * Y0 - q, 1, small_rational(rng, allow_zero=True)
        return Y1 + k * t * Y0 - c * t, 0, small_rational(rng, allow_zero=True)
    if family == "separable":
        choice = rng.choice(["tan", "sqrt", "square", "exp"])
        if choice == "tan":
            return Y1 - rng.choice([R(1, 2), 1]) * (1 + Y0**2), 0, rng.choice([0, R(1, 2), -1])
        if choice == "sqrt":
            return Y1 - rng.choice([1, 2, R(1, 2)]) * t / Y0, 0, rng.choice([1, 2, 3])
        if choice == "square":
            return Y1 - rng.choice([-1, -2, R(1, 2)]) * t * Y0**2, 0, rng.choice([R(1, 2), 1, -1])
        return Y1 - rng.choice([-1, R(1, 2)]) * Y0**2 * sp.exp(t), 0, rng.choice([R(1, 2), 1])
    if family == "bernoulli":
        b = rng.choice([1, -1, R(1, 2), 2])
        choice = rng.choice(["logistic", "over-t", "cubic"])
        if choice == "logistic":
            return Y1 + k * Y0 - b * Y0**2, 0, rng.choice([R(1, 2), 1, 2])
        if choice == "over-t":
            return Y1 + Y0 / t - b * Y0**2, 1, rng.choice([R(1, 2), 1, -1])
        return Y1 - Y0 - b * t * Y0**3, 0, rng.choice([R(1, 2), 1])
    # exact: M + N·y' = 0 with M = F_t, N = F_y.
    d = rng.choice([0, 1, -1])
    if rng.random() < 0.5:
        potential = t**2 * Y0 + c * t + k * Y0**2 + d * t**3
    else:
        potential = t * Y0 + k * Y0**3 / 3 + c * t**2
    m_part = sp.diff(potential, t)
    n_part = sp.diff(potential, Y0)
    while True:
        y0 = rng.choice([1, 2, -1, 3])
        if n_part.subs({t: 1, Y0: y0}) != 0:
            return m_part + n_part * Y1, 1, y0


def euler_cauchy(rng):
    kind = rng.choice(["distinct", "distinct", "repeated", "complex"])
    if kind == "distinct":
        r1, r2 = rng.sample([-2, -1, 0, 1, 2, 3], 2)
        total, product = r1 + r2, r1 * r2
        roots = [r1, r2]
    elif kind == "repeated":
        r = rng.choice([-1, 1, 2, R(1, 2)])
        total, product = 2 * r, r * r
        roots = [r]
    else:
        alpha = rng.choice([0, R(-1, 2), 1])
        beta = rng.choice([1, 2])
        total, product = 2 * alpha, alpha**2 + beta**2
        roots = []
    # r(r − 1) + β r + γ = r² − (r1 + r2) r + r1 r2: β = 1 − (r1 + r2), γ = r1 r2.
    beta_coefficient = 1 - total
    forcing = 0
    if rng.random() < 0.5:
        m = rng.choice([m for m in (0, 1, 2, 3) if m not in roots])
        forcing = small_rational(rng) * t**m
    difference = t**2 * Y2 + beta_coefficient * t * Y1 + product * Y0 - forcing
    return difference, 1, [rng.randint(-3, 3), rng.randint(-3, 3)]


def ode_values(difference, t0, initial, order):
    """y at t0 + offsets by scipy's DOP853 (explicit Runge-Kutta of order 8, rtol 1e-12,
    atol 1e-14), checked by LSODA (ODEPACK's Adams/BDF multistep method, rtol 1e-11, atol
    1e-13): the two must agree to 1e-9 relative at every point, and a draw whose solution
    grows large or which an integrator cannot follow (a blow-up or a vertical tangent near the
    interval) is replaced. Both integrate the equation solved for its highest derivative; no
    symbolic solution is involved."""
    highest = Y1 if order == 1 else Y2
    solved = sp.solve(sp.Eq(difference, 0), highest)
    if len(solved) != 1:
        raise ValueError("not solvable for the highest derivative")
    right = sp.lambdify((t, Y0, Y1), solved[0], "math")

    def field(u, state):
        if order == 1:
            return [right(u, state[0], 0.0)]
        return [state[1], right(u, state[0], state[1])]

    start = [float(initial)] if order == 1 else [float(v) for v in initial]
    begin = float(t0)
    # Each point is integrated to as an end point, so no dense-output interpolation enters.
    ends = [float(t0 + offset) for offset in ODE_OFFSETS]

    def values_by(method, rtol, atol):
        values = []
        for end in ends:
            result = solve_ivp(field, (begin, end), start, method=method, rtol=rtol, atol=atol)
            if not result.success:
                raise ValueError("%s: %s" % (method, result.message))
            values.append(float(result.y[0, -1]))
        return values

    values = values_by("DOP853", 1e-12, 1e-14)
    check = values_by("LSODA", 1e-11, 1e-13)
    for value, other in zip(values, check):
        if not math.isfinite(value) or abs(value) >= 1e4:
            raise ValueError("the solution grows too large")
        if relative_difference(value, other) > 1e-9:
            raise ValueError("DOP853 and LSODA disagree for %s" % difference)
    return values


ODE_FAMILIES = ["linear", "separable", "bernoulli", "exact", "euler-cauchy"]


def ode_class_case(rng, index):
    family = ODE_FAMILIES[index % len(ODE_FAMILIES)]
    while True:
        if family == "euler-cauchy":
            difference, t0, initial = euler_cauchy(rng)
            order = 2
        else:
            difference, t0, initial = random_first_order(rng, family)
            order = 1
        try:
            values = ode_values(difference, t0, initial, order)
        except Exception:  # a draw whose solution misbehaves is replaced
            continue
        if all(abs(v) < 1e4 for v in values):
            break
    initial_list = [[0, to_input(initial)]] if order == 1 else [[j, to_input(v)] for j, v in enumerate(initial)]
    return {
        "name": "ode-%s-%03d" % (family, index),
        "family": family,
        "equation": ode_text(difference),
        "point": to_input(t0),
        "initial": initial_list,
        "points": [[number(t0 + offset), number(value)] for offset, value in zip(ODE_OFFSETS, values)],
    }


# ---------------------------------------------------------------------------------------------
# polynomial systems


y_unknown = sp.Symbol("y")
z_unknown = sp.Symbol("z")


def polynomial_system_case(rng, index):
    kind = rng.choice(["circle-line", "hyperbola", "conics", "product", "symmetric"])
    unknowns = [x, y_unknown]
    if kind == "circle-line":
        a, b = rng.choice([(1, 1), (1, -1), (2, 1), (1, 3)])
        px, py = rng.randint(-3, 3), rng.randint(-3, 3)
        radius = rng.choice([px**2 + py**2, px**2 + py**2 + rng.randint(1, 4)])
        equations = [x**2 + y_unknown**2 - radius, a * x + b * y_unknown - (a * px + b * py)]
    elif kind == "hyperbola":
        p, q = rng.randint(-6, 6), rng.randint(-5, 5)
        equations = [x * y_unknown - p, x + y_unknown - q]
    elif kind == "conics":
        r1, r2 = rng.randint(1, 9), rng.randint(-3, 3)
        equations = [x**2 + y_unknown**2 - r1, x**2 - y_unknown - r2]
    elif kind == "product":
        a, b, c = rng.randint(-3, 3), rng.randint(-3, 3), rng.randint(-4, 4)
        equations = [sp.expand((x - a) * (y_unknown - b)), x + y_unknown - c]
    else:
        roots = [rng.randint(-3, 3) for _ in range(3)]
        unknowns = [x, y_unknown, z_unknown]
        e1 = sum(roots)
        e2 = roots[0] * roots[1] + roots[1] * roots[2] + roots[0] * roots[2]
        e3 = roots[0] * roots[1] * roots[2]
        equations = [
            x + y_unknown + z_unknown - e1,
            x * y_unknown + y_unknown * z_unknown + x * z_unknown - e2,
            x * y_unknown * z_unknown - e3,
        ]
    found = sp.solve(equations, unknowns, dict=True)
    real_solutions = []
    for solution in found:
        values = [sp.N(solution[u], 30) for u in unknowns]
        if any(abs(sp.im(v)) > 1e-25 for v in values):
            continue
        numeric = [mp.mpf(sp.re(v)) for v in values]
        # Substitution checks SymPy's solution.
        for equation in equations:
            residual = sp.lambdify(unknowns, equation, "mpmath")(*numeric)
            if abs(residual) > mp.mpf(10) ** -20:
                raise AssertionError("SymPy's solution %s does not solve %s" % (solution, equations))
        real_solutions.append([number(v) for v in numeric])
    real_solutions.sort()
    return {
        "name": "polysystem-%03d" % index,
        "equations": [to_input(e) + " = 0" for e in equations],
        "unknowns": [str(u) for u in unknowns],
        "solutions": real_solutions,
    }


# ---------------------------------------------------------------------------------------------


CLASSES = {
    # name: (generator of one case, seed, description)
    "laplace": (
        laplace_case,
        1401,
        "laplace: 'input' f(t); 'points' are [s, F(s)] with s above every exponent, F from the "
        "table checked by quadrature of the integral of e^(-st) f(t) from 0 to infinity.",
    ),
    "ilaplace": (
        ilaplace_case,
        1402,
        "ilaplace: 'input' F(s), a proper rational function (real and complex poles up to "
        "multiplicity 3, sometimes times a delay exp(-T*s)); 'points' are [t, f(t)] by residues, "
        "checked by Talbot inversion.",
    ),
    "dsolve": (
        dsolve_case,
        1403,
        "dsolve: 'equation' for y(t), linear with constant coefficients, order 1-4, forcing "
        "that resonates or not; 'initial' = [[k, y^(k)(0)], ...]; 'points' are [t, y(t)] by "
        "inverting the transformed problem (residues, checked by Talbot).",
    ),
    "integrate": (
        integrate_case,
        1404,
        "integrate: 'integrand' in x; 'kind' elementary (any answer must differentiate back) or "
        "nonelementary (must be declined); 'points' are [x, integrand(x)], 'definite' the "
        "integral over 'interval' by quadrature.",
    ),
    "linsolve": (
        linsolve_case,
        1405,
        "linsolve: A x = b with 'a' rows and 'b' entries (integers, some linear in the "
        "symbol k); 'kind' unique / infinite / none with the generic ranks; 'points' give for "
        "unique systems the solution at sample values of k.",
    ),
    "eig": (
        eig_case,
        1406,
        "eig: an integer 'matrix'; 'exact' says whether every factor of the characteristic "
        "polynomial over Q has degree <= 2 (closed-form eigenvalues); 'eigenvalues' are "
        "re, im, algebraic multiplicity and, for rational ones, the geometric multiplicity.",
    ),
    "expm": (
        expm_case,
        1409,
        "expm: an integer 'matrix' A (drawn as for eig); 'points' are [t, e^(At) row by row] "
        "from mpmath's Pade approximant, checked by its Taylor series.",
    ),
    "limit": (
        limit_case,
        1407,
        "limit: 'input' in x, 'point' (or oo, -oo), 'approach' both / right / left / infinity; "
        "'limit' is SymPy's value as a number (checked by mpmath near the point), or oo, -oo, "
        "or dne (the one-sided limits differ).",
    ),
    "taylor": (
        taylor_case,
        1408,
        "taylor: 'input' in x, 'point' a, 'order' n (the terms of degree below n, MATLAB's "
        "meaning); 'points' are [x, the Taylor polynomial at x] from mpmath's numeric "
        "derivatives (checked against SymPy's exact derivatives), order + 1 of them.",
    ),
    "fourier": (
        fourier_case,
        1410,
        "fourier: 'input' f(x), sums of c*exp(-a*abs(x - x0))(*cos), causal and anticausal "
        "exponential polynomials cut by heaviside, pulses, Gaussians and Dirac deltas; 'points' "
        "are [w, Re F(w), Im F(w)] with F(w) the integral of f(x) e^(-i w x) dx by "
        "Gauss-Legendre quadrature in pieces of length 1 on [-64, 64], 30 nodes checked by 20.",
    ),
    "ifourier": (
        ifourier_case,
        1411,
        "ifourier: 'real' and 'imaginary' parts of F(w), transforms of causal, anticausal "
        "and two-sided exponential polynomials (SymPy, exact) and Gaussians; 'points' are "
        "[x, f(x)], the pair checked by quadrature of the forward transform at w = 1.1.",
    ),
    "ode_classes": (
        ode_class_case,
        1412,
        "ode_classes: 'equation' for y(t) of a 'family' (first-order linear with variable "
        "coefficients, separable, Bernoulli, exact; Euler-Cauchy), initial values at 'point'; "
        "'points' are [t, y(t)] by scipy's DOP853 (rtol 1e-12, atol 1e-14), checked by LSODA "
        "(rtol 1e-11, atol 1e-13) to 1e-9 relative.",
    ),
    "polynomial_system": (
        polynomial_system_case,
        1413,
        "polynomial_system: 'equations' (each = 0) in 'unknowns'; 'solutions' are every "
        "real solution (SymPy's solve, to 30 digits, checked by substitution in mpmath).",
    ),
}


# The classes whose references also use scipy's integrators, which record its version too.
USES_SCIPY = {"ode_classes"}


def write(name, cases, seed, description):
    document = {
        "generator": "crates/cas/tests/differential/generate.py",
        "sympy_version": sp.__version__,
        "mpmath_version": mp.__version__,
    }
    if name in USES_SCIPY:
        document["scipy_version"] = scipy.__version__
        document["numpy_version"] = numpy.__version__
    document["seed"] = seed
    document["description"] = description
    lines = [json.dumps(case, ensure_ascii=False) for case in cases]
    head = json.dumps(document, indent=1, ensure_ascii=False)[:-2]
    text = head + ',\n "cases": [\n  ' + ",\n  ".join(lines) + "\n ]\n}\n"
    json.loads(text)
    (OUT / ("%s.json" % name)).write_text(text)


def main(selected):
    for name, (generator, seed, description) in CLASSES.items():
        if selected and name not in selected:
            continue
        rng = random.Random(seed)
        cases = [generator(rng, index) for index in range(CASES_PER_CLASS)]
        write(name, cases, seed, description)
        print("%s: %d cases" % (name, len(cases)))


if __name__ == "__main__":
    main(sys.argv[1:])
