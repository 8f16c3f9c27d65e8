#!/usr/bin/env bash
# Edge pass throughput: vertex-pulled strokes vs the same strokes from a
# pre-expanded vertex buffer, at 1280x720, for 10k and 100k buildings.
# Prints one line per run; the numbers in BENCHMARKS.md come from here.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
capture="${VEDUTE_CAPTURE:-$root/build/apps/vedute-capture}"
export LP_NUM_THREADS="${LP_NUM_THREADS:-2}"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
printf "%-9s %-9s %10s %12s %12s %14s\n" buildings source edges "edges ms" "tone ms" "quads/s"
for n in ${VEDUTE_BENCH_SIZES:-10000 100000}; do
  for rep in 1 2; do
    for src in pulled expanded; do
      "$capture" --quiet --buildings "$n" --seed 7 --width 1280 --height 720 --camera birdseye \
        --frames "${VEDUTE_BENCH_FRAMES:-3}" --edge-source "$src" --out "$tmp/f.png" --stats "$tmp/s.json"
      python3 - "$tmp/s.json" "$n" "$src" <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); m = j["median"]["passes_ms"]; e = j["frames"][0]["edges_submitted"]
print(f"{sys.argv[2]:<9} {sys.argv[3]:<9} {e:>10} {m['edges']:>12.1f} {m['tone']:>12.1f} {e / (m['edges'] / 1000):>14,.0f}")
PY
    done
  done
done
