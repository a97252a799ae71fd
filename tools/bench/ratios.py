#!/usr/bin/python3
"""The ratios of the speed issue in one table: sid / LIGGGHTS per core on the settled 10k and 100k beds (and a
big bed when given, e.g. the 589k channel of ../shared/bench/liggghts/make_bed.py), the cost of a piston-impact
(wave) run per particle-step against the settled run on the 100k bed, and the memory per grain (maximum resident
set of the run minus that of the same process on the 526-grain test bed, over the grain count).

Every row is bench_vs_liggghts.py (runs alternate LIGGGHTS, sid on the identical bed, physics, dt 1e-6, skin R/2;
medians of --repeats pairs). Rates are wall clock (loop time); "per CPU s" divides by the CPU seconds of the step
loop instead, which a shared host disturbs less. The issue's wave run is 20 000 steps: --wave-steps 20000.

usage: ratios.py [--repeats K] [--steps-10k N] [--steps-100k N] [--wave-steps N] [--big FILE --steps-big N]
                 [--sid PATH] [--out DIR]"""
import argparse
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
BEDS = os.path.join(ROOT, "..", "shared", "bench", "beds")

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--repeats", type=int, default=3)
ap.add_argument("--steps-10k", type=int, default=2000)
ap.add_argument("--steps-100k", type=int, default=1000)
ap.add_argument("--wave-steps", type=int, default=3000, help="steps of the 100k wave run and its settled twin")
ap.add_argument("--wave-speed", type=float, default=10.0)
ap.add_argument("--big", default="", help="a bigger bed (LIGGGHTS data file), e.g. bed_t56.data (589k)")
ap.add_argument("--steps-big", type=int, default=300)
ap.add_argument("--tiny", default=os.path.join(ROOT, "tests", "data", "bed_526.data"))
ap.add_argument("--sid", default=os.path.join(ROOT, "build", "bin", "sid"))
ap.add_argument("--out", default=os.path.join(ROOT, "runs", "ratios"))
a = ap.parse_args()
bed10k, bed100k = os.path.join(BEDS, "bed_t1_settled.data"), os.path.join(BEDS, "bed_t10_settled.data")
for b in [bed10k, bed100k, a.tiny] + ([a.big] if a.big else []):
    if not os.path.exists(b):
        sys.exit(f"bed not found: {b}")


def bench(name, bed, steps, repeats, *extra):
    out = os.path.join(a.out, name)
    cmd = [sys.executable, os.path.join(HERE, "bench_vs_liggghts.py"), "--bed", bed, "--steps", str(steps),
           "--repeats", str(repeats), "--sid", a.sid, "--out", out, *extra]
    print(f"== {name}: {' '.join(cmd[1:])}", flush=True)
    subprocess.run(cmd, check=True)
    return json.load(open(os.path.join(out, "bench.json")))


tiny = bench("tiny", a.tiny, 200, 1)
rows = {"10k": bench("settled_10k", bed10k, a.steps_10k, a.repeats),
        "100k": bench("settled_100k", bed100k, a.steps_100k, a.repeats)}
if a.big:
    rows["big"] = bench("settled_big", a.big, a.steps_big, a.repeats)
# The wave run and a settled run of the same length on the same bed (the cost ratio compares like with like).
wave = bench("wave_100k", bed100k, a.wave_steps, a.repeats, "--warm", "0", "--wave", str(a.wave_speed))
twin = rows["100k"] if a.wave_steps == a.steps_100k else bench("settled_100k_wave_length", bed100k, a.wave_steps,
                                                               a.repeats, "--warm", "0")


def per_grain(r, code):
    return (r["medians"][f"{code}_rss_kB"] - tiny["medians"][f"{code}_rss_kB"]) * 1024 / (r["particles"] - tiny["particles"])


def per_cpu(x, scale=1.0):
    """A per-CPU-second figure, or n/a: LIGGGHTS 3.8.0 logs no CPU use on one rank (bench_vs_liggghts records 0)."""
    return f"{x / scale:.2f}" if x else "n/a"


print("\n| quantity | sid | LIGGGHTS 3.8.0 | ratio | issue target |\n|---|---|---|---|---|")
for key, target in [("10k", ">= 3"), ("100k", ">= 3"), ("big", ">= 4 (589k)")]:
    if key not in rows:
        continue
    m = rows[key]["medians"]
    print(f"| settled {rows[key]['particles']} grains, 1 rank, M particle-steps/s (per CPU s) | "
          f"{m['sid'] / 1e6:.2f} ({per_cpu(m['sid_cpu'], 1e6)}) | {m['liggghts'] / 1e6:.2f} "
          f"({per_cpu(m['liggghts_cpu'], 1e6)}) | **{rows[key]['ratio']:.2f}** ({per_cpu(rows[key]['ratio_cpu'])}) | "
          f"{target} |")
ws, wl = wave["medians"], twin["medians"]
print(f"| wave / settled cost per particle-step, {wave['particles']} grains, {a.wave_speed:g} m/s, {a.wave_steps} steps "
      f"(per CPU s) | **{wl['sid'] / ws['sid']:.2f}** ({per_cpu(wl['sid_cpu'] / ws['sid_cpu'] if ws['sid_cpu'] else 0)}) | "
      f"{wl['liggghts'] / ws['liggghts']:.2f} | | <= 1.1 |")
for key in [k for k in ("100k", "big") if k in rows]:
    s, g = per_grain(rows[key], "sid"), per_grain(rows[key], "liggghts")
    print(f"| memory per grain at {rows[key]['particles']} (max RSS - {tiny['particles']}-grain run), kB | {s / 1e3:.2f} | "
          f"{g / 1e3:.2f} | {s / g:.2f} | <= 0.5 kB (589k) |")
