#!/usr/bin/python3
"""Rank-count invariance (issue 3): the ~2k-particle dense bed with gravity, walls, a frozen floor raft and
frozen movers driven along it (plus launched piston grains) run for 2000 steps on NP ranks must end in a
final state identical bit for bit to the 1-rank run.
With CASE = rebalance the bed fills only the left half of a box twice as long, so the uniform slabs start
badly unbalanced and the load balancer moves the faces at the first rebuild (particles then migrate several
slabs at once).
usage: rank_invariance.py SID BED WORKDIR NP [CASE]   (NP = 1 makes the reference)"""
import filecmp
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import ENV, base_config, impact_sets  # noqa: E402

SID, BED, WORK, NP = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3], int(sys.argv[4])
CASE = sys.argv[5] if len(sys.argv) > 5 else "channel"
BOX = "length = 0.0714286\nwidth = 0.02\nheight = 0.25\n" if CASE in ("rebalance", "empty") else ""
# CASE = empty: the same half-filled box with rebalancing off, so the right-hand ranks own no particle at all.
RUN = "rebalance_every = 0\n" if CASE == "empty" else ""
os.makedirs(WORK, exist_ok=True)
cfg = os.path.join(WORK, "invariance.toml")
with open(cfg, "w") as f:
    f.write(base_config(BED, 2000, domain=BOX, run="lost_particles = \"delete\"\n" + RUN) +
            impact_sets((6.0, 0.5, 1.0)))
env = ENV
out = os.path.join(WORK, f"np{NP}")
r = subprocess.run(["mpirun", "-np", str(NP), "--oversubscribe", SID, "run", cfg, "-o", out, "--overwrite"], env=env, check=True,
                   capture_output=True, text=True)
print("\n".join(l for l in r.stdout.splitlines() if "rebalanced" in l))
if CASE == "rebalance" and NP > 1 and "rebalanced" not in r.stdout:
    sys.exit("the load balancer did not move the slab faces")
if NP == 1:
    print("reference written:", out)
    sys.exit(0)
ref = os.path.join(WORK, "np1", "final.dump")
same = filecmp.cmp(ref, os.path.join(out, "final.dump"), shallow=False)
print(f"np={NP}: final state {'identical bit for bit' if same else 'DIFFERS'} to np=1")
# Each contact is counted once, by the rank owning its lower-id grain (or its free grain, with a mover).
counts = [json.load(open(os.path.join(WORK, d, "summary.json")))["contacts"] for d in ("np1", f"np{NP}")]
thermo = [open(os.path.join(WORK, d, "thermo.csv")).read().splitlines()[-1].split(",")[5] for d in ("np1", f"np{NP}")]
print(f"np={NP}: contacts {counts[1]} (np=1: {counts[0]}), last thermo row {thermo[1]} (np=1: {thermo[0]})")
sys.exit(0 if same and counts[0] == counts[1] and thermo[0] == thermo[1] else 1)
