#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job: configs/paper.yaml,
# the paper's four scenes x every planner x 10 seeds, into results/paper/
# (runs/<scene>/<planner>/seed-<k>/, summary.csv, table.md, figures).
#   scripts/run_paper.sh [--jobs N] [--resume]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
# shellcheck source=deps.sh
source "$root/scripts/deps.sh"
hphs_install_deps python3-matplotlib python3-numpy
hphs_build "$root" hphs-sim
start=$(date +%s)
"$root/build/hphs-sim" batch "$root/configs/paper.yaml" --out "$root/results/paper" "$@"
echo "run_paper: $(( $(date +%s) - start )) s; the table is $root/results/paper/table.md"
