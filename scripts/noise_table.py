#!/usr/bin/env python3
"""Tables of a noise batch (configs/noise_batch.yaml) for the README.

    scripts/noise_table.py results/noise/summary.csv > results/noise/noise_table.md

A method's label there is <planner>_<level> (odometry drift and sensor faults
of configs/noise/<level>.yaml) or <planner>_<level>_sm (the same with the
scan matcher). One table per level: a row per scene and planner, the mean
over the seeds of completion (against the observable area), distance, final
pose error and map accuracy (occupied / free, issue 19's fields), without
and with scan matching side by side, and how many runs ended `complete`.
Standard library only.
"""
import csv
import sys
from collections import OrderedDict, defaultdict

LEVELS = ["mild", "typical", "harsh"]


def split_label(label):
    """'tare_typical_sm' -> ('tare', 'typical', True)."""
    sm = label.endswith("_sm")
    core = label[:-3] if sm else label
    for level in LEVELS:
        if core.endswith("_" + level):
            return core[: -len(level) - 1], level, sm
    return None


def mean(rows, key):
    return sum(float(r[key]) for r in rows) / len(rows)


def cell(rows):
    if not rows:
        return "| | | | | "
    done = sum(1 for r in rows if r["status"] == "complete")
    worst = min(float(r["completion"]) for r in rows)
    return (f"| {done}/{len(rows)} | {100 * mean(rows, 'completion'):.2f} ({100 * worst:.1f}) "
            f"| {mean(rows, 'distance_m'):.0f} | {mean(rows, 'final_pose_error_m'):.2f} "
            f"| {mean(rows, 'map_occupied_accuracy'):.2f} / {mean(rows, 'map_free_accuracy'):.3f} ")


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else "results/noise/summary.csv"
    groups = defaultdict(list)
    scenes, planners, seeds = OrderedDict(), OrderedDict(), set()
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            parts = split_label(r["planner"])
            if parts is None:
                continue
            planner, level, sm = parts
            scenes[r["scene"]] = None
            planners[planner] = None
            seeds.add(int(r["seed"]))
            groups[(level, r["scene"], planner, sm)].append(r)
    seed_text = ", ".join(str(s) for s in sorted(seeds))
    out = [f"Means over seeds {seed_text}; completion in % of the observable area, (lowest); "
           "distance in m; final pose error in m; map accuracy occupied / free; "
           "`done`: runs that ended `complete`.", ""]
    for level in LEVELS:
        if not any(k[0] == level for k in groups):
            continue
        out.append(f"**{level}** (configs/noise/{level}.yaml)")
        out.append("")
        out.append("| scene | planner | done | completion | distance | pose error | map accuracy "
                   "| done (sm) | completion (sm) | distance (sm) | pose error (sm) | map accuracy (sm) |")
        out.append("|---|---|---|---|---|---|---|---|---|---|---|---|")
        for scene in scenes:
            for planner in planners:
                off = groups.get((level, scene, planner, False), [])
                on = groups.get((level, scene, planner, True), [])
                if not off and not on:
                    continue
                out.append(f"| {scene} | {planner} " + cell(off) + cell(on) + "|")
        out.append("")
    sys.stdout.write("\n".join(out))


if __name__ == "__main__":
    main()
