"""What the SymPy comparisons share: divan's medians read from its table, and times and ratios
formatted for the Markdown tables of BENCHMARKS.md. Imported by the table step of
bench/compare_core.sh and bench/compare_toolbox.sh (through bench/compare_with_sympy.sh)."""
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
