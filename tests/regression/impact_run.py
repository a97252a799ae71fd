#!/usr/bin/python3
"""The impact run (issue 11, part 1) on a bed prepared in the test (160 R x 8 R x 20 R, medium preset, g = 9.81):
  - the decks' start sequence: the piston strip (x < 2R) at v0, its raft grains the sliding driver, which leaves
    through the far end and is counted (movers_removed = the strip's movers);
  - the DSW speed: with v0 above the bed's sound speed c0 (paper eq. 5 at the floor depth, from `sid predict`),
    the front travels at about v0 (the paper: c_p ~ 10.8 m/s at v0 = 10 m/s): within 10 %;
  - a SIGTERM mid-run checkpoints (exit 75) and --resume ends bit for bit as the straight run;
  - 2, 3 and 4 ranks end bit for bit as 1 rank, sensor results, dilation and time series included;
  - the in-situ detectors against the authors' rule applied here to the sensors' time series (every sample of
    one column): the same peak times, delta_0, delta_m and max |F|;
  - the blast-loading profile, the wavefront angle, the dilation (Voronoi start vs end) and the theory's
    assessment are reported.
usage: impact_run.py SID WORKDIR"""
import filecmp
import json

import h5py
import numpy as np
import os
import shutil
import signal
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import Checks, ENV, sid_runner  # noqa: E402

SID, WORK = sys.argv[1], os.path.abspath(sys.argv[2])
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
os.chdir(WORK)
R, V0, G, HEIGHT_R = 1.25e-3, 12.0, 9.81, 20
check = Checks()




sid = sid_runner(SID)


open("bed.toml", "w").write(f'[domain]\ngravity = {G}\n[prepare]\npreset = "medium"\n'
                            f'size_in_radii = [160, 8, {HEIGHT_R}]\n[run]\nprogress_seconds = 60\n')
sid("prepare", "bed.toml", "-q")
bed = json.load(open("bed/summary.json"))
print(f"bed: {bed['grains']} grains, phi0 {bed['phi0']:.4f}")

# c0 at the floor of this bed: eq. 5 grows as depth^(1/6) (delta0 from eq. 4), sid predict gives it at 160 R.
pred = json.loads(sid("predict", "--set", f"gravity={G}", "--set", f"packing_fraction={bed['phi0']}",
                      "--format", "json").stdout)
c0 = pred["c0_floor"] * (HEIGHT_R / 160.0) ** (1.0 / 6.0)
check("v0 above the bed's sound speed (the DSW regime)", V0 > c0, f"(v0 {V0} m/s, c0 at the floor {c0:.2f} m/s)")


def impact_config(name, extra=""):
    open(name + ".toml", "w").write(
        f'[domain]\ngravity = {G}\n[interaction]\nrestitution = 0.55\n[run]\ninitial = "bed/bed.h5"\n'
        f'timestep = 1e-6\nprogress_seconds = 0.2\n{extra}[impact]\nv0 = {V0}\nmax_time = 0.025\n'
        f'[sensors]\nseries_x_R = [{SERIES_X_R}]\n')


SERIES_X_R = 100


impact_config("straight")
sid("run", "straight.toml", "-q")
s = json.load(open("straight/summary.json"))
imp = s["impact"]
print("end:", s["end_reason"])
check("ends at its time limit, reported", s["end_reason"].startswith("time limit"), s["end_reason"])
check("the driver is the strip's raft grains", imp["piston_strip_movers"] > 0 and
      imp["piston_strip_grains"] > imp["piston_strip_movers"],
      f"({imp['piston_strip_grains']} strip grains, {imp['piston_strip_movers']} sliding movers)")
check("the driver left through the far end and was counted", s["movers_removed"] == imp["piston_strip_movers"],
      f"(removed {s['movers_removed']})")
c, err = imp["front_speed_m_per_s"], imp["front_speed_stderr_m_per_s"]
check("DSW front speed within 10 % of v0", abs(c - V0) < 0.1 * V0 and err < 0.03 * c,
      f"(c_front {c:.3f} +- {err:.3f} m/s, v0 {V0})")

sens = s["sensors"]
cps = [r["c_p"]["speed_m_per_s"] for r in sens["per_row"] if r["c_p"]["points"] >= 3]
check("sensor grid: the authors' peak detector gives c_p within 10 % of v0 in every depth row",
      len(cps) == sens["rows"] and all(abs(c - V0) < 0.1 * V0 for c in cps),
      f"({sens['columns']} x {sens['rows']} sensors, every {sens['sample_every_steps']} steps; c_p per row "
      f"{', '.join(f'{c:.2f}' for c in cps)} m/s)")
cw = sens["c_w_over_rows"]["mean"]
check("... and the blast-loading zone's c_w faster than the DSW (the paper: c_w > c_p)", cw > max(cps),
      f"(c_w {cw:.2f} m/s)")

