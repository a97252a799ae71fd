#!/usr/bin/python3
"""Run directories and resumes that lose nothing (issue 14 items 1, 2 and 5), each against an uninterrupted run
of the same config (bit for bit) or the files as they were before the command:
  - a new run into a directory holding a run is refused (exit 2) and leaves every file of it as it was;
    --overwrite replaces it: only the new run's checkpoints remain and summary.json names one that exists;
  - a run whose setup fails (a rejected time step) leaves an existing run untouched and makes no directory;
  - resume cuts thermo.csv and trajectory.dump back to the checkpoint it resumes from: after a half-written row,
    a partial frame and a fallback to an older checkpoint they equal the uninterrupted run's, byte for byte;
    a thermo.csv emptied by an early kill gets its header back;
  - resume refuses a RUN/config.toml edited since the checkpoint (exit 2, the key named, both values), applies
    it with --accept-changes and records it in summary.json; --steps alone is no change;
  - a checkpoint whose `step` attribute was edited fails its metadata checksum: skipped with a warning.
usage: faults_outputs.py SID WORKDIR"""
import filecmp
import hashlib
import json
import os
import shutil
import sys

import h5py

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import Checks, gas_config, sid_runner  # noqa: E402

SID, WORK = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
os.chdir(WORK)
check = Checks()
sid = sid_runner(SID)

def gas(steps, extra=""):
    return gas_config(run=f"steps = {steps}\nthermo_every = 50\ndump_every = 100\ncheckpoint_every = 100\n"
                          f"checkpoint_keep = 3\n{extra}")


open("a.toml", "w").write(gas(600))
open("b.toml", "w").write(gas(300))
open("bad_dt.toml", "w").write(gas(300, "timestep = 1.0\n"))


def digest(d):
    """Every file under d with its content hash (the state a refused command must leave alone)."""
    out = {}
    for root, _, files in os.walk(d):
        for f in files:
            p = os.path.join(root, f)
            out[os.path.relpath(p, d)] = hashlib.sha256(open(p, "rb").read()).hexdigest()
    return out


sid("run", "a.toml", "-o", "ref", "-q")  # the uninterrupted run
sid("run", "a.toml", "-o", "RUN", "-q")
before = digest("RUN")

# 1. A second run into RUN: refused, nothing touched.
p = sid("run", "b.toml", "-o", "RUN", "-q", check_rc=False)
check("a new run into a run directory is refused with exit 2", p.returncode == 2, f"(rc {p.returncode})")
check("the message says how to continue, replace or move aside",
      all(w in p.stderr for w in ("--resume", "--overwrite", "-o")), f"({p.stderr.strip()[:200]})")
check("the refused run left every file of the earlier run as it was", digest("RUN") == before)

# 2. A failing setup with --overwrite: the earlier run untouched; a new directory is not even made.
p = sid("run", "bad_dt.toml", "-o", "RUN", "-q", "--overwrite", check_rc=False)
check("a rejected time step exits 2", p.returncode == 2, f"(rc {p.returncode}: {p.stderr.strip()[:160]})")
check("... and with --overwrite leaves the earlier run untouched", digest("RUN") == before)
p = sid("run", "bad_dt.toml", "-o", "fresh", "-q", check_rc=False)
check("a rejected time step makes no run directory", p.returncode == 2 and not os.path.exists("fresh"))

# 3. --overwrite replaces the run: only the new run's checkpoints, the summary's checkpoint exists.
open("RUN/notes.txt", "w").write("mine\n")
sid("run", "b.toml", "-o", "RUN", "-q", "--overwrite")
cps = sorted(os.listdir("RUN/checkpoints"))
summ = json.load(open("RUN/summary.json"))
check("--overwrite: the checkpoints are the new run's alone", cps == [f"step_{s:012d}.h5" for s in (100, 200, 300)],
      f"({cps})")
check("--overwrite: summary.json names a checkpoint that exists",
      os.path.exists(os.path.join("RUN", summ["final_checkpoint"])) and summ["steps"] == 300)
check("--overwrite: a file that is not sid's stays", open("RUN/notes.txt").read() == "mine\n")
p = sid("run", "--resume", "RUN", "--steps", "600", "-q", check_rc=False)
check("the replaced run resumes as itself (step 300 -> 600)", p.returncode == 0 and
      json.load(open("RUN/summary.json"))["resumed_from"].endswith("step_000000000300.h5"))
