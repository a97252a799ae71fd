#!/usr/bin/python3
"""F_m against v0 (issue 11): the wavefront force of the paper's eq. 11/12, F_m,3D = C_1 k (5 m v0^2 / (4 k))^(3/5),
grows as v0^(6/5). The speeds are the paper's velocity sweep (the authors' deck velocitysweep_1mmDiam/in.shock:
1, 3.16, 5.62, 7.50, 10 m/s, log-spaced; its validity-table rows give c_p 7.06-9.23 m/s at c0 7.35 and F_m 0.18-3.0
mN, whose own fitted exponent is 1.198). On one medium bed prepared here (LENGTH R x 8 R x HEIGHT R, base grains,
lunar g; default 240 R x 8 R x 160 R, the paper's depth); per run F_m is the paper's own number: its analysis
script's rule (summary.json sensors.paper_wavefront.paper_bed, docs/measurements.md): per sensor the maximum over
the run of its mean |F| at the authors' output cadence, averaged over the depth rows but the 3 at the floor for
the lateral columns 8 R .. 152 R from the piston wall, sum / 40. The DSW first-peak force of the middle half
(sensors.h5 peak_force) is printed beside it. Checked against the paper:
  - c_p close to v0 (within 15 %) where v0 > c0 (the DSW runs at the driver's speed; the paper: ~10.8 m/s at
    10 m/s), and c_p rising with v0 (the paper's validity table: 7.06 .. 9.23 m/s over these speeds);
  - below c0 there is no DSW (the paper: the PSW decays, "the DSW propagates more slowly") and no closed-form
    speed to hold c_p to, so the slowest run is checked against LIGGGHTS 3.8.0 on the same bed
    (liggghts_impact.py --bed: c_p per row and over the rows, F_m, BL end within 10 %) where `liggghts` is
    installed (~20 min more, ~9 GB of dumps removed once measured);
  - the least-squares exponent of log F_m against log v0 is 6/5 within 0.1 (eq. 11);
  - the C_1 each F_m implies lies in the range of the paper's fitted C_1 (its table: 1.7e-3 .. 17.8e-3); where it
    falls against eq. 12's mean +- sd band (7.3 +- 3.2) 1e-3 is printed.
dt = 0.46 % of tau_c (eq. 8 at each v0; the paper's ratio, below its 1 %); each run ends ([impact] max_time) when
the front has run about the channel's length (--margin x L / max(v0, c0)), before the end wall's reflection
comes back to the rule's columns.

Measured (2026-12-18, 240 R x 8 R x 160 R, 43 180 grains, phi0 0.595, c0 8.13 m/s; ~50 min of preparation and
~40 min of runs on 2 busy cores): F_m = 1.68, 7.06, 15.7, 22.8, 32.3 mN: exponent 1.292 +- 0.015 (passes);
C_1 1.01-1.23e-2 (inside the paper's range; above eq. 12's band from 3.16 m/s on; the paper's own fit of this
sweep at R = 1.25 mm, medium: 5.3e-3); c_p = 6.05, 7.55, 8.54, 9.18, 10.33 m/s. At 10 m/s the paper (R =
1.25 mm, medium) has F_m 27.58 mN, c_w 15.71, c_p 9.58 m/s; sid 32.3 mN, 15.57, 10.33 m/s. At 1 m/s (0.74 c0 here,
0.96 c0 in the paper's 1600 R channel at R = 0.5 mm) LIGGGHTS on the same bed, started from the same data file:
c_p 6.683 vs sid 6.668 m/s (28 rows with a fit in both, every row within 7 %), c_w 8.920 vs 8.923, the paper's
F_m 1.813 vs 1.814 mN, BL end 62 R both: the slow subsonic wave is the physics of this bed, not sid's.
usage: fm_v0_sweep.py SID WORKDIR [--length R] [--height R] [--speeds v1,...] [--np P] [--margin M] [--reuse-bed]"""
import argparse
import json
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "support"))
from sidtest import Checks, sid_runner  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("sid")
ap.add_argument("work")
ap.add_argument("--length", type=int, default=240)
ap.add_argument("--height", type=int, default=160)
ap.add_argument("--speeds", default="1,3.16227766,5.62341325,7.49894209,10")
ap.add_argument("--np", type=int, default=2)
ap.add_argument("--until", choices=("front", "driver"), default="front",
                help="end each run when the front (default) or the floor driver has crossed the channel")
