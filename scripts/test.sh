#!/usr/bin/env bash
# One command on a fresh Debian 12 machine: installs what is missing, builds
# the test suite and runs all of it through ctest (the fuzz targets' seeds
# and kept findings are replayed there, FuzzReplay.*). Validation layers are
# on in every GPU test; warnings are errors under CI=true.
# VEDUTE_FUZZ_SECONDS=N also fuzzes each target for N seconds with libFuzzer
# afterwards (scripts/fuzz.sh, clang; about 4 minutes of build first, which
# CI leaves out to stay under 15 minutes on a fresh two-core machine).
#
# The suite is built with AddressSanitizer, UndefinedBehaviorSanitizer and
# LeakSanitizer (scripts/sanitize.sh, folder build-asan): every test runs
# under them, GPU tests on lavapipe included. VEDUTE_SANITIZE=0 runs the same
# suite on the Release build (folder build) instead, about twice as fast.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ "${VEDUTE_SANITIZE:-1}" = "0" ]; then
  build="${VEDUTE_BUILD_DIR:-$root/build}"
  "$root/scripts/build.sh" "$build" Release
  (cd "$build" && ctest --output-on-failure --parallel "${VEDUTE_TEST_JOBS:-2}" "$@")
else
  "$root/scripts/sanitize.sh" "$@"
fi
# Then, when asked, each fuzz target (skipped without clang/libFuzzer).
if [ "${VEDUTE_FUZZ_SECONDS:-0}" != "0" ]; then
  "$root/scripts/fuzz.sh" "$VEDUTE_FUZZ_SECONDS"
fi
