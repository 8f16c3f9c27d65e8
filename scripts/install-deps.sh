#!/usr/bin/env bash
# Installs the Debian 12 packages Vedute needs to build, run and test.
# Idempotent: packages already present are skipped, and apt is not touched
# at all when nothing is missing (so repeated runs are fast and offline-safe).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config ccache
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
  glslang-tools spirv-tools
  libglm-dev libglfw3-dev libtinygltf-dev nlohmann-json3-dev libpugixml-dev
  libopenimageio-dev openimageio-tools libpng-dev
  libgtest-dev libgmock-dev
  clang libclang-rt-14-dev
  libimgui-dev
  xvfb xauth x11-utils libx11-dev
  python3
  ffmpeg
)

# Optional, only for scripts/bench-peer.sh (the three.js peer benchmark), not
# for building, running or testing Vedute: Debian's Chromium, with
# --peer-bench (or VEDUTE_PEER_BENCH=1). The peer also needs Node 20 or newer
# with npm (playwright-core asks for it; Debian 12's nodejs is 18), which
# this script does not install.
if [ "${1:-}" = "--peer-bench" ] || [ "${VEDUTE_PEER_BENCH:-}" = "1" ]; then
  packages+=(chromium)
fi

# Optional, only for scripts/test-slurm-local.sh (the Slurm example run as a
# real job array on a single-node cluster here): Debian's Slurm daemons and
# clients, with --slurm (or VEDUTE_SLURM=1).
for arg in "$@"; do
  if [ "$arg" = "--slurm" ]; then VEDUTE_SLURM=1; fi
done
if [ "${VEDUTE_SLURM:-}" = "1" ]; then
  packages+=(slurmctld slurmd slurm-client)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} missing packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "install-deps: need root (or sudo) to install: ${missing[*]}" >&2; exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
