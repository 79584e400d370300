#!/usr/bin/env python3
"""results/bench.md from Google Benchmark's JSON (and the last reproduction).

    scripts/bench_report.py build/bench.json [results/paper/summary.csv]

Standard library only.
"""
import csv
import datetime
import json
import os
import statistics
import subprocess
import sys


def ms(b):
    unit = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b.get("time_unit", "ns")]
    return b["real_time"] * unit


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown"


def main():
    data = json.load(open(sys.argv[1]))
    # With repetitions, the medians; otherwise the single runs.
    runs = [b for b in data["benchmarks"] if b.get("aggregate_name") == "median"]
    if not runs:
        runs = [b for b in data["benchmarks"] if b.get("run_type", "iteration") == "iteration"]
    by = {}
    for b in runs:
        by.setdefault(b.get("run_name", b["name"]).split("/")[0], []).append(b)
    out = []
    w = out.append
    w("# Benchmarks")
    w("")
    w(f"Machine: {os.cpu_count()} cores ({cpu_model()}), one thread per run. "
      f"Date: {datetime.date.today().isoformat()}. Made by `scripts/bench.sh`; each figure is the "
      f"median of 3 repetitions (this machine is a VM whose timings drift by 20 % or so between runs).")
    load = data.get("context", {}).get("load_avg")
    if load:
        # Other work on the machine stretches every wall-clock figure below.
        w("")
        w(f"Load average when the benchmarks started (1, 5, 15 min): "
          f"{', '.join(f'{x:.2f}' for x in load)} on {os.cpu_count()} cores.")
    w("")
    targets = []

    def table(name, title, cols=("case", "time (ms)")):
        w(f"## {title}")
        w("")
        w("| " + " | ".join(cols) + " |")
        w("|" + "---|" * len(cols))
        for b in by.get(name, []):
            w(f"| {b.get('label', b['name'])} | {ms(b):.3f} |")
        w("")

    table("BM_LidarScan", "LiDAR scan (16 channels x N columns)")
    table("BM_MapperInsert", "Mapper: insertion of one 16 x 360 scan")
    table("BM_GroundTruthObservable", "Observable-area reference: the sweep, once per run (sim/truth/ground_truth.h)")
    table("BM_ScanMatch", "Scan matcher: one scan against the map of ten scans (opt-in, scan_matching:)")
    table("BM_GridGrowth", "Grid growth")
    table("BM_AStarIndoor2", "A* across indoor 2 (fully known map)")
    table("BM_HphsCycle", "HPHS planner cycle (fixed map and scan)")
    table("BM_HphsLidarSampling", "HPHS LiDAR frontier sampling (Eq. 1-2) on the tiled maze")
    table("BM_HphsImageSampling", "HPHS image frontier sampling, local window")
    table("BM_HphsGlobalImageSearch", "HPHS termination: the global image search over a whole known scene")
    table("BM_HphsArrangement", "HPHS subregion arrangement (Eq. 3-4)")
    table("BM_FullMapFrontierDetection", "Full-map dense frontier detection on the tiled maze")
    table("BM_FrontierCycle", "Frontier baseline cycle (fixed map)")
    loop = by.get("BM_ClosedLoop", [])
    if loop:
        w("## Closed loop (one full exploration, seed 1)")
        w("")
        w("| case | real-time factor | simulated s | planner p99 (ms) |")
        w("|---|---|---|---|")
        for b in loop:
            w(f"| {b.get('label')} | {b['real_time_factor']:.0f} | {b['sim_time_s']:.1f} | {b['planner_ms_p99']:.2f} |")
        w("")
    # Targets of issue 7.
    def get(name, label_part):
        for b in by.get(name, []):
            if label_part in b.get("label", ""):
                return b
        return None

    w("## Targets")
    w("")
    w("| target | measured | met |")
    w("|---|---|---|")
    hphs_rtf = [b["real_time_factor"] for b in loop if "hphs" in b.get("label", "")]
    if hphs_rtf:
        m = statistics.median(hphs_rtf)
        w(f"| closed loop, median real-time factor of HPHS >= 500, each scene >= 300 (issue 18) | "
          f"{m:.0f} ({min(hphs_rtf):.0f} to {max(hphs_rtf):.0f}) | "
          f"{'yes' if m >= 500 and min(hphs_rtf) >= 300 else 'no'} |")
    frontier_rtf = [b["real_time_factor"] for b in loop if "frontier" in b.get("label", "")]
    if frontier_rtf:
        m = statistics.median(frontier_rtf)
        w(f"| closed loop, median real-time factor of the frontier baseline >= 500 (issue 18) | {m:.0f} | "
          f"{'yes' if m >= 500 else 'no'} |")
    hphs_p99 = [b["planner_ms_p99"] for b in loop if "hphs" in b.get("label", "")]
    if hphs_p99:
        w(f"| HPHS planner_ms_p99 <= 2 ms on every paper scene (closed loop; issue 18) | "
          f"{min(hphs_p99):.2f} to {max(hphs_p99):.2f} ms | {'yes' if max(hphs_p99) <= 2 else 'no'} |")
    scans = [ms(b) for b in by.get("BM_LidarScan", []) if "x360" in b.get("label", "")]
    if scans:
        w(f"| LiDAR scan 16 x 360 <= 0.3 ms | {min(scans):.3f} to {max(scans):.3f} ms | {'yes' if max(scans) <= 0.3 else 'no'} |")
    ins = [ms(b) for b in by.get("BM_MapperInsert", [])]
    if ins:
        w(f"| mapper insertion <= 0.2 ms | {max(ins):.3f} ms | {'yes' if max(ins) <= 0.2 else 'no'} |")
    p99 = [b["planner_ms_p99"] for b in loop if "indoor_1 hphs" in b.get("label", "")]
    if p99:
        w(f"| HPHS cycle p99 <= 2 ms on indoor 1 (closed loop) | {p99[0]:.2f} ms | {'yes' if p99[0] <= 2 else 'no'} |")
    c1, c4 = get("BM_HphsCycle", "maze_1x1 path"), get("BM_HphsCycle", "maze_4x4 path")
    f1, f4 = get("BM_FullMapFrontierDetection", "maze_1x1"), get("BM_FullMapFrontierDetection", "maze_4x4")
    if c1 and c4 and f1 and f4:
        r = ms(c4) / ms(c1)
        w(f"| HPHS cycle at 4 x 4 tiles <= 1.5 x at 1 x 1 | {r:.2f} x ({ms(c1):.3f} -> {ms(c4):.3f} ms); "
          f"full-map detection {ms(f4) / ms(f1):.1f} x | {'yes' if r <= 1.5 else 'no'} |")
    if len(sys.argv) > 2 and os.path.exists(sys.argv[2]):
        rows = list(csv.DictReader(open(sys.argv[2])))
        rss = max(float(r["peak_rss_mb"]) for r in rows if r.get("peak_rss_mb"))
        w(f"| peak memory of one run <= 150 MB | {rss:.0f} MB (max over {len(rows)} runs of results/paper) | {'yes' if rss <= 150 else 'no'} |")
    w("")
    print("\n".join(out))


if __name__ == "__main__":
    main()
