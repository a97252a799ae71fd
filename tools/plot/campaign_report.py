#!/usr/bin/python3
"""The paper's figures and one Markdown page for a campaign (`sid report DIR` runs this after `sid fit` and
`sid campaign collect`; docs/campaigns.md "report"). Reads DIR/campaign.json, DIR/results.json, OUT/fit.json
and each run's out/sensors.h5; writes into OUT:
  fm_vs_<key>.png     F_m against each swept key (log-log): the runs with their spread, the C_1 fit of eq. 11,
                      the free power law and a line of the slope eq. 11 expects
  fm_vs_depth.png     F_m per depth row over the measurement region (sensors.h5 peak_force), one line per run
  blast_loading.png   delta_m / delta_0 against x / R per run, with its BL end
  dilation.png        %drho(z) per run with the LCS reference curve (tools/plot/lcs_reference.py)
  dz_vs_params.png    the surface rise dz (% of R) against each swept key
  zsd_vs_zld.png      measured z_SD against eq. 12's z_LD (the prediction-vs-comparison table)
  report.md           the figures, the fit table and the collected results
A panel without data says why instead of failing; a figure that fails is replaced by one saying so.
usage: campaign_report.py DIR OUT"""
import json
import math
import os
import re
import sys
import traceback

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lcs_reference  # noqa: E402

DIR, OUT = sys.argv[1], sys.argv[2]
os.makedirs(OUT, exist_ok=True)
PLAN = json.load(open(os.path.join(DIR, "campaign.json")))
RESULTS = json.load(open(os.path.join(DIR, "results.json")))
FIT = json.load(open(os.path.join(OUT, "fit.json")))
RUNS = RESULTS["runs"]
SUMMARY = {r["id"]: (r.get("summary") or {}) for r in RUNS}
NOTES = []  # what the page says about missing data


def get(d, path, default=None):
    """d["a"]["b"]... for the dotted path, default where any level is missing."""
    for k in path.split("."):
        if not isinstance(d, dict) or k not in d:
            return default
        d = d[k]
    return d


def say(ax, text):
    ax.text(0.5, 0.5, text, ha="center", va="center", wrap=True, transform=ax.transAxes, fontsize=9)
    ax.set_xticks([])
    ax.set_yticks([])


def label(run):
    a = run.get("assignments") or {}
    return run["id"] + (" (" + ", ".join(f"{k.split('.')[-1]}={v}" for k, v in a.items()) + ")" if a else "")


def swept_keys():
    keys = []
    for r in RUNS:
        for k in (r.get("assignments") or {}):
            if k not in keys:
                keys.append(k)
    return keys


def number(text):
    try:
        v = float(text)
        return v if math.isfinite(v) else None
    except (TypeError, ValueError):
        return None


def slug(key):
    return re.sub(r"[^A-Za-z0-9]+", "_", key).strip("_")


def save(fig, name):
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, name), dpi=110)
    plt.close(fig)
    return name


