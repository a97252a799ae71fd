#!/usr/bin/python3
"""Loft depth z_LD versus grain radius R for several Young's moduli, log-log, R_c marked.

The paper's figure "Loft depth vs maximum lofted particle size" (eq. 12 solved for z at each R; the curve
ends at the critical radius R_c where z_LD reaches 0). The numbers come from `sid predict --sweep radius=...
--format json`: either this script runs sid, or it reads sweep outputs saved earlier (--input).

  /usr/bin/python3 tools/plot/loft_depth_vs_radius.py --sid build/bin/sid --out loft_depth_vs_radius.png

Needs Debian's python3-matplotlib and python3-numpy (hence /usr/bin/python3).
"""
import argparse
import json
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def run_predict(sid, args):
    """One `sid predict ... --format json` call, parsed."""
    env = dict(os.environ)
    # sid is an MPI program; Open MPI refuses to start as root without these.
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    cmd = [sid, "predict", *args, "--format", "json"]
    done = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if done.returncode != 0:
        sys.exit(f"{' '.join(cmd[:4])} ... failed ({done.returncode}):\n{done.stderr}")
    return json.loads(done.stdout)


def radius_grid(r_min, r_c, n):
    """Log-spaced radii from r_min up to just below R_c, denser where the curve plunges to zero."""
    body = np.geomspace(r_min, 0.9 * r_c, max(n - 12, 2))
    tail = r_c * (1.0 - np.geomspace(0.1, 1e-4, 12))
    return np.concatenate([body, tail])


def curve_from_sweep(doc):
    """(R, z_LD, z_lo, z_hi, R_c, E) from one sweep JSON document; rows without lofting are dropped."""
    rows = doc["results"] if "results" in doc else [doc]
    r, z, lo, hi = [], [], [], []
    for row in rows:
        if row["z_LD"] is None:
            continue
        r.append(row["inputs"]["radius"])
        z.append(row["z_LD"])
        lo.append(row["z_LD_range"][0] if row["z_LD_range"][0] is not None else np.nan)
        hi.append(row["z_LD_range"][1] if row["z_LD_range"][1] is not None else np.nan)
    first = rows[0]
    return (np.array(r), np.array(z), np.array(lo), np.array(hi), first["R_c"], first["inputs"]["youngs_modulus"])


def label_modulus(e):
    for scale, unit in ((1e9, "GPa"), (1e6, "MPa"), (1e3, "kPa")):
        if e >= scale:
            return f"E = {e / scale:g} {unit}"
    return f"E = {e:g} Pa"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sid", default="build/bin/sid", help="path to the sid executable (default %(default)s)")
    ap.add_argument("--out", default="loft_depth_vs_radius.png", help="PNG to write (default %(default)s)")
    ap.add_argument("--moduli", default="5e6,5e7,5e8,5e9,5e10",
                    help="comma list of Young's moduli in Pa (default %(default)s, the paper's E rows)")
    ap.add_argument("--rmin", type=float, default=1e-6, help="smallest radius in m (default 1 um, as the paper)")
    ap.add_argument("--points", type=int, default=60, help="radii per curve (default %(default)s)")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                    help="extra `sid predict --set` for every curve (e.g. gravity=9.8)")
    ap.add_argument("--no-band", action="store_true", help="omit the C_1 +- sigma band")
    ap.add_argument("--input", nargs="+", metavar="JSON",
                    help="plot saved `sid predict --sweep radius=... --format json` outputs instead of running sid")
    args = ap.parse_args()

    curves = []
    if args.input:
        for path in args.input:
            with open(path) as f:
                curves.append(curve_from_sweep(json.load(f)))
    else:
        extra = [a for s in args.set for a in ("--set", s)]
        for e in (float(x) for x in args.moduli.split(",")):
            base = run_predict(args.sid, ["--set", f"youngs_modulus={e:.17g}", *extra])
            if base["R_c"] is None:
                why = [n for n in base["notes"] if n.startswith("R_c:")]
                print(f"{label_modulus(e)}: skipped, {why[0] if why else 'no critical radius'}", file=sys.stderr)
                continue
            radii = radius_grid(args.rmin, base["R_c"], args.points)
            sweep = ",".join(f"{r:.17g}" for r in radii)
            curves.append(curve_from_sweep(
                run_predict(args.sid, ["--set", f"youngs_modulus={e:.17g}", *extra, "--sweep", f"radius={sweep}"])))

    if not curves:
        sys.exit("nothing to plot: no curve has a loft depth")
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    colors = plt.cm.viridis(np.linspace(0.0, 0.9, max(len(curves), 1)))
    for (r, z, lo, hi, r_c, e), color in zip(curves, colors):
        ax.loglog(r, z, color=color, lw=1.8, label=f"{label_modulus(e)}, $R_c$ = {r_c * 1e3:.3g} mm")
        if not args.no_band:
            ax.fill_between(r, lo, hi, color=color, alpha=0.12, lw=0)
        ax.axvline(r_c, color=color, ls=":", lw=1.0)
        ax.plot([r_c], [0.0], marker="v", color=color, ms=8, clip_on=False,
                transform=ax.get_xaxis_transform())  # R_c marked on the R axis
    ax.set_xlabel("grain radius $R$ [m]")
    ax.set_ylabel("loft depth $z_{LD}$ [m]")
    ax.set_title("Loft depth vs radius (eq. 12; v$_0$ = 10 m/s, $\\phi$ = 0.62, $\\theta$ = 1$^\\circ$)", fontsize=10)
    ax.grid(True, which="both", alpha=0.25)
    ax.legend(fontsize=8, loc="lower left")
    note = "band: $C_1$ = (7.3 $\\pm$ 3.2)$\\times$10$^{-3}$; dotted lines / triangles: $R_c$ (z$_{LD}$ = 0)"
    if args.no_band:
        note = "dotted lines / triangles: $R_c$ (z$_{LD}$ = 0)"
    fig.text(0.01, 0.01, note, fontsize=7, alpha=0.7)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    fig.savefig(args.out, dpi=150)
    print(f"wrote {args.out} ({len(curves)} curves)")


if __name__ == "__main__":
    main()
