#!/bin/bash
# A sid run that survives the time limit: Slurm sends SIGUSR1 five minutes before the end, every rank stops at
# the same step, writes a checkpoint and exits with 75; the job then requeues itself and resumes.
#   sbatch --export=ALL,CONFIG=jobs/demo/chain_wave.toml,RUN=runs/chain jobs/slurm/run_resumable.sbatch
# (--export=ALL keeps PATH and the rest of the environment; without ALL only the listed variables reach the job.)
# Tested on a localhost Slurm by CTest slurm.templates (tests/slurm/job_templates.py).
#SBATCH --job-name=sid-run
#SBATCH --ntasks=16
#SBATCH --time=04:00:00
#SBATCH --signal=USR1@300
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=%x-%j.out
set -u
SID=${SID:-build/bin/sid}
if ls "${RUN}"/checkpoints/step_*.h5 >/dev/null 2>&1; then
  srun "$SID" run --resume "$RUN"
else
  srun "$SID" run "$CONFIG" -o "$RUN" --overwrite  # no checkpoint: at most a cut first attempt
fi
rc=$?
if [ $rc -eq 75 ]; then
  echo "sid checkpointed at the time limit; requeueing job $SLURM_JOB_ID"
  scontrol requeue "$SLURM_JOB_ID"
fi
exit $rc
