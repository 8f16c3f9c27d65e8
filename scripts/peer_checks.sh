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