# The detectors against the authors' rule applied to the column's full time series (every sample kept).
h5 = h5py.File("straight/sensors.h5", "r")
fields = h5["series"].attrs["fields"]
fields = (fields.decode() if isinstance(fields, bytes) else str(fields)).split()
col = int(SERIES_X_R * R / sens["sensor_pitch_m"])
ts = h5[f"series/column_{col}"][:]  # [sample][row][field]
t_s, fx, fabs, ov = (ts[:, :, fields.index(k)] for k in ("t_s", "force_x_N", "force_abs_N", "overlap_m"))
same = True
for row in range(sens["rows"]):
    a = np.abs(fx[:, row])
    f0 = a[:3].mean()
    peaks = [k for k in range(1, len(a) - 1) if a[k] > a[k - 1] and a[k] > a[k + 1] and (a[k] - f0) / f0 > 100]
    want = t_s[peaks[0], row] if peaks else -1.0
    got = h5["sensors/peak_time"][col, row]
    same &= (want == got and h5["sensors/delta_0"][col, row] == ov[0, row] and
             h5["sensors/delta_m"][col, row] == ov[:, row].max() and h5["sensors/f_max"][col, row] == fabs[:, row].max())
check("in-situ detectors = the authors' rule on the time series (peak time, delta_0, delta_m, max |F|)", same,
      f"(column {col}, {ts.shape[0]} samples x {sens['rows']} rows)")
bl, ang, dil = sens["blast_loading"], sens["wavefront_angle"], s["dilation"]
check("blast-loading profile and end reported", len(bl["delta_m_over_delta_0"]) == sens["columns"] and
      (bl["end_x_over_R"] is not None or bl.get("none_reason")),
      f"(BL end {bl['end_x_over_R']} R, DSW delta_m/delta_0 {bl['dsw']['mean']:.1f} +- {bl['dsw']['sd']:.1f})")
check("wavefront angle from the arrival field", ang["theta_deg"] is not None, f"(theta {ang['theta_deg']:.2f} deg)")
phi_start = dil["start_packing"]["phi"]
check("dilation: the start's Voronoi phi in the region matches the bed's phi0 within 3 %",
      s["assessment"]["theory"]["phi0_from"].startswith("the start's Voronoi") and
      abs(s["assessment"]["theory"]["phi0_used"] - bed["phi0"]) < 0.03 * bed["phi0"],
      f"(phi0 {s['assessment']['theory']['phi0_used']:.4f} vs bed {bed['phi0']:.4f}; %drho "
      f"{', '.join(f'{p:.1f}' for p in dil['percent_change'])}, z_SD {dil['z_SD_over_R']})")
check("assessment: dt / tau_c passes, lost grains pass",
      all(c["status"] == "pass" for c in s["assessment"]["validity"] if c["check"] in ("dt / tau_c", "lost grains")))

# SIGTERM mid-run, then resume: the same end state.
impact_config("stopped")
proc = subprocess.Popen([SID, "run", "stopped.toml"], env=ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                        text=True)
for line in proc.stdout:  # progress lines carry the front once the impact has started
    if "front" in line:
        break
proc.send_signal(signal.SIGTERM)
out, err_text = proc.communicate(timeout=300)
check("SIGTERM in the impact stage -> checkpoint, exit 75", proc.returncode == 75, f"(exit {proc.returncode})")
if proc.returncode == 75:
    sid("run", "--resume", "stopped", "-q")
    r = json.load(open("stopped/summary.json"))
    check("... resumed: bit for bit the straight run",
          filecmp.cmp("straight/final.dump", "stopped/final.dump", shallow=False) and
          r["impact"]["front_time_s_x_m"] == imp["front_time_s_x_m"] and r["sensors"] == sens and
          r["dilation"] == dil and
          np.array_equal(h5py.File("stopped/sensors.h5", "r")[f"series/column_{col}"][:], ts))
    p = sid("run", "--resume", "stopped", "-q", check_rc=False)
    check("... resuming an ended impact run is refused", p.returncode == 2 and "already ended" in p.stderr,
          p.stderr.strip()[:120])

# 2, 3 and 4 ranks: the same answer bit for bit.
for n in (2, 3, 4):
    impact_config(f"np{n}")
    sid("run", f"np{n}.toml", "-q", ranks=n)
    same_state = filecmp.cmp("straight/final.dump", f"np{n}/final.dump", shallow=False)
    nn = json.load(open(f"np{n}/summary.json"))
    series_n = h5py.File(f"np{n}/sensors.h5", "r")[f"series/column_{col}"][:]
    check(f"{n} ranks: final state, front record, sensor results, dilation and series bit for bit",
          same_state and nn["impact"] == imp and nn["sensors"] == sens and nn["dilation"] == dil and
          np.array_equal(series_n, ts))
check.finish()
