#!/bin/bash
# Prepare the paper's channel on a cluster node:
#   sbatch --export=PRESET=compact jobs/slurm/prepare_channel.sbatch
#SBATCH --job-name=sid-prepare
#SBATCH --ntasks=32
#SBATCH --time=02:00:00
#SBATCH --output=%x-%j.out
set -eu
SID=${SID:-build/bin/sid}
srun "$SID" prepare "jobs/prepare/channel_${PRESET}.toml" -o "channel_${PRESET}"
