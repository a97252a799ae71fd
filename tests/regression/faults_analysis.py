#!/usr/bin/python3
"""`sid packing` never prints nan or impossible values (issue 14 item 7): it refuses the input with the reason.
  - a multi-frame dump: refused, the frame count named (it used the first frame silently);
  - a measurement region without grains (an over-large --floor-layer, a two-grain bed): exit 2 with the
    floor, surface and layers, no nan;
  - --bin 0: a short message (CLI11 printed a 300-digit bound);
  - a sid checkpoint (bed.h5, a run's checkpoint) is read ("unrecognised header line ''" before): phi0 equals
    that of the same state as a dump, and its frozen grains are the raft.
usage: faults_analysis.py SID BED WORKDIR"""
import json
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import ENV, Checks, base_config, impact_sets, sid_runner  # noqa: E402

SID, BED, WORK = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3])
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
os.chdir(WORK)
check = Checks()
sid = sid_runner(SID)


def packing(*args):
    return subprocess.run([SID, "packing", *args], env=ENV, capture_output=True, text=True)


open("run.toml", "w").write(base_config(BED, 20, run="dump_every = 10\ncheckpoint_every = 0\n") +
                            impact_sets((0.0, 0.0, 0.0)))  # the floor raft frozen
sid("run", "run.toml", "-o", "run", "-q")
p = packing("run/trajectory.dump")
check("a multi-frame dump is refused, its frame count named", p.returncode == 2 and "3 frames" in p.stderr,
      f"(rc {p.returncode}: {p.stderr.strip()[:160]})")
p = packing("run/final.dump", "--floor-layer", "1000")
check("an empty measurement region: exit 2 with the reason, no nan",
      p.returncode == 2 and "no grains between" in p.stderr and "nan" not in p.stdout + p.stderr.split("(")[0],
      f"(rc {p.returncode}: {p.stderr.strip()[:200]})")
lines = open("run/final.dump").read().split("\n")
head = [k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS")][0]
lines[3] = "2"
open("two.dump", "w").write("\n".join(lines[:head + 3]) + "\n")
p = packing("two.dump")
check("a two-grain bed: exit 2 with the reason", p.returncode == 2 and "no grains between" in p.stderr,
      f"(rc {p.returncode}: {p.stderr.strip()[:200]})")
p = packing("run/final.dump", "--bin", "0")
check("--bin 0: exit 2 with a short message", p.returncode == 2 and "must be > 0" in p.stderr and
      len(p.stderr) < 200, f"(rc {p.returncode}: {p.stderr.strip()[:200]})")
ck = os.path.join("run", json.load(open("run/summary.json"))["final_checkpoint"])
a, b = packing(ck, "--json"), packing("run/final.dump", "--json")
check("a sid checkpoint is read", a.returncode == 0, f"(rc {a.returncode}: {a.stderr.strip()[:200]})")
if a.returncode == 0 and b.returncode == 0:
    ja, jb = json.loads(a.stdout), json.loads(b.stdout)
    check("... phi0 equals that of the same state as a dump", ja["phi0"] == jb["phi0"] and
          ja["phi0_cells"] == jb["phi0_cells"], f"({ja['phi0']} vs {jb['phi0']})")
    c = packing(ck, "--json", "--exclude-frozen", "--floor-layer", "0")
    jc = json.loads(c.stdout) if c.returncode == 0 else {}
    d = packing("run/final.dump", "--json", "--exclude-frozen", "--frozen-below", "0.002", "--floor-layer", "0")
    e = packing(ck, "--json", "--floor-layer", "0")
    je = json.loads(e.stdout) if e.returncode == 0 else {}
    jd = json.loads(d.stdout) if d.returncode == 0 else {}
    check("... its frozen grains are the raft (as --frozen-below 2 mm on the dump)",
          jc.get("phi0_cells") == jd.get("phi0_cells") and jc.get("phi0") == jd.get("phi0") and
          jc.get("phi0_cells", 0) < je.get("phi0_cells", 0),
          f"({jc.get('phi0_cells')} vs {jd.get('phi0_cells')}, {je.get('phi0_cells')} with the raft)")
check.finish()
