#!/usr/bin/python3
"""`sid export-liggghts` writes a bed that LIGGGHTS runs as the same problem: for the 526-particle bed with a
frozen floor raft and a piston strip (movers included), LIGGGHTS' step-0 forces from the exported deck agree
with sid's step-0 forces to 1e-9 relative.
usage: export_liggghts.py SID BED WORKDIR"""
import os
import subprocess
import sys

import numpy as np

SID, BED, WORK = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3]
os.makedirs(WORK, exist_ok=True)
cfg = os.path.join(WORK, "exp.toml")
with open(cfg, "w") as f:
    f.write(f"""[domain]
gravity = 1.625
[[species]]
name = "base"
[interaction]
restitution = 0.55
[run]
initial = "{BED}"
steps = 0
skin = 0.000625
[[set]]
region = [-1, 1, -1, 1, -1, 0.002]
frozen = true
[[set]]
region = [-1, 0.0025, -1, 1, -1, 1]
velocity = [1.0, 0, 0]
""")
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
exp = os.path.join(WORK, "liggghts")
subprocess.run([SID, "export-liggghts", cfg, "-o", exp], env=env, check=True)
subprocess.run(["liggghts", "-in", "in.sid", "-log", "log.liggghts", "-screen", "none"], cwd=exp, env=env, check=True)
subprocess.run([SID, "run", cfg, "-o", os.path.join(WORK, "sid"), "-q"], env=env, check=True)


def read(path):
    lines = open(path).read().split("\n")
    i = [k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS")][0]
    a = np.array([[float(x) for x in l.split()] for l in lines[i + 1:] if l.strip()])
    return a[np.argsort(a[:, 0])]


lig, sid = read(os.path.join(exp, "dump0.txt")), read(os.path.join(WORK, "sid", "final.dump"))
ok = lig.shape == sid.shape and (lig[:, 0] == sid[:, 0]).all()
F, G = lig[:, 8:11], sid[:, 8:11]
scale = np.maximum(np.linalg.norm(F, axis=1), 1e-3 * np.abs(F).max())
rel = (np.linalg.norm(F - G, axis=1) / scale).max()
dx = np.abs(lig[:, 2:5] - sid[:, 2:5]).max()
print(f"exported bed: {lig.shape[0]} atoms, step-0 force max relative difference {rel:.3e} (limit 1e-9), "
      f"positions differ by {dx:.1e} m, frozen in deck: {'fix freezer' in open(os.path.join(exp, 'in.sid')).read()}")
ok = ok and rel < 1e-9 and dx == 0.0
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
