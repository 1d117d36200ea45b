"""Reference transfer functions for symlab's ss2tf, computed with SymPy.

For each model, G(s) = C (sI - A)^(-1) B + D is formed with SymPy's exact matrix inverse, put
over the common denominator det(sI - A), and each numerator is written out expanded. The test
`crates/symlab/tests/ss2tf_reference.rs` parses these strings with the engine and requires its
ss2tf numerators and denominator to equal them after expansion.

Run: python3 generate.py > ss2tf.json   (sympy==1.13.3, mpmath==1.3.0)
"""

import json

import sympy as sp

s = sp.Symbol("s")
a, b, k, m, d, c = sp.symbols("a b k m d c")

MODELS = [
    (
        "mass_spring_damper_with_parameters",
        sp.Matrix([[0, 1], [-k / m, -d / m]]),
        sp.Matrix([[0], [1 / m]]),
        sp.Matrix([[1, 0], [0, 1]]),
        sp.Matrix([[0], [0]]),
    ),
    (
        "three_states_two_inputs_with_feedthrough",
        sp.Matrix([[0, 1, 0], [0, 0, 1], [-a, -b, -3]]),
        sp.Matrix([[0, 1], [0, 0], [1, 2]]),
        sp.Matrix([[1, 0, 0], [0, 1, 1]]),
        sp.Matrix([[0, 0], [c, 1]]),
    ),
    (
        "coupled_oscillators",
        sp.Matrix([[0, 0, 1, 0], [0, 0, 0, 1], [-2, 1, -sp.Rational(1, 10), 0], [1, -2, 0, -sp.Rational(1, 10)]]),
        sp.Matrix([[0], [0], [1], [0]]),
        sp.Matrix([[0, 1, 0, 0]]),
        sp.Matrix([[0]]),
    ),
]


def entry_text(matrix):
    return [[str(sp.expand(value)) for value in matrix.row(row)] for row in range(matrix.rows)]


def reference(name, A, B, C, D):
    n = A.rows
    denominator = sp.expand((s * sp.eye(n) - A).det())
    transfer = C * (s * sp.eye(n) - A).inv() * B + D
    numerators = [
        [str(sp.expand(sp.cancel(transfer[row, col] * denominator))) for col in range(transfer.cols)]
        for row in range(transfer.rows)
    ]
    return {
        "name": name,
        "a": entry_text(A),
        "b": entry_text(B),
        "c": entry_text(C),
        "d": entry_text(D),
        "denominator": str(denominator),
        "numerators": numerators,
    }


print(json.dumps([reference(*model) for model in MODELS], indent=1))
