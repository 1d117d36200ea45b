"""The engine-core comparison's table: divan's cold and warm medians against SymPy's."""
import json
import sys

from divan_table import divan_medians, ratio, show

medians = divan_medians(sys.argv[1])
records = [json.loads(line) for line in open(sys.argv[2], encoding="utf-8")]
print(f"Machine: {sys.argv[3]}.")
print(f"SymPy {records[0]['sympy']}; symlab: divan median; SymPy: timeit best of N;")
print("ratio = SymPy / symlab; the goal (>= 50×) is judged on the cold columns.")
print()
print("| operation | symlab cold | SymPy cold | ratio cold | goal | "
      "symlab warm | SymPy warm | ratio warm |")
print("|---|---:|---:|---:|:-:|---:|---:|---:|")
for record in records:
    name = record["operation"]
    # An operation without arena work (gcd) has one bench for both columns.
    cold = medians.get(f"{name}_cold", medians.get(name))
    warm = medians.get(f"{name}_warm", medians.get(name))
    if cold is None:
        goal = "not measured"
    else:
        goal = "met" if record["cold_s"] / cold >= 50 else "missed"
    print(f"| {name} | {show(cold)} | {show(record['cold_s'])} | "
          f"{ratio(record['cold_s'], cold)} | {goal} | {show(warm)} | "
          f"{show(record['warm_s'])} | {ratio(record['warm_s'], warm)} |")
