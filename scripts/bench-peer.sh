#!/usr/bin/env bash
# The three.js peer (../shared/peers/threejs: three.js on SwiftShader in
# headless Chromium) and vedute-bench --model (lavapipe) on the same
# make_city.py files, in one run, several rounds to show the spread, as the
# peer's compare.sh does; writes the table into BENCHMARKS.md between its
# bench-peer markers (scripts/bench_tables.py --peer), so a rerun replaces it.
#
# usage: scripts/bench-peer.sh [BUILD_DIR]      (default: build)
# env:   RUNS (3) rounds, FRAMES (10) timed frames a file and round,
#        PEER_DIR (../shared/peers/threejs), WORK (/tmp/vedute-peer: the
#        peer's writable copy, its node_modules, the cities and the reports),
#        CHROMIUM (/usr/bin/chromium), BENCHMARKS (BENCHMARKS.md; "-" prints
#        the table instead), FILES (the make_city.py files, named
#        city_<buildings>_<block|building|city>.glb).
# Skips with one line (exit 0) where node, npm, Chromium or the peer is
# missing or npm install fails (no network). Chromium:
# scripts/install-deps.sh --peer-bench.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
peer="${PEER_DIR:-$root/../shared/peers/threejs}"
work="${WORK:-/tmp/vedute-peer}"
runs="${RUNS:-3}"
frames="${FRAMES:-10}"
chromium="${CHROMIUM:-/usr/bin/chromium}"
benchmarks="${BENCHMARKS:-$root/BENCHMARKS.md}"
bench="$build/apps/vedute-bench"

. "$root/scripts/peer_checks.sh"
peer_checks bench-peer "$chromium" "$bench" "$peer/bench.mjs"

mkdir -p "$work/cities"
peer_install "$peer" "$work"
# Only the faces+edges mode is compared.
peer_faces_edges_only "$work/peer/bench.mjs" '\n\]'

# The issue's files (city_<buildings>_<batch>.glb); FILES="a.glb b.glb" for others.
read -r -a files <<<"${FILES:-city_1000_block.glb city_10000_block.glb city_10000_building.glb city_10000_city.glb}"
for f in "${files[@]}"; do
  [ -f "$work/cities/$f" ] && continue
  IFS=_ read -r _ n batch <<<"${f%.glb}"
  python3 "$work/peer/make_city.py" --buildings "$n" --seed 1 --batch "$batch" --out "$work/cities/$f" >/dev/null
done

out="$work/results"
rm -rf "$out"
mkdir -p "$out"
load() { cut -d' ' -f1 /proc/loadavg; }
load_before=$(load)
list=$(IFS=,; echo "${files[*]}")
for r in $(seq 1 "$runs"); do
  mkdir -p "$out/run$r"
  echo "bench-peer: round $r/$runs: three.js"
  CITY_DIR="$work/cities" SHOT_DIR="$out/run$r/shots" CHROMIUM="$chromium" \
    node "$work/peer/bench.mjs" --frames "$frames" --aa 0 --cities "$list" --results "$out/run$r/three.md" \
    >"$out/run$r/three.log" 2>&1 || echo "bench-peer: three.js failed in round $r (see $out/run$r/three.log)"
  for f in "${files[@]}"; do
    echo "bench-peer: round $r/$runs: vedute-bench $f"
    LP_NUM_THREADS=2 "$bench" --model "$work/cities/$f" --warmup 3 --frames "$frames" --quiet --compare direct \
      --json "$out/run$r/vedute_${f%.glb}.json" >"$out/run$r/vedute_${f%.glb}.log" 2>&1 ||
      echo "bench-peer: vedute-bench failed on $f in round $r (see $out/run$r/vedute_${f%.glb}.log)"
  done
done
load_after=$(load)

python3 - "$out" "$runs" "$frames" "$load_before" "$load_after" "$chromium" "$root" "${files[@]}" <<'PY'
import datetime, glob, json, os, subprocess, sys
out, runs, frames, before, after, chromium, root, *files = sys.argv[1:]
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
mem = next((int(l.split()[1]) for l in open("/proc/meminfo") if l.startswith("MemTotal")), 0)
dev, others, three = "?", [], "?"
for p in sorted(glob.glob(f"{out}/run*/vedute_*.json")):
    d = json.load(open(p))["device"]
    dev = f"{d['name']}, {d['driver']}"
for p in sorted(glob.glob(f"{out}/run*/three.json")):
    for r in json.load(open(p)):
        if "othersCores" in r:
            others.append(r["othersCores"])
try:
    three = json.load(open(f"{out}/../peer/node_modules/three/package.json"))["version"]
except OSError:
    pass
git = subprocess.run(["git", "-C", root, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
info = {
    "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
    "git": git or "?", "runs": int(runs), "frames": int(frames), "files": files,
    "machine": f"{cpu}, {os.cpu_count()} cores, {mem / 2**20:.0f} GiB",
    "vedute_device": dev, "three": f"r{three.split('.')[1]}" if three.count(".") == 2 else three,
    "chromium": subprocess.run([chromium, "--version"], capture_output=True, text=True).stdout.strip() or chromium,
    "load_before": before, "load_after": after,
    "others": (f"{min(others):.2f}–{max(others):.2f}" if others else "?"),
}
json.dump(info, open(f"{out}/info.json", "w"), indent=1)
PY

if [ "$benchmarks" = "-" ]; then
  python3 "$root/scripts/bench_tables.py" --peer "$out"
else
  python3 "$root/scripts/bench_tables.py" --peer "$out" --into "$benchmarks"
  echo "bench-peer: wrote the table into $benchmarks (reports in $out)"
fi
