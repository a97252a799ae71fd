#!/usr/bin/python3
"""The same prepared bed run by sid and by LIGGGHTS 3.8.0 through the impact experiment, each measured by sid's
sensor grid: sid in situ, LIGGGHTS offline by `sid measure` on the decks' dump pair its deck writes.
  - a bed prepared in the test (160 R x 8 R x 20 R, medium preset, g = 9.81), exported once to a data file
    (no contact histories), so both codes start from the same state: sid reads the data file as [run] initial
    with the prepared raft frozen by id ([[set]]), LIGGGHTS reads the same file through in.impact, which
    `sid export-liggghts` writes from that very config (same material, walls, g, dt, skin, frozen group, raft,
    strip, v0, density ratio, dump pair every sensor sample, end step);
  - the decks' dump pair: the start frame, then one at every step sid's sensors sample, the driver gone through
    the far end, as sid removes it;
  - density ratio 2 and spins zeroed through the deck: the same state as sid after two samples;
  - `sid measure` on LIGGGHTS' dumps against sid's in-situ sensors: c_p per depth row and over the rows,
    F_m (the summary's mean peak force over the measurement region, the middle half; from sensors.h5 over
    the c_p columns where a summary lacks it) and the blast-loading end (both find the same, or neither),
    within 10 %.
On another bed: --bed BED.h5 (a `sid prepare` bed, for instance the deep bed of impact.fm_v0_sweep) with
--gravity, --timestep and --max-time; --drop-dumps removes LIGGGHTS' dumps once measured (GB on deep beds).
Rows where neither code's detector gave a c_p fit (too few peaks, deep rows of a slow wave) agree; one fit
alone does not.
usage: liggghts_impact.py SID WORKDIR [V0] [--bed BED.h5] [--gravity G] [--timestep DT] [--max-time T]
                          [--drop-dumps]"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import Checks, ENV, read_dump  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("sid")
ap.add_argument("work")
ap.add_argument("v0", nargs="?", type=float, default=12.0)
ap.add_argument("--bed", help="a prepared bed (bed.h5) instead of the 160 R x 8 R x 20 R one prepared here")
ap.add_argument("--gravity", type=float, default=9.81, help="m/s^2 (the bed's material: base grains, e 0.55)")
ap.add_argument("--timestep", type=float, default=1e-6)
ap.add_argument("--max-time", type=float, default=0.025, help="s, the impact run's end")
ap.add_argument("--drop-dumps", action="store_true", help="remove LIGGGHTS' dumps once measured")
opt = ap.parse_args()
SID, WORK, V0 = os.path.abspath(opt.sid), os.path.abspath(opt.work), opt.v0
R, G, LENGTH_R, WIDTH_R, HEIGHT_R, MAX_TIME = 1.25e-3, opt.gravity, 160, 8, 20, opt.max_time
BED = os.path.abspath(opt.bed) if opt.bed else "bed/bed.h5"
TOL = 0.10
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
os.chdir(WORK)
check = Checks()




def run(cmd, cwd=None, log=None):
    t = time.time()
    p = subprocess.run(cmd, env=ENV, capture_output=True, text=True, cwd=cwd)
    if log:
        open(log, "w").write(p.stdout + p.stderr)
    if p.returncode != 0:
        sys.exit(f"FAIL: {' '.join(cmd)} -> {p.returncode}\n{p.stdout[-3000:]}\n{p.stderr[-3000:]}")
    return p, time.time() - t


# 1. The prepared bed, exported once: its state as a data file (the deck's frozen group names the raft).
t_prepare = 0.0
if not opt.bed:
    open("bed.toml", "w").write(f'[domain]\ngravity = {G}\n[prepare]\npreset = "medium"\n'
                                f'size_in_radii = [{LENGTH_R}, {WIDTH_R}, {HEIGHT_R}]\n[run]\nprogress_seconds = 60\n')
    _, t_prepare = run([SID, "prepare", "bed.toml", "-q"])
IMPACT = f"[impact]\nv0 = {V0}\nmax_time = {MAX_TIME!r}\n"
HEAD = (f"[domain]\ngravity = {G}\n[interaction]\nrestitution = 0.55\n[run]\ntimestep = {opt.timestep!r}\n"
        "progress_seconds = 60\n")
open("export.toml", "w").write(HEAD + f'initial = "{BED}"\n' + IMPACT)
run([SID, "export-liggghts", "export.toml", "-o", "state"])
deck = open("state/in.sid").read()
frozen = [int(x) for x in re.search(r"^group frozen id (.*)$", deck, re.M).group(1).split()]
print(f"bed: prepared in {t_prepare:.1f} s; {len(frozen)} grains of the floor raft frozen")

# 2. The impact run both codes make: the data file (no histories) with the prepared raft frozen by id.
open("impact.toml", "w").write(HEAD + 'initial = "state/bed.data"\n' + IMPACT +
                               f"[[set]]\nids = {frozen}\nfrozen = true\n")
run([SID, "export-liggghts", "impact.toml", "-o", "lig"])
check("the exported state reads back as itself (data file round trip)",
      open("state/bed.data").read() == open("lig/bed.data").read())
in_impact = open("lig/in.impact").read()
every = int(re.search(r"^dump dmp all custom (\d+) ", in_impact, re.M).group(1))
end_step = int(re.search(r"^variable end_step index (\d+)$", in_impact, re.M).group(1))

# 3. Both runs at once, one core each.
t0 = time.time()
sid_proc = subprocess.Popen([SID, "run", "impact.toml", "-o", "sid", "-q"], env=ENV, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)
lig_proc = subprocess.Popen(["liggghts", "-in", "in.impact", "-log", "log.liggghts", "-screen", "none"],
                            cwd="lig", env=ENV)
sid_out = sid_proc.communicate()[0]
t_sid = time.time() - t0
lig_rc = lig_proc.wait()
t_lig = time.time() - t0
if sid_proc.returncode != 0 or lig_rc != 0:
    sys.exit(f"FAIL: sid run -> {sid_proc.returncode}, liggghts -> {lig_rc}\n{sid_out[-3000:]}")
s = json.load(open("sid/summary.json"))
print(f"runs: sid {t_sid:.0f} s, LIGGGHTS {t_lig:.0f} s (wall, side by side on one core each); "
      f"{end_step} steps, dump pair every {every} steps")
check("sid ended at its time limit, the step the deck runs to",
      s["end_reason"].startswith("time limit") and s["steps"] == end_step,
      f"(sid: {s['end_reason']}, step {s['steps']}; deck: end_step {end_step})")
sens = s["sensors"]
check("the deck dumps at sid's sensor sampling interval", sens["sample_every_steps"] == every,
      f"({every} steps)")


# 4. The dump pair LIGGGHTS wrote.
def frame_steps(folder, prefix):
    return sorted(int(f[len(prefix):-5]) for f in os.listdir(folder) if f.startswith(prefix))


steps = frame_steps("lig/post", "dump")
check("the start frame (the time origin), then a frame at every step sid's sensors sample",
      steps == [1] + list(range(every, end_step + 1, every)) and
      frame_steps("lig/post_computes", "dump_computes") == steps,
      f"({len(steps)} frames, steps {steps[0]}..{steps[-1]})")


def read_frame(path):
    lines = open(path).read().splitlines()
    head = lines[8].split()[2:]
    return head, np.loadtxt(lines[9:], ndmin=2)


head, last = read_frame(f"lig/post/dump{steps[-1]}.post")
_, first = read_frame(f"lig/post/dump{steps[1]}.post")
AUTHORS_COLUMNS = ("id type x y z vx vy vz radius fx fy fz mass c_stressed[1] c_stressed[2] c_stressed[3] "
                   "c_stressed[4] c_stressed[5] c_stressed[6]").split()
check("the frames carry the authors' columns", head == AUTHORS_COLUMNS, " ".join(head))
n_driver = s["impact"]["piston_strip_movers"]
lost_lig = first.shape[0] - last.shape[0]
# The driver leaves through the far end when it reaches it (this test's own bed: 20 cm at 12 m/s in 25 ms).
check("LIGGGHTS lost as many movers through the far end as sid removed" + ("" if opt.bed else ": the driver"),
      lost_lig == s["movers_removed"] and (opt.bed or lost_lig == n_driver),
      f"({first.shape[0]} -> {last.shape[0]} atoms; sid removed {s['movers_removed']} of {n_driver} movers)")

# 5. The other [impact] keys through the deck, briefly: density ratio 2 and spins zeroed, 2 samples; LIGGGHTS'
#    second frame against sid's state at that step, to the dump's 6 digits (x < 0.2 m, |v| <= v0).
open("ratio.toml", "w").write(open("impact.toml").read().replace(
    "[impact]\n", "[impact]\ndensity_ratio = 2\nkeep_spins = false\n"))
run([SID, "export-liggghts", "ratio.toml", "-o", "ratio_lig"])
run(["liggghts", "-in", "in.impact", "-var", "end_step", str(2 * every), "-log", "log.liggghts", "-screen", "none"],
    cwd="ratio_lig")
run([SID, "run", "ratio.toml", "-o", "ratio_sid", "--steps", str(2 * every), "-q"])
_, lig2 = read_frame(f"ratio_lig/post/dump{2 * every}.post")
sid2 = read_dump("ratio_sid/final.dump")
lig2 = lig2[np.argsort(lig2[:, 0])]
_, start = read_frame("ratio_lig/post/dump1.post")
strip = start[:, 2] < 2 * R
rho = start[:, 12] / (4.0 / 3.0 * np.pi * start[:, 8] ** 3)
dx, dv = np.abs(sid2[:, 2:5] - lig2[:, 2:5]).max(), np.abs(sid2[:, 5:8] - lig2[:, 5:8]).max()
check("density ratio 2, spins zeroed: the strip at 2 rho and v0, then the same state in both codes",
      np.allclose(rho[strip], 5000) and np.allclose(rho[~strip], 2500) and np.all(start[strip, 5] == V0) and
      sid2.shape[0] == lig2.shape[0] and dx < 1e-6 and dv < 1e-4,
      f"({strip.sum()} strip grains; after {2 * every} steps |dx| {dx:.1e} m, |dv| {dv:.1e} m/s)")

# 6. sid measure on LIGGGHTS' dumps, against sid's own sensors.
_, t_measure = run([SID, "measure", "impact.toml", "--dumps", "lig", "-o", "measured", "-q"])
m = json.load(open("measured/summary.json"))["sensors"]
print(f"sid measure: {t_measure:.0f} s on {len(steps)} frames")
if opt.drop_dumps:  # GB on a deep bed; the measurement is in measured/
    shutil.rmtree("lig/post")
    shutil.rmtree("lig/post_computes")


def rel(a, b):
    return abs(a - b) / abs(b)


def fits_agree(q, r):
    """c_p fits of one row agree: within TOL, or neither code's detector had peaks enough for one."""
    fq, fr = q["c_p"]["points"] >= 2, r["c_p"]["points"] >= 2
    return (not fq and not fr) or (fq and fr and rel(q["c_p"]["speed_m_per_s"], r["c_p"]["speed_m_per_s"]) < TOL)


