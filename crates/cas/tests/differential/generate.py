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

Each class has its own generator function and its own seed, so adding a class leaves the data
of the others unchanged. Run from the repository root (about three minutes of CPU):

    python3 -m venv venv && venv/bin/pip install sympy==1.14.0 mpmath==1.3.0
    venv/bin/python crates/cas/tests/differential/generate.py

The output depends only on the seeds and the SymPy and mpmath versions (recorded in every
file): no clock, no unseeded randomness.
"""

import json
import pathlib
import random
import sys

import mpmath as mp
import sympy as sp
from sympy.printing.str import StrPrinter

OUT = pathlib.Path(__file__).resolve().parent
mp.mp.dps = 30

t = sp.Symbol("t")
s = sp.Symbol("s")
x = sp.Symbol("x")
k_param = sp.Symbol("k")
R = sp.Rational

# The cases per class: at least 300 each.
CASES_PER_CLASS = 320


class InputFormPrinter(StrPrinter):
    """SymPy's `str` with the spellings symlab's parser reads."""

    def _print_Heaviside(self, expr):
        return "heaviside(%s)" % self._print(expr.args[0])

    def _print_DiracDelta(self, expr):
        return "dirac(%s)" % self._print(expr.args[0])

    def _print_Exp1(self, expr):
        return "exp(1)"

    def _print_Float(self, expr):
        raise ValueError("float in an input: %s" % expr)

    def _print_ImaginaryUnit(self, expr):
        raise ValueError("I in an input")


def to_input(expr):
    text = InputFormPrinter().doprint(sp.sympify(expr))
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
}


def write(name, cases, seed, description):
    document = {
        "generator": "crates/cas/tests/differential/generate.py",
        "sympy_version": sp.__version__,
        "mpmath_version": mp.__version__,
        "seed": seed,
        "description": description,
    }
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
