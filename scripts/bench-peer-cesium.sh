#!/usr/bin/env bash
# The CesiumJS peer (../shared/peers/cesium: CesiumJS streaming a 3D Tiles
# 1.1 tileset on SwiftShader in headless Chromium, toon CustomShader and
# outlines) and vedute-bench --model (lavapipe) on the same tilesets, in one
# run, several rounds to show the spread, as scripts/bench-peer.sh does for
# the three.js peer (issue 15). Tilesets: make_tileset.py's 10k city (seed 1;
# also its --wide-edges 2 twin, the peer's 2 px edge mode) and the shared
# 3D BAG sample. Writes the table into BENCHMARKS.md between its
# bench-peer-cesium markers, so a rerun replaces it.
#
# The Vedute camera replays the peer's orbit: bench.mjs reports the extent
# it orbits (the tileset's box, or for the 3D BAG sample the loaded
# content's sphere); a camera path puts the eye at radius 0.55 x extent,
# height 0.32 x extent, looking at the ground centre, 45 degree vertical fov,
# at the same FRAMES angles i / FRAMES x 360 degrees.
#
# usage: scripts/bench-peer-cesium.sh [BUILD_DIR]      (default: build)
# env:   RUNS (3) rounds, FRAMES (30) timed frames a tileset, mode and round,
#        PEER_DIR (../shared/peers/cesium), BAG_DIR
#        (../shared/data/city-gltf-3dbag-sibbe), WORK (/tmp/vedute-peer-cesium:
#        the peer's writable copy, its node_modules, the tilesets, the
#        reports), CHROMIUM (/usr/bin/chromium), BENCHMARKS (BENCHMARKS.md;
#        "-" prints the table instead), WIDE (1: also the 2 px edge tileset,
#        the slowest peer run; 0: only the 1 px outline mode), STREAM (1: also
#        vedute-bench --stream with its default budgets), REPORT_ONLY (1: no
#        runs, the table again from the last run's reports in WORK/results).
# Skips with one line (exit 0) where node, npm, Chromium or the peer is
# missing or npm install fails (no network).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
peer="${PEER_DIR:-$root/../shared/peers/cesium}"
bag="${BAG_DIR:-$root/../shared/data/city-gltf-3dbag-sibbe}"
work="${WORK:-/tmp/vedute-peer-cesium}"
runs="${RUNS:-3}"
frames="${FRAMES:-30}"
wide="${WIDE:-1}"
stream="${STREAM:-1}"
chromium="${CHROMIUM:-/usr/bin/chromium}"
benchmarks="${BENCHMARKS:-$root/BENCHMARKS.md}"
bench="$build/apps/vedute-bench"

. "$root/scripts/peer_checks.sh"
peer_checks bench-peer-cesium "$chromium" "$bench" "$peer/bench.mjs" "$peer/make_tileset.py"

# The shared peer folder is read-only: a writable copy with its packages
# (playwright-core downloads no browser). make_tileset.py imports
# make_city.py from its own folder or ../threejs/, so it comes along.
mkdir -p "$work/tilesets"
copy_make_city() {
  [ -f "$work/peer/make_city.py" ] || cp "$peer/../threejs/make_city.py" "$work/peer/" 2>/dev/null ||
    skip "no make_city.py beside the peer (../threejs/make_city.py)"
}
peer_install "$peer" "$work" copy_make_city
# Only the modes with edges are compared (Vedute always draws strokes): the
# copy's mode list is cut to faces+edges; the wide tileset keeps its own
# faces+wide-edges.
peer_faces_edges_only "$work/peer/bench.mjs" '\]'

# The tilesets (kept between runs: same N and seed, same city).
names=(city_10000)
[ "$wide" = 1 ] && names+=(city_10000_wide)
for n in "${names[@]}"; do
  [ -f "$work/tilesets/$n/tileset.json" ] && continue
  extra=()
  [ "$n" = city_10000_wide ] && extra=(--wide-edges 2)
  python3 "$work/peer/make_tileset.py" --buildings 10000 --seed 1 "${extra[@]}" --out "$work/tilesets/$n" >/dev/null
