"""Times the engine-core comparison's operations in SymPy: the same operations,
on the same inputs, that crates/cas/benches/core.rs times in symlab
(construction, expand, diff, multivariate gcd, simplify of R^T R).

Each operation is timed with timeit, best of N, in two ways:
  cold  SymPy's cache is cleared before the inputs are built and again before
        the one timed call, so the call computes everything itself. Without
        this, a repeated expand() or diff() only looks its result up.
  warm  the same call repeated on the same inputs after one untimed call, so
        the cache holds everything it can.
Inputs that are not part of the measured operation (the expression to
differentiate, the polynomials of the gcd, the matrix entries) are built
outside the timing. Prints one JSON object per operation, times in seconds.

Run by bench/compare_core.sh; by hand: python3 bench/sympy_core.py [--quick]
"""

import json
import sys
import timeit

import sympy
from sympy import Add, Matrix, Poly, cos, diff, expand, simplify, sin, symbols
from sympy.core.cache import clear_cache


def construction_input():
    return symbols("x y")


def construction(inputs):
    """(a) sum of i*x^i*y^(i mod 7), i = 1..1000, built from scratch."""
    x, y = inputs
    return Add(*[i * x**i * y ** (i % 7) for i in range(1, 1001)])


def expand_input():
    return symbols("x y z")


def expand_power(inputs):
    """(b) expand((x + y + z + 1)^15): 816 terms."""
    x, y, z = inputs
    return expand((x + y + z + 1) ** 15)


def diff_input():
    """expand((1 + x + y + sin(x) + cos(x))^10): 1001 terms, and x."""
    x, y = symbols("x y")
    return expand((1 + x + y + sin(x) + cos(x)) ** 10), x


def diff_large(inputs):
    """(c) d/dx of the 1001-term expression."""
    value, x = inputs
    return diff(value, x)


def gcd_input():
    """(x+y+z+1)^5 (x-y+2)^3 and (x+y+z+1)^5 (x+3y-z)^3 as Poly objects."""
    x, y, z = symbols("x y z")
    common = (x + y + z + 1) ** 5
    return (
        Poly(common * (x - y + 2) ** 3, x, y, z),
        Poly(common * (x + 3 * y - z) ** 3, x, y, z),
    )


def gcd_multivariate(inputs):
    """(d) the multivariate gcd, (x+y+z+1)^5 with 56 terms."""
    a, b = inputs
    return a.gcd(b)


def rotation_input():
    """The nine entries of R^T R for R = Rz(a) Ry(b) Rx(c)."""
    a, b, c = symbols("a b c")
    rz = Matrix([[cos(a), -sin(a), 0], [sin(a), cos(a), 0], [0, 0, 1]])
    ry = Matrix([[cos(b), 0, sin(b)], [0, 1, 0], [-sin(b), 0, cos(b)]])
    rx = Matrix([[1, 0, 0], [0, cos(c), -sin(c)], [0, sin(c), cos(c)]])
    r = rz * ry * rx
    return list(r.T * r)


def simplify_rotation(entries):
    """(e) simplify each entry of R^T R: the identity matrix."""
    return [simplify(entry) for entry in entries]


# (name as in core.rs, builds the inputs, the measured call, cold repeats)
OPERATIONS = [
    ("construction", construction_input, construction, 7),
    ("expand", expand_input, expand_power, 5),
    ("diff_large", diff_input, diff_large, 3),
    ("gcd_multivariate", gcd_input, gcd_multivariate, 7),
    ("simplify_rotation", rotation_input, simplify_rotation, 3),
]


def check():
    """The results have the expected size, so both engines do the same work."""
    assert len(construction(construction_input()).args) == 1000
    assert len(expand_power(expand_input()).args) == 816
    assert len(diff_input()[0].args) == 1001
    assert len(gcd_multivariate(gcd_input()).terms()) == 56
    assert simplify_rotation(rotation_input()) == [1, 0, 0, 0, 1, 0, 0, 0, 1]


def best_cold(make_input, run, repeats):
    """Best time of one call, each on fresh inputs and an empty cache."""
    state = {}

    def setup():
        clear_cache()
        state["input"] = make_input()
        clear_cache()

    timer = timeit.Timer(lambda: run(state["input"]), setup=setup)
    return min(timer.repeat(repeat=repeats, number=1))


def best_warm(make_input, run, repeats):
    """Best time per call of a call repeated on the same inputs."""
    inputs = make_input()
    run(inputs)
    timer = timeit.Timer(lambda: run(inputs))
    # Enough calls per repeat for at least 0.2 s, as `python -m timeit` does.
    number, _ = timer.autorange()
    return min(timer.repeat(repeat=repeats, number=number)) / number, number


def main():
    quick = "--quick" in sys.argv[1:]
    check()
    for name, make_input, run, repeats in OPERATIONS:
        if quick:
            repeats = 1
        cold = best_cold(make_input, run, repeats)
        warm, calls = best_warm(make_input, run, max(repeats, 3))
        record = {
            "operation": name,
            "cold_s": cold,
            "warm_s": warm,
            "cold_repeats": repeats,
            "warm_calls_per_repeat": calls,
            "sympy": sympy.__version__,
        }
        print(json.dumps(record), flush=True)


if __name__ == "__main__":
    main()
