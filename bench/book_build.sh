#!/usr/bin/env bash
# Times the book build: a cold build (no cache, no compiled chapter
# programs), a warm build with nothing changed, and a build after editing one chapter (a new
# block appended to book/introduction.md), each with wall time and peak memory from
# /usr/bin/time -v, and the CLI's own timing report (target/symlab/last-build.json) after each.
#
# Usage: bench/book_build.sh   (from anywhere; honours CARGO_TARGET_DIR)
# It works on a copy of the committed tree (git archive HEAD) in
# $CARGO_TARGET_DIR/bench-book/repo, with the chapter programs compiled in
# $CARGO_TARGET_DIR/bench-book/target (emptied first: the cold build compiles the engine for
# the chapters from scratch, minutes on a busy 2-core machine), so the work tree is untouched.
# BOOK_BUILD_KEEP_COLD=1 skips emptying it (a "cold" build then only lacks the cache).
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
target="${CARGO_TARGET_DIR:-$repo/target}"
work="$target/bench-book"
copy="$work/repo"
chapters_target="$work/target"

echo "== cargo build --release -p symlab-cli" >&2
(cd "$repo" && cargo build --release -p symlab-cli --quiet)
symlab="$target/release/symlab"

rm -rf "$copy"
mkdir -p "$copy"
git -C "$repo" archive HEAD | tar -x -C "$copy"
if [[ -z "${BOOK_BUILD_KEEP_COLD:-}" ]]; then
    rm -rf "$chapters_target"
fi
mkdir -p "$chapters_target"

# build LABEL: one `symlab build` in the copy under /usr/bin/time -v; prints a table row.
build() {
    local label="$1"
    (cd "$copy" && CARGO_TARGET_DIR="$chapters_target" /usr/bin/time -v "$symlab" build) \
        >"$work/$label.out" 2>"$work/$label.time"
    local wall memory
    wall="$(sed -n 's/^\s*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$work/$label.time")"
    memory="$(sed -n 's/^\s*Maximum resident set size (kbytes): //p' "$work/$label.time")"
    cp "$copy/target/symlab/last-build.json" "$work/$label.json"
    python3 - "$label" "$wall" "$memory" "$work/$label.json" <<'PY'
import json
import sys

label, wall, memory, path = sys.argv[1:]
report = json.load(open(path, encoding="utf-8"))
minutes, _, seconds = wall.rpartition(":")
wall_seconds = float(seconds) + 60 * float(minutes or 0)
statuses = {}
for chapter in report["chapters"]:
    statuses[chapter["status"]] = statuses.get(chapter["status"], 0) + 1
ran = ", ".join(f"{count} {status}" for status, count in sorted(statuses.items()))
run = sum(chapter["run_seconds"] for chapter in report["chapters"])
print(f"| {label} | {wall_seconds:.2f} s | {int(memory) / 1024:.0f} MiB | "
      f"{report['compile_seconds']:.2f} s | {run:.2f} s | {report['total_seconds']:.2f} s | {ran} |")
PY
}

load_start="$(cut -d' ' -f1-3 /proc/loadavg)"
echo "| build | wall time | peak memory | compile (report) | run (report) | preprocessor total (report) | chapters |"
echo "|---|---:|---:|---:|---:|---:|---|"
build cold
build warm
cat >>"$copy/book/introduction.md" <<'MD'

```rust,symlab
// Added by bench/book_build.sh: an edit of one chapter's blocks.
let bench_edit = 6 * 7;
println!("{bench_edit}");
```
MD
build one-edit
load_end="$(cut -d' ' -f1-3 /proc/loadavg)"
echo
echo "Load average $load_start at the start, $load_end at the end; $(nproc) cores."
