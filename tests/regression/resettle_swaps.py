#!/usr/bin/python3
"""Resettled beds against fresh pours (issue 15): a medium 72 R x 12 R x 48 R bed of the base grain is swapped to
E = 50 MPa and, separately, to rho = 25 g/cc and resettled in its own box; each is compared with fresh pours of
the target material on the same box, by depth from 2 R below the surface to 4 R above the floor:
sigma_zz / overburden within 10 % of the value a fresh pour reaches and the mean overlap delta_0(z) within 15 %.
"The value a fresh pour reaches" is the mean of two pours (seeds 1 and 2). The 4 R bins (~250 grains in the
middle half) are printed, but they scatter too much to be the test: two pours of one material differ by up to
11-13 % in sigma_zz / overburden there, more than the tolerance. So the 10 % and 15 % are checked on 8 R bins
(pairs of 4 R bins: stresses and overburdens summed, overlaps weighted by their pairs), where the heavy
grain's pours agree to ~4 % and the stiff grain's to ~11 %; each pour's own deviation and the pour-to-pour
scatter are printed for both. The lateral stress ratio sigma_xx / sigma_zz and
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


def merged(b, depths):
    """8 R bins from consecutive pairs of the 4 R bins `depths` (a last odd one joins the pair before it):
    midpoint depth -> (sigma_zz / overburden, mean overlap)."""
    groups = [depths[i:i + 2] for i in range(0, len(depths), 2)]
    if len(groups) > 1 and len(groups[-1]) == 1:
        last = groups.pop()
        groups[-1] += last
    out = {}
    for g in groups:
        szz = sum(b[z]["sigma_zz_Pa"] for z in g)
        ob = sum(b[z]["overburden_Pa"] for z in g)
        pairs = sum(b[z]["pairs"] for z in g)
        d0 = sum(b[z]["pairs"] * b[z]["mean_overlap_m"] for z in g) / pairs
        out[round(sum(g) / len(g))] = (szz / ob, d0)
    return out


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
    m = {k: merged(b, depths) for k, b in (("res", res), ("fresh", fresh), ("fresh2", fresh2))}
    print("8 R bins, depth/R | sigma_zz/overburden: resettled, seed 1, seed 2, res. vs mean | delta_0/R: the same")
    dev_q, dev_d, pp_q, pp_d = [], [], [], []
    for z in m["res"]:
        (rq, rd), (aq, ad), (bq, bd) = m["res"][z], m["fresh"][z], m["fresh2"][z]
        dev_q.append(rq / (0.5 * (aq + bq)) - 1)
        dev_d.append(rd / (0.5 * (ad + bd)) - 1)
        pp_q.append(bq / aq - 1)
        pp_d.append(bd / ad - 1)
        print(f"{z:7d} | {rq:.3f} {aq:.3f} {bq:.3f} {100 * dev_q[-1]:+6.1f} % | {rd / 1.25e-3:.3e} {ad / 1.25e-3:.3e} "
              f"{bd / 1.25e-3:.3e} {100 * dev_d[-1]:+6.1f} %")
    print(f"8 R bins, pour to pour: sigma_zz/overburden up to {100 * max(map(abs, pp_q)):.1f} %, delta_0 up to "
          f"{100 * max(map(abs, pp_d)):.1f} %")
    wq, wd = max(map(abs, dev_q)), max(map(abs, dev_d))
    check(f"swap {key}: sigma_zz / overburden within 10 % of the fresh pours' at every depth (8 R bins)", wq <= 0.10,
          f"(worst {100 * wq:.1f} %; 4 R bins: {100 * dq:.1f} %)")
    check(f"swap {key}: delta_0(z) within 15 % of the fresh pours' at every depth (8 R bins)", wd <= 0.15,
          f"(worst {100 * wd:.1f} %; 4 R bins: {100 * dd:.1f} %)")
check.finish()