def fm_vs_key(key):
    sweeps = [s for s in FIT["sweeps"] if s["key"] == key]
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    drawn = False
    for s in sweeps:
        pts = [p for p in s["points"] if p["x"] is not None]
        if not pts:
            continue
        x = np.array([p["x"] for p in pts])
        f = np.array([p["F_sim_N"] for p in pts])
        sd = np.array([p["F_sd_N"] for p in pts])
        o = np.argsort(x)
        line = ax.errorbar(x[o], f[o] * 1e3, yerr=sd[o] * 1e3, fmt="o", capsize=3, label=f"{s['label']}: F_m")
        c = line[0].get_color()
        fit = s["fit"]
        ax.plot(x[o], np.array([p["F_fit_N"] for p in pts])[o] * 1e3, "-", color=c,
                label=f"C_1 F_m,3D, C_1 = {fit['C1'] * 1e3:.3g}e-3")
        ex = fit.get("exponent")
        xx = np.geomspace(x.min(), x.max(), 50)
        if ex:
            ax.plot(xx, ex["prefactor"] * xx ** ex["exponent"] * 1e3, ":", color=c,
                    label=f"free fit x^{ex['exponent']:.2f}")
        if fit.get("expected_exponent") is not None:
            e = fit["expected_exponent"]
            g = math.exp(np.mean(np.log(f)) - e * np.mean(np.log(x)))  # through the points' centroid
            ax.plot(xx, g * xx ** e * 1e3, "--", color="0.5", lw=1, label=f"expected slope {e:.2f}")
        drawn = True
    if not drawn:
        why = "; ".join(filter(None, (s.get("error") or (s["fit"] or {}).get("exponent_note") for s in sweeps)))
        why = why or "no run with a measured F_m"
        say(ax, f"F_m against {key}: nothing to plot\n({why})")
    else:
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(key)
        ax.set_ylabel(f"F_m (mN): {FIT.get('force', 'F_m')}")
        ax.legend(fontsize=7)
    ax.set_title(f"F_m vs {key}")
    return save(fig, f"fm_vs_{slug(key)}.png")


def region_rows(run_id):
    """F_m per depth row over the region's columns from sensors.h5, or the reason there is none."""
    path = os.path.join(DIR, "runs", run_id, "out", "sensors.h5")
    cols = get(SUMMARY[run_id], "sensors.region.columns")
    if not os.path.exists(path):
        return None, "no sensors.h5"
    if not cols:
        return None, "no measurement region in its summary"
    with h5py.File(path, "r") as h:
        R = h.attrs["base_radius_m"]
        ze = h["grid/z_edges"][:]
        peak = h["sensors/peak_force"][cols[0]:cols[1], :]
    depth = (ze[0] - 0.5 * (ze[:-1] + ze[1:])) / R
    f = np.where(peak >= 0, peak, np.nan)
    seen = np.isfinite(f).any(axis=0)
    if not seen.any():
        return None, "no sensor saw a peak"
    mean = np.full(f.shape[1], np.nan)
    mean[seen] = np.nanmean(f[:, seen], axis=0)
    return (depth, mean), None


def fm_vs_depth():
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    missing = []
    for r in RUNS:
        rows, why = region_rows(r["id"])
        if rows is None:
            missing.append(f"{r['id']}: {why}")
            continue
        line, = ax.plot(rows[1] * 1e3, rows[0], "o-", ms=4, label=label(r))
        f3d = get(SUMMARY[r["id"]], "assessment.theory.F_m3d_N")
        if f3d:
            ax.axvline(f3d * 1e3, color=line.get_color(), ls=":", lw=1)
    if missing:
        NOTES.append("F_m vs depth: " + "; ".join(missing))
    if len(missing) == len(RUNS):
        say(ax, "F_m vs depth: no run has sensor peaks\n" + "\n".join(missing))
    else:
        ax.invert_yaxis()
        ax.set_xlabel("F_m (mN), mean over the region's sensors of the row (dotted: eq. 11, C_1 = 7.3e-3)")
        ax.set_ylabel("depth z / R")
        ax.legend(fontsize=7)
    ax.set_title("F_m vs depth")
    return save(fig, "fm_vs_depth.png")


def blast_loading():
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    missing = []
    for r in RUNS:
        bl = get(SUMMARY[r["id"]], "sensors.blast_loading")
        if not bl or not bl.get("x_over_R"):
            missing.append(f"{r['id']}: no blast-loading profile")
            continue
        line, = ax.plot(bl["x_over_R"], bl["delta_m_over_delta_0"], ".-", label=label(r))
        if bl.get("end_x_over_R") is not None:
            ax.axvline(bl["end_x_over_R"], color=line.get_color(), ls="--", lw=1)
        else:
            missing.append(f"{r['id']}: no BL end ({bl.get('none_reason', 'not found')})")
    if missing:
        NOTES.append("Blast loading: " + "; ".join(missing))
    if all("profile" in m for m in missing) and len(missing) == len(RUNS):
        say(ax, "no run has a blast-loading profile")
    else:
        ax.set_xlabel("x / R from the piston wall (dashed: BL end)")
        ax.set_ylabel("delta_m / delta_0 (depth mean)")
        ax.legend(fontsize=7)
    ax.set_title("Blast loading")
    return save(fig, "blast_loading.png")


