#!/usr/bin/python3
"""The localhost Slurm runs sid as an MPI job: `srun -n 2` starts one sid run on 2 ranks (PMIx), which ends
bit for bit as the same run on 1 rank without Slurm (sid is rank-count invariant).
usage: srun_ranks.py SID BED WORKDIR   (inside tests/slurm/localhost_slurm.sh)"""
import json
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import ENV, Checks, base_config, impact_sets, read_dump, sid_runner  # noqa: E402

SID, BED, WORK = sys.argv[1], sys.argv[2], os.path.abspath(sys.argv[3])
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
os.chdir(WORK)
check = Checks()
open("run.toml", "w").write(base_config(BED, 400) + impact_sets((1.0, 0, 0)))
sid_runner(SID)("run", "run.toml", "-o", "local", "-q")
p = subprocess.run(["srun", "-n", "2", SID, "run", "run.toml", "-o", "srun", "-q"], env=ENV,
                   capture_output=True, text=True, timeout=120)
check("srun -n 2 sid run exits 0", p.returncode == 0, f"(rc {p.returncode}) {p.stderr[-1500:]}")
if p.returncode == 0:
    s = json.load(open("srun/summary.json"))
    check("the run had 2 MPI ranks", s["ranks"] == 2, f"(ranks {s['ranks']})")
    a, b = read_dump("local/final.dump"), read_dump("srun/final.dump")
    check("2 ranks under srun = 1 rank without Slurm, bit for bit", a.shape == b.shape and (a == b).all(),
          f"({a.shape[0]} grains)")
check.finish()