ap.add_argument("--margin", type=float, default=1.0,
                help="--until front: end at margin x L / max(v0, c0) (the front past the middle half and the "
                     "paper's columns, before the end wall's reflection returns)")
ap.add_argument("--region", default="", help="columns x/R lo,hi of the F_m mean (default: the middle half)")
ap.add_argument("--reuse-bed", action="store_true", help="keep WORKDIR/bed if it is there (development)")
a = ap.parse_args()
SID, WORK = os.path.abspath(a.sid), os.path.abspath(a.work)
SPEEDS = [float(v) for v in a.speeds.split(",")]
R, G, C1, C1_SD = 1.25e-3, 1.625, 7.3e-3, 3.2e-3
# The paper's measurement region: the middle half of the channel (x/R from the piston wall).
CP_RANGE_R = tuple(float(x) for x in a.region.split(",")) if a.region else (0.25 * a.length, 0.75 * a.length)
if not a.reuse_bed:
    shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK, exist_ok=True)
os.chdir(WORK)
check = Checks()




sid = sid_runner(SID)


MATERIAL = f'[domain]\ngravity = {G}\n[[species]]\nname = "base"\n[interaction]\nrestitution = 0.55\n'
if not os.path.exists("bed/summary.json"):
    open("bed.toml", "w").write(MATERIAL + f'[prepare]\npreset = "medium"\nsize_in_radii = [{a.length}, 8, '
                                f'{a.height}]\n[run]\nprogress_seconds = 60\n')
    sid("prepare", "bed.toml", "-q", ranks=a.np)
bed = json.load(open("bed/summary.json"))
print(f"bed: {bed['grains']} grains, phi0 {bed['phi0']:.4f}, {a.length} R x 8 R x {a.height} R")

pred = json.loads(sid("predict", "--set", f"gravity={G}", "--set", f"packing_fraction={bed['phi0']}",
                      "--sweep", "piston_velocity=" + ",".join(map(str, SPEEDS)), "--format", "json").stdout)
pred = {r["inputs"]["piston_velocity"]: r for r in pred["results"]}
c0_bed = pred[SPEEDS[0]]["c0_mean"] * (a.height / 160.0) ** (1.0 / 6.0)  # eq. 5 ~ depth^(1/6); predict: 160 R


DT_OVER_TAU_C = 0.0046  # the paper's dt / tau_c (1e-6 s at 10 m/s), below its 1 % bound


def impact(v0):
    name = f"v{v0:g}"
    dt = DT_OVER_TAU_C * pred[v0]["tau_c"]  # tau_c (eq. 8) at this v0: ~ v0^(-1/5)
    # The front crossing the channel, with margin: it runs at about max(v0, c0) (c_p ~ v0 above c0, ~c0 below;
    # the paper's c_p 7.06 m/s at v0 = 1 m/s, c0 7.35); F_m is read as the wave passes, no need for the landing.
    t_end = a.margin * a.length * R / max(v0, c0_bed) if a.until == "front" else 1.1 * a.length * R / v0
    if not os.path.exists(f"{name}/sensors.h5"):
        open(name + ".toml", "w").write(MATERIAL + f'[run]\ninitial = "bed/bed.h5"\ntimestep = {dt!r}\n'
                                        f'progress_seconds = 60\n[impact]\nv0 = {v0}\nmax_time = {t_end!r}\n')
        sid("run", name + ".toml", "-q", ranks=a.np)
    summ = json.load(open(f"{name}/summary.json"))
    c_p = summ["sensors"]["c_p_over_rows"]
    with h5py.File(f"{name}/sensors.h5", "r") as f:
        xe, ze, peak = f["grid/x_edges"][()], f["grid/z_edges"][()], f["sensors/peak_force"][()]
        other = {k: f["sensors/" + k][()] for k in ("f_max", "filtered_peak_force", "peak_time", "f_max_time")}
    xc_R = (0.5 * (xe[:-1] + xe[1:]) - xe[0]) / R
    cols = (xc_R >= CP_RANGE_R[0]) & (xc_R <= CP_RANGE_R[1])
    rows = np.arange(1, len(ze) - 2)  # below the top row, above the stretched floor row
    sel = peak[np.ix_(cols, rows)]
    found = sel > 0  # -1: the detector saw no peak there
    per_row = [float(np.mean(sel[found[:, k], k])) if found[:, k].any() else float("nan")
               for k in range(len(rows))]
    all_rows = peak[cols, :]
    depth_R = (ze[0] - 0.5 * (ze[rows] + ze[rows + 1])) / R
    regions = {}  # diagnostics: the same mean over other column ranges (blast-loading zone, beyond c_p)
    L = a.length
    for lo, hi in ((6, 0.2 * L), (0.2 * L, 0.4 * L), (0.4 * L, 0.6 * L), (0.6 * L, 0.8 * L), (0.8 * L, L)):
        part = peak[np.ix_((xc_R >= lo) & (xc_R <= hi), rows)]
        regions[f"{lo:.0f}-{hi:.0f}"] = float(np.mean(part[part > 0])) if (part > 0).any() else float("nan")
    alt = {k: float(np.mean(v[np.ix_(cols, rows)][found])) for k, v in other.items()}  # diagnostics
    return {"alt": alt, "regions": regions, "v0": v0, "dt": dt, "dt_over_tau_c": dt / pred[v0]["tau_c"], "t_end": t_end,
            "c_p": c_p["mean"], "c_p_sd": c_p["sd"], "front_speed": summ["impact"]["front_speed_m_per_s"],
            "max_overlap_over_R": summ.get("max_overlap_over_radius"), "wall_s": summ.get("wall_time_s"), "F_m_dsw": float(np.mean(sel[found])), "found": int(found.sum()), "sensors": sel.size,
            "F_m_all_rows": float(np.mean(all_rows[all_rows > 0])), "per_row": per_row,
            "paper": summ["sensors"]["paper_wavefront"]["paper_bed"],
            "paper_this_bed": summ["sensors"]["paper_wavefront"]["this_bed"],
            "depth_R": depth_R.tolist(), "F_m3d": pred[v0]["F_m3d"]}