def dilation():
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    missing, deepest = [], 0.0
    for r in RUNS:
        d = get(SUMMARY[r["id"]], "dilation")
        if not d or not d.get("percent_change"):
            missing.append(f"{r['id']}: no dilation profile")
            continue
        ax.plot(d["percent_change"], d["depth_mid_over_R"], "o-", ms=4, label=label(r))
        deepest = max([deepest] + d["depth_mid_over_R"])
    if missing:
        NOTES.append("Dilation: " + "; ".join(missing))
    if len(missing) == len(RUNS):
        say(ax, "no run has a dilation profile")
    else:
        ax.axvline(0, color="0.6", lw=0.8)
        ax.axvline(-1, color="0.6", lw=0.8, ls=":")
        ax.invert_yaxis()
        ax.set_xlabel("%drho (negative: dilated; dotted: -1 %, z_SD's threshold)")
        ax.set_ylabel("depth z / R")
        zr, pc = lcs_reference.curve_over_R(deepest)
        ax.plot(pc, zr, "k-", lw=1.5, label="LCS expected (H-parameter profiles, z / R at R = 250 um)")
        ax.legend(fontsize=7)
    ax.set_title("Bulk density change vs depth")
    return save(fig, "dilation.png")


def dz_vs_params():
    keys = swept_keys() or ["(no swept key)"]
    fig, axes = plt.subplots(1, len(keys), figsize=(4.5 * len(keys), 4), squeeze=False)
    for ax, key in zip(axes[0], keys):
        xs, ys, es, bad = [], [], [], []
        for r in RUNS:
            x = number((r.get("assignments") or {}).get(key))
            dz = get(SUMMARY[r["id"]], "dilation.height_change.dz_percent_of_R")
            if x is None or not dz or not dz.get("n"):
                bad.append(r["id"])
                continue
            xs.append(x), ys.append(dz["mean"]), es.append(dz["sd"])
        if not xs:
            say(ax, f"dz vs {key}: no run with a numeric value and a measured dz")
            continue
        ax.errorbar(xs, ys, yerr=es, fmt="o", capsize=3)
        if min(xs) > 0 and max(xs) / min(xs) > 10:
            ax.set_xscale("log")
        ax.set_xlabel(key + (f"  (not shown: {', '.join(bad)})" if bad else ""), fontsize=8)
        ax.set_ylabel("dz (% of R), region mean +- sd")
    fig.suptitle("Surface rise dz vs the swept parameters")
    return save(fig, "dz_vs_params.png")


