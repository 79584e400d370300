#!/usr/bin/env bash
# Fuzzes every loader with libFuzzer (clang, ASan + UBSan) for a bounded time.
#   scripts/fuzz.sh [SECONDS] [TARGET...]   default: 60 s each, every target
# Targets: world config batch regression map_yaml map_image sdf model_config mesh (tests/fuzz/).
# Each starts from its committed seeds in tests/fuzz/corpus/<target>/ and
# grows a working corpus in build-fuzz/corpus/<target>/. A crash, a leak, a
# timeout or an out-of-memory is saved under build-fuzz/crashes/<target>/ and
# the script exits 1; copy the input into tests/fuzz/corpus/<target>/ once
# fixed, so the corpus replay test (FuzzCorpus) keeps it as a regression.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(world config batch regression map_yaml map_image sdf model_config mesh)
# shellcheck source=deps.sh
source "$root/scripts/deps.sh"
hphs_install_deps clang libclang-rt-14-dev
dir="$root/build-fuzz"
CC=clang CXX=clang++ cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHPHS_FUZZ=ON \
  -DHPHS_BUILD_TESTS=ON >/dev/null
cmake --build "$dir" -j"$(nproc)" --target "${targets[@]/#/fuzz_}"
export LSAN_OPTIONS="suppressions=$root/tests/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
failed=()
for t in "${targets[@]}"; do
  mkdir -p "$dir/corpus/$t" "$dir/crashes/$t"
  echo "fuzz: $t for ${seconds} s"
  if ! "$dir/tests/fuzz_$t" "$dir/corpus/$t" "$root/tests/fuzz/corpus/$t" \
      -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
      -artifact_prefix="$dir/crashes/$t/" -print_final_stats=1 >"$dir/$t.log" 2>&1; then
    failed+=("$t")
    tail -40 "$dir/$t.log"
  fi
  grep -E "^stat::number_of_executed_units|^stat::new_units_added" "$dir/$t.log" | tr '\n' ' '
  echo
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: FAILED: ${failed[*]} (inputs in $dir/crashes/)" >&2
  exit 1
fi
echo "fuzz: ${#targets[@]} targets, ${seconds} s each, no crash"
