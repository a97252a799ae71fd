#!/usr/bin/python3
"""The decks' dump pair and `sid measure` (issue 11, item 4) on a small impact (160 R x 6 R x 12 R bed):
  - [post] writes post/dump<N>.post and post_computes/dump_computes<N>.post with exactly the authors' column
    headers (their in.shock decks), at the start of the impact and on the sensors' sampling steps;
  - stress/atom in the dump against an independent sum: the pair virial from the local dump's overlaps and
    the positions (Hertz normal force of the base material, the tangential part dropped: trace only);
  - `sid measure` on those dumps gives the in-situ sensors.h5's per-sensor peak_time, arrival_time and sample
    counts exactly (the same samples), c_p per row within 1 %, and in fact every dataset and the summary's
    whole `sensors` object bit for bit;
  - 2 ranks write the same bytes as 1 rank, and a stopped + resumed run writes the same files;
  - the authors' frame (x width, y length) measured with --frame authors gives the same sensors.
usage: post_measure.py SID WORKDIR"""
import filecmp
import glob
import json
import os
import shutil
import signal
import subprocess
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import Checks, ENV, sid_runner  # noqa: E402

SID, WORK = sys.argv[1], os.path.abspath(sys.argv[2])
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
os.chdir(WORK)
R, V0, G, EVERY = 1.25e-3, 12.0, 9.81, 125
check = Checks()




sid = sid_runner(SID)


open("bed.toml", "w").write(f'[domain]\ngravity = {G}\n[prepare]\npreset = "medium"\n'
                            f'size_in_radii = [160, 6, 12]\n[run]\nprogress_seconds = 60\n')
sid("prepare", "bed.toml", "-q")


def impact_config(name, frame="sid"):
    open(name + ".toml", "w").write(
        f'[domain]\ngravity = {G}\n[interaction]\nrestitution = 0.55\n[run]\ninitial = "bed/bed.h5"\n'
        f'timestep = 1e-6\nprogress_seconds = 0.2\n[impact]\nv0 = {V0}\nmax_time = 0.0175\n'
        f'[sensors]\nevery = {EVERY}\n[post]\nevery = {EVERY}\nframe = "{frame}"\n')


impact_config("straight")
sid("run", "straight.toml", "-q")
steps = sorted(int(os.path.basename(p)[4:-5]) for p in glob.glob("straight/post/dump*.post"))
locs = sorted(int(os.path.basename(p)[13:-5]) for p in glob.glob("straight/post_computes/dump_computes*.post"))
check("a dump pair per output step", steps == locs and len(steps) > 20, f"({len(steps)} steps)")
check("the origin frame, then the sampling steps", all(s % EVERY == 0 for s in steps[1:]) and
      steps[0] % EVERY != 0 and steps[1] - steps[0] < EVERY, f"(first {steps[:3]})")

# The authors' headers (piston_impacts/*/in.shock: dump custom + dump local of pair/gran/local).
head = open(f"straight/post/dump{steps[5]}.post").read().split("\n")
check("dump custom: the authors' 9 header lines and columns",
      head[0] == "ITEM: TIMESTEP" and head[2] == "ITEM: NUMBER OF ATOMS" and head[4].startswith("ITEM: BOX BOUNDS")
      and head[8].split() == ("ITEM: ATOMS id type x y z vx vy vz radius fx fy fz mass c_stressed[1] "
                              "c_stressed[2] c_stressed[3] c_stressed[4] c_stressed[5] c_stressed[6]").split())
ids = [int(l.split()[0]) for l in head[9:] if l.strip()]
check("... grains sorted by id, each once", ids == sorted(set(ids)) and ids[0] >= 1, f"({len(ids)} grains)")
lhead = open(f"straight/post_computes/dump_computes{steps[5]}.post").read().split("\n")
check("dump local: the authors' columns", lhead[2] == "ITEM: NUMBER OF ENTRIES" and
      lhead[8].split() == "ITEM: ENTRIES c_deltas[1] c_deltas[2] c_deltas[4]".split())

