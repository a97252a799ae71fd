#!/usr/bin/python3
"""sid and LIGGGHTS 3.8.0 on a random poly-disperse, two-species bed that no other test uses, generated here:
radii 1.0-1.4 mm, E 5 and 20 MPa, spins, cohesion, rolling resistance, walls xlo xhi zlo, a frozen floor raft,
a piston of frozen movers, and grains crossing the periodic y seam while touching.

1. A jittered lattice with random velocities packs and jostles in sid (contact mode, 8000 steps); its final
   state, with fresh random spins and lateral velocities, becomes the shared data file (no histories).
2. LIGGGHTS and sid ([interaction] history = "liggghts", LIGGGHTS' rebuild schedule) run it for STEPS steps
   (default 10 000), dumping every 500: positions must agree within 1e-6 R at every frame, the grains must move
   far more than that, and grains must cross the seam.
3. sid on 3 ranks in the same mode gives the same final state bit for bit.
4. Skin independence of the default mode: skin R/2 and R/4 for 3000 steps agree within 1e-9 R (the LIGGGHTS
   mode is printed beside it: there the skin changes the answer).
usage: liggghts_random_bed.py SID_BINARY WORKDIR"""
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import ENV, LIGGGHTS_MODEL, liggghts_channel_preamble  # noqa: E402

SID, WORK = sys.argv[1], os.path.abspath(sys.argv[2])
STEPS = int(os.environ.get("RANDOM_BED_STEPS", "10000"))
EVERY = 500
R = 1.25e-3  # reference radius for the tolerances (radii span 1.0-1.4 mm)
LX, W, LZ = 0.03, 0.012, 0.05
SKIN = 6.25e-4
G = 9.81
SPECIES = [(5.0e6, 0.2, 2500.0), (2.0e7, 0.25, 2700.0)]  # E, nu, rho
E, MU, MU_R, ETA_R, KC = 0.55, 0.6, 0.3, 0.5, 2000.0
COLS = "id type x y z vx vy vz fx fy fz omegax omegay omegaz radius"
FMT = " ".join(["%d", "%d"] + ["%.17g"] * 13)
rng = np.random.default_rng(20261215)
os.makedirs(WORK, exist_ok=True)


def read_frames(path):
    """Every frame of a text dump: list of (step, array sorted by id)."""
    frames, lines, k = [], open(path).read().split("\n"), 0
    while k < len(lines):
        if lines[k].startswith("ITEM: TIMESTEP"):
            step = int(lines[k + 1])
            n = int(lines[k + 3])
            a = np.array([[float(x) for x in l.split()] for l in lines[k + 9:k + 9 + n]])
            frames.append((step, a[np.argsort(a[:, 0])]))
            k += 9 + n
        else:
            k += 1
    return frames


def write_data(path, ids, types, radius, rho, x, v, w):
    with open(path, "w") as f:
        f.write(f"random poly-disperse bed (tests/regression/liggghts_random_bed.py)\n\n{len(ids)} atoms\n"
                f"2 atom types\n\n0 {LX!r} xlo xhi\n0 {W!r} ylo yhi\n0 {LZ!r} zlo zhi\n\nAtoms\n\n")
        for k in range(len(ids)):
            f.write(f"{ids[k]} {types[k]} {2 * radius[k]!r} {rho[k]!r} {x[k, 0]!r} {x[k, 1]!r} {x[k, 2]!r}\n")
        f.write("\nVelocities\n\n")
        for k in range(len(ids)):
            f.write(f"{ids[k]} {v[k, 0]!r} {v[k, 1]!r} {v[k, 2]!r} {w[k, 0]!r} {w[k, 1]!r} {w[k, 2]!r}\n")


def sid_config(data, steps, history, skin=SKIN, sets=True, dump_every=0):
    species = "".join(f'[[species]]\nname = "s{k}"\nyoungs_modulus = {e!r}\npoisson_ratio = {nu!r}\n'
                      f"density = {rho!r}\n" for k, (e, nu, rho) in enumerate(SPECIES))
    run = f"dump_every = {dump_every}\n" if dump_every else ""
    cfg = f"""[domain]
walls = ["xlo", "xhi", "zlo"]
gravity = {G}
{species}[interaction]
restitution = {E}
friction = {MU}
rolling_friction = {MU_R}
rolling_damping = {ETA_R}
cohesion_energy_density = {KC}
history = "{history}"
[run]
initial = "{data}"
timestep = 1e-6
steps = {steps}
skin = {skin!r}
movers_trigger_rebuild = true
lost_particles = "delete"
{run}"""
    if sets:  # floor raft frozen, piston strip x < 2.6 mm driven at 0.3 m/s (raft grains in it slide too)
        cfg += """[[set]]
region = [-1, 1, -1, 1, -1, 0.0016]
frozen = true
[[set]]
region = [-1, 0.0026, -1, 1, -1, 1]
frozen = true
velocity = [0.3, 0.0, 0.0]
"""
    return cfg


