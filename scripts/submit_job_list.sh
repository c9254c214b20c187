#!/bin/sh
# Submits a stemcut job list (the file `--job-list FILE` writes: one shell command per line) to
# Slurm as one job array, a task per line; further options go to sbatch (for example --wait,
# --partition=NAME, --time=30). STEMCUT_ARRAY_LIMIT=K runs at most K tasks at a time.
# Usage: scripts/submit_job_list.sh JOBS.txt [sbatch options...]
# Each task runs its line with sh (the line writes its own job.log); sbatch's output goes to
# JOBS.txt.slurm-<job>_<task>.out beside the list.
set -eu
[ $# -ge 1 ] || { echo "usage: $0 JOBS.txt [sbatch options...]" >&2; exit 2; }
list="$1"; shift
[ -s "$list" ] || { echo "$0: $list: no such job list, or it is empty" >&2; exit 2; }
list=$(readlink -f "$list")
n=$(grep -c . "$list")
limit=${STEMCUT_ARRAY_LIMIT:+%$STEMCUT_ARRAY_LIMIT}
exec sbatch --job-name="stemcut-$(basename "$list" .txt)" --array="1-$n$limit" --cpus-per-task=1 \
  --output="$list.slurm-%A_%a.out" "$@" \
  --wrap "sh -c \"\$(sed -n \"\${SLURM_ARRAY_TASK_ID}p\" '$list')\""
