#!/usr/bin/python3
"""Contact springs carried across the periodic y seam, against the analytic spring law (PHYSICS.md 2.4, 2.5).

Five pairs, each a frozen grain B and a very heavy free grain A (density 1e9 kg/m^3, so its velocity and spin
stay constant to 1e-6) pressed together along x with overlap 0.03 R; A slides along y and crosses the seam
(y = W or y = 0) at the first neighbor rebuild while B stays. No gravity, e = 1 (no dashpots), eta_r = 0.
  sticking pairs (A translates at 0.1 m/s): xi grows as v t, so the tangential force F_t = F - (F.n) n on A
    has |F_t| = k_t(delta) v t with k_t = 8 G* sqrt(R* delta) (mu = 1 keeps it below the Coulomb cap);
  rolling pairs (A also spins at v / c_A about z: no slip at the contact): the rolling spring grows as
    M = k_r(delta) omega t with k_r = 2.25 k_n mu_r^2 R*^2, k_n = 4/3 E* sqrt(R* delta) (below the cap
    mu_r |F_n| R*), seen through A's spin: I dw/dt = -M, while F_t stays ~0.
Three of the pairs straddle the slab faces of the 2- and 3-rank runs (x = 6, 4 and 8 columns), so there the
seam crossing is also a rank crossing. A reset at the crossing would drop the spring by a third. Run at 1, 2
and 3 ranks; the three runs must also agree bit for bit.
usage: seam_history.py SID_BINARY WORKDIR"""
import json
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import ENV  # noqa: E402

SID, WORK = sys.argv[1], os.path.abspath(sys.argv[2])
R, E_Y, NU, RHO_B, RHO_A = 1.25e-3, 5.0e6, 0.2, 2500.0, 1.0e9
DELTA0, V, DT, STEPS = 0.03 * R, 0.1, 1e-6, 200
SKIN = 0.01 * R  # rebuilds after a drift of 0.005 R: A crosses at the first one, then two more follow
MU_R = 0.8
COLUMN = 2 * R + SKIN  # slab faces snap to columns one interaction range wide
LX, W, LZ = 12 * COLUMN, 0.012, 0.01
E_STAR = E_Y / (2 * (1 - NU ** 2))
G_STAR = E_Y / (4 * (2 - NU) * (1 + NU))
R_STAR = R / 2
D = 2 * R - DELTA0  # centre distance
Y_HI, Y_LO = W - 0.002 * R, 0.002 * R  # start just inside the seam: moving +y from Y_HI, -y from Y_LO
# (name, kind, x of the pair's middle, z, A has the lower id, A starts at, direction along y)
PAIRS = [
    ("stick", "stick", 2 * COLUMN, 0.003, True, Y_HI, +1),
    ("roll", "roll", 2 * COLUMN, 0.007, False, Y_HI, +1),
    ("stick@2-rank face", "stick", 6 * COLUMN, 0.005, False, Y_LO, -1),
    ("roll@3-rank face", "roll", 4 * COLUMN, 0.003, True, Y_LO, -1),
    ("stick@3-rank face", "stick", 8 * COLUMN, 0.007, True, Y_HI, +1),
]
os.makedirs(WORK, exist_ok=True)


def read_frames(path):
    frames, lines, k = {}, open(path).read().split("\n"), 0
    while k < len(lines):
        if lines[k].startswith("ITEM: TIMESTEP"):
            step, n = int(lines[k + 1]), int(lines[k + 3])
            a = np.array([[float(x) for x in l.split()] for l in lines[k + 9:k + 9 + n]])
            frames[step] = a[np.argsort(a[:, 0])]
            k += 9 + n
        else:
            k += 1
    return frames


atoms, vel, sets, who = [], [], [], []
for p, (name, kind, xm, z, a_low, y0, sign) in enumerate(PAIRS):
    ia, ib = (2 * p + 1, 2 * p + 2) if a_low else (2 * p + 2, 2 * p + 1)
    xa, xb = xm + D / 2, xm - D / 2  # A on the +x side: n (B to A) = +x
    c_a = R - DELTA0 / 2
    omega = sign * V / c_a if kind == "roll" else 0.0  # n x (c_A w) cancels the sliding velocity
    atoms += [(ia, 2 * R, RHO_A, xa, y0, z), (ib, 2 * R, RHO_B, xb, y0, z)]
    vel += [(ia, 0, sign * V, 0, 0, 0, omega), (ib, 0, 0, 0, 0, 0, 0)]
    sets.append(ib)
    who.append((name, kind, ia, ib, sign))
data = os.path.join(WORK, "pairs.data")
with open(data, "w") as f:
    f.write(f"seam history pairs\n\n{len(atoms)} atoms\n1 atom types\n\n0 {LX!r} xlo xhi\n0 {W!r} ylo yhi\n"
            f"0 {LZ!r} zlo zhi\n\nAtoms\n\n")
    f.writelines(f"{i} 1 {d!r} {rho!r} {x!r} {y!r} {z!r}\n" for i, d, rho, x, y, z in atoms)
    f.write("\nVelocities\n\n")
    f.writelines(" ".join(str(c) for c in v) + "\n" for v in vel)

