#!/usr/bin/env bash
# One command on a fresh Debian 12 machine: installs what is missing, builds
# in Release and renders the built-in default city to vedute.png.
# Extra arguments go to vedute-capture (e.g. --buildings 20000 --camera oblique).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh" "$root/build" Release
"$root/build/apps/vedute-capture" --out "$root/vedute.png" "$@"
echo "image: $root/vedute.png"
