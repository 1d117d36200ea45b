#!/usr/bin/env python3
"""Reference operation counts for `tests/shortest_form.rs`, computed by SymPy (an independent engine).

Reads `shortest_form_corpus.json` (symlab's results in its ASCII input form, written by the Rust
test) and writes `shortest_form_reference.json` next to this script: for every result,
`printed_ops = count_ops(expr)` of the result as SymPy parses it,
`simplified_ops = count_ops(simplify(expr))`, SymPy's shortest form of the same value, and
`reference_ops`, the count the entry is held to: that of `simplify(expr)`, or of `factor(expr)`
for an entry whose `reference` is "factor" (a `factor` result, compared with SymPy's `factor`).

Symbols: a parameter marked 'positive' is positive, 'unit' is positive (it lies in (0, 1)), `t`
is positive, every other symbol is real.

Run (from the repository root), with the versions pinned:

    python3 -m venv $CARGO_TARGET_DIR/venv
    $CARGO_TARGET_DIR/venv/bin/pip install sympy==1.14.0 mpmath==1.3.0
    $CARGO_TARGET_DIR/venv/bin/python crates/cas/tests/reference/shortest_form_reference.py

The output depends only on the corpus and the SymPy version (recorded in the file).
"""

import json
import pathlib
import platform
import re

import mpmath
import sympy as sp
from sympy.parsing.sympy_parser import convert_xor, parse_expr, standard_transformations

HERE = pathlib.Path(__file__).resolve().parent
CORPUS = HERE / "shortest_form_corpus.json"
OUT = HERE / "shortest_form_reference.json"

FUNCTIONS = {
    "heaviside": sp.Heaviside,
    "dirac": sp.DiracDelta,
    "abs": sp.Abs,
    "sign": sp.sign,
    "pi": sp.pi,
    "i": sp.I,
    "exp": sp.exp,
    "log": sp.log,
    "sin": sp.sin,
    "cos": sp.cos,
    "tan": sp.tan,
    "atan": sp.atan,
    "atan2": sp.atan2,
    "sinh": sp.sinh,
    "cosh": sp.cosh,
    "sqrt": sp.sqrt,
}


def parse(text, parameters):
    """symlab's input form as a SymPy expression with the corpus's assumptions."""
    names = dict(FUNCTIONS)
    for name in re.findall(r"[A-Za-z_][A-Za-z_0-9]*", text):
        if name not in names:
            names[name] = sp.Symbol(name)
    expr = parse_expr(
        text,
        local_dict=names,
        transformations=standard_transformations + (convert_xor,),
    )
    replacements = {}
    for symbol in expr.free_symbols:
        kind = parameters.get(symbol.name)
        if kind in ("positive", "unit") or symbol.name == "t":
            replacements[symbol] = sp.Symbol(symbol.name, positive=True)
        else:
            replacements[symbol] = sp.Symbol(symbol.name, real=True)
    return expr.xreplace(replacements)


def main():
    corpus = json.loads(CORPUS.read_text())
    cases = []
    for case in corpus["cases"]:
        expr = parse(case["input"], case["parameters"])
        simplified = sp.simplify(expr)
        reference = case.get("reference", "simplify")
        if reference == "factor":
            referenced = sp.factor(expr)
        elif reference == "simplify":
            referenced = simplified
        else:
            raise ValueError(f"{case['name']}: unknown reference {reference!r}")
        cases.append(
            {
                "name": case["name"],
                "input": case["input"],
                "printed_ops": int(sp.count_ops(expr)),
                "simplified_ops": int(sp.count_ops(simplified)),
                "simplified": sp.sstr(simplified),
                "reference": reference,
                "reference_ops": int(sp.count_ops(referenced)),
            }
        )
    document = {
        "generator": "crates/cas/tests/reference/shortest_form_reference.py",
        "sympy_version": sp.__version__,
        "mpmath_version": mpmath.__version__,
        "python_version": platform.python_version(),
        "description": "count_ops of each corpus result as parsed (printed_ops), of its simplify() (simplified_ops), and of the SymPy function it is held to (reference_ops: simplify(), or factor() for a factor result).",
        "cases": cases,
    }
    OUT.write_text(json.dumps(document, indent=1, ensure_ascii=False) + "\n")


if __name__ == "__main__":
    main()
