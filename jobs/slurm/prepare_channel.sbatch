#!/bin/bash
# Prepare a channel on a cluster node (the paper's by default), surviving the time limit like
# run_resumable.sbatch: SIGUSR1 five minutes before the end -> stage checkpoint, exit 75 -> requeue -> --resume.
#   sbatch --export=ALL,PRESET=compact jobs/slurm/prepare_channel.sbatch
#   sbatch --export=ALL,CONFIG=my_bed.toml,OUT=beds/mine jobs/slurm/prepare_channel.sbatch
# (--export=ALL keeps PATH and the rest of the environment; without ALL only the listed variables reach the job.)
# Tested on a localhost Slurm by CTest slurm.templates (tests/slurm/job_templates.py).
#SBATCH --job-name=sid-prepare
#SBATCH --ntasks=32
#SBATCH --time=02:00:00
#SBATCH --signal=USR1@300
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=%x-%j.out
set -u
SID=${SID:-build/bin/sid}
PRESET=${PRESET:-medium}
CONFIG=${CONFIG:-jobs/prepare/channel_${PRESET}.toml}
OUT=${OUT:-channel_${PRESET}}
if [ -f "$OUT/prepare_checkpoint.h5" ] && [ ! -f "$OUT/bed.h5" ]; then
  srun "$SID" prepare "$CONFIG" -o "$OUT" --resume
else
  srun "$SID" prepare "$CONFIG" -o "$OUT"
fi
rc=$?
if [ $rc -eq 75 ]; then
  echo "sid checkpointed the preparation at the time limit; requeueing job $SLURM_JOB_ID"
  scontrol requeue "$SLURM_JOB_ID"
fi
exit $rc