CONFIG = f"""[domain]
walls = []
gravity = 0.0
[[species]]
name = "base"
youngs_modulus = {E_Y!r}
poisson_ratio = {NU!r}
[interaction]
restitution = 1.0
friction = 1.0
rolling_friction = {MU_R!r}
rolling_damping = 0.0
cohesion_energy_density = 0.0
[run]
initial = "{data}"
timestep = {DT!r}
steps = {STEPS}
skin = {SKIN!r}
dump_every = 1
rebalance_every = 0
[[set]]
ids = {sets}
frozen = true
"""
cfg = os.path.join(WORK, "seam.toml")
open(cfg, "w").write(CONFIG)


def run(ranks):
    out = os.path.join(WORK, f"np{ranks}")
    cmd = [SID, "run", cfg, "-o", out, "-q", "--overwrite"]
    if ranks > 1:
        cmd = ["mpirun", "--oversubscribe", "-np", str(ranks)] + cmd
    subprocess.run(cmd, env=ENV, check=True)
    return out


def tangential_torque_z(a, b):
    """z torque on A of the tangential part of its force, -c_A n x F_t (c_A = R - delta / 2)."""
    d = a[2:5] - b[2:5]
    d[1] -= W * np.round(d[1] / W)
    r = np.linalg.norm(d)
    n = d / r
    F = a[8:11]
    return -(R - (2 * R - r) / 2) * np.cross(n, F - F.dot(n) * n)[2]


def check(frames, summary, ranks):
    ok = True
    faces = summary["slab_faces_x_m"]
    for name, kind, ia, ib, sign in who:
        errs, crossed, peak = [], False, 0.0
        spring = [0.0]  # rolling: M_k = sum over passes j <= k of k_r(delta_j) omega dt (the rate law, summed)
        for step in range(1, STEPS + 1):
            a, b = frames[step][ia - 1], frames[step][ib - 1]
            d = a[2:5] - b[2:5]
            if abs(d[1]) > W / 2:
                crossed = True
            d[1] -= W * np.round(d[1] / W)
            r = np.linalg.norm(d)
            n, delta = d / r, 2 * R - r
            t = step * DT
            if kind == "stick":
                F = a[8:11]
                got = np.linalg.norm(F - F.dot(n) * n)
                want = 8 * G_STAR * np.sqrt(R_STAR * delta) * V * t
            else:  # torque on A from its spin change: the Verlet half kicks average two passes
                kn = 4 / 3 * E_STAR * np.sqrt(R_STAR * delta)
                spring.append(spring[-1] + 2.25 * kn * MU_R ** 2 * R_STAR ** 2 * (V / (R - DELTA0 / 2)) * DT)
                if step < 2:
                    continue
                prev = frames[step - 1][ia - 1]
                inertia = 0.4 * (4 / 3 * np.pi * R ** 3 * RHO_A) * R ** 2
                # minus the torque of the small tangential force (A's lever c_A shrinks as delta does)
                lever = 0.5 * (tangential_torque_z(a, b) + tangential_torque_z(prev, frames[step - 1][ib - 1]))
                got = -sign * (inertia * (a[13] - prev[13]) / DT - lever)
                want = 0.5 * (spring[-1] + spring[-2])
            errs.append(abs(got - want) / want)
            peak = max(peak, want)
        xa = frames[STEPS][ia - 1][2]
        xb = frames[STEPS][ib - 1][2]
        ra = int(np.searchsorted(faces, xa, side="right") - 1)
        rb = int(np.searchsorted(faces, xb, side="right") - 1)
        bad = max(errs)
        line = (f"{ranks} rank(s), {name}: spring vs analytic law max relative error {bad:.2e} (limit 1e-4), "
                f"final {'force' if kind == 'stick' else 'torque'} {peak:.3e}, seam crossed: {crossed}, "
                f"grains on ranks {ra} and {rb}")
        print(line)
        ok &= bad < 1e-4 and crossed
        if "face" in name and ranks == int(name.split("@")[1][0]) and ra == rb:
            print(f"  this pair was meant to straddle a slab face at {ranks} ranks (faces {faces})")
            ok = False
    return ok


ok = True
finals = {}
for ranks in (1, 2, 3):
    out = run(ranks)
    frames = read_frames(os.path.join(out, "trajectory.dump"))
    summary = json.load(open(os.path.join(out, "summary.json")))
    ok &= check(frames, summary, ranks)
    finals[ranks] = open(os.path.join(out, "final.dump")).read()
same = finals[1] == finals[2] == finals[3]
print(f"final dumps at 1, 2 and 3 ranks: {'bit for bit identical' if same else 'DIFFERENT'}")
ok &= same
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