rows = [(r, q) for r, q in zip(sens["per_row"], m["per_row"])]
cp_sid = [r["c_p"]["speed_m_per_s"] for r, _ in rows]
cp_lig = [q["c_p"]["speed_m_per_s"] for _, q in rows]
check("the same sensor grid", (m["columns"], m["rows"]) == (sens["columns"], sens["rows"]),
      f"({sens['columns']} x {sens['rows']})")
check("c_p per depth row within 10 %", all(fits_agree(q, r) for r, q in rows),
      "(sid / LIGGGHTS m/s: " + ", ".join(f"{b:.2f}/{a:.2f}" for a, b in zip(cp_lig, cp_sid)) + ")")
a, b = m["c_p_over_rows"]["mean"], sens["c_p_over_rows"]["mean"]
check("c_p over the rows within 10 %", rel(a, b) < TOL, f"(sid {b:.3f} m/s, LIGGGHTS {a:.3f} m/s)")


def peak_force_mean(path, cp_range_R):
    """F_m from sensors.h5: the mean of the authors' peak force over the sensors of the c_p columns."""
    with h5py.File(path) as f:
        x = f["/grid/x_edges"][:]
        pf = f["/sensors/peak_force"][:]
    centre_R = (0.5 * (x[:-1] + x[1:]) - x[0]) / R
    sel = pf[(centre_R >= cp_range_R[0]) & (centre_R <= cp_range_R[1])]
    return float(np.mean(sel[sel > 0])), [float(np.mean(c[c > 0])) for c in sel.T]


