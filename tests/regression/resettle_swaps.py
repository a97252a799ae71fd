#!/usr/bin/python3
"""Resettled beds against fresh pours (issue 15): a medium 72 R x 12 R x 48 R bed of the base grain is swapped to
E = 50 MPa and, separately, to rho = 25 g/cc and resettled in its own box; each is compared with fresh pours of
the target material on the same box, per 4 R depth bin from 2 R below the surface to 4 R above the floor:
sigma_zz / overburden within 10 % of the value a fresh pour reaches and the mean overlap delta_0(z) within 15 %.
"The value a fresh pour reaches" is the mean of two pours (seeds 1 and 2): one pour's 4 R bins scatter by
several per cent (force chains; ~250 grains per bin), so a single pour is a noisy reference; each pour's own
deviation and the pour-to-pour scatter are printed. The lateral stress ratio sigma_xx / sigma_zz and
delta_0 / eq. 4 show the locked-in stress. Also checked: the resettled bed carries its overburden from 6 R down
(static balance against the weight alone).

usage: resettle_swaps.py SID WORKDIR [ranks] [LENGTH,WIDTH,HEIGHT in R (default 72,12,48)]"""
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import Checks, sid_runner  # noqa: E402

sid = sid_runner(sys.argv[1])
WORK = sys.argv[2]
RANKS = int(sys.argv[3]) if len(sys.argv) > 3 else 1
SIZE = "[" + (sys.argv[4] if len(sys.argv) > 4 else "72, 12, 48") + "]"
os.makedirs(WORK, exist_ok=True)
os.chdir(WORK)
check = Checks()
SWAPS = {"E": ("stiff", "youngs_modulus = 5e7"), "rho": ("heavy", "density = 25000.0")}


def prepare(name, text):
    open(f"{name}.toml", "w").write(text + "[run]\nprogress_seconds = 60\n")
    sid("prepare", f"{name}.toml", "-q", ranks=RANKS)
    a = np.genfromtxt(f"{name}/overlap_vs_depth.csv", delimiter=",", names=True)
    return a, json.load(open(f"{name}/summary.json"))


def bins(a, s):
    """Rows of the 4 R bins with midpoints from 2 R below the surface to 4 R above the floor, by midpoint."""
    R = 1.25e-3
    top = s["surface_height_m"] / R
    return {round(r["depth_mid_over_R"]): r for r in a if 2 <= r["depth_mid_over_R"] <= top - 4}


base = bins(*prepare("base", f'[prepare]\npreset = "medium"\nsize_in_radii = {SIZE}\n'))
for key, (name, line) in SWAPS.items():
    species = f'[[species]]\nname = "{name}"\n{line}\n'
    fresh = bins(*prepare(f"fresh_{key}", species + f'[prepare]\npreset = "medium"\nsize_in_radii = {SIZE}\n'))
    fresh2 = bins(*prepare(f"fresh2_{key}",
                           species + f'[prepare]\npreset = "medium"\nseed = 2\nsize_in_radii = {SIZE}\n'))
    a, s = prepare(f"resettle_{key}", species + '[prepare]\nfrom = "base/bed.h5"\n')
    res = bins(a, s)
    depths = [z for z in sorted(fresh) if z in res and z in fresh2]
    q = {k: {z: b[z]["sigma_zz_Pa"] / b[z]["overburden_Pa"] for z in depths}
         for k, b in (("res", res), ("fresh", fresh), ("fresh2", fresh2))}
    d0 = {k: {z: b[z]["mean_overlap_m"] for z in depths} for k, b in (("res", res), ("fresh", fresh), ("fresh2", fresh2))}
    for v in (q, d0):  # the value a fresh pour reaches: the mean of the two pours
        v["pour"] = {z: 0.5 * (v["fresh"][z] + v["fresh2"][z]) for z in depths}
    print(f"\nswap {key} ({line}): resettled phi0 {s['phi0']:.4f}, {s['settle_steps']} settle steps")
    print("depth/R | sigma_zz/overburden: resettled, fresh seed 1, seed 2, res. vs mean | delta_0/R: the same | "
          "sigma_xx/sigma_zz: resettled fresh | delta_0/eq.4: resettled fresh")
    for z in depths:
        print(f"{z:7d} | {q['res'][z]:.3f} {q['fresh'][z]:.3f} {q['fresh2'][z]:.3f} "
              f"{100 * (q['res'][z] / q['pour'][z] - 1):+6.1f} % | {d0['res'][z] / 1.25e-3:.3e} "
              f"{d0['fresh'][z] / 1.25e-3:.3e} {d0['fresh2'][z] / 1.25e-3:.3e} "
              f"{100 * (d0['res'][z] / d0['pour'][z] - 1):+6.1f} % | "
              f"{res[z]['sigma_xx_Pa'] / res[z]['sigma_zz_Pa']:.2f} {fresh[z]['sigma_xx_Pa'] / fresh[z]['sigma_zz_Pa']:.2f}"
              f" | {res[z]['mean_overlap_m'] / res[z]['theory_overlap_m']:.2f} "
              f"{fresh[z]['mean_overlap_m'] / fresh[z]['theory_overlap_m']:.2f}")
    dq = max(abs(q["res"][z] / q["pour"][z] - 1) for z in depths)
    dd = max(abs(d0["res"][z] / d0["pour"][z] - 1) for z in depths)
    for k in ("fresh", "fresh2"):
        print(f"resettled vs the seed-{1 if k == 'fresh' else 2} pour alone: sigma_zz/overburden up to "
              f"{100 * max(abs(q['res'][z] / q[k][z] - 1) for z in depths):.1f} %, delta_0 up to "
              f"{100 * max(abs(d0['res'][z] / d0[k][z] - 1) for z in depths):.1f} %")
    dq2 = max(abs(q["fresh2"][z] / q["fresh"][z] - 1) for z in depths)
    dd2 = max(abs(d0["fresh2"][z] / d0["fresh"][z] - 1) for z in depths)
    print(f"pour to pour (seed 2 vs seed 1): sigma_zz/overburden up to {100 * dq2:.1f} %, delta_0 up to {100 * dd2:.1f} %")
    # Static balance on its own: the resettled bed's contacts carry the weight above (the band prepare.swap uses;
    # the top bin is left out: its overburden rho g phi0 z takes the bulk packing for the rough surface layer).
    own = [q["res"][z] for z in depths if z >= 6]
    check(f"swap {key}: the resettled bed carries its overburden (0.85 .. 1.15) from 6 R down", 0.85 < min(own) and
          max(own) < 1.15, f"({min(own):.3f} .. {max(own):.3f})")
    check(f"swap {key}: sigma_zz / overburden within 10 % of the fresh pours' at every depth", dq <= 0.10,
          f"(worst {100 * dq:.1f} %)")
    check(f"swap {key}: delta_0(z) within 15 % of the fresh pours' at every depth", dd <= 0.15,
          f"(worst {100 * dd:.1f} %)")
check.finish()