done
[ -f "$bag/tileset.json" ] && names+=(3dbag) || echo "bench-peer-cesium: no 3D BAG sample at $bag: left out"
list=$(IFS=,; echo "${names[*]}")

# What the Cesium page draws: toon faces and edges, no shadows, no windows,
# no fog. The same without the engine's default extras, from panorama.
python3 - "$root/styles/panorama.json" "$work/style-peer.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["name"] = "cesium-peer"
s["description"] = "panorama without ground shadows, windows and fog: toon faces and strokes, what the CesiumJS peer page draws"
s["shadows"] = {"type": "none"}
s.setdefault("windows", {})["enabled"] = False
s.setdefault("fog", {})["enabled"] = False
json.dump(s, open(sys.argv[2], "w"), indent=1)
PY

# The peer's orbit as a Vedute camera path, from the extent bench.mjs
# orbited in this round (its JSON), else from the tileset's root volume.
camera_path() {  # cesium.json tileset-name tileset.json out.json
  python3 - "$@" "$frames" <<'PY'
import json, math, sys
cesium, name, tileset, out, frames = sys.argv[1:6]
frames = int(frames)
extent = None
try:
    for r in json.load(open(cesium)):
        if r.get("tileset") == name and not r.get("error"):
            extent = r.get("fittedExtent") or r.get("extent")
            break
except (OSError, ValueError):
    pass
if not extent:  # the peer's rule (main.js setupOrbit) on the root volume
    bv = json.load(open(tileset))["root"]["boundingVolume"]
    if "box" in bv:
        b = bv["box"]
        extent = 2 * max(math.hypot(*b[3:6]), math.hypot(*b[6:9]))
    else:
        w, s, e, n = bv["region"][:4]
        extent = max((e - w) * 6378137 * math.cos((n + s) / 2), (n - s) * 6378137)
r, h = 0.55 * extent, 0.32 * extent
kf = [{"time": float(i), "position": [r * math.cos(a), -r * math.sin(a), h], "target": [0, 0, 0], "fov": 45}
      for i, a in ((i, 2 * math.pi * i / frames) for i in range(frames))]
if frames == 1:
    kf.append({"time": 1.0, "position": kf[0]["position"], "target": [0, 0, 0], "fov": 45})
json.dump({"vedute_camera_path": 1, "description": f"the CesiumJS peer's orbit of {name}: extent {extent:.1f} m",
           "keyframes": kf}, open(out, "w"), indent=1)
print(f"{extent:.1f}")
PY
}

out="$work/results"
load() { cut -d' ' -f1 /proc/loadavg; }
if [ "${REPORT_ONLY:-0}" = 1 ]; then  # the table again from the last run's reports
  [ -f "$out/load" ] || { echo "bench-peer-cesium: no reports in $out" >&2; exit 1; }
  read -r runs frames load_before load_after <"$out/load"
  runs_to_do=""
else
  rm -rf "$out"
  mkdir -p "$out"
  load_before=$(load)
  runs_to_do=$(seq 1 "$runs")
fi
for r in $runs_to_do; do
  rd="$out/run$r"
  mkdir -p "$rd"
  echo "bench-peer-cesium: round $r/$runs: CesiumJS on $list"
  TILESET_DIR="$work/tilesets" BAG_DIR="$bag" SHOT_DIR="$rd/shots" CHROMIUM="$chromium" \
    node "$work/peer/bench.mjs" --frames "$frames" --tilesets "$list" --results "$rd/cesium.md" \
    >"$rd/cesium.log" 2>&1 || echo "bench-peer-cesium: CesiumJS failed in round $r (see $rd/cesium.log)"
  for n in "${names[@]}"; do
    [ "$n" = city_10000_wide ] && continue  # the same buildings and edges as city_10000
    ts="$work/tilesets/$n/tileset.json"
    [ "$n" = 3dbag ] && ts="$bag/tileset.json"
    camera_path "$rd/cesium.json" "$n" "$ts" "$rd/path_$n.json" >/dev/null
    modes=("peer:--style $work/style-peer.json" "panorama:--style panorama")
    [ "$stream" = 1 ] && modes+=("stream:--style $work/style-peer.json --stream")
    for m in "${modes[@]}"; do
      tag="${m%%:*}"
      read -r -a args <<<"${m#*:}"
      echo "bench-peer-cesium: round $r/$runs: vedute-bench $n ($tag)"
      LP_NUM_THREADS=2 "$bench" --model "$ts" "${args[@]}" --workload path --camera-path "$rd/path_$n.json" \
        --width 1280 --height 720 --warmup 2 --frames "$frames" --quiet --json "$rd/vedute_${n}_$tag.json" \
        >"$rd/vedute_${n}_$tag.log" 2>&1 ||
        echo "bench-peer-cesium: vedute-bench failed on $n ($tag) in round $r (see $rd/vedute_${n}_$tag.log)"
    done
  done