if "region" in sens and "region" in m:  # the summary's F_m: over the measurement region (middle half)
    where = "the measurement region, x %.0f..%.0f R" % tuple(sens["region"]["x_over_R"])
    fm_sid, fm_lig = sens["region"]["F_m_N"]["mean"], m["region"]["F_m_N"]["mean"]
    fm_rows = [(a["F_m_N"]["mean"], b["F_m_N"]["mean"]) for a, b in
               zip(sens["region"]["per_row"], m["region"]["per_row"])]
else:  # before the summary had it: sensors.h5 over the c_p columns
    cp_range = sens.get("cp_range_R", [78, 158])
    where = "the c_p columns, %.0f..%.0f R" % tuple(cp_range)
    fm_sid, rs = peak_force_mean("sid/sensors.h5", cp_range)
    fm_lig, rl = peak_force_mean("measured/sensors.h5", cp_range)
    fm_rows = list(zip(rs, rl))
check(f"F_m (mean peak force over {where}) within 10 %", rel(fm_lig, fm_sid) < TOL,
      f"(sid {fm_sid:.4g} N, LIGGGHTS {fm_lig:.4g} N; per row sid/LIGGGHTS: " +
      ", ".join(f"{p:.3g}/{q:.3g}" for p, q in fm_rows) + ")")
