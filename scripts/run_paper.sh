#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job: every planner on
# the paper's four scenes. Results go to results/paper/<scene>/<planner>/seed-<k>/.
#   scripts/run_paper.sh [SEEDS]     (default: 1)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
# shellcheck source=deps.sh
source "$root/scripts/deps.sh"
hphs_install_deps
hphs_build "$root" hphs-sim
seeds="${1:-1}"
out="$root/results/paper"
status=0
for scene in maze office indoor_1 indoor_2; do
  for planner in hphs frontier; do
    for seed in $(seq 1 "$seeds"); do
      "$root/build/hphs-sim" run --world "$root/worlds/$scene.yaml" --planner "$planner" \
        --seed "$seed" --out "$out/$scene/$planner/seed-$seed" || status=$?
    done
  done
done
echo "results in $out (summary.json, map.png per run)"
exit $status
