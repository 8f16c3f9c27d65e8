#!/usr/bin/env bash
# Fuzzes the model loaders (glTF, CityJSON, OSM) and the style and camera
# path readers with libFuzzer, ASan and UBSan for a short time each:
#   scripts/fuzz.sh [SECONDS_PER_TARGET]  (20; 0 skips, as scripts/test.sh
#   does with VEDUTE_FUZZ_SECONDS=0)
#
# Builds tests/fuzz (a standalone clang project) in build-fuzz/, seeds one
# corpus per target (build-fuzz/corpus-<name>) from the real test data
# ($VEDUTE_TEST_DATA, default ../shared/data next to the checkout), the
# style presets (styles/), the tiny hand-written seeds in
# tests/fuzz/seeds/<name>/ and the loader findings kept in tests/fuzz/crashes/
# (so every run replays them), runs each target with
# its dictionary (tests/fuzz/dicts/<name>.dict) and exits 1 naming the target
# and its reproducer (build-fuzz/artifacts/) when one crashed, hung
# (-timeout=10 per input) or ran out of memory (-rss_limit_mb=2048, also the
# limit for a single allocation). Replay one:
#   build-fuzz/fuzz_<name> build-fuzz/artifacts/<file>
# Skips (exit 0) when clang++ or the libFuzzer runtime is missing.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-20}"
if ! [[ "$seconds" =~ ^[0-9]+$ ]]; then
  echo "usage: scripts/fuzz.sh [SECONDS_PER_TARGET]  (0: skip)" >&2
  exit 2
fi
if [ "$seconds" -eq 0 ]; then
  echo "fuzz: 0 seconds per target, skipping"
  exit 0
fi
build="${VEDUTE_FUZZ_BUILD_DIR:-$root/build-fuzz}"
data="${VEDUTE_TEST_DATA:-$root/../shared/data}"
targets=(gltf cityjson osm style camera_path)
targets+=(tileset)  # 3D Tiles tileset.json (issue 15)
targets+=(b3dm i3dm)
max_seed=$((1024 * 1024))  # the targets ignore larger inputs

# clang++ and a libFuzzer runtime that links (Debian: libclang-rt-14-dev).
have_fuzzer() {
  command -v clang++ >/dev/null 2>&1 || return 1
  local probe ok=0
  probe="$(mktemp -d)" || return 1
  printf '#include <cstddef>\n#include <cstdint>\nextern "C" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n' \
    >"$probe/probe.cpp"
  clang++ -fsanitize=fuzzer,address,undefined "$probe/probe.cpp" -o "$probe/probe" >/dev/null 2>&1 || ok=1
  rm -rf "$probe"
  return "$ok"
}
if ! have_fuzzer; then
  echo "fuzz: clang++/libFuzzer not found, skipping"
  exit 0
fi

# Build (an existing build-fuzz keeps its generator).
cmake_args=(-S "$root/tests/fuzz" -B "$build" -DCMAKE_CXX_COMPILER=clang++)
if [ ! -f "$build/CMakeCache.txt" ] && command -v ninja >/dev/null 2>&1; then
  cmake_args+=(-G Ninja)
fi
cmake "${cmake_args[@]}" >/dev/null
cmake --build "$build" --parallel "${VEDUTE_FUZZ_BUILD_JOBS:-2}"

