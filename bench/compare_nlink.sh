#!/usr/bin/env bash
# Compares symlab with SymPy, Maxima and symplex on the equations of motion of the n-link
# pendulum on a cart (the n-link suite), all in one run on this machine: for n = 1…12
# every tool (a) derives M(q)·q̈ = f and (b) also solves for the accelerations, each (tool, n)
# in a fresh process (so every call is cold), under a time limit. Every tool prints M, f and
# the accelerations at the same pseudo-random state (bench/nlink/state.py); the report checks
# them against symlab's and against a numeric solve of M·q̈ = f to 1e-8 relative, and prints
# the times, the ratios and the size of the accelerations.
#
# Usage: bench/compare_nlink.sh     (from anywhere; honours CARGO_TARGET_DIR)
#   NLINK_MAX_N=12          the largest n
#   NLINK_TIME_LIMIT=120    seconds per (tool, n); a tool that runs out is not run for
#                           larger n at that stage (the times only grow with n)
#   NLINK_TOOLS="symlab sympy maxima symplex"
#   NLINK_REPEATS=3         fresh processes per (tool, n) for symlab, Maxima and symplex (the
#                           fastest counts: on a shared machine the noise only adds time);
#                           SymPy runs once
# SymPy (pinned) is installed from PyPI into $CARGO_TARGET_DIR/bench-venv, Maxima with
# apt-get if missing. Raw outputs: $CARGO_TARGET_DIR/bench-nlink/results.jsonl.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo"
target="${CARGO_TARGET_DIR:-$repo/target}"
venv="$target/bench-venv"
out="$target/bench-nlink"
max_n="${NLINK_MAX_N:-12}"
limit="${NLINK_TIME_LIMIT:-120}"
tools="${NLINK_TOOLS:-symlab sympy maxima symplex}"
repeats="${NLINK_REPEATS:-3}"
sympy_spec="${SYMPY_SPEC:-sympy==1.14.0}"
mkdir -p "$out"
results="$out/results.jsonl"
: > "$results"

if [[ ! -x "$venv/bin/python" ]]; then
    python3 -m venv "$venv"
fi
if ! "$venv/bin/python" -c "import sympy" 2>/dev/null; then
    "$venv/bin/pip" install --quiet "$sympy_spec"
fi
if [[ " $tools " == *" maxima "* ]] && ! command -v maxima >/dev/null; then
    apt-get install -y maxima >&2
fi

echo "== building the symlab bench and symplex-nlink" >&2
symlab_bench="$(cargo bench -p symlab-mechanics --bench nlink --no-run --message-format=json 2>/dev/null \
    | "$venv/bin/python" -c '
import json, sys
for line in sys.stdin:
    message = json.loads(line)
    if message.get("reason") == "compiler-artifact" and message["target"]["name"] == "nlink" and message.get("executable"):
        print(message["executable"])')"
symplex_bin=""
if [[ " $tools " == *" symplex "* ]]; then
    (cd bench/symplex-nlink && CARGO_TARGET_DIR="$target/symplex-nlink" cargo build --release --quiet)
    symplex_bin="$target/symplex-nlink/release/symplex-nlink"
fi

# run TOOL N MODE: one process, its JSON lines appended to the results. MODE is "all" or
# "derive". Returns 124 if the time limit was hit.
run() {
    local tool="$1" n="$2" mode="$3" status=0
    case "$tool" in
        symlab)
            if [[ "$mode" == derive ]]; then
                SYMLAB_NLINK_ONE_SHOT="$n" SYMLAB_NLINK_DERIVE_ONLY=1 timeout "$limit" "$symlab_bench" >"$out/run.txt" || status=$?
            else
                SYMLAB_NLINK_ONE_SHOT="$n" timeout "$limit" "$symlab_bench" >"$out/run.txt" || status=$?
            fi ;;
        sympy)
            local extra=""
            if [[ "$mode" == derive ]]; then extra=derive; elif (( n <= 5 )); then extra=size; fi
            (cd bench/nlink && timeout "$limit" "$venv/bin/python" sympy_nlink.py "$n" $extra) >"$out/run.txt" || status=$? ;;
        maxima)
            local values only=false
            values="$("$venv/bin/python" bench/nlink/state.py "$n" maxima)"
            [[ "$mode" == derive ]] && only=true
            (cd bench/nlink && timeout "$limit" maxima --very-quiet \
                --batch-string="n : $n\$ derive_only : $only\$ $values batchload(\"maxima_nlink.mac\")\$") \
                | grep '^{' >"$out/run.txt" || status=${PIPESTATUS[0]} ;;
        symplex)
            local extra=""
            [[ "$mode" == derive ]] && extra=derive
            timeout "$limit" "$symplex_bin" "$n" $extra >"$out/run.txt" || status=$? ;;
    esac
    cat "$out/run.txt" >>"$results"
    return "$status"
}

load_start="$(cut -d' ' -f1-3 /proc/loadavg)"
declare -A stopped
for n in $(seq 1 "$max_n"); do
    for tool in $tools; do
        [[ "${stopped[$tool]:-}" == all ]] && continue
        mode=all
        [[ "${stopped[$tool]:-}" == solve ]] && mode=derive
        echo "== $tool n=$n ($mode)" >&2
        status=0
        tries=1
        [[ "$tool" != sympy ]] && tries="$repeats"
        for _ in $(seq 1 "$tries"); do
            run "$tool" "$n" "$mode" || status=$?
            (( status == 0 )) || break
        done
        if (( status == 124 )); then
            if grep -q '"stage": "solve"' "$out/run.txt"; then
                echo "$tool n=$n: evaluating the result at the state ran out of time" >&2
            elif grep -q '"stage": "derive"' "$out/run.txt"; then
                stopped[$tool]=solve
                echo "{\"tool\": \"$tool\", \"n\": $n, \"stage\": \"solve\", \"timed_out\": $limit}" >>"$results"
            else
                stopped[$tool]=all
                echo "{\"tool\": \"$tool\", \"n\": $n, \"stage\": \"derive\", \"timed_out\": $limit}" >>"$results"
            fi
        elif (( status != 0 )); then
            echo "$tool failed at n=$n with status $status" >&2
        fi
    done
done
load_end="$(cut -d' ' -f1-3 /proc/loadavg)"
cpu="$(lscpu | sed -n 's/^Model name: *//p' | head -n 1)"
machine="$(nproc) cores ($cpu); load average $load_start at the start, $load_end at the end"
"$venv/bin/python" bench/nlink/report.py "$results" "$machine" "$limit"
