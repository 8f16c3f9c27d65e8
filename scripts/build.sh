#!/usr/bin/env bash
# Configures and builds Vedute. Usage: scripts/build.sh [BUILD_DIR] [CMAKE_BUILD_TYPE] [extra cmake args...]
# Installs missing Debian packages first (scripts/install-deps.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
type="${2:-Release}"
shift $(( $# > 2 ? 2 : $# )) || true

"$root/scripts/install-deps.sh"

generator=()
if command -v ninja >/dev/null 2>&1; then generator=(-G Ninja); fi
werror=OFF
if [ "${CI:-}" = "true" ]; then werror=ON; fi
jobs="${VEDUTE_JOBS:-$(nproc)}"

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE="$type" -DVEDUTE_WERROR="$werror" "$@"
else
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE="$type" -DVEDUTE_WERROR="$werror" "$@" >/dev/null
fi
cmake --build "$build" --parallel "$jobs"
