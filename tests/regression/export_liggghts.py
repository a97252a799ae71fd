#!/usr/bin/python3
"""`sid export-liggghts` writes a bed that LIGGGHTS runs as the same problem: for the 526-particle bed with a
frozen floor raft and a piston strip (movers included), LIGGGHTS' step-0 forces from the exported deck agree
with sid's step-0 forces to 1e-9 relative.
usage: export_liggghts.py SID BED WORKDIR"""
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import ENV, base_config, impact_sets, max_relative_force_difference, read_dump  # noqa: E402

SID, BED, WORK = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3]
os.makedirs(WORK, exist_ok=True)
cfg = os.path.join(WORK, "exp.toml")
with open(cfg, "w") as f:
    f.write(base_config(BED, 0) + impact_sets((1.0, 0, 0)))
env = ENV
exp = os.path.join(WORK, "liggghts")
subprocess.run([SID, "export-liggghts", cfg, "-o", exp], env=env, check=True)
subprocess.run(["liggghts", "-in", "in.sid", "-log", "log.liggghts", "-screen", "none"], cwd=exp, env=env, check=True)
subprocess.run([SID, "run", cfg, "-o", os.path.join(WORK, "sid"), "-q", "--overwrite"], env=env, check=True)


lig, sid = read_dump(os.path.join(exp, "dump0.txt")), read_dump(os.path.join(WORK, "sid", "final.dump"))
ok = lig.shape == sid.shape and (lig[:, 0] == sid[:, 0]).all()
rel = max_relative_force_difference(lig, sid)
dx = np.abs(lig[:, 2:5] - sid[:, 2:5]).max()
print(f"exported bed: {lig.shape[0]} atoms, step-0 force max relative difference {rel:.3e} (limit 1e-9), "
      f"positions differ by {dx:.1e} m, frozen in deck: {'fix freezer' in open(os.path.join(exp, 'in.sid')).read()}")
ok = ok and rel < 1e-9 and dx == 0.0
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