def run_sid(name, cfg, ranks=1):
    d = os.path.join(WORK, name)
    os.makedirs(d, exist_ok=True)
    path = os.path.join(d, "run.toml")
    open(path, "w").write(cfg)
    cmd = [SID, "run", path, "-o", os.path.join(d, "out"), "-q", "--overwrite"]
    if ranks > 1:
        cmd = ["mpirun", "--oversubscribe", "-np", str(ranks)] + cmd
    subprocess.run(cmd, env=ENV, check=True)
    return os.path.join(d, "out")


# 1. The pile: a 10 x 4 x 10 lattice of 3 mm pitch (one row of grains straddles the seam), radii 1.0-1.4 mm,
# random species, jitter and velocities of up to 0.5 m/s: it packs and jostles at once.
pts = np.array([[(i + 0.5) * 0.003, np.mod((j + 0.5) * 0.003 + 0.0013, W), 0.0015 + k * 0.003]
                for k in range(10) for j in range(4) for i in range(10)])
n = len(pts)
radius = rng.uniform(1.0e-3, 1.4e-3, n)
types = rng.integers(1, 3, n)
rho = np.array([SPECIES[t - 1][2] for t in types])
pts += rng.uniform(-5e-5, 5e-5, (n, 3))
pts[:, 1] = np.mod(pts[:, 1], W)
pts[:, 0] = np.clip(pts[:, 0], radius + 1e-5, LX - radius - 1e-5)
pts[:, 2] = np.maximum(pts[:, 2], radius + 1e-5)
ids = np.arange(1, n + 1)
pile = os.path.join(WORK, "pile.data")
write_data(pile, ids, types, radius, rho, pts, rng.uniform(-0.5, 0.5, (n, 3)), np.zeros((n, 3)))
out = run_sid("pile", sid_config(pile, 8000, "contact", sets=False))
pile_end = read_frames(os.path.join(out, "final.dump"))[0][1]
x = pile_end[:, 2:5].copy()
x[:, 1] = np.mod(x[:, 1], W)
v = pile_end[:, 5:8] + np.column_stack([np.zeros(n), rng.uniform(-0.3, 0.3, n), np.zeros(n)])
w = rng.uniform(-80, 80, (n, 3))
raft = x[:, 2] < 0.0016  # the frozen floor starts at rest (the decks' velocity all set 0 0 0)
v[raft] = 0
w[raft] = 0
bed = os.path.join(WORK, "bed.data")
write_data(bed, pile_end[:, 0].astype(int), pile_end[:, 1].astype(int), pile_end[:, 14], rho[
    pile_end[:, 0].astype(int) - 1], x, v, w)
print(f"bed: {n} grains, top at z = {(x[:, 2] + pile_end[:, 14]).max() * 1e3:.1f} mm")