if "paper_wavefront" in sens and "paper_wavefront" in m:  # the paper's F_m rule (its fits' number)
    ps, pl = sens["paper_wavefront"]["paper_bed"], m["paper_wavefront"]["paper_bed"]
    check("the paper's F_m rule (max mean |F|, columns of a 160 R bed) within 10 %",
          "F_m_N" in ps and "F_m_N" in pl and rel(pl["F_m_N"], ps["F_m_N"]) < TOL,
          f"(sid {ps.get('F_m_N', float('nan')):.4g} N, LIGGGHTS {pl.get('F_m_N', float('nan')):.4g} N over "
          f"{ps.get('x_over_R')} R)")
if "blast_loading" in sens and "blast_loading" in m:  # both summaries report the blast-loading zone
    bl_sid, bl_lig = sens["blast_loading"]["end_x_over_R"], m["blast_loading"]["end_x_over_R"]
    if bl_sid is not None and bl_lig is not None:
        check("the blast-loading end within 10 %", rel(bl_lig, bl_sid) < TOL,
              f"(sid {bl_sid:.1f} R, LIGGGHTS {bl_lig:.1f} R from x_lo)")
    else:
        check("the blast-loading end: both find one, or neither", bl_sid is None and bl_lig is None,
              f"(sid {bl_sid}: {sens['blast_loading'].get('none_reason', '')}; LIGGGHTS {bl_lig}: "
              f"{m['blast_loading'].get('none_reason', '')})")
check.finish()
