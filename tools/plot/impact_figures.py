#!/usr/bin/python3
"""Figures and the results table of an impact run (the main job), from its sensors.h5 and summary.json (the
measurements, and under `assessment` the paper's theory for this run's material, v0 and measured phi0):
  xt_diagram.png        peak-force time against position per depth row, with the c_w and c_p fits
  force_vs_depth.png    F_m (the authors' peak detector) and delta_m, delta_0 against depth (measurement region),
                        with F_m,3D (eq. 11, the C_1 band) and delta_0(z) (eq. 4) beside them
  blast_loading.png     delta_m / delta_0 against x / R (depth mean), the DSW band and the BL end
  dilation.png          Voronoi packing per depth at the start and the end, and %drho(z) with z_SD
usage: impact_figures.py RUN_DIR OUT_DIR"""
import json
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lcs_reference  # noqa: E402

run, out = sys.argv[1], sys.argv[2]
os.makedirs(out, exist_ok=True)
S = json.load(open(os.path.join(run, "summary.json")))
sens, dil, A = S.get("sensors"), S.get("dilation"), S.get("assessment") or {}
if not sens or not os.path.exists(os.path.join(run, "sensors.h5")):
    sys.exit(f"{run}: no sensor results (an impact run with [sensors] enabled writes them)")
T = A.get("theory", {})
f = h5py.File(os.path.join(run, "sensors.h5"), "r")
R = f.attrs.get("base_radius_m", None) or S["sensors"]["sensor_pitch_m"] / 4.0
xe, ze = f["grid/x_edges"][:], f["grid/z_edges"][:]
xc = 0.5 * (xe[:-1] + xe[1:])
x_R = (xc - xe[0]) / R
depth_R = (ze[0] - 0.5 * (ze[:-1] + ze[1:])) / R
peak_t = f["sensors/peak_time"][:]
v0 = f.attrs["piston_speed_m_per_s"]

# x-t diagram: every row's peak times, the fits over their ranges.
fig, ax = plt.subplots(figsize=(7, 4.5))
colors = plt.cm.viridis(np.linspace(0, 0.9, len(depth_R)))
for r, c in enumerate(colors):
    ok = peak_t[:, r] >= 0
    ax.plot(peak_t[ok, r] * 1e3, x_R[ok], ".", color=c, ms=4, label=f"depth {depth_R[r]:.0f} R")
for name, style in (("c_w", "--"), ("c_p", "-")):
    fits = [row[name] for row in sens["per_row"] if row[name]["points"] >= 3 and row[name]["speed_m_per_s"] > 0]
    if not fits:
        continue
    lo, hi = sens.get(f"{name.replace('_', '')}_range_R", (6, 46) if name == "c_w" else (78, 158))
    sel = (x_R >= lo) & (x_R <= hi)
    t = peak_t[sel, :]
    good = t >= 0
    if good.sum() < 3:
        continue
    m = sens[f"{name}_over_rows"]
    # The row-mean speed drawn through the centroid of the points it was fitted to.
    tm, xm = t[good].mean(), np.repeat(x_R[sel][:, None], t.shape[1], axis=1)[good].mean()
    tt = np.linspace(t[good].min(), t[good].max(), 2)
    ax.plot(tt * 1e3, xm + m["mean"] * (tt - tm) / R, "k" + style, lw=1.5,
            label=f"{name} = {m['mean']:.2f} +- {m['sd']:.2f} m/s (rows)")
ax.set_xlabel("peak-force time (ms)")
ax.set_ylabel("x / R from the piston wall")
ax.set_title(f"wavefront, v0 = {v0:g} m/s")
ax.legend(fontsize=7, ncol=2)
fig.tight_layout()
fig.savefig(os.path.join(out, "xt_diagram.png"), dpi=130)