# Seed corpora: files named by their SHA-1 as libFuzzer names its own
# (duplicates collapse, reruns add nothing twice); what the fuzzer found in
# earlier runs stays.
seed() {  # seed <name> <file>...
  local dir="$build/corpus-$1" f size dest
  shift
  mkdir -p "$dir"
  for f in "$@"; do
    size=$(stat -L -c %s "$f")
    if [ "$size" -eq 0 ] || [ "$size" -gt "$max_seed" ]; then continue; fi
    dest="$dir/$(sha1sum "$f" | cut -c1-40)"
    [ -e "$dest" ] || cat "$f" >"$dest"  # a writable copy (the data is read-only)
  done
}
from_data() {  # from_data <find arguments>...: NUL-separated matches under $data
  if [ -d "$data" ]; then find -L "$data" "$@" -type f -print0; fi
}
for t in "${targets[@]}"; do
  mapfile -d '' -t files < <(find "$root/tests/fuzz/seeds/$t" -type f -print0)
  mapfile -d '' -t -O "${#files[@]}" files < <(find "$root/tests/fuzz/crashes" -name "$t-*.bin" -type f -print0)
  case "$t" in
    gltf) mapfile -d '' -t -O "${#files[@]}" files < <(from_data \( -name '*.gltf' -o -name '*.glb' \)) ;;
    cityjson)
      mapfile -d '' -t -O "${#files[@]}" files < <(from_data -path "$data/cityjson-*" \( -name '*.json' -o -name '*.jsonl' \)) ;;
    osm) mapfile -d '' -t -O "${#files[@]}" files < <(from_data -name '*.osm') ;;
    style) mapfile -d '' -t -O "${#files[@]}" files < <(find "$root/styles" -name '*.json' -type f -print0) ;;
  esac
  seed "$t" "${files[@]}"
done
mapfile -d '' -t files < <(from_data -name '*.b3dm')
seed b3dm "${files[@]}"
if [ ! -d "$data" ]; then
  echo "fuzz: no test data at $data; seeding from tests/fuzz/seeds only"
fi

# Run each target; report all of them, then fail if any found something.
mkdir -p "$build/artifacts"
export VEDUTE_FUZZ_TMP="$build/tmp"  # the targets' per-process input files
rm -rf "$VEDUTE_FUZZ_TMP"
mkdir -p "$VEDUTE_FUZZ_TMP"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
failed=()
for t in "${targets[@]}"; do
  exe="$build/fuzz_$t"
  log="$build/fuzz_$t.log"
  dict=()
  if [ -f "$root/tests/fuzz/dicts/$t.dict" ]; then dict=(-dict="$root/tests/fuzz/dicts/$t.dict"); fi
  start=$SECONDS
  rc=0
  "$exe" "$build/corpus-$t" "${dict[@]}" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$build/artifacts/$t-" >"$log" 2>&1 || rc=$?
  elapsed=$((SECONDS - start))
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  if [ "$rc" -eq 0 ]; then
    # libFuzzer keeps inputs slower than 10 s that stayed under -timeout.
    slow=$(sed -n 's/.*Test unit written to \(.*slow-unit-.*\)$/\1/p' "$log" | tail -n 1)
    echo "fuzz_$t: ${runs:-?} runs in ${elapsed} s, no crash${slow:+ (slow input kept: $slow)}"
    continue
  fi
  artifact=$(sed -n 's/.*Test unit written to \(.*\)$/\1/p' "$log" | tail -n 1)
  what=$(grep -m1 -oE "terminate called after throwing an instance of '[^']*'|runtime error: .*|ERROR: (libFuzzer|AddressSanitizer|LeakSanitizer): [a-zA-Z-]+( signal| after [0-9]+ seconds| \\(.*)?" "$log" || true)
  echo "fuzz_$t: FAILED after ${runs:-?} runs in ${elapsed} s (exit $rc): ${what:-see log}" >&2
  echo "fuzz_$t: reproducer ${artifact:-none written}; log $log" >&2
  {  # the report's first line, its frames in our code, the summary
    grep -m1 -E "^terminate called|runtime error:|^==[0-9]+== ?ERROR" "$log" || tail -n 20 "$log"
    grep -E '^ +#[0-9]+ .* in (vedute::|LLVMFuzzerTestOneInput)' "$log" | head -n 12 | cut -c1-240 || true
    grep -m1 '^SUMMARY' "$log" || true
  } >&2
  failed+=("fuzz_$t (${artifact:-see $log})")
done
rm -rf "$VEDUTE_FUZZ_TMP"

if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: FAILED: ${failed[*]}" >&2
  exit 1
fi