done
if [ "${REPORT_ONLY:-0}" != 1 ]; then
  load_after=$(load)
  echo "$runs $frames $load_before $load_after" >"$out/load"
fi

python3 - "$out" "$runs" "$frames" "$load_before" "$load_after" "$chromium" "$root" "$benchmarks" "${names[@]}" <<'PY'
import datetime, glob, json, os, subprocess, sys
out, runs, frames, before, after, chromium, root, benchmarks, *names = sys.argv[1:]
runs, frames = int(runs), int(frames)
BEGIN = "<!-- bench-peer-cesium:begin (scripts/bench-peer-cesium.sh rewrites what is between these markers) -->"
END = "<!-- bench-peer-cesium:end -->"


def load(p):
    try:
        return json.load(open(p))
    except (OSError, ValueError):
        return None


def cesium(r, name):
    rows = load(f"{out}/run{r}/cesium.json") or []
    return next((x for x in rows if x.get("tileset") == name and not x.get("error")), None)


def vedute(r, name, tag):
    d = load(f"{out}/run{r}/vedute_{name}_{tag}.json")
    if not d:
        return None, None
    if d.get("stream"):
        return d["stream"]["median_wall_ms"], d
    if d.get("runs"):
        return d["runs"][0]["summary"]["wall_ms"]["median"], d
    return None, d


sys.path.insert(0, os.path.join(root, "scripts"))
from bench_tables import spread, write_between_markers  # median (min–max) of one number per run, as the three.js peer's table


def per_run(f):
    return [f(r) for r in range(1, runs + 1)]


def ratio(a, b):
    return a / b if a and b else None


# Rows: (label, peer tileset, peer mode, what Cesium drew)
rows = []
if "city_10000" in names:
    rows.append(("city_10000", "city_10000", "faces+edges", "`make_tileset.py --buildings 10000 --seed 1` (81 content tiles of 120)"))
if "city_10000_wide" in names:
    rows.append(("city_10000", "city_10000_wide", "faces+wide-edges", "the same city, `--wide-edges 2`"))
if "3dbag" in names:
    rows.append(("3dbag", "3dbag", "faces+edges", "3D BAG sample (`city-gltf-3dbag-sibbe`, 2 content tiles load, 4 are missing on purpose)"))

dev, others, chrome, cesium_v, tris = "?", [], "?", "?", {}
for p in sorted(glob.glob(f"{out}/run*/vedute_*.json")):
    d = load(p)
    if d:
        dev = f"{d['device']['name']}, {d['device']['driver']}"
for r in range(1, runs + 1):
    for x in load(f"{out}/run{r}/cesium.json") or []:
        if "othersCores" in x:
            others.append(x["othersCores"])
        if x.get("gl"):
            cesium_v = x["gl"].get("cesium", cesium_v)
        if x.get("browserVersion"):
            chrome = x["browserVersion"]
        if "medianTriangles" in x:
            tris.setdefault(x["tileset"], x["medianTriangles"])
