#!/usr/bin/env bash
# Runs one SymPy comparison: the divan benchmark BENCH of symlab-cas and the SymPy script
# SCRIPT, the same operations on the same inputs, one after the other in one run, then the
# table step TABLE (a Python file reading divan.txt, sympy.jsonl and the machine line, with
# bench/divan_table.py importable). Used by bench/compare_core.sh and bench/compare_toolbox.sh.
# Each further argument PACKAGE:BENCH names a divan benchmark of another crate whose output is
# appended to divan.txt (for operations that live outside symlab-cas).
#
# Usage: bench/compare_with_sympy.sh BENCH SCRIPT TABLE [PACKAGE:BENCH ...]
# SymPy is installed from PyPI into <target>/bench-venv on the first run, where <target> is
# $CARGO_TARGET_DIR or target/; raw outputs are kept in <target>/bench-BENCH/.
set -euo pipefail

bench="$1"
script="$2"
table="$3"
shift 3
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo"
target="${CARGO_TARGET_DIR:-$repo/target}"
venv="$target/bench-venv"
out="$target/bench-$bench"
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
echo "== cargo bench -p symlab-cas --bench $bench" >&2
cargo bench -p symlab-cas --bench "$bench" -- --color never | tee "$out/divan.txt" >&2
for extra in "$@"; do
    echo "== cargo bench -p ${extra%%:*} --bench ${extra#*:}" >&2
    cargo bench -p "${extra%%:*}" --bench "${extra#*:}" -- --color never | tee -a "$out/divan.txt" >&2
done
echo "== $script" >&2
"$venv/bin/python" "$script" | tee "$out/sympy.jsonl" >&2
load_end="$(cut -d' ' -f1-3 /proc/loadavg)"
cpu="$(lscpu | sed -n 's/^Model name: *//p' | head -n 1)"
machine="$(nproc) cores ($cpu); load average $load_start at the start, $load_end at the end"

PYTHONPATH="$repo/bench" "$venv/bin/python" "$table" "$out/divan.txt" "$out/sympy.jsonl" "$machine"
