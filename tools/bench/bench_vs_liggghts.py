#!/usr/bin/python3
"""Side-by-side throughput of sid and LIGGGHTS 3.8.0 on the identical bed, physics, dt and skin.

Both codes read the same LIGGGHTS data file (atom_style granular), run the paper's base material
(tools/bench/liggghts/physics.in: E 5 MPa, nu 0.2, rho 2500, e 0.5, mu 1, mu_r 0.8, eta_r 2, k_c 1 kPa),
walls xlo xhi zlo, periodic y, lunar g, dt 1e-6, skin R/2, on NP ranks. Runs alternate A B A B; the medians of
particle-steps per second are compared. LIGGGHTS is timed by its "Loop time" of the timed run (after NWARM
untimed steps); sid by its step loop (summary.json, excluding read and setup).

Also records every run's maximum resident set (the process tree's largest) and the rates per CPU second.

usage: bench_vs_liggghts.py [--bed FILE] [--steps N] [--warm N] [--repeats K] [--np P] [--out DIR] [--sid-only]"""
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
ap.add_argument("--sid-only", action="store_true", help="run sid alone (no LIGGGHTS runs, no ratio)")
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


def run_measured(cmd, **kw):
    """Runs cmd to completion; returns its maximum resident set in kB (largest of the process tree)."""
    proc = subprocess.Popen(cmd, **kw)
    _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode != 0:
        raise subprocess.CalledProcessError(proc.returncode, cmd)
    return usage.ru_maxrss


def run_liggghts(k):
    d = os.path.join(a.out, f"liggghts_{k}")
    os.makedirs(d, exist_ok=True)
    subprocess.run(["cp", os.path.join(HERE, "liggghts", "physics.in"), d], check=True)
    cmd = mpirun + ["liggghts", "-in", deck, "-var", "data", bed,
                    "-var", "nsteps", str(a.steps), "-var", "nwarm", str(a.warm), "-log", "log.bench",
                    "-screen", "none"]
    rss = run_measured(cmd, cwd=d, env=env)
    log = open(os.path.join(d, "log.bench")).read()
    loops = re.findall(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps with (\d+) atoms", log)
    cpu_use = re.findall(r"([0-9.]+)% CPU use with", log)  # CPU time / loop time of each run, per rank
    t, n, natoms = loops[1]
    rate = int(natoms) * int(n) / float(t)
    return rate, int(natoms), rss, rate / (float(cpu_use[1]) / 100) if len(cpu_use) > 1 else 0.0


def run_sid(k):
    d = os.path.join(a.out, f"sid_{k}")
    rss = run_measured(mpirun + [a.sid, "run", cfg, "-o", d, "-q", "--overwrite"], env=env)
    s = json.load(open(os.path.join(d, "summary.json")))
    return s["particle_steps_per_second"], s["particles_initial"], rss, s.get("particle_steps_per_cpu_second", 0.0)


# Rates are particle-steps per second of wall time; the *_cpu rates per CPU second of the step loop (the slowest
# rank's for sid, LIGGGHTS' "% CPU use"), which other tenants of a shared host disturb less.
runs = {"liggghts": [], "sid": [], "liggghts_rss_kB": [], "sid_rss_kB": [], "liggghts_cpu": [], "sid_cpu": []}
for k in range(a.repeats):
    if not a.sid_only:
        r, n, rss, cpu = run_liggghts(k)
        runs["liggghts"].append(r), runs["liggghts_rss_kB"].append(rss), runs["liggghts_cpu"].append(cpu)
    q, n, rss, cpu = run_sid(k)
    runs["sid"].append(q), runs["sid_rss_kB"].append(rss), runs["sid_cpu"].append(cpu)
    lig = f"LIGGGHTS {runs['liggghts'][-1] / 1e6:.3f} M particle-steps/s, " if runs["liggghts"] else ""
    print(f"run {k + 1}/{a.repeats}: {lig}sid {q / 1e6:.3f} M ({n} particles, {a.steps} steps, {a.np} rank(s))",
          flush=True)
med = {key: statistics.median(v) if v else 0.0 for key, v in runs.items()}
ratio = med["sid"] / med["liggghts"] if med["liggghts"] else 0.0
ratio_cpu = med["sid_cpu"] / med["liggghts_cpu"] if med["liggghts_cpu"] and med["sid_cpu"] else 0.0
# LIGGGHTS 3.8.0 prints no "% CPU use" line on one rank: no CPU-second ratio then, rather than a 0.
per_cpu = f"{ratio_cpu:.2f}" if ratio_cpu else "n/a, LIGGGHTS logged no CPU use"
if a.sid_only:  # no LIGGGHTS runs: no ratio to print
    print(f"median: sid {med['sid'] / 1e6:.3f} M particle-steps/s; max RSS sid {med['sid_rss_kB'] / 1e3:.0f} MB")
else:
    print(f"median: LIGGGHTS {med['liggghts'] / 1e6:.3f} M particle-steps/s, sid {med['sid'] / 1e6:.3f} M; ratio "
          f"sid/LIGGGHTS = {ratio:.2f} (per CPU second: {per_cpu}); max RSS sid {med['sid_rss_kB'] / 1e3:.0f} MB, "
          f"LIGGGHTS {med['liggghts_rss_kB'] / 1e3:.0f} MB")
json.dump(dict(runs, bed=bed, particles=n, steps=a.steps, ranks=a.np, wave_speed=a.wave, ratio=ratio,
               ratio_cpu=ratio_cpu, medians=med), open(os.path.join(a.out, "bench.json"), "w"), indent=2)