# stress/atom against an independent sum: per grain far from the piston (the bed at rest, so the damping is
# negligible; checked below per grain), the trace of the pair virial is sum over its contacts of 1/2 |x_i - x_j| F_n (the tangential
# force is perpendicular to the branch vector), F_n = 4/3 E* sqrt(R* delta) delta - k_c pi (R delta - delta^2/4)
# (Hertz and SJKR cohesion of the base material, PHYSICS.md 2.2-2.3), from the local dump's overlaps and the
# positions. Frozen raft grains feel no pair force: not compared.
a = np.loadtxt(f"straight/post/dump{steps[1]}.post", skiprows=9)
c = np.loadtxt(f"straight/post_computes/dump_computes{steps[1]}.post", skiprows=9, ndmin=2)
ylo, yhi = map(float, open(f"straight/post/dump{steps[1]}.post").read().split("\n")[6].split())
width = yhi - ylo
row = {int(r[0]): r for r in a}
E, NU, KC = 5e6, 0.2, 1000.0
e_star = E / (2 * (1 - NU * NU))
trace = {i: 0.0 for i in row}
# "At rest" made explicit: a grain is compared only if it and all its partners move slower than 0.1 mm/s (the
# normal damping force, which the sum leaves out, scales with their relative speed).
speed = {i: float(np.linalg.norm(r[5:8])) for i, r in row.items()}
moving = {i: speed[i] for i in row}
for i, j, d in c:
    moving[int(i)] = max(moving[int(i)], speed[int(j)])
    moving[int(j)] = max(moving[int(j)], speed[int(i)])
for i, j, d in c:
    dx = row[int(i)][2:5] - row[int(j)][2:5]
    dx[1] -= width * round(dx[1] / width)
    fn = 4.0 / 3.0 * e_star * np.sqrt(R / 2 * d) * d - KC * np.pi * (R * d - d * d / 4)
    w = 0.5 * np.linalg.norm(dx) * fn
    trace[int(i)] += w
    trace[int(j)] += w
# Near the surface the contact forces are tiny and a creep of 0.1 mm/s makes the damping a percent of them:
# grains at least 4 R below the highest centre only.
z_top = max(r[4] for r in row.values())
worst, n = 0.0, 0
for i, r in row.items():
    if r[2] < 40 * R or not np.any(r[9:12]) or trace[i] == 0 or moving[i] > 1e-4 or r[4] > z_top - 4 * R:
        continue
    dump_trace = -r[13:16].sum() - r[12] * (r[5:8] ** 2).sum()
    worst = max(worst, abs(dump_trace - trace[i]) / trace[i])
    n += 1
check("stress/atom: per grain, the pair virial's trace = the local dump's Hertz + SJKR forces within 0.1 %",
      n > 500 and worst < 1e-3, f"({n} grains, worst {100 * worst:.2g} %)")

# sid measure on those dumps: the in-situ sensors on the same samples.
sid("measure", "straight.toml", "--dumps", "straight", "-o", "measured", "-q")
ins, off = h5py.File("straight/sensors.h5", "r"), h5py.File("measured/sensors.h5", "r")
for name in ("peak_time", "arrival_time", "samples"):
    same = np.array_equal(ins["sensors"][name][()], off["sensors"][name][()])
    seen = int((ins["sensors"][name][()] >= 0).sum()) if name != "samples" else ins["sensors"][name][()].max()
    check(f"sid measure: per-sensor {name} equal to the in-situ sensors.h5", same, f"({seen} seen)")
check("... the same grid", np.array_equal(ins["grid"]["z_edges"][()], off["grid"]["z_edges"][()]) and
      np.array_equal(ins["grid"]["x_edges"][()], off["grid"]["x_edges"][()]))
s_in = json.load(open("straight/summary.json"))["sensors"]
s_off = json.load(open("measured/summary.json"))["sensors"]
check("summary.json sensors: the same layout", s_in.keys() == s_off.keys() and
      all(a.keys() == b.keys() for a, b in zip(s_in["per_row"], s_off["per_row"])))
rest = [n for n in ins["sensors"] if not np.array_equal(ins["sensors"][n][()], off["sensors"][n][()])]
check("... and on the same samples every per-sensor dataset and the whole `sensors` object are equal",
      not rest and s_in == s_off, f"(differing: {rest})")
cp_in = [r["c_p"]["speed_m_per_s"] for r in s_in["per_row"]]
cp_off = [r["c_p"]["speed_m_per_s"] for r in s_off["per_row"]]
check("c_p per row within 1 %", all(abs(a - b) <= 0.01 * abs(a) for a, b in zip(cp_in, cp_off)) and
      all(r["c_p"]["points"] >= 3 for r in s_in["per_row"]),
      f"(in situ {', '.join(f'{x:.3f}' for x in cp_in)}; offline {', '.join(f'{x:.3f}' for x in cp_off)} m/s)")

