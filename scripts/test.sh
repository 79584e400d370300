#!/usr/bin/env bash
# Installs what is missing, builds (Release, build/) and runs every test.
#   scripts/test.sh
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
# shellcheck source=deps.sh
source "$root/scripts/deps.sh"
hphs_install_deps
hphs_build "$root"
cd "$root/build"
ctest --output-on-failure -j"$(nproc)"
