#!/usr/bin/env bash
# Times a newcomer's first `cargo run --release`, from an empty cargo home (every crate is
# downloaded) and an empty target directory, up to a finished book (site and PDF), in the
# parts BENCHMARKS.md reports: download, dependency build, our crates, and the book run (its
# chapter-program compile from last-build.json, the rest running blocks and rendering).
#
# Usage: bench/first_build.sh [WORK]   (WORK defaults to a new directory under /tmp)
# It clones the committed tree (HEAD) into WORK/clone, so the work tree is untouched, and
# keeps cargo's timing report in WORK/target/cargo-timings/. Run it on an otherwise idle
# machine: the figures are wall times.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
work="${1:-$(mktemp -d /tmp/symlab-first-build.XXXXXX)}"
rm -rf "$work/clone" "$work/target" "$work/cargo-home"
mkdir -p "$work"
git clone --quiet --no-hardlinks "$repo" "$work/clone"
cd "$work/clone"

export CARGO_HOME="$work/cargo-home"
export CARGO_TARGET_DIR="$work/target"
export CARGO_TERM_COLOR=never

seconds() { date +%s.%N; }

started=$(seconds)
cargo fetch --locked --quiet
fetched=$(seconds)
cargo build --release --locked --timings --quiet
built=$(seconds)
"$CARGO_TARGET_DIR/release/symlab" build --quiet
finished=$(seconds)

python3 - "$CARGO_TARGET_DIR" "$work/clone" "$started" "$fetched" "$built" "$finished" <<'PYTHON'
import glob, json, re, sys

target, clone, started, fetched, built, finished = sys.argv[1], sys.argv[2], *map(float, sys.argv[3:])
report = sorted(glob.glob(f"{target}/cargo-timings/cargo-timing-*.html"))[-1]
html = open(report, encoding="utf-8").read()
units = json.loads(re.search(r"const UNIT_DATA = (\[.*?\]);\n", html, re.S).group(1))
ours = ("symlab", "mdbook-symlab")
dependencies_done = max(
    unit["start"] + unit["duration"]
    for unit in units
    if not unit["name"].startswith(ours)
)
build = built - fetched
# The build report lies below the book root, the chapter programs below CARGO_TARGET_DIR.
book = json.load(open(f"{clone}/target/symlab/last-build.json"))
chapter_compile = book["compile_seconds"]
book_total = finished - built

def minutes(value):
    return f"{int(value // 60)} min {value % 60:04.1f} s"

rows = [
    ("download (cargo fetch)", fetched - started),
    ("dependency build", dependencies_done),
    ("our crates (after the last dependency)", build - dependencies_done),
    ("book: chapter programs compiled", chapter_compile),
    ("book: blocks run, HTML and PDF rendered", book_total - chapter_compile),
    ("total", finished - started),
]
print("| part | wall time |")
print("|---|---|")
for name, value in rows:
    print(f"| {name} | {minutes(value)} |")
print()
print("Longest dependency units (seconds):")
for unit in sorted(units, key=lambda unit: -unit["duration"])[:10]:
    print(f"  {unit['name']} {unit['duration']:.0f}")
PYTHON