check("... and ends as the uninterrupted run", filecmp.cmp("RUN/final.dump", "ref/final.dump", shallow=False))

# 4. Resume after a kill: a half-written row, a partial frame, the newest checkpoint lost.
shutil.rmtree("K", ignore_errors=True)
sid("run", "a.toml", "-o", "K", "-q")
os.remove("K/checkpoints/step_000000000600.h5")
os.remove("K/checkpoints/step_000000000500.h5")  # falls back to step 400: rows 450..600 are already there
for f in ("summary.json", "final.dump"):
    os.remove(os.path.join("K", f))
open("K/thermo.csv", "a").write("650,0.0001")
open("K/trajectory.dump", "a").write("ITEM: TIMESTEP\n700\nITEM: NUMBER OF ATOMS\n60\nITEM: BOX")
p = sid("run", "--resume", "K", "-q")
check("resume from an older checkpoint says what it cut", "cut" in p.stderr, f"({p.stderr.strip()[-200:]})")
for f in ("thermo.csv", "trajectory.dump", "final.dump"):
    check(f"after the kill and the fallback {f} equals the uninterrupted run's",
          filecmp.cmp(f"K/{f}", f"ref/{f}", shallow=False))

# 5. A thermo.csv emptied by an early kill gets its header back.
shutil.rmtree("E", ignore_errors=True)
sid("run", "a.toml", "-o", "E", "-q", "--steps", "100")
open("E/thermo.csv", "w").close()
sid("run", "--resume", "E", "--steps", "600", "-q")
lines = open("E/thermo.csv").read().splitlines()
ref_lines = open("ref/thermo.csv").read().splitlines()
check("an emptied thermo.csv restarts with its header and the rows after the checkpoint",
      lines[0] == ref_lines[0] and lines[1:] == [l for l in ref_lines[1:] if int(l.split(",")[0]) > 100])

# 6. An edited config.toml: refused, then accepted and recorded; --steps alone is no change.
shutil.rmtree("C", ignore_errors=True)
sid("run", "a.toml", "-o", "C", "-q", "--steps", "300")
text = open("C/config.toml").read()
open("C/config.toml", "w").write(text.replace("restitution = 0.80000000000000004", "restitution = 0.7"))
p = sid("run", "--resume", "C", "--steps", "600", "-q", check_rc=False)
check("resume refuses an edited physics key with exit 2", p.returncode == 2, f"(rc {p.returncode})")
check("... naming the key and both values", "interaction.restitution" in p.stderr and "0.7" in p.stderr and
      "0.8" in p.stderr, f"({p.stderr.strip()[:300]})")
p = sid("run", "--resume", "C", "--steps", "600", "-q", "--accept-changes", check_rc=False)
ch = json.load(open("C/summary.json")).get("config_changes_on_resume", []) if p.returncode == 0 else []
check("--accept-changes applies it and summary.json records it",
      p.returncode == 0 and [c["key"] for c in ch] == ["interaction.restitution"], f"({ch})")
shutil.rmtree("S", ignore_errors=True)
sid("run", "a.toml", "-o", "S", "-q", "--steps", "300")
p = sid("run", "--resume", "S", "--steps", "600", "-q", check_rc=False)
check("--steps alone resumes without a change to accept, and ends as the uninterrupted run",
      p.returncode == 0 and filecmp.cmp("S/final.dump", "ref/final.dump", shallow=False))

# 7. A checkpoint whose step attribute was edited: its metadata checksum refuses it.
shutil.rmtree("T", ignore_errors=True)
sid("run", "a.toml", "-o", "T", "-q", "--steps", "400")
with h5py.File("T/checkpoints/step_000000000400.h5", "r+") as f:
    f.attrs.modify("step", 350)
os.remove("T/summary.json")
p = sid("run", "--resume", "T", "--steps", "600", "-q", check_rc=False)
check("an edited step attribute fails the checkpoint's metadata checksum (skipped, named)",
      "checksummed copy" in p.stderr and "step_000000000400.h5" in p.stderr, f"({p.stderr.strip()[:300]})")
check("... and the run resumes from the older checkpoint to the uninterrupted run's end",
      p.returncode == 0 and filecmp.cmp("T/final.dump", "ref/final.dump", shallow=False) and
      filecmp.cmp("T/thermo.csv", "ref/thermo.csv", shallow=False))
check.finish()
