#!/usr/bin/python3
"""Fault injection (issue 14): a 2-rank run is killed with SIGKILL (every process of the job at once, as a node
loss or the OOM killer would) five times, then resumed each time, and must end with final.dump, thermo.csv and
trajectory.dump byte for byte those of an uninterrupted run. The kills land at different moments:
  1. right after the start, before the first checkpoint (the run is started again with --overwrite);
  2. while a checkpoint is being written (its PATH.tmp exists);
  3. between checkpoints, thermo rows already past the newest checkpoint;
  4. while a trajectory frame is being appended;
  5. at a random moment (seeded; the seed is printed).
usage: faults_sigkill.py SID WORKDIR [--seed N]"""
import filecmp
import os
import random
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import ENV, Checks, gas_config, sid_runner  # noqa: E402

SID, WORK = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
SEED = int(sys.argv[sys.argv.index("--seed") + 1]) if "--seed" in sys.argv else 20261218
rng = random.Random(SEED)
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
os.chdir(WORK)
check = Checks()
sid = sid_runner(SID)
STEPS = 20000  # ~10 s on 2 quiet cores: long enough for every kill to land on a running job
open("bed.toml", "w").write(gas_config((0.08, 0.03, 0.08), count=5000, seed=11, fill_height=0.07,
                                      run=f"steps = {STEPS}\nthermo_every = 100\ndump_every = 2000\n"
                                          "checkpoint_every = 1000\ncheckpoint_keep = 2\n"))
MPI = ["mpirun", "--oversubscribe", "-np", "2", SID]
t0 = time.time()
sid("run", "bed.toml", "-o", "ref", "-q", ranks=2)
t_ref = time.time() - t0
print(f"uninterrupted 2-rank run: {t_ref:.1f} s (seed {SEED})")


def kill_job(p):
    """SIGKILL to mpirun and every rank: the whole session the job was started in."""
    for pid in [int(d) for d in os.listdir("/proc") if d.isdigit()]:
        try:
            if os.getsid(pid) == p.pid:
                os.kill(pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
    p.wait()


def rows(path):
    try:
        return open(path).read().count("\n")
    except FileNotFoundError:
        return 0


def newest_checkpoint_step():
    try:
        names = [n for n in os.listdir("RUN/checkpoints") if n.endswith(".h5")]
    except FileNotFoundError:
        return -1
    return max((int(n[5:17]) for n in names), default=-1)


# Each trigger returns True when the job is to be killed now (polled every millisecond).
def soon_after_start(t):
    """As soon as the setup wrote config.toml: stepping, no checkpoint yet."""
    return os.path.exists("RUN/config.toml") and newest_checkpoint_step() < 0


def during_checkpoint_write(t):
    try:
        return any(n.endswith(".tmp") for n in os.listdir("RUN/checkpoints"))
    except FileNotFoundError:
        return False


def rows_past_checkpoint(t):
    s = newest_checkpoint_step()
    return s >= 0 and rows("RUN/thermo.csv") - 1 > (s // 100) + 3  # header + rows 0..s, and some beyond


traj_size = [0]


def during_frame_write(t):
    try:
        size = os.path.getsize("RUN/trajectory.dump")
    except FileNotFoundError:
        return False
    grew = traj_size[0] > 0 and size > traj_size[0]
    traj_size[0] = size
    return grew


at_random = rng.uniform(0.2, 0.8) * t_ref


def random_moment(t):
    # A host that speeds up after the reference run can finish the segment before the random time: then the
    # kill lands once 90 % of the run's thermo rows are out, still mid-run.
    return t > at_random or rows("RUN/thermo.csv") - 1 >= 0.9 * STEPS / 100


triggers = [("soon after the start", soon_after_start), ("during a checkpoint write", during_checkpoint_write),
            ("between checkpoints", rows_past_checkpoint), ("during a trajectory frame", during_frame_write),
            (f"at a random moment ({at_random:.2f} s in)", random_moment)]
first = True
kills = 0
for name, trigger in triggers:
    if first or newest_checkpoint_step() < 0:
        cmd = MPI + ["run", "bed.toml", "-o", "RUN", "-q"] + ([] if first else ["--overwrite"])
    else:
        cmd = MPI + ["run", "--resume", "RUN", "-q"]
    first = False
    p = subprocess.Popen(cmd, env=ENV, start_new_session=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    start, fired = time.time(), False
    while p.poll() is None:
        if trigger(time.time() - start):
            kill_job(p)
            fired = True
            break
        time.sleep(0.001)
    err = p.stdout.read().decode()
    print(f"kill {name}: {'killed' if fired else 'the segment finished first'} at checkpoint step "
          f"{newest_checkpoint_step()}, thermo rows {rows('RUN/thermo.csv') - 1} {err.strip()[-160:]}")
    kills += fired
    if not fired and p.returncode != 0:
        check(f"segment '{name}' ran", False, f"(rc {p.returncode}: {err[-400:]})")
check("five SIGKILLs landed on a running job", kills == 5, f"({kills})")
cmd = ["run", "--resume", "RUN", "-q"] if newest_checkpoint_step() >= 0 else ["run", "bed.toml", "-o", "RUN",
                                                                              "-q", "--overwrite"]
sid(*cmd, ranks=2)
for f in ("final.dump", "thermo.csv", "trajectory.dump"):
    check(f"after 5 kills and resumes {f} equals the uninterrupted run's, byte for byte",
          filecmp.cmp(f"RUN/{f}", f"ref/{f}", shallow=False))

# SIGTERM to the launcher (tools/sid-mpirun; plain mpirun aborts with exit 1): the job checkpoints, exits 75.
LAUNCHER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "sid-mpirun")
p = subprocess.Popen([LAUNCHER, "--oversubscribe", "-np", "2", SID, "run", "bed.toml", "-o", "W", "-q"], env=ENV,
                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
while p.poll() is None and not (os.path.isdir("W/checkpoints") and any(
        n.endswith(".h5") for n in os.listdir("W/checkpoints"))):
    time.sleep(0.01)
p.send_signal(signal.SIGTERM)
out = p.communicate()[0].decode()
check("SIGTERM to tools/sid-mpirun: the job checkpoints and exits 75", p.returncode == 75,
      f"(rc {p.returncode}: {out.strip()[-300:]})")
sid("run", "--resume", "W", "-q", ranks=2)
check("... and resumes to the uninterrupted run's final.dump", filecmp.cmp("W/final.dump", "ref/final.dump",
                                                                          shallow=False))
check.finish()
