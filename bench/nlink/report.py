"""The report of bench/compare_nlink.sh: agreement, times, ratios and sizes as Markdown.

Usage: python report.py RESULTS.jsonl MACHINE LIMIT

Agreement: every tool's M, f and accelerations at the shared state against symlab's, and
symlab's accelerations against a numeric solve of its own M·q̈ = f (Gaussian elimination with
partial pivoting here), each as max |a − b| / max |b| over the entries; above 1e-8 is a failure
and makes the exit status 1.
"""

import json
import sys

TOLERANCE = 1e-8
TOOLS = ["symlab", "sympy", "maxima", "symplex"]


def relative_error(values, reference):
    scale = max(abs(value) for value in reference) or 1.0
    return max(abs(a - b) for a, b in zip(values, reference, strict=True)) / scale


def numeric_solve(mass, forcing):
    size = len(forcing)
    rows = [mass[row * size:(row + 1) * size] + [forcing[row]] for row in range(size)]
    for col in range(size):
        pivot = max(range(col, size), key=lambda row: abs(rows[row][col]))
        rows[col], rows[pivot] = rows[pivot], rows[col]
        for row in range(col + 1, size):
            factor = rows[row][col] / rows[col][col]
            rows[row] = [a - factor * b for a, b in zip(rows[row], rows[col])]
    solution = [0.0] * size
    for row in reversed(range(size)):
        known = sum(rows[row][col] * solution[col] for col in range(row + 1, size))
        solution[row] = (rows[row][size] - known) / rows[row][row]
    return solution


def show_time(seconds):
    if seconds is None:
        return "—"
    if seconds >= 1:
        return f"{seconds:.3g} s"
    if seconds >= 1e-3:
        return f"{seconds * 1e3:.3g} ms"
    return f"{seconds * 1e6:.3g} µs"


def main():
    records = [json.loads(line) for line in open(sys.argv[1], encoding="utf-8")]
    machine, limit = sys.argv[2], float(sys.argv[3])
    by_key = {}
    for record in records:
        key = (record["tool"], record["n"], record["stage"])
        known = by_key.get(key)
        # Repeated runs: keep the fastest; values (separate records) are the same in each.
        if known is None or record.get("seconds", float("inf")) < known.get("seconds", float("inf")):
            by_key[key] = record
    for (tool, n, stage), record in list(by_key.items()):
        if stage == "solve_values" and (tool, n, "solve") in by_key:
            by_key[(tool, n, "solve")] = {**by_key[(tool, n, "solve")], **record, "stage": "solve"}
    ns = sorted({record["n"] for record in records})
    versions = {r["tool"]: r["version"] for r in records if "version" in r}

    failures = []
    worst = {}
    for n in ns:
        reference = by_key.get(("symlab", n, "derive"))
        solved = by_key.get(("symlab", n, "solve"))
        if reference is None:
            continue
        if solved is not None:
            numeric = numeric_solve(reference["mass"], reference["forcing"])
            error = relative_error(solved["accelerations"], numeric)
            worst["symlab (vs numeric solve)"] = max(worst.get("symlab (vs numeric solve)", 0), error)
            if error > TOLERANCE:
                failures.append(f"symlab n={n}: accelerations vs numeric solve {error:.2e}")
        for tool in TOOLS[1:]:
            derived = by_key.get((tool, n, "derive"))
            if derived is not None and "mass" in derived:
                for part in ("mass", "forcing"):
                    error = relative_error(derived[part], reference[part])
                    worst[tool] = max(worst.get(tool, 0), error)
                    if error > TOLERANCE:
                        failures.append(f"{tool} n={n}: {part} {error:.2e}")
            other = by_key.get((tool, n, "solve"))
            if other is not None and "accelerations" in other and solved is not None:
                error = relative_error(other["accelerations"], solved["accelerations"])
                worst[tool] = max(worst.get(tool, 0), error)
                if error > TOLERANCE:
                    failures.append(f"{tool} n={n}: accelerations {error:.2e}")

    print(f"Machine: {machine}.")
    print("Versions: " + ", ".join(f"{tool} {version}" for tool, version in sorted(versions.items()))
          + f"; time limit {limit:g} s per tool and n; every (tool, n) a fresh process; "
          "times are the fastest of the repeats.")
    print()
    print("Agreement at the shared state (max relative difference to symlab; symlab to a numeric "
          "solve of its M·q̈ = f): " + ", ".join(f"{tool} {error:.1e}" for tool, error in worst.items())
          + (" — all within 1e-8." if not failures else " — FAILED: " + "; ".join(failures)))

    for stage, title in (("derive", "(a) deriving M(q)·q̈ = f"),
                         ("solve", "(b) deriving and solving for q̈")):
        print()
        print(f"{title}:")
        print()
        print("| n | symlab | SymPy | Maxima | symplex | SymPy / symlab | "
              "min(Maxima, symplex) / symlab |")
        print("|---:|---:|---:|---:|---:|---:|---:|")
        for n in ns:
            cells, times = [], {}
            for tool in TOOLS:
                record = by_key.get((tool, n, stage))
                if record is None:
                    cells.append("—")
                elif "timed_out" in record:
                    times[tool] = ("more than", limit)
                    cells.append(f"> {limit:g} s")
                elif "error" in record:
                    cells.append("error")
                else:
                    times[tool] = ("exactly", record["seconds"])
                    cells.append(show_time(record["seconds"]))

            def ratio(tools):
                own = times.get("symlab")
                others = [times[tool] for tool in tools if tool in times]
                if own is None or own[0] != "exactly" or not others:
                    return "—"
                best = min(others, key=lambda item: item[1])
                prefix = "> " if best[0] == "more than" else ""
                return f"{prefix}{best[1] / own[1]:.3g}×"

            print(f"| {n} | " + " | ".join(cells) + f" | {ratio(['sympy'])} | "
                  f"{ratio(['maxima', 'symplex'])} |")

    print()
    print("Size of the accelerations: symlab's expression graph (distinct operations) and the "
          "same written out as a tree; SymPy's and symplex's `count_ops` of their results:")
    print()
    print("| n | symlab graph | symlab tree | SymPy count_ops | symplex count_ops |")
    print("|---:|---:|---:|---:|---:|")
    for n in ns:
        solved = by_key.get(("symlab", n, "solve"), {})
        size = by_key.get(("sympy", n, "size"), {})
        other = by_key.get(("symplex", n, "solve"), {})
        graph = solved.get("operations_graph", "—")
        tree = solved.get("operations_tree")
        print(f"| {n} | {graph} | {f'{tree:.3g}' if tree is not None else '—'} | "
              f"{size.get('operations_tree', '—')} | {other.get('operations_tree', '—')} |")
    if failures:
        sys.exit(1)


if __name__ == "__main__":
    main()
