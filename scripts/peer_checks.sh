# Sourced by the peer benchmark scripts (bench-peer.sh, bench-peer-cesium.sh):
# what a peer run needs, each missing piece a one-line skip (exit 0), and a
# missing vedute-bench an error. skip() stays defined for the script's
# later checks (npm install).
# usage: peer_checks NAME CHROMIUM BENCH PEER_FILE...
skip() { echo "$peer_name: skipped: $*"; exit 0; }
peer_checks() {
  peer_name="$1"
  local chromium="$2" bench="$3" f
  shift 3
  command -v node >/dev/null 2>&1 || skip "no node (the peer needs Node 20 or newer)"
  command -v npm >/dev/null 2>&1 || skip "no npm"
  [ -x "$chromium" ] || skip "no Chromium at $chromium (scripts/install-deps.sh --peer-bench)"
  for f in "$@"; do [ -f "$f" ] || skip "no peer at $(dirname "$f") ($(basename "$f") missing)"; done
  [ -x "$bench" ] || { echo "$peer_name: $bench: not built" >&2; exit 1; }
}

# The peer's folder is read-only where it is shared: a writable copy in
# WORK/peer, its packages installed there (a skip when npm cannot).
# usage: peer_install PEER_DIR WORK [EXTRA_STEP]  (EXTRA_STEP: a command run after the copy)
peer_install() {
  local peer="$1" work="$2"
  mkdir -p "$work/peer"
  cp -r "$peer/." "$work/peer/"
  if [ $# -ge 3 ]; then "$3"; fi
  chmod -R u+w "$work/peer"
  (cd "$work/peer" && npm install --no-audit --no-fund >"$work/npm.log" 2>&1) ||
    skip "npm install failed in $work/peer (no network?), see $work/npm.log"
}

# The copy's bench.mjs cut to its faces+edges mode (it has no option for
# it); if its MODES list is not found (MODES_END: the regex that closes the
# list), every mode runs.
peer_faces_edges_only() {
  python3 - "$1" "$2" "$peer_name" <<'PY'
import re, sys
p, end, name = sys.argv[1], sys.argv[2], sys.argv[3]
s = open(p).read()
t = re.sub(r"(const MODES = \[.*?" + end + r")(;)", r"\1.filter((m) => m.name === 'faces+edges')\2", s, count=1, flags=re.S)
if t == s:
    print(f"{name}: bench.mjs's MODES not found: every mode runs", file=sys.stderr)
open(p, "w").write(t)
PY
}