# Without the local dumps: contacts from positions and radii.
shutil.copytree("straight/post", "nolocal/post")
sid("measure", "straight.toml", "--dumps", "nolocal", "-o", "measured_nolocal", "-q")
nl = h5py.File("measured_nolocal/sensors.h5", "r")
check("... without the local dumps (overlaps from positions): the same peak and arrival times",
      np.array_equal(nl["sensors"]["peak_time"][()], ins["sensors"]["peak_time"][()]) and
      np.array_equal(nl["sensors"]["arrival_time"][()], ins["sensors"]["arrival_time"][()]))
d_in, d_nl = ins["sensors"]["delta_m"][()], nl["sensors"]["delta_m"][()]
check("... and delta_m within 1e-9 R", np.abs(d_in - d_nl).max() < 1e-9 * R, f"(max diff {np.abs(d_in - d_nl).max():.2g} m)")


def same_files(a, b):
    fa = sorted(os.path.relpath(p, a) for p in glob.glob(f"{a}/post*/*.post"))
    fb = sorted(os.path.relpath(p, b) for p in glob.glob(f"{b}/post*/*.post"))
    return fa == fb and all(filecmp.cmp(f"{a}/{f}", f"{b}/{f}", shallow=False) for f in fa), len(fa)


# Two ranks: the same bytes.
impact_config("np2")
sid("run", "np2.toml", "-q", ranks=2)
same, n = same_files("straight", "np2")
check("2 ranks write the same bytes as 1 rank", same, f"({n} files)")

# Stop and resume: the same files.
impact_config("stopped")
proc = subprocess.Popen([SID, "run", "stopped.toml"], env=ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                        text=True)
for line in proc.stdout:
    if "front" in line:
        break
proc.send_signal(signal.SIGTERM)
proc.communicate(timeout=300)
check("SIGTERM -> checkpoint (exit 75)", proc.returncode == 75, f"(exit {proc.returncode})")
if proc.returncode == 75:
    sid("run", "--resume", "stopped", "-q")
    same, n = same_files("straight", "stopped")
    check("... resumed: the same dump pairs as the straight run", same, f"({n} files)")

# The authors' axes: written swapped, measured back with --frame authors.
impact_config("authors", frame="authors")
sid("run", "authors.toml", "-q")
ah = open(f"authors/post/dump{steps[5]}.post").read().split("\n")
check("authors' frame: x the periodic width, y the length", ah[4] == "ITEM: BOX BOUNDS pp ff fm" and
      ah[6].split() == head[5].split(), f"({ah[4]!r}, y: {ah[6]!r})")
sid("measure", "authors.toml", "--dumps", "authors", "-o", "measured_authors", "-q")
au = h5py.File("measured_authors/sensors.h5", "r")
check("... sid measure (frame from [post]) gives the in-situ peak times",
      np.array_equal(au["sensors"]["peak_time"][()], ins["sensors"]["peak_time"][()]))

# Any code's dumps: the authors' files rewritten as LIGGGHTS writes them (6 significant digits, grains in
# processor order, contact sides in neighbour-list order): the same sensors up to that rounding.
rng = np.random.default_rng(7)


def liggghts_text(src, dst, shuffle_pairs):
    lines = open(src).read().split("\n")
    body = [l.split() for l in lines[9:] if l.strip()]
    rng.shuffle(body)
    out = []
    for cols in body:
        if shuffle_pairs and rng.random() < 0.5:
            cols[0], cols[1] = cols[1], cols[0]
        out.append(" ".join(f"{float(x):g}" for x in cols) + " ")
    os.makedirs(os.path.dirname(dst), exist_ok=True)
    open(dst, "w").write("\n".join(lines[:9] + out) + "\n")


for p in glob.glob("authors/post/*.post"):
    liggghts_text(p, p.replace("authors/", "lig/"), False)
for p in glob.glob("authors/post_computes/*.post"):
    liggghts_text(p, p.replace("authors/", "lig/"), True)
sid("measure", "straight.toml", "--dumps", "lig", "--frame", "authors", "-o", "measured_lig", "-q")
lg = h5py.File("measured_lig/sensors.h5", "r")
pt_in, pt_lg = ins["sensors"]["peak_time"][()], lg["sensors"]["peak_time"][()]
same = (pt_in == pt_lg).mean()
cp_lg = [r["c_p"]["speed_m_per_s"] for r in json.load(open("measured_lig/summary.json"))["sensors"]["per_row"]]
check("LIGGGHTS-style text (6 digits, any order): peak times of most sensors and c_p per row within 1 %",
      same > 0.9 and all(abs(a - b) <= 0.01 * abs(a) for a, b in zip(cp_in, cp_lg)),
      f"({100 * same:.0f} % of sensors the same peak time; c_p {', '.join(f'{x:.3f}' for x in cp_lg)} m/s)")
check.finish()
