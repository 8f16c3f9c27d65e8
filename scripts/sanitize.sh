#!/usr/bin/env bash
# The test suite built with AddressSanitizer, UndefinedBehaviorSanitizer and
# LeakSanitizer (-O1, assertions on) and run through ctest:
#   scripts/sanitize.sh [ctest arguments...]
# Build folder: $VEDUTE_SANITIZE_BUILD_DIR (default build-asan). Any ASan or
# UBSan report aborts the test that hit it; a leak fails it at exit. The
# only suppressions (tests/sanitizers/lsan.supp) are third-party libraries
# (lavapipe, LLVM, the Vulkan loader and validation layer); none is ours.
# Tests left out here and why: VEDUTE_SANITIZE_EXCLUDE below, README
# "What the tests guarantee".
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${VEDUTE_SANITIZE_BUILD_DIR:-$root/build-asan}"
"$root/scripts/build.sh" "$build" RelWithDebInfo -DVEDUTE_SANITIZE=ON \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1"

# detect_stack_use_after_return would double the stack of lavapipe's threads;
# the quarantine is bounded so that the soak test's memory settles.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:strict_string_checks=1:check_initialization_order=1:detect_invalid_pointer_pairs=0}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
exclude="${VEDUTE_SANITIZE_EXCLUDE:-}"
cd "$build"
ctest --output-on-failure --parallel "${VEDUTE_TEST_JOBS:-2}" ${exclude:+-E "$exclude"} "$@"