def zsd_vs_zld():
    fig, ax = plt.subplots(figsize=(5.5, 5))
    pts, missing = [], []
    for r in RUNS:
        s = SUMMARY[r["id"]]
        zsd, zld = get(s, "dilation.z_SD_over_R"), get(s, "assessment.theory.z_LD.value_over_R")
        depth = get(s, "assessment.theory.bed_depth_m")
        R = get(s, "assessment.inputs.radius_m") or (get(s, "sensors.sensor_pitch_m") or 0) / 4  # pitch 4 R
        floor = zsd == "n/a" and depth and R  # dilation reaches the floor: z_SD is at least the bed's depth
        if floor:
            zsd = depth / R
        if not isinstance(zsd, (int, float)):
            missing.append(f"{r['id']}: z_SD {zsd if zsd is not None else 'missing'}"
                           + (f" ({get(s, 'dilation.z_SD_note')})" if get(s, "dilation.z_SD_note") else ""))
            continue
        if zld is None:
            missing.append(f"{r['id']}: no z_LD ({get(s, 'assessment.theory.z_LD.reason', 'not computed')})")
            continue
        pts.append((zld, zsd, r["id"] + (" (floor)" if floor else ""), "^" if floor else "o"))
    if missing:
        NOTES.append("z_SD vs z_LD: " + "; ".join(missing))
    if not pts:
        say(ax, "z_SD vs z_LD: no run has both\n" + "\n".join(missing[:8]))
    else:
        for zld, zsd, rid, marker in pts:
            ax.plot(zld, zsd, marker)
            ax.annotate(rid, (zld, zsd), fontsize=7)
        hi = max(max(p[0] for p in pts), max(p[1] for p in pts)) * 1.1 or 1
        ax.plot([0, hi], [0, hi], "k--", lw=0.8, label="z_SD = z_LD")
        ax.set_xlabel("z_LD / R (eq. 12)")
        ax.set_ylabel("z_SD / R (measured; triangle: dilated to the floor, the bed's depth)")
        ax.legend(fontsize=7)
    ax.set_title("Measured vs predicted lofting depth")
    return save(fig, "zsd_vs_zld.png")


def failed_figure(name, err):
    fig, ax = plt.subplots(figsize=(6, 3))
    say(ax, f"{name}: this figure failed:\n{err}")
    NOTES.append(f"{name} failed: {err}")
    return save(fig, name)


def cell(v, f="%.4g"):
    if v is None:
        return ""
    if isinstance(v, float):
        return f % v
    return str(v)


def fit_table_md():
    rows = ["| E (MPa) | rho (g/cc) | R (mm) | v0 (m/s) | phi0 | C_1 x1e3 [95 % CI] | r^2 (%) | R^2 (%) | n "
            "| exponent [95 % CI] | expected | sweep | left out |",
            "|" + "---|" * 13]
    for s in FIT["sweeps"]:
        f = s["fit"] or {}
        ex = f.get("exponent") or {}
        ci = f.get("C1_ci")
        c1 = f"{f['C1'] * 1e3:.3g}" + (f" [{ci[0] * 1e3:.3g}, {ci[1] * 1e3:.3g}]" if ci else "") if f else "-"
        e = (f"{ex['exponent']:.3f}" + (f" [{ex['ci'][0]:.2f}, {ex['ci'][1]:.2f}]" if ex.get("ci") else "")
             if ex else "-")
        p = s["phi0"]
        phi = " ".join(x for x in (p.get("preset") or "", f"{p['measured'][0]:.3f}" if p.get("measured") else "") if x)
        left = "; ".join(f"{lo['run']}: {lo['reason']}" for lo in s["left_out"]) + (s.get("error") or "")
        pct = (lambda v: f"{v * 100:.1f}" if v is not None else "n/a")
        rows.append(f"| {cell(s['E_MPa'], '%g')} | {cell(s['rho_g_per_cc'], '%g')} | {cell(s['R_mm'], '%g')} | "
                    f"{cell(s['v0_m_per_s'], '%g')} | {phi} | {c1} | {pct(f.get('r2_correlation')) if f else '-'} | "
                    f"{pct(f.get('r2_determination')) if f else '-'} | {s['n']} | {e} | "
                    f"{cell(f.get('expected_exponent'), '%.3f') if f else '-'} | {s['label']} | {left} |")
    if not FIT["sweeps"]:
        rows.append("| no sweep: no two runs differ in one swept key |" + " |" * 12)
    return "\n".join(rows)


