#!/usr/bin/python3
"""Cuts the bottom of the settled LIGGGHTS bed (../shared/bench/beds/bed_t1_settled.data) into a small dense
random bed: z < 10.5 mm gives the 526-particle bed of the sid-vs-LIGGGHTS side-by-side test
(tests/data/bed_526.data), z < 42 mm the ~2k bed of the rank-invariance tests (tests/data/bed_2k.data).
Run once; the outputs are committed.  usage: make_test_bed.py SRC.data OUT.data [ZMAX]"""
import sys

src, out = sys.argv[1], sys.argv[2]
zmax = float(sys.argv[3]) if len(sys.argv) > 3 else 0.0105
lines = open(src).read().split("\n")
i = lines.index("Atoms")
atoms = []
for l in lines[i + 1:]:
    if not l.strip():
        if atoms:
            break
        continue
    if l[0].isalpha():
        break
    p = l.split()
    if float(p[6]) < zmax:
        atoms.append(p)
with open(out, "w") as f:
    f.write("sid test bed: bottom %g mm of a settled LIGGGHTS channel tile (R = 1.25 mm)\n\n" % (zmax * 1e3))
    f.write("%d atoms\n1 atom types\n\n0 0.0357143 xlo xhi\n0 0.02 ylo yhi\n0 0.25 zlo zhi\n\nAtoms\n\n" % len(atoms))
    for k, p in enumerate(atoms):
        f.write(" ".join([str(k + 1)] + p[1:7]) + "\n")
print(len(atoms), "atoms ->", out)
