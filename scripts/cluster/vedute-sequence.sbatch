#!/usr/bin/env bash
# A Slurm job array rendering one camera path's frames, one shard a task:
#
#   sbatch --array=0-3 scripts/cluster/vedute-sequence.sbatch fly.json frames/city_%05d.png [capture options...]
#   # when every task is done (or: sbatch --dependency=afterok:<jobid> ...):
#   vedute-capture --assemble frames --out city.mp4
#
# Each task renders frames i, i+n, i+2n, ... of the path (vedute-capture
# reads SLURM_ARRAY_TASK_ID, _MIN, _STEP and _COUNT itself), into a folder
# every node sees (a shared file system). Tasks are idempotent: a preempted
# or failed task resubmitted (scontrol requeue, or the same sbatch again)
# skips the frames already complete and finishes the rest. Give the array
# as a range (0-3, or 0-15:4 with a step); a list such as 1,5,7 numbers no
# shards and is refused.
#
# The options after the output pattern go to vedute-capture unchanged
# (--buildings, --model, --style, --width, --height, --fps ...); they must be
# the same for every task, or the frames of one job key won't match.
# VEDUTE_CAPTURE names the program (default: vedute-capture on PATH, else
# build/apps/vedute-capture of this checkout).
#SBATCH --job-name=vedute-sequence
#SBATCH --cpus-per-task=2
#SBATCH --mem=4G
#SBATCH --time=02:00:00
#SBATCH --output=vedute-sequence-%A_%a.log
#SBATCH --requeue
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: sbatch --array=0-N $0 CAMERA_PATH.json OUT_PATTERN [vedute-capture options...]" >&2
  exit 1
fi
path="$1"
out="$2"
shift 2

capture="${VEDUTE_CAPTURE:-}"
if [ -z "$capture" ]; then
  if command -v vedute-capture >/dev/null 2>&1; then capture=vedute-capture
  else capture="${SLURM_SUBMIT_DIR:-$(pwd)}/build/apps/vedute-capture"; fi
fi

echo "vedute-sequence: task ${SLURM_ARRAY_TASK_ID:-?} of ${SLURM_ARRAY_TASK_COUNT:-?} on $(hostname)"
exec "$capture" --camera-path "$path" --out "$out" "$@"
