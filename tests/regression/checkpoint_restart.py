#!/usr/bin/python3
"""Checkpoints: N + N steps through a checkpoint equal 2N straight bit for bit (same and other rank counts),
a damaged / truncated / incomplete checkpoint is refused with a clear error while the previous one is used,
and SIGTERM / SIGUSR1 stop every rank at one step boundary with a checkpoint and exit code 75.

usage: checkpoint_restart.py SID BED WORKDIR [np_list]"""
import os
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import ENV, base_config, impact_sets, read_dump  # noqa: E402

SID, BED, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
N = 600  # steps per half: enough for rebuilds, new contacts and mover hits in the impact bed


def config(path, steps, extra_run="", interaction=""):
    with open(path, "w") as f:
        f.write(base_config(BED, steps, run="progress_seconds = 0.2\n" + extra_run, interaction=interaction) +
                impact_sets((1.0, 0, 0)))


def sid(args, np=1, check=True, **kw):
    cmd = ["mpirun", "--oversubscribe", "-np", str(np), SID] if np > 1 else [SID]
    p = subprocess.run(cmd + args, env=ENV, capture_output=True, text=True, **kw)
    if check and p.returncode != 0:
        sys.exit(f"FAIL: {' '.join(args)} -> {p.returncode}\n{p.stdout}\n{p.stderr}")
    return p


def same_state(a, b, what):
    A, B = read_dump(a), read_dump(b)
    if A.shape != B.shape or not (A == B).all():
        diff = abs(A - B).max() if A.shape == B.shape else "shape"
        sys.exit(f"FAIL: {what}: final states differ (max |diff| {diff})")
    print(f"ok: {what}: {A.shape[0]} particles bit for bit")


shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
os.chdir(WORK)
config("straight.toml", 2 * N)
config("half.toml", N)
sid(["run", "straight.toml", "-q"])

# 1. Same rank count: N steps (final checkpoint), then --resume to 2N.
sid(["run", "half.toml", "-q"])
assert os.path.exists("half/checkpoints/step_%012d.h5" % N), os.listdir("half/checkpoints")
shutil.copytree("half", "half_np2")
shutil.copytree("half", "half_bad")
sid(["run", "--resume", "half", "--steps", str(2 * N), "-q"])
same_state("straight/final.dump", "half/final.dump", "resume on 1 rank")

# 2. Another rank count reads the same checkpoint (sid is rank-count invariant bit for bit).
for np in (2, 3):
    d = f"half_np{np}"
    if not os.path.exists(d):
        shutil.copytree("half_bad", d)
    sid(["run", "--resume", d, "--steps", str(2 * N), "-q"], np=np)
    same_state("straight/final.dump", f"{d}/final.dump", f"checkpoint from 1 rank resumed on {np} ranks")

# 2b. The LIGGGHTS history mode keeps springs of separated pairs and movers until the next rebuild: the
# checkpoint must carry them (and their touch state) so that the resumed run keeps and drops the same ones.
LIG = 'history = "liggghts"\n'
config("lig_straight.toml", 2 * N, "movers_trigger_rebuild = true\n", LIG)
config("lig_half.toml", N, "movers_trigger_rebuild = true\n", LIG)
sid(["run", "lig_straight.toml", "-q"])
sid(["run", "lig_half.toml", "-q"])
shutil.copytree("lig_half", "lig_half_np2")
sid(["run", "--resume", "lig_half", "--steps", str(2 * N), "-q"])
same_state("lig_straight/final.dump", "lig_half/final.dump", "history = liggghts: resume on 1 rank")
sid(["run", "--resume", "lig_half_np2", "--steps", str(2 * N), "-q"], np=2)
same_state("lig_straight/final.dump", "lig_half_np2/final.dump", "history = liggghts: resume on 2 ranks")

# 3. A damaged newest checkpoint is refused by name and the previous one is used; a lone damaged one is an error.
config("every.toml", N, "checkpoint_every = 200\ncheckpoint_keep = 3\n")  # keeps 200, 400, 600
sid(["run", "every.toml", "-q"])
cps = sorted(os.listdir("every/checkpoints"))
assert cps == ["step_%012d.h5" % s for s in (200, 400, 600)], cps
newest = "every/checkpoints/" + cps[-1]
# Flip bytes inside the chunk of particles/velocity (located with h5py): Fletcher32 must catch it.
loc = subprocess.run(["/usr/bin/python3", "-c", "import h5py, sys; d = h5py.File(sys.argv[1], 'r')"
                      "['particles/velocity']; c = d.id.get_chunk_info(0); print(c.byte_offset, c.size)", newest],
                     check=True, capture_output=True, text=True).stdout.split()
