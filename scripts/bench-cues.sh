#!/usr/bin/env bash
# The cartographic cues' cost (issue 12): ground shadows (hard, soft,
# hatched), procedural windows and the shadow map, each on alone and all on
# together, against all off, in the same run: 10k and 100k buildings,
# 1280x720, bird's-eye orbit and street level. Prints the median frame time
# and the per-pass GPU times (shadow pass, shadow map, tone) of every
# variant, and the targets' ratios (ground shadows <= 25 % and windows <= 15 %
# of the face pass, the shadow map <= 30 % of the frame).
#   scripts/bench-cues.sh [OUT] [SIZES]   (bench-cues/, 10000,100000)
#   environment: BUILD_DIR (build), BASE_STYLE (architect), LP_NUM_THREADS (2),
#   VARIANTS (all of them: "off hard soft hatched windows shadow_map all";
#   "off" always runs, the ratios need it)
# The variants are the base style with the cue sections changed, written to
# OUT as JSON files. About 10 minutes on a 2-core machine with llvmpipe; run
# it on a quiet machine (it fills Mesa's shader cache first, untimed).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bench="${BUILD_DIR:-$root/build}/apps/vedute-bench"
out="${1:-bench-cues}"
sizes="${2:-10000,100000}"
base="${BASE_STYLE:-architect}"
export LP_NUM_THREADS="${LP_NUM_THREADS:-2}"
[ -x "$bench" ] || { echo "bench-cues.sh: $bench: not built (scripts/build.sh)" >&2; exit 1; }
[ -f "$root/styles/$base.json" ] || { echo "bench-cues.sh: styles/$base.json: no such preset" >&2; exit 1; }
command -v python3 >/dev/null || { echo "bench-cues.sh: needs python3 (to write the style variants)" >&2; exit 1; }
mkdir -p "$out"

read -r -a variants <<<"${VARIANTS:-off hard soft hatched windows shadow_map all}"
[[ " ${variants[*]} " == *" off "* ]] || variants=(off "${variants[@]}")
python3 - "$root/styles/$base.json" "$out" "${variants[@]}" <<'PY'
import json, sys
base, out, names = sys.argv[1], sys.argv[2], sys.argv[3:]
s = json.load(open(base))
def variant(name):
    v = json.loads(json.dumps(s))
    shadows = dict(v.get("shadows", {}))
    windows = dict(v.get("windows", {}))
    smap = dict(v.get("shadow_map", {}))
    shadows["type"] = {"hard": "hard", "soft": "soft", "hatched": "hatched", "all": "hatched"}.get(name, "none")
    windows["enabled"] = name in ("windows", "all")
    smap["enabled"] = name in ("shadow_map", "all")
    v.update(name=f"cues-{name}", shadows=shadows, windows=windows, shadow_map=smap)
    return v
for n in names:
    json.dump(variant(n), open(f"{out}/style-{n}.json", "w"), indent=1)
PY

# Mesa's shader cache first (untimed, small city): every variant's shaders.
for v in "${variants[@]}"; do
  "$bench" --sizes 1000 --frames 1 --warmup 1 --style "$out/style-$v.json" --quiet --json "$out/warm-up.json"
done
for w in orbit street; do
  for v in "${variants[@]}"; do
    echo "bench-cues: $w, $v" >&2
    "$bench" --sizes "$sizes" --workload "$w" --style "$out/style-$v.json" --quiet --json "$out/$w-$v.json"
  done
done

python3 - "$out" "${variants[@]}" <<'PY'
import json, sys
out, names = sys.argv[1], sys.argv[2:]
def med(run, key):
    p = run["summary"]["passes_ms"].get(key)
    m = p["median"] if p else 0.0
    if key == "shadow_map":  # both halves (shadow_map_late: with occlusion culling)
        q = run["summary"]["passes_ms"].get("shadow_map_late")
        m += q["median"] if q else 0.0
    return m
for w in ("orbit", "street"):
    runs = {n: json.load(open(f"{out}/{w}-{n}.json"))["runs"] for n in names}
    print(f"\n{w}: median ms (GPU), per pass")
    print("| buildings | variant | frame | tone (+late) | shadows (ground) | shadow_map | edges |")
    print("|---:|---|---:|---:|---:|---:|---:|")
    for i, off in enumerate(runs["off"]):
        for n in names:
            r = runs[n][i]
            tone = med(r, "tone") + med(r, "tone_late")
            ground = sum(med(r, k) for k in r["summary"]["passes_ms"] if k.startswith("shadow") and not k.startswith("shadow_map"))
            print(f"| {r['size']} | {n} | {r['summary']['gpu_ms']['median']:.1f} | {tone:.1f} | {ground:.1f} | "
                  f"{med(r, 'shadow_map'):.1f} | {med(r, 'edges'):.1f} |")
        t_off = med(off, "tone") + med(off, "tone_late")
        def ratio(n, what):
            if n not in runs:
                return float("nan")
            r = runs[n][i]
            if what == "ground":
                return sum(med(r, k) for k in r["summary"]["passes_ms"] if k.startswith("shadow") and not k.startswith("shadow_map")) / t_off
            if what == "windows":
                return (med(r, "tone") + med(r, "tone_late") - t_off) / t_off
            return med(r, "shadow_map") / r["summary"]["gpu_ms"]["median"]
        print(f"\n{off['size']} buildings, {w}: ground shadows / face pass: hard {ratio('hard','ground'):.0%}, "
              f"soft {ratio('soft','ground'):.0%}, hatched {ratio('hatched','ground'):.0%} (target <= 25 %); "
              f"windows' extra face-pass time {ratio('windows','windows'):.0%} (target <= 15 %); "
              f"shadow map / frame {ratio('shadow_map','map'):.0%} (target <= 30 %)\n")
PY
