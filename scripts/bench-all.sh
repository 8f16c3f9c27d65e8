#!/usr/bin/env bash
# Reproduces every vedute-bench number in BENCHMARKS.md (issues 4 and 6):
# the 1k-1M sweeps from a bird's-eye orbit and at street level (with the
# device's calibrated floor and the SVG plots), and the baselines side by
# side. Writes JSON, CSV, SVG and PNG files to OUT (default bench-results/)
# and prints the tables of BENCHMARKS.md from them.
#   scripts/bench-all.sh [OUT]     environment: BUILD_DIR (build), LP_NUM_THREADS (2)
# About 4 minutes on a 2-core machine with llvmpipe; run it on a quiet machine.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bench="${BUILD_DIR:-$root/build}/apps/vedute-bench"
out="${1:-bench-results}"
export LP_NUM_THREADS="${LP_NUM_THREADS:-2}"
[ -x "$bench" ] || { echo "bench-all.sh: $bench: not built (scripts/build.sh)" >&2; exit 1; }
mkdir -p "$out"

# With Mesa's on-disk shader cache (~/.cache/mesa_shader_cache) cold, as
# after a shader change, llvmpipe frames ran ~100 ms slower in their first
# pass for the whole process (measured by emptying the cache). Fill it first,
# untimed, with every mode. Right after a rebuild that was not always
# enough: if the tables show a ~100 ms "cull" at 1k buildings, run the
# script again (BENCHMARKS.md keeps the second of two runs).
all=direct,cpu-cull,no-occlusion,no-hierarchy,expanded,geometry,screen-edges
for w in orbit street; do
  "$bench" --sizes 1000 --frames 3 --warmup 3 --quiet --workload $w --compare $all --json "$out/warm-up.json"
done

# The sweeps: 1k, 10k, 100k, 1M buildings, 1280x720, panorama, 2 warm-up + 10 timed frames.
"$bench" --calibrate --json "$out/orbit.json" --csv "$out/orbit.csv" --plot "$out/orbit.svg"
"$bench" --calibrate --workload street --json "$out/street.json" --csv "$out/street.csv" --plot "$out/street.svg"

# Baselines in the same run, on the same scenes and cameras.
"$bench" --sizes 1000,10000,100000 --frames 5 \
  --compare direct,cpu-cull,no-occlusion,no-hierarchy,expanded,geometry,screen-edges \
  --images "$out/images" --json "$out/compare-orbit.json"
"$bench" --sizes 1000000 --workload street --frames 5 --compare cpu-cull,no-occlusion,no-hierarchy \
  --json "$out/compare-street.json"

python3 "$root/scripts/bench_tables.py" "$out"
