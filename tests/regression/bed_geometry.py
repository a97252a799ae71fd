#!/usr/bin/python3
"""Every command that reads a bed takes its channel from it (issue 15): `sid prepare` with `[prepare] from`
resettles in the bed's box, walls, periodicity and floor raft (a checkpoint; a LIGGGHTS data file gives its
box), says what it took, and refuses a size that is not the bed's (a new channel: exit 2); `sid run` takes the
same with the same rule.

usage: bed_geometry.py SID WORKDIR"""
import os
import shutil
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import Checks, sid_runner  # noqa: E402

sid = sid_runner(sys.argv[1])
WORK = sys.argv[2]
R = 1.25e-3
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
os.chdir(WORK)
check = Checks()
STIFF = '[[species]]\nname = "stiff"\nyoungs_modulus = 5e7\n'


def write(name, text):
    open(name, "w").write(text)
    return name


def box(path):
    with h5py.File(path, "r") as f:
        return np.r_[f.attrs["box_lo"], f.attrs["box_hi"]], int(f.attrs["walls"]), f.attrs["config"].decode()


# Two small beds: the default channel shape, and one periodic in x with only a floor wall.
sid("prepare", write("plain.toml", '[prepare]\npreset = "medium"\nsize_in_radii = [24, 8, 16]\n'), "-q")
sid("prepare", write("px.toml", '[domain]\nperiodic_x = true\nwalls = ["zlo"]\n'
                                '[prepare]\npreset = "medium"\nsize_in_radii = [20, 8, 12]\n'), "-q")
b_plain, _, _ = box("plain/bed.h5")
b_px, walls_px, _ = box("px/bed.h5")
with h5py.File("px/bed.h5", "r") as f:
    raft_px = int((f["particles/flags"][:, 0] & 1).sum())

# A resettle names no size: the bed's box, shape and raft, said in one line.
p = sid("prepare", write("r_px.toml", STIFF + '[prepare]\nfrom = "px/bed.h5"\n'))
line = [ln for ln in p.stdout.splitlines() if "resettle in the bed's channel" in ln]
b, w, cfg = box("r_px/bed.h5")
check("resettle keeps the bed's box", np.allclose(b, b_px, rtol=0, atol=1e-15), f"{b} vs {b_px}")
check("resettle keeps the bed's walls and periodicity",
      w == walls_px == 1 and "periodic_x = true" in cfg and "walls = [ 'zlo' ]" in cfg, f"{w} walls")
check("resettle says what it took", len(line) == 1 and "20 R x 8 R x 12 R" in line[0] and
      "periodic x y" in line[0] and "walls zlo (the bed's)" in line[0] and
      f"floor raft: {raft_px} frozen grains" in line[0], line[0] if line else p.stdout[:300])

# A LIGGGHTS data file brings its box (sid prepare writes it up to 2 R above the surface).
with open("plain/bed.data") as f:
    head = f.read().split("Atoms")[0]
lo_hi = {ax: [float(v) for v in ln.split()[:2]] for ln in head.splitlines() for ax in "xyz"
         if ln.strip().endswith(f"{ax}lo {ax}hi")}
sid("prepare", write("r_data.toml", STIFF + '[prepare]\nfrom = "plain/bed.data"\n'), "-q")
b, _, _ = box("r_data/bed.h5")
want = np.array([lo_hi[a][0] for a in "xyz"] + [lo_hi[a][1] for a in "xyz"])
check("resettle from a data file takes its box", np.allclose(b, want, rtol=1e-12), f"{b} vs {want}")

# The config sizes another channel: a new channel, refused with the sizes named.
p = sid("prepare", write("r_bad.toml", STIFF + '[prepare]\nfrom = "plain/bed.h5"\nsize_in_radii = [48, 8, 16]\n'),
        "-q", check_rc=False)
check("a size that is not the bed's is refused (exit 2)", p.returncode == 2 and "not the bed's" in p.stderr and
      "length [0, 0.06] m (the bed's [0, 0.03] m)" in p.stderr and not os.path.exists("r_bad/bed.h5"),
      f"rc {p.returncode}: {p.stderr.strip()[:300]}")
# ... while the same size as the bed's is the bed's channel.
sid("prepare", write("r_same.toml", STIFF + '[prepare]\nfrom = "plain/bed.h5"\nsize_in_radii = [24, 8, 16]\n'), "-q")
check("the bed's own size given explicitly is accepted", np.allclose(box("r_same/bed.h5")[0], b_plain, atol=1e-15))

# sid run: the same rule (the bed of a periodic-x channel runs periodic in x, with its one wall).
p = sid("run", write("run_px.toml", '[run]\ninitial = "px/bed.h5"\nsteps = 20\n'))
line = [ln for ln in p.stdout.splitlines() if "the bed's channel" in ln]
check("sid run takes the bed's channel and says so", len(line) == 1 and "periodic x y" in line[0] and
      "walls zlo (the bed's)" in line[0], line[0] if line else p.stdout[:300])
check.finish()
