#!/usr/bin/env bash
# Installs the Debian 12 packages hphs-sim needs, if any is missing.
# Sourced by test.sh and run_paper.sh. As root it runs apt-get; otherwise it
# prints the exact command to run and exits non-zero.
HPHS_PACKAGES=(
  cmake g++ make pkg-config
  libbox2d-dev libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libopencv-dev libtinyxml2-dev libstb-dev libassimp-dev
  libgtest-dev libbenchmark-dev
  python3-dev python3-numpy pybind11-dev python3-pytest
)

# hphs_install_deps [EXTRA_PACKAGE...]
hphs_install_deps() {
  local missing=()
  for p in "${HPHS_PACKAGES[@]}" "$@"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return 0
  fi
  local cmd="apt-get install -y --no-install-recommends ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "hphs-sim: missing Debian packages; run as root:" >&2
    echo "  apt-get update && $cmd" >&2
    exit 1
  fi
  echo "hphs-sim: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  # shellcheck disable=SC2086
  apt-get install -y -qq --no-install-recommends ${missing[*]} >/dev/null
}

# hphs_build ROOT [TARGET]: configures build/ (Release, tests on) and builds
# TARGET, or everything.
hphs_build() {
  local root="$1"
  cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DHPHS_BUILD_TESTS=ON >/dev/null
  if [ $# -ge 2 ]; then
    cmake --build "$root/build" -j"$(nproc)" --target "$2"
  else
    cmake --build "$root/build" -j"$(nproc)"
  fi
}