res = [impact(v) for v in SPEEDS]
for r in res:  # the paper's F_m: its analysis script's rule on the columns of its 160 R bed (8 R .. 152 R)
    r["F_m"] = r["paper"]["F_m_N"]
json.dump(res, open("fm_v0_sweep.json", "w"), indent=1)
print(f"rows used: depths {res[0]['depth_R'][0]:.0f}..{res[0]['depth_R'][-1]:.0f} R below the grain line; columns "
      f"{CP_RANGE_R[0]:.0f}..{CP_RANGE_R[1]:.0f} R")
print(f"bed c0 ~ {c0_bed:.2f} m/s (eq. 5 at this depth)")
print("   v0 (m/s)  dt (s)     dt/tau_c  t_end (s)  c_p (m/s)       front (m/s)  wall (s)")
for r in res:
    print(f"   {r['v0']:7.3g}  {r['dt']:.3e}  {100 * r['dt_over_tau_c']:.2f} %  {r['t_end']:.3e}  "
          f"{r['c_p']:6.2f} +- {r['c_p_sd']:.2f}  {r['front_speed']:8.2f}  {r['wall_s'] or 0:8.0f}")
p0 = res[0]["paper"]
print(f"F_m, the paper's rule (sensors.paper_wavefront.paper_bed): max over the run of the sensor's mean |F|, "
      f"columns {p0['x_over_R'][0]:.0f}..{p0['x_over_R'][1]:.0f} R, Z = {p0['depth_rows']}; DSW: the first-peak "
      f"detector over the middle half")
print("   v0 (m/s)   F_m (N)    C_1 implied  eq.12 band (N)          this bed's Z  DSW F_m (N)  all rows   peaks")
for r in res:
    lo, hi = (r["F_m3d"] / C1 * c for c in (C1 - C1_SD, C1 + C1_SD))
    print(f"   {r['v0']:7.3g}  {r['F_m']:.4e}  {r['F_m'] / r['F_m3d'] * C1:.2e}     [{lo:.3e}, {hi:.3e}]  "
          f"{r['paper_this_bed'].get('F_m_N', float('nan')):.4e}   {r['F_m_dsw']:.4e}  {r['F_m_all_rows']:.4e}  "
          f"{r['found']}/{r['sensors']}")
    print("            DSW per row: " + " ".join(f"{f:.3e}" for f in r["per_row"]))
for r in res:
    if r["v0"] > c0_bed:
        check(f"v0 = {r['v0']:g} > c0: c_p close to v0 (within 15 %)", abs(r["c_p"] - r["v0"]) <= 0.15 * r["v0"],
              f"(c_p {r['c_p']:.2f} +- {r['c_p_sd']:.2f} m/s over the rows, c0 {c0_bed:.2f} m/s)")
