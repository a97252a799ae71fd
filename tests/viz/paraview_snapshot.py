#!/usr/bin/python3
"""The snapshots open where users look at them: ParaView (Debian paraview / python3-paraview, tools/install-viz)
loads a snapshot's .xdmf2 sidecar with its XDMF reader, and what ParaView holds is checked against the H5MD file
read independently with h5py and against the run itself:
  - the point count is the run's grain count (summary.json) and the H5MD row count;
  - positions, velocity, radius and id equal the H5MD datasets value for value (same rows, same doubles);
  - the frame's time is the H5MD time.
The run (a poly-disperse lattice gas written by the test) is on 2 ranks, so the rows are not sorted by id: a reader that reorders or mixes rows would fail.
usage: paraview_snapshot.py SID WORKDIR"""
import json
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

SID, WORK = sys.argv[1], os.path.abspath(sys.argv[2])
HERE = os.path.dirname(os.path.abspath(__file__))
PVPYTHON = shutil.which("pvpython")
if PVPYTHON is None:
    sys.exit("FAIL: pvpython not found: install ParaView with tools/install-viz (Debian paraview, python3-paraview)")
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
# A poly-disperse lattice gas (radii 1.0-1.4 mm, random velocities; 3 mm pitch, so nothing touches at start):
# every grain has its own radius, so a reader that reorders rows fails the radius check too.
rng = np.random.default_rng(11)
LX, W, LZ = 0.03, 0.012, 0.03
pts = np.array([[(i + 0.5) * 0.003, (j + 0.5) * 0.003, 0.0015 + k * 0.003]
                for k in range(8) for j in range(4) for i in range(10)])
n0 = len(pts)
radius = rng.uniform(1.0e-3, 1.4e-3, n0)
vel = rng.uniform(-0.5, 0.5, (n0, 3))
bed = os.path.join(WORK, "lattice.data")
with open(bed, "w") as f:
    f.write(f"viz test lattice\n\n{n0} atoms\n1 atom types\n\n0 {LX!r} xlo xhi\n0 {W!r} ylo yhi\n"
            f"0 {LZ!r} zlo zhi\n\nAtoms\n\n")
    f.writelines(f"{k + 1} 1 {2 * radius[k]!r} 2500 {pts[k, 0]!r} {pts[k, 1]!r} {pts[k, 2]!r}\n" for k in range(n0))
    f.write("\nVelocities\n\n")
    f.writelines(f"{k + 1} {vel[k, 0]!r} {vel[k, 1]!r} {vel[k, 2]!r} 0 0 0\n" for k in range(n0))
cfg = os.path.join(WORK, "snap.toml")
with open(cfg, "w") as f:  # a time step with many digits: the frame time must reach ParaView in full
    f.write(f"""[[species]]
name = "base"
[run]
initial = "{bed}"
timestep = 1.23456789e-6
steps = 200
snapshot_every = 200
""")
run = os.path.join(WORK, "run")
subprocess.run(["mpirun", "-np", "2", "--oversubscribe", SID, "run", cfg, "-o", run, "-q"], env=env, check=True)
snap = os.path.join(run, "snapshots", "step_000000200.h5")
xdmf = snap.replace(".h5", ".xdmf2")
npz = os.path.join(WORK, "paraview.npz")
p = subprocess.run([PVPYTHON, os.path.join(HERE, "pv_read_xdmf.py"), xdmf, npz], env=env, capture_output=True,
                   text=True, timeout=300)
print(p.stdout.strip(), p.stderr.strip()[-2000:], sep="\n")
if p.returncode != 0:
    sys.exit(f"FAIL: pvpython could not load {xdmf} (exit {p.returncode})")
pv = np.load(npz)
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


grains = json.load(open(os.path.join(run, "summary.json")))["particles_final"]
with h5py.File(snap, "r") as h:
    g = h["particles/all"]
    x, v, r, ids = g["position/value"][0], g["velocity/value"][0], g["radius"][()], g["id"][()]
    t = float(g["position/time"][0])
n = int(pv["n_points"])
check(n == grains == len(r) == n0,
      f"ParaView's point count {n} = the run's grains {grains} = H5MD rows {len(r)} = the lattice's {n0}")
check(np.any(np.diff(ids) < 0), "the 2-rank file is not sorted by id (so row order is really tested)")
check(pv["points"].shape == x.shape and np.array_equal(pv["points"], x), "point coordinates = H5MD position")
check("point_radius" in pv and np.array_equal(pv["point_radius"], r),
      f"radius = H5MD radius, value for value (range {r.min():.6g}..{r.max():.6g} m)")
check("point_velocity" in pv and pv["point_velocity"].shape == v.shape and np.array_equal(pv["point_velocity"], v),
      f"velocity = H5MD velocity (max |v| {np.abs(v).max():.4g} m/s)")
check("point_id" in pv and np.array_equal(pv["point_id"].astype(np.int64), ids), "id = H5MD id")
check(len(pv["times"]) == 1 and abs(pv["times"][0] - t) <= 1e-12 * max(t, 1e-300),
      f"frame time {list(pv['times'])} = H5MD time {t}")
print("arrays as ParaView typed them:", ", ".join(pv["point_dtypes"]))

# The sensor grid of an impact run (the 2140-grain test bed, a short v0 = 5 m/s impact): sensors.xdmf2 opens as
# one quadrilateral per sensor carrying every /sensors array, cell for cell the [column][row] datasets.
imp = os.path.join(WORK, "impact.toml")
with open(imp, "w") as f:
    f.write(f"""[domain]
gravity = 1.625
[[species]]
name = "base"
[run]
initial = "{os.path.join(HERE, '..', 'data', 'bed_2k.data')}"
timestep = 1e-6
[impact]
v0 = 5.0
max_time = 0.002
""")
irun = os.path.join(WORK, "impact")
subprocess.run(["mpirun", "-np", "2", "--oversubscribe", SID, "run", imp, "-o", irun, "-q"], env=env, check=True)
snpz = os.path.join(WORK, "sensors.npz")
p = subprocess.run([PVPYTHON, os.path.join(HERE, "pv_read_xdmf.py"), os.path.join(irun, "sensors.xdmf2"), snpz],
                   env=env, capture_output=True, text=True, timeout=300)
print(p.stdout.strip(), p.stderr.strip()[-2000:], sep="\n")
check(p.returncode == 0, f"pvpython loads sensors.xdmf2 (exit {p.returncode})")
if p.returncode == 0:
    sv = np.load(snpz)
    with h5py.File(os.path.join(irun, "sensors.h5"), "r") as h:
        xe, ze = h["grid/x_edges"][()], h["grid/z_edges"][()]
        fields = {k: h["sensors/" + k][()] for k in h["sensors"]}
    cols, rows = len(xe) - 1, len(ze) - 1
    check(int(sv["n_cells"]) == cols * rows, f"ParaView's cell count {int(sv['n_cells'])} = {cols} x {rows} sensors")
    same = [k for k, v in fields.items() if f"cell_{k}" in sv and np.array_equal(sv[f"cell_{k}"], v.ravel())]
    check(len(same) == len(fields), f"cell arrays = /sensors datasets value for value ({len(same)}/{len(fields)})")
    pts = sv["points"]
    check(np.isclose(pts[:, 0].min(), xe.min()) and np.isclose(pts[:, 0].max(), xe.max()) and
          np.isclose(pts[:, 2].min(), ze.min()) and np.isclose(pts[:, 2].max(), ze.max()),
          "the cells span the grid's x and z edges")
print("PASS" if not failures else f"FAIL: {len(failures)} check(s)")
sys.exit(1 if failures else 0)
