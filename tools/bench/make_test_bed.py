#!/usr/bin/python3
"""Cuts the bottom 10.5 mm of the settled LIGGGHTS bed (../shared/bench/beds/bed_t1_settled.data) into a
~500-particle dense random bed for the sid-vs-LIGGGHTS side-by-side test. Run once; the output is committed
as tests/data/bed_526.data.  usage: make_test_bed.py SRC.data OUT.data"""
import sys

src, out = sys.argv[1], sys.argv[2]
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
    if float(p[6]) < 0.0105:
        atoms.append(p)
with open(out, "w") as f:
    f.write("sid side-by-side bed: bottom 10.5 mm of a settled LIGGGHTS channel tile (R = 1.25 mm)\n\n")
    f.write("%d atoms\n1 atom types\n\n0 0.0357143 xlo xhi\n0 0.02 ylo yhi\n0 0.25 zlo zhi\n\nAtoms\n\n" % len(atoms))
    for k, p in enumerate(atoms):
        f.write(" ".join([str(k + 1)] + p[1:7]) + "\n")
print(len(atoms), "atoms ->", out)
