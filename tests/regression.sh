#!/usr/bin/env bash
# CI regression: every planner (hphs, frontier, tdle, tare, oracle, the Python example) on the four paper scenes
# with 2 seeds (configs/regression.yaml), checked against the limits in
# results/regression.yaml. Fails naming scene, planner, seed and figure.
#   tests/regression.sh HPHS_SIM OUT_DIR
set -euo pipefail
exe="$1"
out="$2"
root="$(cd "$(dirname "$0")/.." && pwd)"
rm -rf "$out"
"$exe" batch "$root/configs/regression.yaml" --out "$out" --jobs 2
"$exe" check "$root/results/regression.yaml" "$out"
