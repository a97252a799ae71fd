#!/usr/bin/python3
"""The plain job templates of jobs/slurm/ on a real (localhost) Slurm, 2 tasks each:
  - prepare_channel.sbatch prepares a tiny medium channel (32 R x 8 R x 16 R, ~550 grains); the bed equals, bit
    for bit, the one `sid prepare` makes on 1 rank without Slurm;
  - run_resumable.sbatch runs an impact on that bed; mid-run the job gets SIGUSR1 the way Slurm sends it before
    the time limit (`scancel --signal=USR1`, to the job's steps), sid checkpoints and exits 75, the job requeues
    itself, resumes from the checkpoint and ends bit for bit as the same run made straight through on 1 rank.
usage: job_templates.py SID REPO WORKDIR   (inside tests/slurm/localhost_slurm.sh)"""
import json
import os
import re
import shutil
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "support"))
sys.path.insert(0, HERE)
from sidtest import ENV, Checks, read_dump, sid_runner  # noqa: E402
from slurm_jobs import job, sbatch, wait_for, wait_for_text  # noqa: E402

SID, REPO, WORK = sys.argv[1], sys.argv[2], os.path.abspath(sys.argv[3])
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
os.chdir(WORK)
check = Checks()
sid = sid_runner(SID)
STEPS = 60000  # about 10-20 s on 2 shared cores: long enough to be stopped in the middle

# 1. The preparation template, and the same preparation without Slurm.
open("bed.toml", "w").write('[domain]\ngravity = 9.81\n[prepare]\npreset = "medium"\n'
                            'size_in_radii = [32, 8, 16]\n[run]\nprogress_seconds = 30\n')
common = ["--ntasks=2", f"--chdir={WORK}"]
j = sbatch(os.path.join(REPO, "jobs/slurm/prepare_channel.sbatch"), *common, "--output=prepare-%j.out",
           f"--export=ALL,SID={SID},CONFIG=bed.toml,OUT=bed", env=ENV)
info = wait_for(j, timeout=180)
check("prepare_channel.sbatch completes", info.get("JobState") == "COMPLETED",
      f"(job {j}: {info.get('JobState')}, exit {info.get('ExitCode')})")
if not os.path.exists("bed/bed.h5"):
    print(open(f"prepare-{j}.out").read()[-3000:])
    check.finish()
sid("prepare", "bed.toml", "-o", "bed_local", "-q")
a, b = read_dump("bed/bed.dump"), read_dump("bed_local/bed.dump")
check("the bed from Slurm (2 ranks) = sid prepare on 1 rank, bit for bit", a.shape == b.shape and (a == b).all(),
      f"({a.shape[0]} grains)")

# 2. The resumable run template, stopped mid-run with the time-limit signal, and the straight run.
open("impact.toml", "w").write(f'[domain]\ngravity = 9.81\n[interaction]\nrestitution = 0.55\n[run]\n'
                               f'initial = "bed/bed.h5"\ntimestep = 1e-6\nsteps = {STEPS}\n'
                               'progress_seconds = 0.5\n[[set]]\nregion = [-1, 0.0025, -1, 1, 0.002, 1]\n'
                               'velocity = [2.0, 0.0, 0.0]\n')
j = sbatch(os.path.join(REPO, "jobs/slurm/run_resumable.sbatch"), *common, "--output=run-%j.out",
           f"--export=ALL,SID={SID},CONFIG=impact.toml,RUN=run", env=ENV)
out = f"run-{j}.out"
started = wait_for_text(out, r"particle-steps/s", timeout=120)  # sid runs and has its signal handlers
check("run_resumable.sbatch starts the run", started, f"(job {j})")
if started:
    os.system(f"scancel --signal=USR1 {j}")  # to the job's steps, as --signal=USR1@300 does at the time limit
sid("run", "impact.toml", "-o", "straight", "-q")  # the reference, on 1 rank, while the job waits to requeue
info = wait_for(j, timeout=300)
log = open(out).read()
stop = re.search(r"stop signal received: checkpoint at step (\d+)", log)
check("sid stopped on SIGUSR1 with a checkpoint in the middle of the run",
      stop is not None and 0 < int(stop.group(1)) < STEPS, f"(step {stop.group(1) if stop else None} of {STEPS})")
check("the job requeued itself on exit 75", "requeueing job" in log and info.get("Restarts") == "1",
      f"(Restarts={info.get('Restarts')})")
check("the requeued job completes", info.get("JobState") == "COMPLETED",
      f"({info.get('JobState')}, exit {info.get('ExitCode')})")
if os.path.exists("run/final.dump"):
    s = json.load(open("run/summary.json"))
    check("the resumed run reached the last step on 2 ranks", s["steps"] == STEPS and s["ranks"] == 2,
          f"(steps {s['steps']}, ranks {s['ranks']})")
    a, b = read_dump("straight/final.dump"), read_dump("run/final.dump")
    check("preempted + resumed under Slurm = straight run, bit for bit", a.shape == b.shape and (a == b).all(),
          f"({a.shape[0]} grains)")
else:
    check("the resumed run wrote final.dump", False)
if not check.ok:
    print(log[-3000:])
print("slurm job record:", {k: job(j).get(k) for k in ("JobState", "Restarts", "ExitCode", "RunTime")})
check.finish()
