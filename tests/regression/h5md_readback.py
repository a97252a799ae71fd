#!/usr/bin/python3
"""Reads sid's H5MD snapshots back with h5py (Debian python3-h5py) and checks the H5MD 1.1 layout, units and
values against the final LIGGGHTS-style dump of the same run, at 1 and 2 ranks (parallel HDF5 writes).
usage: h5md_readback.py SID BED WORKDIR"""
import os
import subprocess
import sys

import h5py
import numpy as np

SID, BED, WORK = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3]
os.makedirs(WORK, exist_ok=True)
cfg = os.path.join(WORK, "snap.toml")
with open(cfg, "w") as f:
    f.write(f"""[[species]]
name = "base"
[run]
initial = "{BED}"
steps = 200
snapshot_every = 100
[[set]]
region = [-1, 0.0025, -1, 1, -1, 1]
velocity = [1.0, 0, 0]
""")
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


for np_ in (1, 2):
    out = os.path.join(WORK, f"np{np_}")
    subprocess.run(["mpirun", "-np", str(np_), "--oversubscribe", SID, "run", cfg, "-o", out, "-q", "--overwrite"], env=env,
                   check=True)
    snap = os.path.join(out, "snapshots", "step_000000200.h5")
    check(os.path.exists(snap) and os.path.exists(os.path.join(out, "snapshots", "step_000000100.h5")),
          f"np={np_}: snapshots at steps 100 and 200")
    check(os.path.exists(snap.replace(".h5", ".xdmf2")), f"np={np_}: XDMF sidecar")
    check(not any(n.endswith(".tmp") for n in os.listdir(os.path.join(out, "snapshots"))), "no temporary files left")
    with h5py.File(snap, "r") as h:
        check(list(h["h5md"].attrs["version"]) == [1, 1], "h5md version 1.1")
        check(h["h5md/creator"].attrs["name"] in (b"sid", "sid"), "creator is sid")
        g = h["particles/all"]
        pos = g["position/value"][()]
        n = pos.shape[1]
        check(pos.shape == (1, n, 3) and n == 526, f"position/value shape (1, N, 3), N = {n}")
        check(g["position/value"].attrs["unit"] in (b"m", "m"), "position unit m")
        check(g["velocity/value"].attrs["unit"] in (b"m s-1", "m s-1"), "velocity unit m s-1")
        check(int(g["position/step"][0]) == 200 and abs(float(g["position/time"][0]) - 2e-4) < 1e-15, "step and time")
        check([b.decode() if isinstance(b, bytes) else b for b in g["box"].attrs["boundary"]] == ["none", "periodic", "none"],
              "box boundary none periodic none")
        ids = g["id"][()]
        check(sorted(ids.tolist()) == list(range(1, n + 1)), "every id once")
        cfgtext = h["parameters"].attrs["config"]
        cfgtext = cfgtext.decode() if isinstance(cfgtext, bytes) else cfgtext
        check("restitution" in cfgtext, "parameters carry the effective config")
        # Values: the final dump of the same run (full precision) by id.
        lines = open(os.path.join(out, "final.dump")).read().split("\n")
        dump = np.array([[float(v) for v in l.split()] for l in lines[9:] if l.strip()])
        by_id = {int(r[0]): r for r in dump}
        ref = np.array([by_id[i][2:5] for i in ids])
        vref = np.array([by_id[i][5:8] for i in ids])
        check(np.array_equal(pos[0], ref), "positions equal the dump bit for bit")
        check(np.array_equal(g["velocity/value"][0], vref), "velocities equal the dump bit for bit")
        check(np.allclose(g["radius"][()], 1.25e-3), "radius")
print("FAILED: " + "; ".join(failures) if failures else "all passed")
sys.exit(1 if failures else 0)
