#!/usr/bin/env python3
"""Writes results/regression.yaml from a committed reproduction.

    scripts/make_regression.py [SOURCE ...] [results/regression.yaml]

SOURCE is a batch folder with a summary.csv; by default results/paper (the
paper's planners) and results/python (the example Python planner, which the
CI regression runs too). The argument ending in .yaml is the output.
For each scene and planner, from the sources' runs with the seeds the
CI regression uses (configs/regression.yaml: 1 and 2):
  completion_floor   = lowest completion of those runs - 0.005
  distance_ceiling_m = 1.15 x their mean distance
The runs are deterministic, so on an unchanged tree CI sees the same
figures; the margins leave room for small intended changes and catch a
planner made worse. Standard library only.
"""
import csv
import sys
from collections import defaultdict

SEEDS = {"1", "2"}
FLOOR_MARGIN = 0.005
CEILING_FACTOR = 1.15


def main():
    args = sys.argv[1:]
    dsts = [a for a in args if a.endswith(".yaml")]
    dst = dsts[-1] if dsts else "results/regression.yaml"
    sources = [a for a in args if not a.endswith(".yaml")] or ["results/paper", "results/python"]
    runs = defaultdict(list)
    order = []
    for src in sources:
        with open(f"{src}/summary.csv", newline="") as f:
            for r in csv.DictReader(f):
                if r["seed"] not in SEEDS:
                    continue
                key = (r["scene"], r["planner"])
                if key in runs and runs[key][0]["_src"] != src:
                    continue  # a planner both sources ran: the first source's runs are the limits
                if key not in runs:
                    order.append(key)
                r["_src"] = src
                runs[key].append(r)
    scenes = list(dict.fromkeys(s for s, _ in order))
    order.sort(key=lambda k: scenes.index(k[0]))  # stable: each scene's planners in source order
    src = " and ".join(f"{s}/summary.csv" for s in sources)
    lines = [
        "# CI regression limits, made by scripts/make_regression.py from " + src,
        f"# (seeds 1 and 2): completion_floor = lowest completion - {FLOOR_MARGIN},",
        f"# distance_ceiling_m = {CEILING_FACTOR} x mean distance. Checked by tests/regression.sh.",
        f"margin_note: 'floor: min completion - {FLOOR_MARGIN}; ceiling: {CEILING_FACTOR} x mean distance'",
        f"source: {' + '.join(sources)}",
        "# check compares only these seeds' runs, so it reads a 10-seed reproduction like with like",
        "seeds: [" + ", ".join(sorted(SEEDS, key=int)) + "]",
        "limits:",
    ]
    scene = None
    for s, p in order:
        rs = runs[(s, p)]
        floor = min(float(r["completion"]) for r in rs) - FLOOR_MARGIN
        ceiling = CEILING_FACTOR * sum(float(r["distance_m"]) for r in rs) / len(rs)
        if s != scene:
            lines.append(f"  {s}:")
            scene = s
        lines.append(f"    {p}: {{completion_floor: {floor:.4f}, distance_ceiling_m: {ceiling:.1f}}}")
    with open(dst, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"{dst}: {len(order)} scene/planner limits")


if __name__ == "__main__":
    main()