start, size = int(loc[0]), int(loc[1])
raw = bytearray(open(newest, "rb").read())
for k in range(start + size // 2, start + size // 2 + 16):
    raw[k] ^= 0xFF
open(newest, "wb").write(raw)
p = sid(["run", "--resume", "every", "--steps", str(2 * N)], check=False)
if p.returncode != 0 or "fails its checksum" not in p.stderr or "step 400" not in p.stdout:
    sys.exit(f"FAIL: a corrupted checkpoint was not refused and skipped (rc {p.returncode})\n{p.stdout}\n{p.stderr}")
print("ok: flipped bytes refused:", p.stderr.strip().splitlines()[0])
same_state("straight/final.dump", "every/final.dump", "corrupt newest skipped, resumed from step 400")
# Truncated: the run above wrote steps 1000, 1200; cut the newest (1200) and drop 1000 -> 800 is used.
cps = sorted(os.listdir("every/checkpoints"))
assert cps[-1] == "step_%012d.h5" % (2 * N), cps
data = open("every/checkpoints/" + cps[-1], "rb").read()
open("every/checkpoints/" + cps[-1], "wb").write(data[: len(data) // 3])
os.remove("every/checkpoints/" + cps[-2])
p = sid(["run", "--resume", "every", "--steps", str(2 * N)], check=False)
if p.returncode != 0 or "skipping checkpoint" not in p.stderr or "step %d" % (2 * N - 400) not in p.stdout:
    sys.exit(f"FAIL: truncated newest checkpoint not skipped (rc {p.returncode})\n{p.stdout}\n{p.stderr}")
print("ok: truncated file refused:", p.stderr.strip().splitlines()[0])
same_state("straight/final.dump", "every/final.dump", "truncated newest skipped, resumed from step 800")
# Incomplete (no `complete` attribute): refused.
h5 = "half_bad/checkpoints/step_%012d.h5" % N
subprocess.run(["/usr/bin/python3", "-c",
                f"import h5py; f = h5py.File('{h5}', 'a'); del f.attrs['complete']; f.close()"], check=True)
p = sid(["run", "--resume", "half_bad", "--steps", str(2 * N), "-q"], check=False)
if p.returncode != 2 or "incomplete" not in p.stderr:
    sys.exit(f"FAIL: incomplete checkpoint not refused (rc {p.returncode})\n{p.stderr}")
print("ok: incomplete checkpoint refused:", p.stderr.strip().splitlines()[-1])


# 4. Signals: the run stops at a step boundary with a checkpoint and exit code 75, and resumes to the same end.
def signal_run(name, np, sig, to_ranks):
    config(f"{name}.toml", 1000000)
    cmd = (["mpirun", "--oversubscribe", "-np", str(np)] if np > 1 else []) + [SID, "run", f"{name}.toml"]
    p = subprocess.Popen(cmd, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    t0 = time.time()
    while not os.path.exists(f"{name}/config.toml"):  # written just before the step loop
        if time.time() - t0 > 60 or p.poll() is not None:
            sys.exit(f"FAIL: {name} did not start")
        time.sleep(0.05)
    time.sleep(1.0)
    if to_ranks:  # as Slurm signals every task: here only one rank, the others must agree anyway
        pids = subprocess.run(["pgrep", "-f", f"{SID} run {name}.toml"], capture_output=True, text=True).stdout.split()
        ranks = [q for q in pids if int(q) != p.pid]
        os.kill(int(ranks[-1]), sig)
    else:
        os.kill(p.pid, sig)
    out, err = p.communicate(timeout=120)
    if p.returncode != 75 or "checkpoint at step" not in err:
        sys.exit(f"FAIL: {name}: signal -> rc {p.returncode}\n{out}\n{err}")
    step = int(err.split("checkpoint at step ")[1].split()[0])
    print(f"ok: {name}: {signal.Signals(sig).name} -> exit 75 at step {step}")
    if not 0 < step < 1000000:
        sys.exit(f"FAIL: {name}: implausible stop step {step}")
    # Resume, possibly on another rank count, and compare with a straight run of the same length.
    sid(["run", "--resume", name, "--steps", str(step + 200), "-q"], np=3 - np if np < 3 else 1)
    config(f"{name}_ref.toml", step + 200)
    sid(["run", f"{name}_ref.toml", "-q"])
    same_state(f"{name}_ref/final.dump", f"{name}/final.dump", f"{name}: resumed after the signal")


signal_run("sigterm", 1, signal.SIGTERM, False)
signal_run("sigusr1", 2, signal.SIGUSR1, False)  # mpirun forwards SIGUSR1 to the ranks
signal_run("sigterm_one_rank", 2, signal.SIGTERM, True)
print("PASS")
