#!/usr/bin/python3
"""Checkpoint format 3 (dense particles/wall_history, one entry per wall for every grain) still reads: a
format-3 fixture written by sid before format 4 holds the same state as a format-4 checkpoint written now
from the same run, and runs started from either end bit for bit alike, on 1 and 2 ranks. Format 4 stores only
the wall histories that are not zero, as rows (wall_contacts/particle, wall, history).

usage: checkpoint_formats.py SID BED FIXTURE WORKDIR
FIXTURE: tests/data/checkpoint_v3_bed526.h5, `sid run` of the half.toml below (300 steps), format 3."""
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import ENV, base_config  # noqa: E402

SID, BED, FIXTURE, WORK = sys.argv[1], sys.argv[2], os.path.abspath(sys.argv[3]), sys.argv[4]
N, M = 300, 300  # the fixture's steps; steps run on from it


def sid(args, np=1):
    cmd = ["mpirun", "--oversubscribe", "-np", str(np), SID] if np > 1 else [SID]
    p = subprocess.run(cmd + args, env=ENV, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"FAIL: {' '.join(args)} -> {p.returncode}\n{p.stdout}\n{p.stderr}")


def wall_rows(path):
    """{(id, wall): 6 history values} of the wall histories that are not zero, from either format."""
    with h5py.File(path, "r") as f:
        ids = f["particles/id"][:, 0]
        if f.attrs["format_version"] >= 4:
            g = f["wall_contacts"]
            return f.attrs["format_version"], {(int(ids[p]), int(w)): tuple(h) for p, w, h in
                                               zip(g["particle"][:, 0], g["wall"][:, 0], g["history"][:])}
        walls = int(f.attrs["walls"])
        dense = f["particles/wall_history"][:].reshape(len(ids), walls, 6)
        return f.attrs["format_version"], {(int(ids[i]), k): tuple(dense[i, k]) for i in range(len(ids))
                                           for k in range(walls) if dense[i, k].view(np.uint64).any()}


def same_file(a, b, what):
    if open(a, "rb").read() != open(b, "rb").read():
        sys.exit(f"FAIL: {what}: {a} and {b} differ")
    print(f"ok: {what}")


shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
os.chdir(WORK)
with open("half.toml", "w") as f:
    f.write(base_config(BED, N, run="progress_seconds = 0.2\n"))
sid(["run", "half.toml", "-q"])
new = "half/checkpoints/step_%012d.h5" % N
v_old, old_rows = wall_rows(FIXTURE)
v_new, new_rows = wall_rows(new)
if (v_old, v_new) != (3, 4):
    sys.exit(f"FAIL: format versions {v_old} (fixture) and {v_new} (written now), expected 3 and 4")
if len(old_rows) < 10 or old_rows != new_rows:
    sys.exit(f"FAIL: wall histories differ: {len(old_rows)} in the fixture, {len(new_rows)} written now")
print(f"ok: the same {len(new_rows)} wall histories, dense in format 3 and as rows in format 4")
with h5py.File(FIXTURE, "r") as a, h5py.File(new, "r") as b:
    for name in ("id", "position", "velocity", "omega", "wall_touch"):
        if not np.array_equal(a["particles/" + name][:], b["particles/" + name][:]):
            sys.exit(f"FAIL: particles/{name} differs between the fixture and the checkpoint written now")
print("ok: the particles of both checkpoints agree")

for np_ in (1, 2):
    for tag, bed in (("v3", FIXTURE), ("v4", os.path.abspath(new))):
        with open(f"{tag}.toml", "w") as f:
            f.write(base_config(bed, M))
        sid(["run", f"{tag}.toml", "-q", "-o", f"{tag}_np{np_}"], np=np_)
    same_file(f"v3_np{np_}/final.dump", f"v4_np{np_}/final.dump",
              f"runs from the format-3 and the format-4 checkpoint end alike on {np_} rank(s)")
same_file("v3_np1/final.dump", "v3_np2/final.dump", "from the format-3 checkpoint, 1 and 2 ranks end alike")
