#!/usr/bin/env bash
# Runs the Slurm example (scripts/cluster/vedute-sequence.sbatch) as a real
# job array on a single-node cluster started here: slurmctld and slurmd on
# localhost, on ports of their own, with a configuration in a temporary
# folder (nothing in /etc is touched). Checks that the array's 4 tasks each
# rendered their shard and that the frames equal one process's, byte for
# byte. Skips (exit 0, "SKIP: ...") where Slurm is not installed
# (scripts/install-deps.sh --slurm) or its daemons cannot start (not root,
# a container without the rights they need).
#
#   scripts/test-slurm-local.sh [BUILD_DIR]     (default: build)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
capture="$build/apps/vedute-capture"

skip() { echo "SKIP: test-slurm-local: $*"; exit 0; }
fail() { echo "FAIL: test-slurm-local: $*" >&2; exit 1; }

for c in slurmctld slurmd sbatch sinfo; do
  command -v "$c" >/dev/null 2>&1 || skip "$c not installed (scripts/install-deps.sh --slurm)"
done
[ "$(id -u)" -eq 0 ] || skip "slurmd runs jobs as root here; run as root"
[ -x "$capture" ] || fail "$capture not built"

tmp="$(mktemp -d /tmp/vedute-slurm.XXXXXX)"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  rm -rf "$tmp"
}
trap cleanup EXIT

host="$(hostname -s)"
cpus="$(nproc)"
mem_mib=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 / 2 ))
mkdir -p "$tmp/state" "$tmp/spool"
cat > "$tmp/slurm.conf" <<EOF
ClusterName=vedute-local
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
AuthType=auth/none
CredType=cred/none
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/pgid
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mib State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$tmp/slurm.conf"

slurmctld -D -i -f "$SLURM_CONF" > "$tmp/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" > "$tmp/slurmd.out" 2>&1 &
pids+=($!)
ready=""
for _ in $(seq 1 60); do
  if sinfo -h -o '%T' 2>/dev/null | grep -qE '^(idle|mixed|allocated)'; then ready=1; break; fi
  sleep 0.5
done
if [ -z "$ready" ]; then
  echo "--- slurmctld:"; tail -5 "$tmp/slurmctld.log" "$tmp/slurmctld.out" 2>/dev/null || true
  echo "--- slurmd:"; tail -5 "$tmp/slurmd.log" "$tmp/slurmd.out" 2>/dev/null || true
  skip "the single-node cluster did not come up within 30 s (see above)"
fi
echo "test-slurm-local: cluster up: $(sinfo -h -o '%P %D %T %c CPUs')"

# 12 frames at 10 fps of a small city: a quick array.
cat > "$tmp/fly.json" <<'EOF'
{"vedute_camera_path": 1, "interpolation": "catmull_rom", "keyframes": [
  {"time": 0.0, "position": [-260, -320, 220], "target": [0, 0, 0], "fov": 40},
  {"time": 0.5, "position": [0, -380, 160], "target": [0, 0, 10], "fov": 45},
  {"time": 1.1, "position": [300, -200, 90], "target": [20, 0, 10], "fov": 50}]}
EOF
opts=(--buildings 40 --seed 3 --width 160 --height 90 --msaa 1 --fps 10)

# Two tasks at a time on a 2-CPU node: -c 1 and a small --mem override the
# script's #SBATCH lines.
cd "$tmp"
export VEDUTE_CAPTURE="$capture"
if ! sbatch --wait --array=0-3 --cpus-per-task=1 --mem=512M --output="$tmp/task-%a.log" \
       "$root/scripts/cluster/vedute-sequence.sbatch" "$tmp/fly.json" "$tmp/frames/f_%03d.png" "${opts[@]}"; then
  cat "$tmp"/task-*.log >&2 || true
  fail "the job array failed"
fi

for i in 0 1 2 3; do
  grep -q "3 frame(s) rendered, 0 skipped (already complete), shard $i/4: 3 of 12" "$tmp/task-$i.log" ||
    { cat "$tmp/task-$i.log" >&2; fail "task $i did not render its 3 frames"; }
done
"$capture" "${opts[@]}" --camera-path "$tmp/fly.json" --out "$tmp/one/f_%03d.png" --quiet
for k in $(seq -f '%03g' 0 11); do
  cmp -s "$tmp/frames/f_$k.png" "$tmp/one/f_$k.png" || fail "frame $k of the array differs from one process's"
done
[ ! -e "$tmp/frames/f_012.png" ] || fail "a frame beyond the path"
if command -v ffmpeg >/dev/null 2>&1; then
  "$capture" --assemble "$tmp/frames" --out "$tmp/city.mp4" --quiet
  [ -s "$tmp/city.mp4" ] || fail "--assemble wrote no video"
fi
echo "test-slurm-local: PASS: a 4-task job array rendered 12 frames, byte-identical to one process"