# F_m, delta_m and delta_0 against depth over the measurement region, the theory beside them.
reg = sens["region"]
rows = reg["per_row"]
dep = np.array([r["depth_over_R"] for r in rows])
get = lambda key, part: np.array([r[key][part] for r in rows])
fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 4.2))
a1.errorbar(get("F_m_N", "mean"), dep, xerr=get("F_m_N", "sd"), fmt="o-", label="F_m (authors' detector)")
a1.plot(get("F_m_filtered_N", "mean"), dep, "s:", label="F_m (filtered detector)")
if "F_m3d_N" in T:
    lo, hi = T["F_m3d_range_N"]
    a1.axvspan(lo, hi, color="0.85", label="F_m,3D with C_1 = (7.3 +- 3.2) 1e-3")
    a1.axvline(T["F_m3d_N"], color="k", ls="--", label=f"F_m,3D (eq. 11) {T['F_m3d_N']:.3g} N")
pw0 = sens.get("paper_wavefront", {}).get("this_bed", {})
if "F_m_N" in pw0:
    a1.axvline(pw0["F_m_N"], color="C3", ls="-.", label=f"F_m, the paper's rule ({pw0['x_over_R'][0]:.0f}-"
               f"{pw0['x_over_R'][1]:.0f} R) {pw0['F_m_N']:.3g} N")
a1.invert_yaxis()
a1.set_xlabel("F_m (N)")
a1.set_ylabel("depth below the grain line (R)")
a1.legend(fontsize=7)
a2.errorbar(get("delta_m_m", "mean") / R, dep, xerr=get("delta_m_m", "sd") / R, fmt="o-", label="delta_m")
a2.plot(get("delta_0_m", "mean") / R, dep, "s-", label="delta_0 (t = 0)")
if T.get("delta_0_per_row"):
    a2.plot([r["delta_0_theory_m"] / R for r in T["delta_0_per_row"]], dep, "k:", label="delta_0(z), eq. 4")
if "delta_m_m" in T:
    a2.axvline(T["delta_m_m"] / R, color="k", ls="--", label=f"theory delta_m {T['delta_m_m'] / R:.2g} R")
a2.set_xscale("log")
a2.invert_yaxis()
a2.set_xlabel("overlap / R")
a2.legend(fontsize=7)
fig.tight_layout()
fig.savefig(os.path.join(out, "force_vs_depth.png"), dpi=130)

# Blast loading: delta_m / delta_0 along the channel, the DSW band and the end.
bl = sens["blast_loading"]
ratio = np.array(bl["delta_m_over_delta_0"], dtype=float)
ratio[ratio < 0] = np.nan
fig, ax = plt.subplots(figsize=(7, 3.8))
ax.plot(bl["x_over_R"], ratio, "o-", ms=3, label="delta_m / delta_0 (depth mean)")
d = bl["dsw"]
ax.axhspan(d["mean"] - 3 * d["sd"], d["mean"] + 3 * d["sd"], color="0.88", label="DSW mean +- 3 sd")
if bl["end_x_over_R"] is not None:
    ax.axvline(bl["end_x_over_R"], color="r", ls="--", label=f"BL end {bl['end_x_over_R']:.0f} R")
    title = f"blast loading ends at {bl['end_x_over_R']:.0f} R"
else:
    title = "no BL end: " + bl.get("none_reason", "")
ax.set_xlabel("x / R from the piston wall")
ax.set_ylabel("delta_m / delta_0")
ax.set_title(title, fontsize=9)
ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(os.path.join(out, "blast_loading.png"), dpi=130)

