#!/usr/bin/env bash
# Installs what is missing, builds (Release, build/) and runs every test.
#   scripts/test.sh              the whole suite, regression included
#   scripts/test.sh --sanitize   ASan + UBSan build in build-sanitize/: the unit
#                                tests and one short closed-loop run
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
# shellcheck source=deps.sh
source "$root/scripts/deps.sh"
hphs_install_deps
if [ "${1:-}" = "--sanitize" ]; then
  dir="$root/build-sanitize"
  cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHPHS_SANITIZE=ON -DHPHS_BUILD_TESTS=ON >/dev/null
  cmake --build "$dir" -j"$(nproc)" --target hphs_tests hphs-sim
  # Leaks inside OpenCV's and Assimp's process-lifetime state are not ours.
  export LSAN_OPTIONS="suppressions=$root/tests/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  cd "$dir"
  ctest --output-on-failure -j"$(nproc)" -LE regression
  "$dir/hphs-sim" run --world "$root/worlds/maze.yaml" --planner hphs --seed 1 --max-time 60 --quiet \
    --out "$dir/sanitize-run" --overwrite || [ $? -eq 3 ]
  echo "sanitize: unit tests and a 60 s closed-loop run clean"
  exit 0
fi
hphs_build "$root"
cd "$root/build"
ctest --output-on-failure -j"$(nproc)"
