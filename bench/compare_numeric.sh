#!/usr/bin/env bash
# Compares symlab's numeric path with scipy on the double pendulum of the lab sheet:
# 100 s at rtol 1e-8, atol 1e-10 with symlab's compiled right-hand side and
# ode45, with the same right-hand side written by hand in Rust (same integrator), and with
# scipy's solve_ivp (RK45) driven by a SymPy-lambdified and by a hand-written NumPy right-hand
# side, all in one run. Prints seconds per integration, right-hand-side evaluations, their
# rate and the ratios; checks that all four right-hand sides agree at a sample state.
#
# Usage: bench/compare_numeric.sh   (from anywhere; honours CARGO_TARGET_DIR)
# SymPy, NumPy and scipy are installed from PyPI into $CARGO_TARGET_DIR/bench-venv.
# Raw outputs: $CARGO_TARGET_DIR/bench-numeric/{rust,scipy}.jsonl.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo"
target="${CARGO_TARGET_DIR:-$repo/target}"
venv="$target/bench-venv"
out="$target/bench-numeric"
mkdir -p "$out"
if [[ ! -x "$venv/bin/python" ]]; then
    python3 -m venv "$venv"
fi
if ! "$venv/bin/python" -c "import sympy, numpy, scipy" 2>/dev/null; then
    "$venv/bin/pip" install --quiet "${SYMPY_SPEC:-sympy==1.14.0}" numpy scipy
fi

load_start="$(cut -d' ' -f1-3 /proc/loadavg)"
echo "== cargo bench -p symlab-mechanics --bench double_pendulum_ode (one shot)" >&2
SYMLAB_ODE_ONE_SHOT=1 cargo bench -p symlab-mechanics --bench double_pendulum_ode >"$out/rust.jsonl"
echo "== bench/numeric/scipy_double_pendulum.py" >&2
"$venv/bin/python" bench/numeric/scipy_double_pendulum.py >"$out/scipy.jsonl"
load_end="$(cut -d' ' -f1-3 /proc/loadavg)"

"$venv/bin/python" - "$out/rust.jsonl" "$out/scipy.jsonl" "$load_start" "$load_end" <<'PY'
"""Joins the four runs into a Markdown table and checks the right-hand sides agree."""
import json
import sys

records = [json.loads(line) for path in sys.argv[1:3] for line in open(path, encoding="utf-8")
           if line.startswith("{")]
by_name = {record["rhs"]: record for record in records}
reference = by_name["hand-written Rust"]["sample_rhs"]
worst = max(abs(a - b) / max(abs(b), 1.0)
            for record in records for a, b in zip(record["sample_rhs"], reference))
print(f"Load average {sys.argv[3]} at the start, {sys.argv[4]} at the end. Right-hand sides at the "
      f"sample state agree to {worst:.1e} (relative).")
print()
print("| right-hand side | integrator | seconds (best of 10 Rust, 3 scipy) | evaluations | evaluations / s | "
      "time / symlab compiled |")
print("|---|---|---:|---:|---:|---:|")
own = by_name["symlab compiled"]["seconds"]
for record in records:
    integrator = "scipy solve_ivp RK45" if record["rhs"].startswith("scipy") else "symlab ode45 (Dormand–Prince)"
    rate = record["evaluations"] / record["seconds"]
    print(f"| {record['rhs']} | {integrator} | {record['seconds']:.4g} | {record['evaluations']} | "
          f"{rate:.3g} | {record['seconds'] / own:.3g}× |")
if worst > 1e-12:
    sys.exit("the right-hand sides disagree")
PY
