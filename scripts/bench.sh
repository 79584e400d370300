#!/usr/bin/env bash
# Builds and runs the benchmarks (tests/bench/) and the Python API's
# (scripts/bench_python.py), then writes results/bench.md with the figures,
# the machine and the date.   scripts/bench.sh
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
# shellcheck source=deps.sh
source "$root/scripts/deps.sh"
hphs_install_deps
hphs_build "$root"
cd "$root"
json="$root/build/bench.json"
"$root/build/tests/hphs_bench" --benchmark_out="$json" --benchmark_out_format=json --benchmark_min_time=0.3 \
  --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
python3 "$root/scripts/bench_report.py" "$json" "$root/results/paper/summary.csv" > "$root/results/bench.md.tmp"
# The Python API's figures (binding overhead, env speed, the Python frontier
# example beside the C++ one), when the module was built.
if [ -d "$root/build/python/hphs_sim" ]; then
  /usr/bin/python3 "$root/scripts/bench_python.py" "$root/build" >> "$root/results/bench.md.tmp"
fi
mv "$root/results/bench.md.tmp" "$root/results/bench.md"
echo "written: results/bench.md"