# the revision vedute-bench was built from (the script's checkout may be newer)
git = next((d["git_revision"] for d in map(load, sorted(glob.glob(f"{out}/run*/vedute_*.json"))) if d and d.get("git_revision")),
           None) or subprocess.run(["git", "-C", root, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
chromium_v = subprocess.run([chromium, "--version"], capture_output=True, text=True).stdout.strip() or chrome
# when the last report was written (REPORT_ONLY renders later)
stamps = [os.path.getmtime(p) for p in glob.glob(f"{out}/run*/*.json")]
date = datetime.datetime.fromtimestamp(max(stamps) if stamps else None, datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")

L = []
L.append(f"Measured by `scripts/bench-peer-cesium.sh` on {date} (vedute-bench git {git or '?'}): {runs} round(s), each CesiumJS "
         f"(`bench.mjs`) on every tileset, then `vedute-bench --model` on the same tilesets; {frames} timed frames a "
         f"tileset, mode and round over one orbit, 1280×720, MSAA off, both cameras on the peer's orbit (radius 0.55 × "
         f"extent, height 0.32 × extent, 45° vertical fov, the same angles). A cell is the median over the rounds of "
         f"each round's median frame, the rounds' range in brackets; a ratio is CesiumJS / Vedute, paired within a round.")
L.append("")
L.append(f"- machine: {cpu}, {os.cpu_count()} cores; Vedute on {dev}, `LP_NUM_THREADS=2`; CesiumJS {cesium_v} on "
         f"{chromium_v} (WebGL2 on SwiftShader), frame = `scene.render()` + 1-pixel `readPixels`")
L.append(f"- load: 1-minute load average {before} before, {after} after; cores' worth of CPU used by other processes "
         f"during the CesiumJS frames: " + (f"{min(others):.2f}–{max(others):.2f}" if others else "?"))
L.append("- CesiumJS draws: the tileset's tiles it selects (frustum-culled per tile), toon `CustomShader` (3 tones, unlit), "
         "a plain-colour globe; *faces+edges*: `CESIUM_primitive_outline` in the face shader (~1 px); "
         "*faces+wide-edges*: 2 px edge quads in an extra pass. Vedute *peer style*: `panorama` without ground "
         "shadows, windows and fog (toon faces + 1.6 px ink strokes, edge LOD), no ground (the tilesets have none); "
         "*panorama*: the default style (adds ground shadows, procedural windows, fog); *stream*: peer style with "
         "`--stream` (default budgets; tiles arrive during the timed frames, which count).")
L.append("")
head = "| tileset | CesiumJS mode | CesiumJS | Vedute peer style | Vedute panorama |"
sep = "|---|---|---|---|---|"
has_stream = any(load(p) for p in glob.glob(f"{out}/run*/vedute_*_stream.json"))
if has_stream:
    head += " Vedute stream |"
    sep += "---|"
head += " CesiumJS / Vedute peer style | CesiumJS / Vedute panorama |" + (" CesiumJS / Vedute stream |" if has_stream else "")
sep += "---|---|" + ("---|" if has_stream else "")
L += [head, sep]
for vname, pname, mode, what in rows:
    c = per_run(lambda r: (cesium(r, pname) or {}).get("medianMs"))
    vp = per_run(lambda r: vedute(r, vname, "peer")[0])
    vq = per_run(lambda r: vedute(r, vname, "panorama")[0])
    vs = per_run(lambda r: vedute(r, vname, "stream")[0])
    t = tris.get(pname)
    label = f"`{pname}`: {what}" + (f"; CesiumJS drew {t:,} triangles (median)" if t else "")
    cells = [label, mode, spread(c), spread(vp), spread(vq)]
    if has_stream:
        cells.append(spread(vs))
    cells += [spread([ratio(a, b) for a, b in zip(c, vp)], 1, "×"), spread([ratio(a, b) for a, b in zip(c, vq)], 1, "×")]
    if has_stream:
        cells.append(spread([ratio(a, b) for a, b in zip(c, vs)], 1, "×"))
    L.append("| " + " | ".join(cells) + " |")
text = "\n".join(L) + "\n"

if benchmarks == "-":
    print(text, end="")
else:
    write_between_markers(benchmarks, text, BEGIN, END, "## Peer: CesiumJS on the same tilesets (issue 15)")
    print(text, end="")
    print(f"bench-peer-cesium: wrote the table into {benchmarks} (reports in {out})")
PY
