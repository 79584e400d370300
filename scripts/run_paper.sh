#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job: configs/paper.yaml,
# the paper's four scenes x every planner x 10 seeds.
#   scripts/run_paper.sh [--out DIR] [--jobs N] [--resume]
#       writes a scratch reproduction, out/paper/ by default (git ignores out/)
#   scripts/run_paper.sh --refresh [--jobs N]
#       re-makes the committed results/paper/ (runs/<scene>/<planner>/seed-<k>/,
#       summary.csv, table.md, figures); the old folder is moved aside first
#       and restored if the batch fails
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="$root/out/paper"
refresh=0
args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --refresh) refresh=1 ;;
    --out) out="$2"; shift ;;
    *) args+=("$1") ;;
  esac
  shift
done
# shellcheck source=deps.sh
source "$root/scripts/deps.sh"
hphs_install_deps python3-matplotlib python3-numpy
hphs_build "$root" hphs-sim
start=$(date +%s)
if [ "$refresh" -eq 1 ]; then
  out="$root/results/paper"
  aside="$root/results/.paper-before-refresh"
  if [ -e "$aside" ]; then echo "run_paper: $aside exists (an earlier refresh failed?); move it first" >&2; exit 2; fi
  [ -e "$out" ] && mv "$out" "$aside"
  restore() { rm -rf "$out"; if [ -e "$aside" ]; then mv "$aside" "$out"; fi; }
  # Stopped (Ctrl-C, kill, a closed terminal) or failed: the old folder comes back.
  trap 'restore; echo "run_paper: interrupted; results/paper is as it was" >&2; exit 130' INT TERM HUP
  if ! "$root/build/hphs-sim" batch "$root/configs/paper.yaml" --out "$out" "${args[@]}"; then
    restore
    echo "run_paper: the batch failed; results/paper is as it was" >&2
    exit 1
  fi
  trap - INT TERM HUP
  rm -rf "$aside"
else
  "$root/build/hphs-sim" batch "$root/configs/paper.yaml" --out "$out" "${args[@]}"
fi
echo "run_paper: $(( $(date +%s) - start )) s; the table is $out/table.md"
