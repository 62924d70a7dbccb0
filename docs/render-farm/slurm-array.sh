#!/bin/bash
#SBATCH --job-name=shot12
#SBATCH --array=0-29%10           # 30 ranges, 10 at a time
#SBATCH --cpus-per-task=2
#SBATCH --mem=4G
#SBATCH --output=logs/shot12_%a.log
set -euo pipefail
FRAMES_PER_TASK=48
FRAME_COUNT=1440
FIRST=$(( SLURM_ARRAY_TASK_ID * FRAMES_PER_TASK ))
LAST=$(( FIRST + FRAMES_PER_TASK - 1 ))
(( LAST > FRAME_COUNT - 1 )) && LAST=$(( FRAME_COUNT - 1 ))
/opt/inkbetween/scripts/render /shared/shots/shot12.inkbetween.json \
  --out /shared/shots/shot12/frames --format png --frames "$FIRST-$LAST" --size 1920x1080
