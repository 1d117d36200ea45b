"""The toolbox comparison's table: divan's medians against SymPy's best cold times."""
import json
import sys

from divan_table import divan_medians, ratio, show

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
