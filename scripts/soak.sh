#!/usr/bin/env bash
# Soak: HPHS and the frontier baseline on N generated worlds (mazes, rooms
# and hazards of varying size), each run under a wall-clock watchdog. Every run
# must end with a status (complete, timeout or stuck), no crash, no hang,
# no NaN in its outputs. Prints the completion distribution.
#   scripts/soak.sh N [OUT_DIR]     (N = 200 for the full soak)
set -euo pipefail
n="${1:?usage: scripts/soak.sh N [OUT_DIR]}"
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${2:-$root/build/soak}"
exe="$root/build/hphs-sim"
watchdog_s=300
[ -x "$exe" ] || { echo "soak: build first (scripts/test.sh)"; exit 1; }
# Only a folder an earlier soak made (it holds .hphs-soak) is replaced.
if [ -e "$out" ] && [ ! -f "$out/.hphs-soak" ]; then
  echo "soak: $out exists and was not made by soak.sh; give another OUT_DIR" >&2
  exit 2
fi
rm -rf "$out"
mkdir -p "$out/worlds"
: > "$out/.hphs-soak"
for i in $(seq 1 "$n"); do
  kind=$(case $((i % 3)) in 0) echo hazards ;; 1) echo maze ;; *) echo rooms ;; esac)
  w=$((15 + (i * 7) % 26))
  h=$((12 + (i * 5) % 19))
  "$exe" generate --kind "$kind" --seed "$i" --size "${w}x${h}" --out "$out/worlds/w$i.yaml" >/dev/null
done
run_one() {  # world-index planner
  local i="$1" p="$2" rc=0
  timeout "$watchdog_s" "$exe" run --world "$out/worlds/w$i.yaml" --planner "$p" --seed "$i" --max-time 1200 \
    --quiet --out "$out/runs/$p/w$i" 2>"$out/runs/$p-w$i.err" || rc=$?
  echo "$i $p $rc" >> "$out/exits.txt"
}
export -f run_one
export exe out watchdog_s
mkdir -p "$out/runs"
: > "$out/exits.txt"
for i in $(seq 1 "$n"); do echo "$i hphs"; echo "$i frontier"; done | xargs -P "$(nproc)" -n 2 bash -c 'run_one "$0" "$1"'
python3 - "$out" <<'PY'
import json, math, os, sys
out = sys.argv[1]
bad = []
stats = {}
for line in open(os.path.join(out, "exits.txt")):
    i, p, rc = line.split()
    rc = int(rc)
    s = os.path.join(out, "runs", p, "w" + i, "summary.json")
    if rc == 124:
        bad.append(f"w{i} {p}: HANG (watchdog)")
        continue
    if rc not in (0, 3, 4) or not os.path.exists(s):
        bad.append(f"w{i} {p}: exit {rc} (crash or error; see {out}/runs/{p}-w{i}.err)")
        continue
    text = open(s).read()
    if "nan" in text.lower() or "inf" in text.lower():
        bad.append(f"w{i} {p}: NaN or inf in summary.json")
    d = json.loads(text)
    stats.setdefault(p, []).append((d["status"], d["completion"]))
for p, rows in sorted(stats.items()):
    c = sorted(x[1] for x in rows)
    st = {k: sum(1 for x in rows if x[0] == k) for k in ("complete", "timeout", "stuck")}
    q = lambda f: c[min(len(c) - 1, int(f * len(c)))]
    print(f"{p}: {len(rows)} runs, status {st}, completion min {c[0]:.3f} p10 {q(0.1):.3f} "
          f"median {q(0.5):.3f} mean {sum(c) / len(c):.3f}; below 0.95: {sum(1 for x in c if x < 0.95)}")
for b in bad:
    print("PROBLEM", b)
print(f"soak: {len(bad)} problem(s)")
sys.exit(1 if bad else 0)
PY
