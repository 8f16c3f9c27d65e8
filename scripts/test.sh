#!/usr/bin/env bash
# One command on a fresh Debian 12 machine: installs what is missing, builds
# everything (warnings are errors under CI=true) and runs the whole test
# suite through ctest. Validation layers are on in every GPU test.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${VEDUTE_BUILD_DIR:-$root/build}"
"$root/scripts/build.sh" "$build" Release
cd "$build"
ctest --output-on-failure --parallel "${VEDUTE_TEST_JOBS:-2}" "$@"
# Then each loader fuzzer for a short time (skipped without clang/libFuzzer
# or with VEDUTE_FUZZ_SECONDS=0).
"$root/scripts/fuzz.sh" "${VEDUTE_FUZZ_SECONDS:-20}"
