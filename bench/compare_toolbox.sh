#!/usr/bin/env bash
# The toolbox comparison: symlab against SymPy on this machine. Runs the divan
# benchmarks crates/cas/benches/toolbox.rs and crates/numeric/benches/vpasolve.rs
# (vpasolve lives in symlab-numeric) and bench/sympy_toolbox.py, the same
# operations on the same inputs, one after the other in one run, and prints a
# table of symlab's median time, SymPy's best time and the ratio SymPy / symlab.
#
# Usage: bench/compare_toolbox.sh        (from anywhere; honours CARGO_TARGET_DIR)
# SymPy is installed from PyPI into <target>/bench-venv on the first run,
# where <target> is $CARGO_TARGET_DIR or target/; raw outputs are kept in
# <target>/bench-toolbox/ (divan.txt, sympy.jsonl).
set -euo pipefail
exec "$(dirname "${BASH_SOURCE[0]}")/compare_with_sympy.sh" toolbox bench/sympy_toolbox.py bench/toolbox_table.py \
    symlab-numeric:vpasolve
