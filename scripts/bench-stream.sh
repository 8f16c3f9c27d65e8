#!/usr/bin/env bash
# Streaming benchmark (issue 15): a synthetic city written straight to a
# tileset (vedute-citygen --tileset, once; kept in WORK), then streamed by
# vedute-bench --stream along a street-level camera path and a bird's-eye
# orbit, each in a process of its own under /usr/bin/time (host peak);
# prints one markdown row per run.
#
# usage: scripts/bench-stream.sh [BUILD_DIR]        (default: build)
# env:   BUILDINGS (10000000), WORK (/tmp/vedute-stream: the tileset and the
#        reports), GPU_BUDGET (1024 MiB), HOST_BUDGET (2048 MiB),
#        FRAMES (300 street, ORBIT_FRAMES 120 orbit), WIDTH/HEIGHT (1280x720)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
n="${BUILDINGS:-10000000}"
work="${WORK:-/tmp/vedute-stream}"
gpu="${GPU_BUDGET:-1024}"
host="${HOST_BUDGET:-2048}"
frames="${FRAMES:-300}"
orbitFrames="${ORBIT_FRAMES:-120}"
size=(--width "${WIDTH:-1280}" --height "${HEIGHT:-720}")
tileset="$work/city_$n/tileset.json"
mkdir -p "$work"
if [ ! -f "$tileset" ]; then
  echo "bench-stream: writing $n buildings to $tileset" >&2
  /usr/bin/time -v "$build/apps/vedute-citygen" --buildings "$n" --quiet --tileset "$tileset" 2>"$work/citygen_$n.time"
  grep -E "Maximum resident|Elapsed" "$work/citygen_$n.time" >&2
fi

run() {  # name, then vedute-bench arguments
  local name="$1"; shift
  /usr/bin/time -v "$build/apps/vedute-bench" --model "$tileset" --stream --gpu-budget "$gpu" --host-budget "$host" \
    "${size[@]}" --quiet --json "$work/$name.json" "$@" 2>"$work/$name.time"
  python3 - "$work/$name.json" "$work/$name.time" "$name" <<'PY'
import json, re, sys
s = json.load(open(sys.argv[1]))["stream"]
rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", open(sys.argv[2]).read()).group(1)) / 1024
mib = lambda b: b / 1048576
print(f"| {sys.argv[3]} | {s['frames']} | {s['median_wall_ms']:.0f} / {s['p95_wall_ms']:.0f} / {s['max_wall_ms']:.0f} | "
      f"{s['median_update_ms']:.2f} / {s['max_update_ms']:.1f} | {s['frames_waited']} | "
      f"{s['first_complete_ms']/1000:.1f} s ({s['first_complete_tiles']} tiles) | {s['tiles_placed_per_s']:.1f} | "
      f"{s['tiles_evicted_total']} | {mib(s['gpu_bytes_peak']):.0f} of {mib(s['gpu_budget_bytes']):.0f} | "
      f"{mib(s['host_bytes_peak']):.0f} of {mib(s['host_budget_bytes']):.0f} | {rss:.0f} | {s['sse_scale_end']:.2f} |")
PY
}

echo "| run | frames | wall ms median / p95 / max | update ms median / max | waited | first complete frame | tiles placed/s | evicted | GPU MiB peak of budget | streamer host MiB peak of budget | process peak RSS MiB | sse scale at end |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
run street --workload path --camera-path "$root/scripts/paths/street-3km.json" --frames "$frames"
run orbit --workload orbit --frames "$orbitFrames"
