#!/usr/bin/python3
"""Figures and the results table of an impact run (the main job), from its sensors.h5 and summary.json, with
the paper's closed-form predictions (`sid predict` JSON) beside the measurements:
  xt_diagram.png        peak-force time against position per depth row, with the c_w and c_p fits
  force_vs_depth.png    F_m (the authors' peak detector) and delta_m against depth (middle half of the channel)
  blast_loading.png     delta_m / delta_0 against x / R, averaged over depth
usage: impact_figures.py RUN_DIR PREDICT_JSON OUT_DIR"""
import json
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

run, pred_path, out = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(out, exist_ok=True)
S = json.load(open(os.path.join(run, "summary.json")))
P = json.load(open(pred_path))
R = P["inputs"]["radius"]
sens = S["sensors"]
f = h5py.File(os.path.join(run, "sensors.h5"), "r")
xe, ze = f["grid/x_edges"][:], f["grid/z_edges"][:]
xc = 0.5 * (xe[:-1] + xe[1:])
x_R = (xc - xe[0]) / R
depth_R = (ze[0] - 0.5 * (ze[:-1] + ze[1:])) / R
peak_t = f["sensors/peak_time"][:]
F_m, d_m, d_0, v_m = (f[f"sensors/{k}"][:] for k in ("peak_force", "delta_m", "delta_0", "v_m"))

# x-t diagram: every row's peak times, the fits over their ranges.
fig, ax = plt.subplots(figsize=(7, 4.5))
colors = plt.cm.viridis(np.linspace(0, 0.9, len(depth_R)))
for r, c in enumerate(colors):
    ok = peak_t[:, r] >= 0
    ax.plot(peak_t[ok, r] * 1e3, x_R[ok], ".", color=c, ms=4, label=f"depth {depth_R[r]:.0f} R")
for name, lo_hi, style in (("c_w", (6, 46), "--"), ("c_p", (78, 158), "-")):
    sel = (x_R >= lo_hi[0]) & (x_R <= lo_hi[1])
    t = peak_t[sel, :].ravel()
    x = np.repeat(x_R[sel], peak_t.shape[1])
    good = t >= 0
    if good.sum() > 2:
        k, b = np.polyfit(t[good], x[good], 1)
        res = x - (k * t + b)  # sid's procedure: one refit without residuals beyond 2 sigma
        good &= np.abs(res) <= 2 * np.std(res[good], ddof=2)
        k, b = np.polyfit(t[good], x[good], 1)
        tt = np.linspace(t[good].min(), t[good].max(), 2)
        m = sens[f"{name}_over_rows"]
        ax.plot(tt * 1e3, k * tt + b, "k" + style, lw=1.5,
                label=f"{name} = {m['mean']:.2f} +- {m['sd']:.2f} m/s (rows)")
ax.set_xlabel("peak-force time (ms)")
ax.set_ylabel("x / R from the piston wall")
ax.set_title(f"wavefront, v0 = {P['inputs']['piston_velocity']:g} m/s")
ax.legend(fontsize=7, ncol=2)
fig.tight_layout()
fig.savefig(os.path.join(out, "xt_diagram.png"), dpi=130)

# F_m and delta_m against depth over the middle half.
mid = (x_R >= 0.25 * x_R.max()) & (x_R <= 0.75 * x_R.max())
def mean_sd(a):
    a = np.where(a > 0, a, np.nan)[mid, :]
    return np.nanmean(a, axis=0), np.nanstd(a, axis=0)
fm, fs = mean_sd(F_m)
dm, ds = mean_sd(d_m)
fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 4.2))
a1.errorbar(fm, depth_R, xerr=fs, fmt="o-", label="measured F_m (authors' detector)")
a1.axvline(P["F_m3d"], color="k", ls="--", label=f"theory F_m,3D (eq. 11) {P['F_m3d']:.3g} N")
a1.invert_yaxis()
a1.set_xlabel("F_m (N)")
a1.set_ylabel("depth below the grain line (R)")
a1.legend(fontsize=7)
a2.errorbar(dm / R, depth_R, xerr=ds / R, fmt="o-", label="measured delta_m")
d0m = np.nanmean(np.where(d_0 > 0, d_0, np.nan)[mid, :], axis=0)
a2.plot(d0m / R, depth_R, "s-", label="measured delta_0")
a2.axvline(P["delta_m"] / R, color="k", ls="--", label=f"theory delta_m {P['delta_m'] / R:.2g} R")
a2.invert_yaxis()
a2.set_xlabel("overlap / R")
a2.legend(fontsize=7)
fig.tight_layout()
fig.savefig(os.path.join(out, "force_vs_depth.png"), dpi=130)

# Blast loading: delta_m / delta_0 along the channel.
ratio = np.where((d_0 > 0) & (d_m > 0), d_m / np.where(d_0 > 0, d_0, 1), np.nan)
fig, ax = plt.subplots(figsize=(7, 3.8))
ax.plot(x_R, np.nanmean(ratio, axis=1), "o-", ms=3)
ax.set_xlabel("x / R from the piston wall")
ax.set_ylabel("delta_m / delta_0 (depth mean)")
ax.set_title("blast-loading profile (the BL end is not computed yet)")
fig.tight_layout()
fig.savefig(os.path.join(out, "blast_loading.png"), dpi=130)

vm = np.nanmean(np.where(v_m > 0, v_m, np.nan)[mid, :])
rows = [("c_w (m/s), BL zone", sens["c_w_over_rows"]["mean"], "-"),
        ("c_p (m/s), DSW", sens["c_p_over_rows"]["mean"], f"~ v0 = {P['inputs']['piston_velocity']:g} when v0 > c0"),
        ("grain front speed (m/s)", S["impact"]["front_speed_m_per_s"], "-"),
        ("c0 (m/s), eq. 5 mean over 160 R", P["c0_mean"], "(theory)"),
        ("F_m (N), middle half", float(np.nanmean(fm)), f"{P['F_m3d']:.4g} (eq. 11)"),
        ("delta_m (m), middle half", float(np.nanmean(dm)), f"{P['delta_m']:.4g}"),
        ("v_m (m/s), middle half", float(vm), f"L_e = {P['L_e']:.3g}")]
print(f"{'quantity':36s} {'measured':>12s}   prediction")
for name, v, p in rows:
    print(f"{name:36s} {v:12.4g}   {p}")
print("end:", S["end_reason"])