# Dilation: the Voronoi packing per depth, start vs end, and %drho(z).
if dil:
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 4.2))
    for key, lab in (("start_packing", "start (settled)"), ("end_packing", "end")):
        p = dil[key]
        ok = np.array(p["cells"]) > 0
        mid = (np.array(p["depth_top_m"]) + 0.5 * p["bin_m"]) / R
        a1.plot(np.array(p["phi"])[ok], mid[ok], "o-", label=lab)
    a1.invert_yaxis()
    a1.set_xlabel("Voronoi packing fraction")
    a1.set_ylabel("depth below the surface (R)")
    a1.legend(fontsize=7)
    a2.plot(dil["percent_change"], dil["depth_mid_over_R"], "o-")
    a2.axvline(-1, color="0.6", ls=":", label="1 % dilated")
    a2.axvline(0, color="k", lw=0.8)
    zr, pc = lcs_reference.curve_over_R(max(dil["depth_mid_over_R"] or [0]))
    a2.plot(pc, zr, "k-", lw=1.2, label="LCS expected (z / R at R = 250 um)")
    z = dil["z_SD_over_R"]
    if not isinstance(z, str) and z > 0:
        a2.axhline(z, color="r", ls="--", label=f"z_SD = {z:.0f} R")
    a2.invert_yaxis()
    a2.set_xlabel("%drho (negative = dilated)")
    a2.set_title(f"z_SD = {z if isinstance(z, str) else f'{z:.0f} R'}", fontsize=9)
    a2.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "dilation.png"), dpi=130)

# The table: measured against predicted.
num = lambda v: "-" if v is None else (f"{v:.4g}" if isinstance(v, (int, float)) else str(v))
table = [
    ("c_w (m/s), BL zone", sens["c_w_over_rows"]["mean"], "c_w > c_p (paper)"),
    ("c_p (m/s), DSW", sens["c_p_over_rows"]["mean"], f"~ v0 = {v0:g} when v0 > c0"),
    ("grain front speed (m/s)", S["impact"]["front_speed_m_per_s"], "-"),
    ("c0 (m/s), eq. 5 mean over the bed", None, num(T.get("c0_mean_m_per_s"))),
    ("F_m (N), DSW first peak, region", reg["F_m_N"]["mean"], f"{num(T.get('F_m3d_N'))} (eq. 11)"),
]
pw = sens.get("paper_wavefront", {}).get("this_bed", {})
if "F_m_N" in pw:  # the number the paper's fits used (docs/measurements.md: its analysis script's rule)
    c1 = T.get("C_1_from_paper_F_m", {}).get("this_bed")
    table += [(f"F_m (N), the paper's rule ({pw['x_over_R'][0]:.0f}-{pw['x_over_R'][1]:.0f} R)", pw["F_m_N"],
               f"{num(T.get('F_m3d_N'))} (eq. 11); implied C_1 = {num(c1)} (paper 7.3e-3 +- 3.2e-3)")]
table += [
    ("delta_m (m)", reg["delta_m_m"]["mean"], num(T.get("delta_m_m"))),
    ("delta_m / delta_0", reg["delta_m_over_delta_0"]["mean"], "-"),
    ("v_m (m/s)", reg["v_m_m_per_s"]["mean"], f"L_e = {num(T.get('L_e_m_per_s'))}"),
    ("BL end (x/R)", bl["end_x_over_R"], "100-300 R on the 1600 R channel (paper)"),
    ("wavefront angle (deg)", sens["wavefront_angle"].get("theta_deg"), "1 (assumed, eq. 12)"),
]
if dil:
    table += [("%drho, region mean", dil["mean_percent_change"], "negative = dilated"),
              ("z_SD (R)", dil["z_SD_over_R"], f"z_LD = {num(T.get('z_LD', {}).get('value_over_R'))} R (eq. 12)"),
              ("dz (% of R)", dil["height_change"]["dz_percent_of_R"]["mean"], "-")]
print(f"{'quantity':36s} {'measured':>12s}   prediction / paper")
for name, v, p in table:
    print(f"{name:36s} {num(v):>12s}   {p}")
for c in A.get("validity", []):
    print(f"validity: {c['check']:30s} {c['value']:.3g} (limit {c['limit']:g}) {c['status']}")
print("regime:", json.dumps(A.get("regime", {})))
print("end:", S["end_reason"])
