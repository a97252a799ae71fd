#!/usr/bin/python3
"""Side-by-side throughput of sid and LIGGGHTS 3.8.0 on the identical bed, physics, dt and skin.

Both codes read the same LIGGGHTS data file (atom_style granular), run the paper's base material
(tools/bench/liggghts/physics.in: E 5 MPa, nu 0.2, rho 2500, e 0.5, mu 1, mu_r 0.8, eta_r 2, k_c 1 kPa),
walls xlo xhi zlo, periodic y, lunar g, dt 1e-6, skin R/2, on NP ranks. Runs alternate A B A B; the medians of
particle-steps per second are compared. LIGGGHTS is timed by its "Loop time" of the timed run (after NWARM
untimed steps); sid by its step loop (summary.json, excluding read and setup).

usage: bench_vs_liggghts.py [--bed FILE] [--steps N] [--warm N] [--repeats K] [--np P] [--out DIR]"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
DEFAULT_BED = os.path.join(ROOT, "..", "shared", "bench", "beds", "bed_t1_settled.data")

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--bed", default=DEFAULT_BED)
ap.add_argument("--steps", type=int, default=2000)
ap.add_argument("--warm", type=int, default=100)
ap.add_argument("--repeats", type=int, default=3)
ap.add_argument("--np", type=int, default=1)
ap.add_argument("--sid", default=os.path.join(ROOT, "build", "bin", "sid"))
ap.add_argument("--out", default=os.path.join(ROOT, "runs", "bench"))
ap.add_argument("--wave", type=float, default=0.0,
                help="piston-impact run: freeze the floor raft z < 2 mm and launch x < 2R at this speed (m/s)")
a = ap.parse_args()
bed = os.path.abspath(a.bed)
if not os.path.exists(bed):
    sys.exit(f"bed not found: {bed} (pass --bed; ../shared/bench/beds has the 10k and 100k settled beds)")
a.out = os.path.abspath(a.out)
os.makedirs(a.out, exist_ok=True)
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
mpirun = ["mpirun", "-np", str(a.np), "--oversubscribe", "--bind-to", "none"]

cfg = os.path.join(a.out, "sid_bench.toml")
with open(cfg, "w") as f:
    f.write(f"""# sid side of the benchmark: the same physics as tools/bench/liggghts/physics.in
[domain]
walls = ["xlo", "xhi", "zlo"]
gravity = 1.625
[[species]]
name = "base"
[interaction]
restitution = 0.5
[run]
initial = "{bed}"
timestep = 1e-6
steps = {a.steps}
skin = 0.000625
thermo_every = {a.steps}
progress_seconds = 1e9
lost_particles = "delete"
""")
    if a.wave > 0:
        f.write(f"""[[set]]
region = [-1, 1, -1, 1, -1, 0.002]
frozen = true
[[set]]
region = [-1, 0.0025, -1, 1, -1, 1]
velocity = [{a.wave}, 0.0, 0.0]
""")
deck = os.path.join(HERE, "liggghts", "in.bench")
if a.wave > 0:  # the same run in LIGGGHTS: freeze + velocity set after read_data, as the authors' in.shock
    deck = os.path.join(a.out, "in.bench_wave")
    text = open(os.path.join(HERE, "liggghts", "in.bench")).read()
    text = text.replace("timestep        1.0e-6", f"""region floor block INF INF INF INF INF 0.002 units box
group floor region floor
region piston block INF 0.0025 INF INF INF INF units box
group piston region piston
fix freezer floor freeze
velocity piston set {a.wave} 0 0 units box
timestep        1.0e-6""")
    assert "fix freezer" in text
    open(deck, "w").write(text)


def run_liggghts(k):
    d = os.path.join(a.out, f"liggghts_{k}")
    os.makedirs(d, exist_ok=True)
    subprocess.run(["cp", os.path.join(HERE, "liggghts", "physics.in"), d], check=True)
    cmd = mpirun + ["liggghts", "-in", deck, "-var", "data", bed,
                    "-var", "nsteps", str(a.steps), "-var", "nwarm", str(a.warm), "-log", "log.bench",
                    "-screen", "none"]
    subprocess.run(cmd, cwd=d, env=env, check=True)
    loops = re.findall(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps with (\d+) atoms",
                       open(os.path.join(d, "log.bench")).read())
    t, n, natoms = loops[1]
    return int(natoms) * int(n) / float(t), int(natoms)


def run_sid(k):
    d = os.path.join(a.out, f"sid_{k}")
    subprocess.run(mpirun + [a.sid, "run", cfg, "-o", d, "-q"], env=env, check=True)
    s = json.load(open(os.path.join(d, "summary.json")))
    return s["particle_steps_per_second"], s["particles_initial"]


lig, sid = [], []
for k in range(a.repeats):
    r, n = run_liggghts(k)
    lig.append(r)
    q, m = run_sid(k)
    sid.append(q)
    print(f"run {k + 1}/{a.repeats}: LIGGGHTS {r / 1e6:.3f} M particle-steps/s, sid {q / 1e6:.3f} M "
          f"({n} particles, {a.steps} steps, {a.np} rank(s))", flush=True)
ml, ms = statistics.median(lig), statistics.median(sid)
print(f"median: LIGGGHTS {ml / 1e6:.3f} M particle-steps/s, sid {ms / 1e6:.3f} M; ratio sid/LIGGGHTS = "
      f"{ms / ml:.2f} (per core: {ms / ml:.2f} at equal ranks)")
json.dump({"bed": bed, "particles": n, "steps": a.steps, "ranks": a.np, "wave_speed": a.wave, "liggghts": lig, "sid": sid,
           "ratio": ms / ml}, open(os.path.join(a.out, "bench.json"), "w"), indent=2)