check("c_p rises with v0 (the paper's validity table)", all(p["c_p"] < q["c_p"] for p, q in zip(res, res[1:])),
      "(" + ", ".join(f"{r['c_p']:.2f}" for r in res) + " m/s)")
slow = res[0]
if slow["v0"] < c0_bed and shutil.which("liggghts"):
    lig = subprocess.run([sys.executable, os.path.join(HERE, "liggghts_impact.py"), SID, "liggghts_slow",
                          f"{slow['v0']!r}", "--bed", "bed/bed.h5", "--gravity", str(G), "--timestep",
                          f"{slow['dt']!r}", "--max-time", f"{slow['t_end']!r}", "--drop-dumps"],
                         capture_output=True, text=True)
    print("LIGGGHTS on the same bed at the slowest v0 (liggghts_impact.py --bed):\n" + lig.stdout[-4000:] +
          lig.stderr[-2000:])
    check(f"v0 = {slow['v0']:g} < c0: c_p, F_m and the BL end as LIGGGHTS 3.8.0 gives them on the same bed",
          lig.returncode == 0, f"(liggghts_impact.py -> {lig.returncode}; its checks above)")
elif slow["v0"] < c0_bed:
    print("note: liggghts not installed: the subsonic run is not compared with LIGGGHTS")
for r in res:
    check(f"v0 = {r['v0']:g}: the detector found the wavefront in most sensors of the region",
          r["found"] >= 0.8 * r["sensors"], f"({r['found']}/{r['sensors']})")
lv, lf = np.log([r["v0"] for r in res]), np.log([r["F_m"] for r in res])
print("diagnostics, F_m over other column ranges (R from the piston; same rows), mN, and the fitted exponent:")
for reg in res[0]["regions"]:
    f = [r["regions"][reg] for r in res]
    print(f"   {reg:>9s} R: " + " ".join(f"{x * 1e3:8.3f}" for x in f) +
          f"   exponent {np.polyfit(lv, np.log(f), 1)[0]:.2f}")
print("diagnostics, same region: max |F| over the run, filtered peak (mN), first-peak and max-|F| times (ms):")
for r in res:
    al = r["alt"]
    print(f"   {r['v0']:7.3g}  f_max {al['f_max'] * 1e3:8.3f}  filtered {al['filtered_peak_force'] * 1e3:8.3f}  "
          f"t_peak {al['peak_time'] * 1e3:.3f}  t_f_max {al['f_max_time'] * 1e3:.3f}")
(slope, icpt), cov = np.polyfit(lv, lf, 1, cov=True) if len(res) > 3 else (np.polyfit(lv, lf, 1), np.zeros((2, 2)))
slope_dsw = np.polyfit(lv, np.log([r["F_m_dsw"] for r in res]), 1)[0]
check("F_m ~ v0^(6/5): fitted exponent within 0.1 of 1.2 (eq. 11)", abs(slope - 1.2) <= 0.1,
      f"(exponent {slope:.3f} +- {np.sqrt(cov[0, 0]):.3f}; DSW first-peak force {slope_dsw:.3f})")
# The range of C_1 the paper's fits found (its goodness-of-fit table: 1.7e-3 .. 17.8e-3 over its 21 sweeps;
# eq. 12's (7.3 +- 3.2) 1e-3 is the mean and spread of its r^2 > 0.99 fits, which 8 of the 21 lie outside).
C1_TABLE = (1.7e-3, 17.8e-3)
for r in res:
    c1 = r["F_m"] / r["F_m3d"] * C1
    lo, hi = (r["F_m3d"] / C1 * c for c in (C1 - C1_SD, C1 + C1_SD))
    band = "inside" if lo <= r["F_m"] <= hi else "outside"
    check(f"v0 = {r['v0']:g}: F_m (the paper's rule) within the range of the paper's fitted C_1",
          C1_TABLE[0] <= c1 <= C1_TABLE[1],
          f"(C_1 {c1:.2e} in [{C1_TABLE[0]:.1e}, {C1_TABLE[1]:.1e}]; {band} eq. 12's mean +- sd band: F_m "
          f"{r['F_m']:.4e} N, band [{lo:.4e}, {hi:.4e}] N)")
check.finish()
