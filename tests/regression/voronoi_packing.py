#!/usr/bin/python3
"""`sid packing` on the settled 2k bed at 1-4 ranks: profile, per-particle phi and phi0 bitwise identical
across rank counts, phi0 plausible for a settled bed, and the Voronoi phi of the measurement region within
2 % of an independent estimate there (exact sphere volume inside the box / box volume).
usage: voronoi_packing.py SID BED WORKDIR"""
import json
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import ENV  # noqa: E402

SID, BED, WORK = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3]
os.makedirs(WORK, exist_ok=True)
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def read_bed(path):
    """Atoms of a LIGGGHTS data file: id, radius, x, y, z (sorted by id) and the box."""
    lines = open(path).read().split("\n")
    box = [[float(v) for v in l.split()[:2]] for l in lines if l.strip().endswith(("xhi", "yhi", "zhi"))]
    i = lines.index("Atoms") + 2
    rows = []
    for l in lines[i:]:
        if not l.strip():
            break
        rows.append([float(v) for v in l.split()[:7]])
    a = np.array(rows)
    a = a[np.argsort(a[:, 0])]
    return a[:, 0].astype(int), 0.5 * a[:, 2], a[:, 4:7], np.array(box)


def solid_in_box(r, x, x0, x1, z0, z1, nq=64):
    """Exact solid volume of spheres inside x in [x0, x1], z in [z0, z1] (full periodic width in y): the disc
    cut at each height is clipped to the x strip in closed form, then Gauss-Legendre in z."""
    t, w = np.polynomial.legendre.leggauss(nq)
    total = 0.0
    for ri, (xc, _, zc) in zip(r, x):
        a, b = max(z0, zc - ri), min(z1, zc + ri)
        if b <= a or xc + ri <= x0 or xc - ri >= x1:
            continue
        z = 0.5 * (b - a) * t + 0.5 * (a + b)
        rho = np.sqrt(np.maximum(ri * ri - (z - zc) ** 2, 0.0))

        def F(u):  # area of the disc of radius rho left of offset u
            u = np.clip(u, -rho, rho)
            return rho * rho * (np.arcsin(np.divide(u, rho, out=np.zeros_like(u), where=rho > 0)) + np.pi / 2) + \
                u * np.sqrt(np.maximum(rho * rho - u * u, 0.0))

        total += 0.5 * (b - a) * np.sum(w * (F(x1 - xc) - F(x0 - xc)))
    return total


results = {}
for n in (1, 2, 3, 4):
    prefix = os.path.join(WORK, f"np{n}")
    p = subprocess.run(["mpirun", "--oversubscribe", "-np", str(n), SID, "packing", BED, "--out", prefix, "--json"],
                       env=ENV, capture_output=True, text=True)
    check(p.returncode == 0, f"np={n}: sid packing exits 0" + ("" if p.returncode == 0 else ": " + p.stderr))
    if p.returncode != 0:
        continue
    results[n] = (json.loads(p.stdout), open(prefix + "_profile.csv").read(), open(prefix + "_particles.csv").read())

ref = results.get(1)
check(ref is not None, "serial reference exists")
if ref:
    j1, prof1, part1 = ref
    for n in (2, 3, 4):
        if n not in results:
            continue
        j, prof, part = results[n]
        check(j["phi0"] == j1["phi0"] and j["phi0_cells"] == j1["phi0_cells"], f"np={n}: phi0 bitwise = np 1")
        check(prof == prof1, f"np={n}: profile CSV bitwise = np 1")
        check(part == part1, f"np={n}: per-particle phi bitwise = np 1")
        check(j["profile"] == j1["profile"], f"np={n}: JSON profile = np 1")

    phi0 = j1["phi0"]
    check(0.58 < phi0 < 0.66, f"phi0 = {phi0:.5f} in (0.58, 0.66) for a settled monodisperse bed")
    check(j1["phi0_cells"] > 500, f"phi0 from {j1['phi0_cells']} cells")
    rows = [l.split(",") for l in prof1.strip().split("\n")[1:]]
    check(sum(int(r[4]) for r in rows) == j1["particles"], "profile counts add up to the particle count")

    # Independent estimate over the measurement region.
    ids, r, x, box = read_bed(BED)
    (x0, x1), (z0, z1) = j1["measurement_region_m"]["x"], j1["measurement_region_m"]["z"]
    width = box[1, 1] - box[1, 0]
    phi_box = solid_in_box(r, x, x0, x1, z0, z1) / ((x1 - x0) * width * (z1 - z0))
    check(abs(phi_box / phi0 - 1) < 0.02, f"box estimate {phi_box:.5f} within 2 % of Voronoi phi0 {phi0:.5f}")
    # phi0 again from the per-particle file: sum V_sphere / sum (V_sphere / phi_i) over the same centres.
    phi_i = np.array([float(l.split(",")[1]) for l in part1.strip().split("\n")[1:]])
    sel = (x[:, 0] >= x0) & (x[:, 0] < x1) & (x[:, 2] >= z0) & (x[:, 2] < z1)
    vs = 4.0 / 3.0 * np.pi * r ** 3
    phi_re = vs[sel].sum() / (vs[sel] / phi_i[sel]).sum()
    check(abs(phi_re / phi0 - 1) < 1e-12, f"phi0 recomputed from the particle file ({phi_re:.12f})")

    # Bad input: exit code 2 and a message.
    p = subprocess.run([SID, "packing", os.path.join(WORK, "np1_profile.csv")], env=ENV, capture_output=True,
                       text=True)
    check(p.returncode == 2 and "sid packing" in p.stderr, "unreadable bed: exit 2 with a message")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
