#!/usr/bin/env bash
# The toolbox comparison: symlab against SymPy on this machine. Runs the divan
# benchmarks crates/cas/benches/toolbox.rs and bench/sympy_toolbox.py, the same
# operations on the same inputs, one after the other in one run, and prints a
# table of symlab's median time, SymPy's best time and the ratio SymPy / symlab.
#
# Usage: bench/compare_toolbox.sh        (from anywhere; honours CARGO_TARGET_DIR)
# SymPy is installed from PyPI into <target>/bench-venv on the first run,
# where <target> is $CARGO_TARGET_DIR or target/; raw outputs are kept in
# <target>/bench-toolbox/ (divan.txt, sympy.jsonl).
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo"
# Outputs go to the cargo target directory (CARGO_TARGET_DIR when set).
target="${CARGO_TARGET_DIR:-$repo/target}"
venv="$target/bench-venv"
out="$target/bench-toolbox"
# Pinned so that reruns compare against the same SymPy; override to try another.
sympy_spec="${SYMPY_SPEC:-sympy==1.14.0}"
mkdir -p "$out"

if [[ ! -x "$venv/bin/python" ]]; then
    python3 -m venv "$venv"
fi
if ! "$venv/bin/python" -c "import sympy" 2>/dev/null; then
    "$venv/bin/pip" install --quiet "$sympy_spec"
fi

# Other work on the machine skews both engines; the load averages say how busy it was.
load_start="$(cut -d' ' -f1-3 /proc/loadavg)"
echo "== cargo bench -p symlab-cas --bench toolbox" >&2
cargo bench -p symlab-cas --bench toolbox -- --color never | tee "$out/divan.txt" >&2
echo "== bench/sympy_toolbox.py" >&2
"$venv/bin/python" bench/sympy_toolbox.py | tee "$out/sympy.jsonl" >&2
load_end="$(cut -d' ' -f1-3 /proc/loadavg)"
cpu="$(lscpu | sed -n 's/^Model name: *//p' | head -n 1)"
machine="$(nproc) cores ($cpu); load average $load_start at the start, $load_end at the end"

"$venv/bin/python" - "$out/divan.txt" "$out/sympy.jsonl" "$machine" <<'PY'
"""Joins divan's medians with SymPy's best times into a Markdown table."""
import json
import re
import sys

UNITS = {"ns": 1e-9, "µs": 1e-6, "μs": 1e-6, "us": 1e-6, "ms": 1e-3, "s": 1.0}


def seconds(text):
    value, unit = text.split()
    return float(value) * UNITS[unit]


def divan_medians(path):
    """Bench name -> median seconds, from divan's table (columns: fastest,
    slowest, median, mean, samples, iters)."""
    medians = {}
    for line in open(path, encoding="utf-8"):
        columns = [column.strip() for column in line.split("│")]
        if len(columns) != 6:
            continue
        match = re.match(r"^[\s│├╰─]*(\w+)\s+(\S+ \S+)$", columns[0])
        if match:
            medians[match.group(1)] = seconds(columns[2])
    return medians


def show(value):
    if value is None:
        return "—"
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("µs", 1e-6)):
        if value >= scale:
            return f"{value / scale:.3g} {unit}"
    return f"{value / 1e-9:.3g} ns"


def ratio(sympy_time, symlab_time):
    if sympy_time is None or symlab_time is None:
        return "—"
    return f"{sympy_time / symlab_time:.3g}×"


medians = divan_medians(sys.argv[1])
records = [json.loads(line) for line in open(sys.argv[2], encoding="utf-8")]
print(f"Machine: {sys.argv[3]}.")
print(f"SymPy {records[0]['sympy']}; symlab: divan median of first calls (each with its own")
print("check); SymPy: best of 5 with the cache cleared; ratio = SymPy / symlab.")
print()
print("| operation | symlab | SymPy | ratio |")
print("|---|---:|---:|---:|")
for record in records:
    name = record["operation"]
    mine = medians.get(name)
    print(f"| {name} | {show(mine)} | {show(record['cold_s'])} | {ratio(record['cold_s'], mine)} |")
PY
