#!/usr/bin/env bash
# Renders one city in every style of styles/ and puts the frames side by side.
# Usage: scripts/contact-sheet.sh [OUT.png] [extra vedute-capture options...]
# e.g.   scripts/contact-sheet.sh sheet.png --buildings 3000 --camera oblique
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$root/contact-sheet.png}"
shift $(( $# > 0 ? 1 : 0 ))
capture="${VEDUTE_CAPTURE:-$root/build/apps/vedute-capture}"
if [ ! -x "$capture" ]; then
  echo "contact-sheet: $capture not found: run scripts/build.sh first" >&2
  exit 1
fi
command -v oiiotool >/dev/null || { echo "contact-sheet: oiiotool missing: run scripts/install-deps.sh" >&2; exit 1; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
tiles=()
for style in "$root"/styles/*.json; do
  name="$(basename "$style" .json)"
  echo "contact-sheet: rendering $name" >&2
  "$capture" --quiet --width 960 --height 540 --buildings 3000 --seed 7 --camera oblique "$@" \
    --style "$style" --out "$tmp/$name.png"
  # Label each tile; skip the label where no font is available.
  if oiiotool "$tmp/$name.png" --text:x=16:y=40:size=28:color=0.1,0.1,0.1 "$name" -o "$tmp/$name.l.png" 2>/dev/null; then
    tiles+=("$tmp/$name.l.png")
  else
    tiles+=("$tmp/$name.png")
  fi
done
n=${#tiles[@]}
cols=3
rows=$(( (n + cols - 1) / cols ))
oiiotool "${tiles[@]}" --mosaic:pad=8 "${cols}x${rows}" -o "$out"
echo "contact sheet: $out ($n styles)"