COLLECT_COLUMNS = [("F_m, paper's rule (mN)", "sensors.paper_wavefront.paper_bed.F_m_N", 1e3),
                   ("F_m, DSW region (mN)", "sensors.region.F_m_N.mean", 1e3), ("c_p (m/s)", "sensors.c_p_over_rows.mean", 1),
                   ("front (m/s)", "impact.front_speed_m_per_s", 1), ("%drho mean", "dilation.mean_percent_change", 1),
                   ("dz (% R)", "dilation.height_change.dz_percent_of_R.mean", 1),
                   ("z_SD / R", "dilation.z_SD_over_R", 1), ("z_LD / R", "assessment.theory.z_LD.value_over_R", 1),
                   ("F_m,3D (mN)", "assessment.theory.F_m3d_N", 1e3), ("end", "end_reason", None)]


def collect_table_md():
    keys = swept_keys()
    head = ["run", "bed", "state"] + keys + [c[0] for c in COLLECT_COLUMNS]
    rows = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in RUNS:
        s, a = SUMMARY[r["id"]], r.get("assignments") or {}
        vals = [r["id"], r.get("bed", ""), r.get("state", "")] + [a.get(k, "") for k in keys]
        for _, path, scale in COLLECT_COLUMNS:
            v = get(s, path)
            vals.append(cell(v * scale) if isinstance(v, (int, float)) and scale else cell(v).replace("|", "/"))
        rows.append("| " + " | ".join(str(v) for v in vals) + " |")
    return "\n".join(rows)


FIGURES = [(f"F_m vs {k}", (lambda k=k: fm_vs_key(k)), f"fm_vs_{slug(k)}.png")
           for k in dict.fromkeys(s["key"] for s in FIT["sweeps"])]
FIGURES += [("F_m vs depth", fm_vs_depth, "fm_vs_depth.png"),
            ("Blast loading: delta_m / delta_0 vs x / R", blast_loading, "blast_loading.png"),
            ("Bulk density change %drho(z)", dilation, "dilation.png"),
            ("Surface rise dz vs the swept parameters", dz_vs_params, "dz_vs_params.png"),
            ("z_SD vs z_LD", zsd_vs_zld, "zsd_vs_zld.png")]

made = []
for title, draw, name in FIGURES:
    try:
        made.append((title, draw()))
    except Exception as e:  # a broken figure must not cost the page: say what failed
        traceback.print_exc()
        made.append((title, failed_figure(name, f"{type(e).__name__}: {e}")))

states = {}
for r in RUNS:
    states[r.get("state", "?")] = states.get(r.get("state", "?"), 0) + 1
page = [f"# Campaign {PLAN.get('name', '')}", "",
        f"{len(RUNS)} runs ({', '.join(f'{n} {s}' for s, n in sorted(states.items()))}), "
        f"{len(PLAN.get('beds', []))} beds, directory `{os.path.abspath(DIR)}`.", "",
        "## Goodness of fit (eq. 11)", "",
        f"F_sim = `{FIT['force']}` per run; C_1 = argmin sum (F_sim - C_1 F_m,3D)^2. {FIT['r2_definition']}. "
        "Intervals: 95 %, t distribution (C_1: n - 1, exponent: n - 2 degrees of freedom); expected: the log-log "
        "slope of eq. 11 over the same runs (6/5 for v0, 2/5 for E, 3/5 for rho, 2 for R). "
        "Also as [fit.csv](fit.csv), [fit.json](fit.json), [fit.txt](fit.txt).", "",
        fit_table_md(), ""]
if FIT.get("not_in_a_sweep"):
    page += [f"Runs in no sweep: {', '.join(FIT['not_in_a_sweep'])}.", ""]
page += ["## Figures", ""]
for title, name in made:
    page += [f"### {title}", "", f"![{title}]({name})", ""]
page += ["## Notes on missing data", ""] + ([f"- {n}" for n in NOTES] or ["- none"]) + [""]
csv_link = os.path.relpath(os.path.join(DIR, "results.csv"), OUT)
page += ["## Collected results", "", f"The whole table: [results.csv]({csv_link}) (`sid campaign collect`).", "",
         collect_table_md(), ""]
open(os.path.join(OUT, "report.md"), "w").write("\n".join(page))
print(f"campaign_report: {len(made)} figures and report.md in {OUT}")
