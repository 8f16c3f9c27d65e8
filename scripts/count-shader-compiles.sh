#!/usr/bin/env bash
# Which frames of a vedute-bench run make lavapipe compile shaders: runs it
# (under a pseudo-terminal, for its per-frame progress lines) with the LLVM
# probe (scripts/shader_compile_probe.c) and, unless MESA_SHADER_CACHE_DIR is
# set, an empty Mesa shader cache; prints per frame the shader variants made
# and the LLVM optimisation runs (cache misses) with their time.
#   scripts/count-shader-compiles.sh build/apps/vedute-bench --sizes 1000 --frames 4
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cc -O2 -shared -fPIC -o "$work/probe.so" "$here/shader_compile_probe.c" -ldl
export MESA_SHADER_CACHE_DIR=${MESA_SHADER_CACHE_DIR:-$work/cache}
LD_PRELOAD="$work/probe.so" script -qec "$(printf '%q ' "$@")" /dev/null >"$work/log" 2>&1 || true
python3 - "$work/log" <<'PY'
import re, sys
text = open(sys.argv[1], errors='replace').read().replace('\r', '\n')
where, rows = 'before the first frame', {}
for line in text.split('\n'):
    m = re.search(r'vedute-bench: (.*?), frame (\d+)/(\d+)( \(warm-up\))?', line)
    if m:
        where = 'after %s, frame %s%s' % (m.group(1), m.group(2), ' (warm-up)' if m.group(4) else '')
        continue
    r = rows.setdefault(where, [0, 0, 0.0])
    if '[llvm] module' in line: r[0] += 1
    m = re.search(r'\[llvm\] optimise ([\d.]+)', line)
    if m: r[1] += 1; r[2] += float(m.group(1))
for where, (variants, runs, ms) in rows.items():
    if variants or runs: print('%-50s %3d variants, %3d LLVM optimisation runs (%.0f ms)' % (where, variants, runs, ms))
PY
