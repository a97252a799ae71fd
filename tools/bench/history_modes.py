#!/usr/bin/python3
"""How much the contact-history lifetime ([interaction] history) changes a piston-impact run.

Runs the same bed twice with sid's own rebuild schedule, history = "contact" (the default) and "liggghts", with
the paper's base material, a 10 m/s piston strip (x < 2R) and the frozen floor raft (z < 2 mm, its piston part
sliding along the floor at v0: the decks' driven floor), and reports every 1000 steps: contacts that re-formed
while springs of an earlier touch were still stored (resumed in "liggghts", reset in "contact") as a fraction
of the contacts, the free grains' kinetic energy and the contact count of both modes, their differences, and
the free grains' mean coordination at the end (from the final dumps).
Results: docs/liggghts-semantics.md.
usage: tools/bench/history_modes.py [--bed ../shared/bench/beds/bed_t1_settled.data] [--steps 5000] [-np N]"""
import argparse
import csv
import json
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "support"))
from sidtest import ENV, base_config, impact_sets, read_dump  # noqa: E402


def mean_coordination(dump, width):
    """Touching grain partners per free grain (frozen grains dump F = 0 and are left out), periodic in y."""
    a = read_dump(dump)
    x, r = a[:, 2:5], a[:, 14]
    free = np.linalg.norm(a[:, 8:11], axis=1) > 0
    cell = 2.2 * r.max()
    key = np.floor(x[:, [0, 2]] / cell).astype(int)
    cells = {}
    for i, k in enumerate(map(tuple, key)):
        cells.setdefault(k, []).append(i)
    z = np.zeros(len(a))
    for (cx, cz), members in cells.items():
        near = [j for dx in (-1, 0, 1) for dz in (-1, 0, 1) for j in cells.get((cx + dx, cz + dz), [])]
        near = np.array(near)
        for i in members:
            d = x[near] - x[i]
            d[:, 1] -= width * np.round(d[:, 1] / width)
            touch = (np.linalg.norm(d, axis=1) < r[near] + r[i]) & (near != i)
            z[i] = touch.sum()
    return z[free].mean()

ap = argparse.ArgumentParser()
ap.add_argument("--bed", default=os.path.join(HERE, "..", "..", "..", "shared", "bench", "beds",
                                              "bed_t1_settled.data"))
ap.add_argument("--steps", type=int, default=5000)
ap.add_argument("--every", type=int, default=1000)
ap.add_argument("-np", type=int, default=1)
ap.add_argument("--sid", default=os.path.join(HERE, "..", "..", "build", "bin", "sid"))
ap.add_argument("--work", default="runs/history_modes")
a = ap.parse_args()
bed = os.path.abspath(a.bed)
ylo, yhi = next([float(v) for v in l.split()[:2]] for l in open(bed) if l.rstrip().endswith("ylo yhi"))
width = yhi - ylo
os.makedirs(a.work, exist_ok=True)
rows = {}
for mode in ("contact", "liggghts"):
    cfg = os.path.join(a.work, f"{mode}.toml")
    with open(cfg, "w") as f:
        f.write(base_config(bed, a.steps, run=f'lost_particles = "delete"\nthermo_every = {a.every}\n',
                            interaction=f'history = "{mode}"\n') + impact_sets((10.0, 0, 0)))
    out = os.path.join(a.work, mode)
    cmd = [a.sid, "run", cfg, "-o", out, "-q"]
    if a.np > 1:
        cmd = ["mpirun", "--oversubscribe", "-np", str(a.np)] + cmd
    subprocess.run(cmd, env=ENV, check=True)
    rows[mode] = list(csv.DictReader(open(os.path.join(out, "thermo.csv"))))
    rows[mode + "_summary"] = json.load(open(os.path.join(out, "summary.json")))
    rows[mode + "_z"] = mean_coordination(os.path.join(out, "final.dump"), width)

print(f"bed {os.path.basename(bed)}, {rows['contact_summary']['particles_initial']} grains, {a.steps} steps, "
      f"10 m/s piston + frozen floor drive, sid's schedule ({rows['contact_summary']['neighbor_rebuilds']} "
      f"rebuilds), {a.np} rank(s)")
print("steps        stale springs / contacts per 1000 steps   KE free (J)              contacts")
print("             contact   liggghts                        contact     liggghts   dKE/KE    contact liggghts")
prev = {m: 0 for m in ("contact", "liggghts")}
for c, l in zip(rows["contact"][1:], rows["liggghts"][1:]):
    frac = {}
    for m, r in (("contact", c), ("liggghts", l)):
        stale = int(r["stale_springs"])
        frac[m] = (stale - prev[m]) / max(1, int(r["contacts"])) * 1000 / a.every
        prev[m] = stale
    kc, kl = float(c["kinetic_J"]), float(l["kinetic_J"])
    print(f"{int(c['step']) - a.every:5d}-{int(c['step']):5d}  {frac['contact']:8.4f}  {frac['liggghts']:8.4f}"
          f"                        {kc:.5e}  {kl:.5e}  {(kl - kc) / kc:+.2e}  {c['contacts']:>7} {l['contacts']:>7}")
zc, zl = rows["contact_z"], rows["liggghts_z"]
print(f"mean coordination of the free grains at step {a.steps}: contact {zc:.5f}, liggghts {zl:.5f} "
      f"(difference {zl - zc:+.2e})")