# 2. LIGGGHTS and sid side by side.
MODEL = LIGGGHTS_MODEL
pair2 = lambda val: f"peratomtypepair 2 {val} {val} {val} {val}"  # noqa: E731
DECK = liggghts_channel_preamble(bed, SKIN) + f"""fix m1 all property/global youngsModulus peratomtype {SPECIES[0][0]!r} {SPECIES[1][0]!r}
fix m2 all property/global poissonsRatio peratomtype {SPECIES[0][1]!r} {SPECIES[1][1]!r}
fix m3 all property/global coefficientRestitution {pair2(E)}
fix m4 all property/global coefficientFriction {pair2(MU)}
fix m5 all property/global characteristicVelocity scalar 0.01
fix m6 all property/global cohesionEnergyDensity {pair2(KC)}
fix m7 all property/global coefficientRollingFriction {pair2(MU_R)}
fix m8 all property/global coefficientRollingViscousDamping {pair2(ETA_R)}
pair_style gran {MODEL} torsionTorque on
pair_coeff * *
fix wall_x1 all wall/gran {MODEL} primitive type 1 xplane 0.0
fix wall_x2 all wall/gran {MODEL} primitive type 1 xplane {LX!r}
fix wall_z1 all wall/gran {MODEL} primitive type 1 zplane 0.0
timestep 1.0e-6
fix integr all nve/sphere
fix grav all gravity {G} vector 0.0 0.0 -1.0
region floor block INF INF INF INF INF 0.0016 units box
group floor region floor
region piston block INF 0.0026 INF INF INF INF units box
group piston region piston
group frozen union floor piston
fix freezer frozen freeze
velocity piston set 0.3 0 0 units box
thermo_modify lost ignore
dump d all custom {EVERY} traj.dump {COLS}
dump_modify d sort id format "{FMT}"
run {STEPS}
"""
ld = os.path.join(WORK, "liggghts")
os.makedirs(ld, exist_ok=True)
open(os.path.join(ld, "in.random_bed"), "w").write(DECK)
subprocess.run(["liggghts", "-in", "in.random_bed", "-log", "log.liggghts", "-screen", "none"], cwd=ld, env=ENV,
               check=True)
lig = read_frames(os.path.join(ld, "traj.dump"))
sid_out = run_sid("sid", sid_config(bed, STEPS, "liggghts", dump_every=EVERY))
sid = read_frames(os.path.join(sid_out, "trajectory.dump"))


def position_difference(a, b):
    d = a[:, 2:5] - b[:, 2:5]
    d[:, 1] -= W * np.round(d[:, 1] / W)  # the same grain on either side of the seam between two rebuilds
    return np.abs(d).max() / R


ok = True
lsteps, ssteps = [s for s, _ in lig], [s for s, _ in sid]
if lsteps != ssteps or any(a.shape != b.shape or (a[:, 0] != b[:, 0]).any() for (_, a), (_, b) in zip(lig, sid)):
    print(f"frames or particle sets differ: LIGGGHTS {lsteps}, sid {ssteps}")
    ok = False
else:
    for (step, a), (_, b) in zip(lig, sid):
        print(f"step {step:5d}: max |x_sid - x_liggghts| = {position_difference(a, b):.3e} R")
    worst = max(position_difference(a, b) for (_, a), (_, b) in zip(lig, sid))
    first, last = lig[0][1], lig[-1][1]
    kept = np.isin(first[:, 0], last[:, 0])
    moved = np.abs(last[:, [2, 4]] - first[kept][:, [2, 4]]).max() / R
    crossings = 0
    for (_, a), (_, b) in zip(lig, lig[1:]):
        common = np.isin(a[:, 0], b[:, 0])
        crossings += int((np.abs(a[common, 3] - b[:, 3][np.isin(b[:, 0], a[:, 0])]) > W / 2).sum())
    print(f"worst over {STEPS} steps: {worst:.3e} R (limit 1e-6); largest displacement in x/z {moved:.3e} R; "
          f"{crossings} seam crossings between frames")
    ok &= worst < 1e-6
    if moved < 1e-2:
        print("the grains barely moved: the comparison would be vacuous")
        ok = False
    if crossings < 5:
        print("too few grains crossed the periodic seam for this test to mean anything")
        ok = False

# 3. The LIGGGHTS mode is rank-invariant too.
par = read_frames(os.path.join(run_sid("sid3", sid_config(bed, STEPS, "liggghts"), ranks=3), "final.dump"))[0][1]
one = read_frames(os.path.join(sid_out, "final.dump"))[0][1]
same = par.shape == one.shape and (par == one).all()
print(f"3 ranks vs 1 rank (history = liggghts): {'bit for bit identical' if same else 'DIFFERENT'}")
ok &= same

# 4. Skin independence of the default mode.
SK = 3000
diffs = {}
for mode in ("contact", "liggghts"):
    a = read_frames(os.path.join(run_sid(f"skin_{mode}_2", sid_config(bed, SK, mode, skin=SKIN)), "final.dump"))
    b = read_frames(os.path.join(run_sid(f"skin_{mode}_4", sid_config(bed, SK, mode, skin=SKIN / 2)),
                                 "final.dump"))
    diffs[mode] = position_difference(a[0][1], b[0][1])
    print(f"history = {mode}: skin R/2 vs R/4 after {SK} steps: max |dx| = {diffs[mode]:.3e} R")
ok &= diffs["contact"] < 1e-9
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
