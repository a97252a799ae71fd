#!/usr/bin/python3
"""Command-line faults (issue 14, item 6 in part): every one must say what is wrong with the documented exit code.
  - an unknown option or a missing argument: exit 2 (not CLI11's 104-109);
  - `sid run --resume DIR --steps N` with N not above the checkpoint's step: exit 2, the run left untouched;
  - a [[set]] that selects nothing: a warning naming it;
  - Ctrl-C (SIGINT) checkpoints like SIGTERM: exit 75, and --resume then ends bit for bit as a straight run;
  - a periodic width below twice the pair cutoff + skin: exit 2 naming [domain] width, the bound and what to
    change (it was exit 1 from the engine); a cubic [generate] spacing below one diameter: exit 2 naming the key,
    refused before a lattice is allocated (spacing = 1e-4 m allocated until bad_alloc); `sid prepare` of a
    channel lower than 4 R: exit 2 (it shaved every grain and wrote an empty bed.h5); a config without [[species]]
    runs the paper's base material with a note saying so.
usage: faults_cli.py SID WORKDIR"""
import filecmp
import os
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import ENV, base_config, gas_config, impact_sets  # noqa: E402

SID, WORK = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
BED = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "bed_526.data")
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
os.chdir(WORK)
ok = True


def sid(*args, **kw):
    return subprocess.run([SID, *args], env=ENV, capture_output=True, text=True, **kw)


def check(name, good, detail=""):
    global ok
    print(f"{'ok' if good else 'FAIL'}: {name} {detail}")
    ok &= good


p = sid("run", "--no-such-option")
check("unknown option", p.returncode == 2, f"-> exit {p.returncode}")
p = sid("prepare")
check("missing argument", p.returncode == 2, f"-> exit {p.returncode}")
p = sid("--help")
check("--help", p.returncode == 0, f"-> exit {p.returncode}")

open("short.toml", "w").write(base_config(BED, 200))
p = sid("run", "short.toml", "-q")
check("a short run", p.returncode == 0, p.stderr[-200:])
before = open("short/final.dump").read()
p = sid("run", "--resume", "short", "--steps", "150", "-q")
check("--resume --steps below the checkpoint", p.returncode == 2 and "already at step 200" in p.stderr,
      f"-> exit {p.returncode}: {p.stderr.strip()[:160]}")
check("... leaves the run untouched", open("short/final.dump").read() == before)

open("noset.toml", "w").write(base_config(BED, 5) + "[[set]]\nregion = [5, 6, 5, 6, 5, 6]\nvelocity = [1, 0, 0]\n")
p = sid("run", "noset.toml", "-q")
check("[[set]] selecting nothing warns", p.returncode == 0 and "[[set]] number 1 selects no particle" in p.stderr,
      p.stderr.strip()[:160])

# SIGINT: a run long enough to be interrupted, then resumed to the end, equals the straight run. About 1 s of
# stepping: 3 000 steps (0.1 s) ended before the signal arrived once the pair pass got faster.
N = 30000
open("straight.toml", "w").write(base_config(BED, N) + impact_sets((1.0, 0, 0)))
open("ctrlc.toml", "w").write(base_config(BED, N, run="progress_seconds = 0.1\n") + impact_sets((1.0, 0, 0)))
sid("run", "straight.toml", "-q", check=True)
proc = subprocess.Popen([SID, "run", "ctrlc.toml"], env=ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                        text=True)
for line in proc.stdout:  # wait for the stepping to start
    if line.startswith("step "):
        break
proc.send_signal(signal.SIGINT)
out, err = proc.communicate(timeout=120)
check("SIGINT -> checkpoint and exit 75", proc.returncode == 75 and "stop signal" in err,
      f"-> exit {proc.returncode}: {err.strip()[:160]}")
if proc.returncode == 75:
    p = sid("run", "--resume", "ctrlc", "-q")
    same = p.returncode == 0 and filecmp.cmp("straight/final.dump", "ctrlc/final.dump", shallow=False)
    check("... resumed after SIGINT: bit for bit the straight run", same)
open("narrow.toml", "w").write(gas_config((0.03, 0.003, 0.03), count=2, seed=1, run="steps = 10\n"))
p = sid("run", "narrow.toml", "-q")
check("a periodic width below 2 x (cutoff + skin): exit 2 naming the key, the bound and the remedy",
      p.returncode == 2 and "[domain] width" in p.stderr and "0.00625 m" in p.stderr and "lower [run] skin" in
      p.stderr, f"-> exit {p.returncode}: {p.stderr.strip()[:200]}")
open("dense.toml", "w").write(gas_config(generate='pattern = "cubic"\nspacing = 1e-4\n', run="steps = 10\n"))
t0 = time.time()
p = sid("run", "dense.toml", "-q", timeout=60)
check("a cubic spacing below one diameter: exit 2 naming [generate] spacing, before allocating",
      p.returncode == 2 and "[generate] spacing" in p.stderr and time.time() - t0 < 30,
      f"-> exit {p.returncode} in {time.time() - t0:.1f} s: {p.stderr.strip()[:200]}")
open("nospecies.toml", "w").write(gas_config(count=2, seed=1, species="", run="steps = 10\n"))
p = sid("run", "nospecies.toml", "-q")
check("a config without [[species]] runs the base material and says so", p.returncode == 0 and
      "no [[species]]" in p.stderr, f"-> exit {p.returncode}: {p.stderr.strip()[:160]}")
open("thin.toml", "w").write('[[species]]\nname = "base"\n[prepare]\nsize_in_radii = [40, 8, 0.5]\n')
p = sid("prepare", "thin.toml", "-q", timeout=60)
check("sid prepare of a channel 0.5 R high: exit 2 naming size_in_radii (it settled an empty bed)",
      p.returncode == 2 and "size_in_radii" in p.stderr and not os.path.exists("thin/bed.h5"),
      f"-> exit {p.returncode}: {p.stderr.strip()[:200]}")
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
