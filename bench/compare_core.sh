#!/usr/bin/env bash
# The engine-core comparison: symlab against SymPy on this machine. Runs the
# divan benchmarks crates/cas/benches/core.rs and bench/sympy_core.py, the
# same operations on the same inputs, one after the other in one run, and
# prints a table of symlab's median time, SymPy's best
# time and the ratio SymPy / symlab for each operation (goal: >= 50x).
#
# Usage: bench/compare_core.sh        (from anywhere; honours CARGO_TARGET_DIR)
# SymPy is installed from PyPI into <target>/bench-venv on the first run,
# where <target> is $CARGO_TARGET_DIR or target/; raw outputs are kept in
# <target>/bench-core/ (divan.txt, sympy.jsonl).
set -euo pipefail
exec "$(dirname "${BASH_SOURCE[0]}")/compare_with_sympy.sh" core bench/sympy_core.py bench/core_table.py
