#!/usr/bin/python3
"""Checkpoint format 3 (dense particles/wall_history, one entry per wall for every grain) still reads.
FIXTURE is a format-3 checkpoint written by sid before format 4 (`sid run` of the half.toml below, 300 steps,
release build); format 4 stores only the wall histories that are not zero, as rows (wall_contacts/).

1. A format-4 checkpoint of the same run written now holds the fixture's wall histories (bit for bit in the
   build that wrote the fixture; to 1e-6 in builds whose floating point differs, e.g. the sanitizer build).
2. Read back: a run started from the fixture carries its wall histories (one step later, xi and Mh of
   each have moved by less than 10 %; a history lost on reading would have moved by all of it).
3. From the fixture, N + N steps through a format-4 checkpoint equal 2N straight, on 1 and 2 ranks, and the
   1- and 2-rank runs agree: bit for bit, as any sid build is with itself.

usage: checkpoint_formats.py SID BED FIXTURE WORKDIR"""
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import ENV, base_config  # noqa: E402

SID, BED, FIXTURE, WORK = sys.argv[1], sys.argv[2], os.path.abspath(sys.argv[3]), sys.argv[4]
N = 300  # the fixture's steps, and the steps run on from it


def sid(args, np=1):
    cmd = ["mpirun", "--oversubscribe", "-np", str(np), SID] if np > 1 else [SID]
    p = subprocess.run(cmd + args, env=ENV, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"FAIL: {' '.join(args)} -> {p.returncode}\n{p.stdout}\n{p.stderr}")


def wall_rows(path):
    """Format version and {(id, wall): 6 history values} of the wall histories that are not zero."""
    with h5py.File(path, "r") as f:
        ids = f["particles/id"][:, 0]
        v = int(f.attrs["format_version"])
        if v >= 4:
            g = f["wall_contacts"]
            return v, {(int(ids[p]), int(w)): h for p, w, h in
                       zip(g["particle"][:, 0], g["wall"][:, 0], g["history"][:])}
        walls = int(f.attrs["walls"])
        dense = f["particles/wall_history"][:].reshape(len(ids), walls, 6)
        return v, {(int(ids[i]), k): dense[i, k] for i in range(len(ids)) for k in range(walls)
                   if dense[i, k].view(np.uint64).any()}


def close(a, b, rtol):
    return all(np.allclose(a[k], b[k], rtol=rtol, atol=rtol * 1e-9) for k in a)


def same_file(a, b, what):
    if open(a, "rb").read() != open(b, "rb").read():
        sys.exit(f"FAIL: {what}: {a} and {b} differ")
    print(f"ok: {what}")


shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
os.chdir(WORK)

# 1.
with open("half.toml", "w") as f:
    f.write(base_config(BED, N, run="progress_seconds = 0.2\n"))
sid(["run", "half.toml", "-q"])
v_old, old = wall_rows(FIXTURE)
v_new, new = wall_rows("half/checkpoints/step_%012d.h5" % N)
if (v_old, v_new) != (3, 4):
    sys.exit(f"FAIL: format versions {v_old} (fixture) and {v_new} (written now), expected 3 and 4")
bitwise = old.keys() == new.keys() and all(np.array_equal(old[k], new[k]) for k in old)
if len(old) < 10 or old.keys() != new.keys() or not close(old, new, 1e-6):
    sys.exit(f"FAIL: wall histories differ: {len(old)} in the fixture, {len(new)} written now")
print(f"ok: the same {len(new)} wall histories, dense in format 3 and as rows in format 4"
      f" ({'bit for bit' if bitwise else 'to 1e-6: this build rounds differently'})")

# 2.
with open("one.toml", "w") as f:
    f.write(base_config(FIXTURE, 1))
sid(["run", "one.toml", "-q"])
_, after = wall_rows("one/checkpoints/step_%012d.h5" % 1)
kept = [k for k in old if k in after]
moved = max(np.linalg.norm(after[k][p] - old[k][p]) / np.linalg.norm(old[k][p]) for k in kept
            for p in (slice(0, 3), slice(3, 6)) if old[k][p].any())
if len(kept) < 0.9 * len(old) or moved > 0.1:  # a history dropped on reading would have moved by ~1
    sys.exit("FAIL: a run from the format-3 fixture lost its wall histories")
print(f"ok: a run from the format-3 fixture carries its {len(kept)} wall histories (moved by {moved:.1%} in a step)")

# 3.
with open("straight.toml", "w") as f:
    f.write(base_config(FIXTURE, 2 * N))
with open("first.toml", "w") as f:
    f.write(base_config(FIXTURE, N))
for np_ in (1, 2):
    sid(["run", "straight.toml", "-q", "-o", f"straight_np{np_}"], np=np_)
    sid(["run", "first.toml", "-q", "-o", f"halves_np{np_}"], np=np_)
    sid(["run", "--resume", f"halves_np{np_}", "--steps", str(2 * N), "-q"], np=np_)
    same_file(f"straight_np{np_}/final.dump", f"halves_np{np_}/final.dump",
              f"from the format-3 fixture, {N} + {N} steps through format 4 equal {2 * N} straight on {np_} rank(s)")
same_file("straight_np1/final.dump", "straight_np2/final.dump", "from the format-3 fixture, 1 and 2 ranks agree")
