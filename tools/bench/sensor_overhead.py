#!/usr/bin/python3
"""Cost of the in-situ sensor grid in an impact run (issue 11: at most 10 % of the wall time of a 100k-grain
impact run with the sensors sampled every 10 steps).

The same impact run twice, alternated A B A B: the settled 100k bed (a LIGGGHTS data file), the paper's base
material as tools/bench/bench_vs_liggghts.py, `[impact] v0` (the decks' start sequence: raft frozen, piston strip
launched), the same number of steps; A with `[sensors] every = EVERY`, B with `[sensors] enabled = false`.
Timed by sid's step loop (summary.json `wall_time_s`: the stages' enter, steps and checks, not read and setup);
the ratio of the medians is printed, with the per-phase medians (summary.json `phase_seconds`) that show where
the difference goes (the sensors run in the `observers` and `after_step` phases).

With --callgrind N (for a noisy host, docs/performance.md): instead, each run once (both at once) for N steps on 1 rank under
valgrind's callgrind, counting only inside the step loop (sid::Runner::run); prints instructions per step and
their ratio, which do not depend on the other tenants of the machine (use a `portable` preset build:
valgrind does not decode every -march=native instruction).

usage: sensor_overhead.py [--bed FILE] [--steps N] [--repeats K] [--every N] [--v0 V] [--np P] [--sid BIN]
                          [--out DIR] [--callgrind N]"""
import argparse
import json
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
DEFAULT_BED = os.path.join(ROOT, "..", "shared", "bench", "beds", "bed_t10_settled.data")

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--bed", default=DEFAULT_BED)
ap.add_argument("--steps", type=int, default=3000)
ap.add_argument("--repeats", type=int, default=3)
ap.add_argument("--every", type=int, default=10)
ap.add_argument("--v0", type=float, default=10.0)
ap.add_argument("--np", type=int, default=1)
ap.add_argument("--sid", default=os.path.join(ROOT, "build", "bin", "sid"))
ap.add_argument("--out", default=os.path.join(ROOT, "runs", "sensor_overhead"))
ap.add_argument("--callgrind", type=int, default=0, metavar="N", help="count instructions of N steps instead")
a = ap.parse_args()
if a.callgrind:
    a.steps = a.callgrind
bed = os.path.abspath(a.bed)
if not os.path.exists(bed):
    sys.exit(f"bed not found: {bed} (pass --bed; ../shared/bench/beds has the 10k and 100k settled beds)")
a.out = os.path.abspath(a.out)
os.makedirs(a.out, exist_ok=True)
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
mpirun = ["mpirun", "-np", str(a.np), "--oversubscribe", "--bind-to", "none"]


def write_config(name, sensors):
    path = os.path.join(a.out, name + ".toml")
    with open(path, "w") as f:
        f.write(f"""# sensor-overhead benchmark ({name}): the physics of tools/bench/liggghts/physics.in, an impact run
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
[impact]
v0 = {a.v0}
[sensors]
{sensors}
""")
    return path


configs = {"sensors": write_config("sensors", f"every = {a.every}"),
           "no_sensors": write_config("no_sensors", "enabled = false")}


def run(name, k):
    d = os.path.join(a.out, f"{name}_{k}")
    subprocess.run(mpirun + [a.sid, "run", configs[name], "-o", d, "-q"], env=env, check=True)
    s = json.load(open(os.path.join(d, "summary.json")))
    if s["steps"] < a.steps:
        sys.exit(f"{d}: ended after {s['steps']} of {a.steps} steps ({s.get('end_reason')})")
    return s


def callgrind_start(name):
    """Counts the instructions inside the step loop (inclusive cost of sid::Runner::run) for a.steps steps."""
    d = os.path.join(a.out, f"{name}_callgrind")
    os.makedirs(d, exist_ok=True)
    prof = os.path.join(d, "callgrind.out")
    cmd = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={prof}", "--toggle-collect=sid::Runner::run()",
           a.sid, "run", configs[name], "-o", os.path.join(d, "run"), "-q"]
    return prof, subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=open(prof + ".log", "w"))


def callgrind_total(prof, proc):
    if proc.wait() != 0:
        sys.exit(f"callgrind run failed, see {prof}.log")
    for line in open(prof):
        if line.startswith("summary:") or line.startswith("totals:"):
            return int(line.split()[1])
    sys.exit(f"{prof}: no totals line")


if a.callgrind:
    started = {n: callgrind_start(n) for n in configs}  # the two at once: the counts do not mind
    ir = {n: callgrind_total(*started[n]) for n in configs}
    for n in ir:
        print(f"{n:10s} {ir[n]:.4e} instructions in {a.steps} steps = {ir[n] / a.steps:.4e} per step")
    ratio = ir["sensors"] / ir["no_sensors"]
    print(f"instruction ratio sensors / no sensors = {ratio:.4f} (overhead {100 * (ratio - 1):+.2f} %, sampled every "
          f"{a.every} steps)")
    json.dump({"bed": bed, "steps": a.steps, "every": a.every, "v0": a.v0, "instructions": ir, "ratio": ratio},
              open(os.path.join(a.out, "sensor_overhead_callgrind.json"), "w"), indent=2)
    sys.exit(0)

res = {"sensors": [], "no_sensors": []}
for k in range(a.repeats):
    for name in ("sensors", "no_sensors"):
        res[name].append(run(name, k))
    w, b = res["sensors"][-1]["wall_time_s"], res["no_sensors"][-1]["wall_time_s"]
    print(f"pair {k + 1}/{a.repeats}: sensors every {a.every} {w:.2f} s, no sensors {b:.2f} s, "
          f"ratio {w / b:.3f} ({res['sensors'][-1]['particles_initial']} grains, {a.steps} steps, "
          f"{a.np} rank(s))", flush=True)
med = {n: statistics.median(s["wall_time_s"] for s in res[n]) for n in res}
ratio = med["sensors"] / med["no_sensors"]
phases = {n: {p: statistics.median(s["phase_seconds"][p] for s in res[n]) for p in res[n][0]["phase_seconds"]}
          for n in res}
print("phase medians (s)    sensors  no sensors  difference")
for p in phases["sensors"]:
    print(f"  {p:16s} {phases['sensors'][p]:9.3f} {phases['no_sensors'][p]:10.3f} "
          f"{phases['sensors'][p] - phases['no_sensors'][p]:+10.3f}")
print(f"median step-loop time: sensors {med['sensors']:.2f} s, no sensors {med['no_sensors']:.2f} s; "
      f"ratio = {ratio:.3f} (overhead {100 * (ratio - 1):+.1f} %, issue target <= +10 %)")
json.dump({"bed": bed, "steps": a.steps, "every": a.every, "v0": a.v0, "ranks": a.np,
           "wall_time_s": {n: [s["wall_time_s"] for s in res[n]] for n in res}, "phase_medians_s": phases,
           "ratio": ratio}, open(os.path.join(a.out, "sensor_overhead.json"), "w"), indent=2)
