#!/usr/bin/python3
"""sid prepare: a preset lands within +-1 % of its Voronoi phi0 target, the bed is settled and reusable, and a
material swap + resettle moves the overlaps as Hertz says (delta0 ~ E*^-2/3, against the paper's eq. 4).

usage: prepare_channel.py SID WORKDIR preset PRESET [size_in_radii L W H] [np N]
       prepare_channel.py SID WORKDIR swap BED_DIR"""
import json
import math
import os
import shutil
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import ENV  # noqa: E402

SID, WORK, MODE = sys.argv[1], sys.argv[2], sys.argv[3]
TARGET = {"loose": 0.55, "medium": 0.59, "compact": 0.62}
R = 1.25e-3


def run(args, np_=1):
    cmd = (["mpirun", "--oversubscribe", "-np", str(np_)] if np_ > 1 else []) + [SID] + args
    p = subprocess.run(cmd, env=ENV, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"FAIL: {' '.join(args)} -> {p.returncode}\n{p.stdout}\n{p.stderr}")
    return p


def h5_flags_z(path):
    code = ("import h5py, sys, numpy as np; f = h5py.File(sys.argv[1], 'r'); "
            "assert f.attrs['complete'] == 1; p = f['particles']; "
            "np.save(sys.stdout.buffer, np.c_[p['flags'][:, 0], p['position'][:, 2]])")
    import io
    out = subprocess.run(["/usr/bin/python3", "-c", code, path], check=True, capture_output=True).stdout
    return np.load(io.BytesIO(out))


def overlap_profile(d):
    a = np.genfromtxt(os.path.join(d, "overlap_vs_depth.csv"), delimiter=",", names=True)
    return a


os.makedirs(WORK, exist_ok=True)
os.chdir(WORK)
if MODE == "preset":
    preset = sys.argv[4]
    size = [float(v) for v in sys.argv[5:8]] if len(sys.argv) > 7 else [64, 16, 48]
    np_ = int(sys.argv[8]) if len(sys.argv) > 8 else 1
    name = f"{preset}_{int(size[0])}x{int(size[2])}_np{np_}"
    shutil.rmtree(name, ignore_errors=True)
    with open(f"{name}.toml", "w") as f:
        f.write(f'[prepare]\npreset = "{preset}"\nsize_in_radii = [{size[0]}, {size[1]}, {size[2]}]\n'
                "[run]\nprogress_seconds = 30\n")
    run(["prepare", f"{name}.toml", "-q"], np_)
    s = json.load(open(f"{name}/summary.json"))
    phi, phi_s = s["phi0"], s["phi0_slices"]
    print(f"{preset} {size}: Voronoi phi0 = {phi:.4f} (target {TARGET[preset]}), slices {phi_s:.4f}, "
          f"{s['grains']} grains, {s['fill_steps']} + {s['settle_steps']} steps, {s['wall_time_s']:.0f} s")
    if abs(phi - TARGET[preset]) > 0.01:
        sys.exit(f"FAIL: phi0 {phi:.4f} outside {TARGET[preset]} +- 0.01")
    # Independent estimate: exact sphere volume per slab of the same region.
    if abs(phi - phi_s) > 0.01:
        sys.exit(f"FAIL: Voronoi phi0 {phi:.4f} and slice phi0 {phi_s:.4f} disagree")
    # Shaved to the target height, settled, floor raft frozen, bed files consistent.
    h = s["surface_height_m"] / R
    if not size[2] - 1 < h < size[2] + 2:
        sys.exit(f"FAIL: surface at {h:.2f} R, expected about {size[2]} R")
    g, m = 1.625, 4 / 3 * math.pi * R**3 * 2500
    if s["final_mean_kinetic_J"] > 1e-4 * m * g * R:
        sys.exit(f"FAIL: not settled: mean KE {s['final_mean_kinetic_J']}")
    fz = h5_flags_z(f"{name}/bed.h5")
    if len(fz) != s["grains"]:
        sys.exit("FAIL: bed.h5 grain count differs from the summary")
    raft = fz[:, 1] < 1.6 * R
    if not ((fz[raft, 0].astype(int) & 1) == 1).all() or ((fz[~raft, 0].astype(int) & 1) == 1).any():
        sys.exit("FAIL: the floor raft (z < 1.6 R) is not exactly the frozen set")
    n_data = int(open(f"{name}/bed.data").read().split("\n")[2].split()[0])
    if n_data != s["grains"]:
        sys.exit("FAIL: bed.data grain count differs")
    # The bed is reusable: a piston run starts from bed.h5 (box, histories and the frozen raft come with it).
    if preset == "medium" and np_ == 1:
        with open("from_bed.toml", "w") as f:
            f.write(f'[run]\ninitial = "{os.path.abspath(name)}/bed.h5"\nsteps = 300\n'
                    "[[set]]\nregion = [-1, 0.0025, -1, 1, -1, 1]\nvelocity = [1.0, 0.0, 0.0]\n")
        run(["run", "from_bed.toml", "-q", "--overwrite"])
        from sidtest import read_dump
        a, b = read_dump(f"{name}/bed.dump"), read_dump("from_bed/final.dump")
        if a.shape != b.shape:
            sys.exit("FAIL: the run from bed.h5 lost grains")
        frozen = (a[:, 4] < 1.6 * R) & (a[:, 2] > 0.0025)  # the raft outside the piston strip
        if not (a[frozen, 2:5] == b[frozen, 2:5]).all():
            sys.exit("FAIL: the floor raft moved in the run from bed.h5 (frozen flags lost)")
        moved = np.abs(b[~frozen, 2] - a[~frozen, 2]).max()
        print(f"ok: run from bed.h5: raft fixed, grains moved up to {moved:.3g} m after the piston started")
    print("PASS")
elif MODE == "swap":
    bed = os.path.abspath(os.path.join(sys.argv[4], "bed.h5"))
    base = os.path.dirname(bed)
    shutil.rmtree("swap_E", ignore_errors=True)
    # Ten times stiffer grains: the settled bed keeps its arrangement, its overlaps shrink as E*^(-2/3).
    with open("swap_E.toml", "w") as f:
        f.write(f'[[species]]\nname = "stiff"\nyoungs_modulus = 5e7\n[prepare]\nfrom = "{bed}"\n'
                'size_in_radii = [64, 16, 48]\n[run]\nprogress_seconds = 30\n')
    run(["prepare", "swap_E.toml", "-q"])
    s0, s1 = json.load(open(os.path.join(base, "summary.json"))), json.load(open("swap_E/summary.json"))
    a0, a1 = overlap_profile(base), overlap_profile("swap_E")
    # Bulk depths (10 R below the surface to 8 R above the floor).
    def bulk(a, s):
        d = a["depth_mid_over_R"]
        return a[(d > 10) & (d < s["surface_height_m"] / R - 8)]
    # Static balance: the vertical contact stress (Love-Weber, middle half) carries the weight above,
    # sigma_zz = rho g phi0 depth, in the poured bed at every bulk depth; in the swapped bed near the surface
    # (deeper, the expansion of the stiffened bed is held by friction on the end walls: locked-in stress,
    # which the paper also saw after its pre-settled swaps).
    def layer(a, lo, hi):
        d = a["depth_mid_over_R"]
        return a[(d > lo) & (d < hi)]
    b0 = bulk(a0, s0)
    q0 = b0["sigma_zz_Pa"] / b0["overburden_Pa"]
    t0, t1 = layer(a0, 4, 16), layer(a1, 4, 16)
    q1 = t1["sigma_zz_Pa"] / t1["overburden_Pa"]
    print(f"sigma_zz / overburden: poured bed {q0.min():.3f} .. {q0.max():.3f} (10 R .. floor - 8 R), "
          f"swapped bed {q1.min():.3f} .. {q1.max():.3f} (4 .. 16 R)")
    if not (0.9 < q0.min() and q0.max() < 1.1) or not (0.85 < q1.min() and q1.max() < 1.15):
        sys.exit("FAIL: the settled beds do not carry their weight (not in static balance)")
    # Hertz near the surface: with the same load per contact, delta ~ E*^(-2/3); the load per contact grows
    # as the stiffer bed keeps fewer contacts, so delta ~ (sigma / N)^(2/3) / k^(2/3).
    ratio = np.median(t1["mean_overlap_m"] / t0["mean_overlap_m"])
    expect = np.median(10 ** (-2 / 3) * (t0["pairs"] / t1["pairs"] * t1["sigma_zz_Pa"] / t0["sigma_zz_Pa"]) ** (2 / 3))
    deep = np.median(bulk(a1, s1)["mean_overlap_m"] / bulk(a1, s1)["theory_overlap_m"])
    print(f"swap E 5 -> 50 MPa: near-surface overlap ratio {ratio:.4f} (Hertz with the measured load per contact "
          f"{expect:.4f}, same contacts {10 ** (-2 / 3):.4f}); phi0 {s0['phi0']:.4f} -> {s1['phi0']:.4f}; "
          f"{s1['settle_steps']} settle steps; deep overlap / eq. 4 after the swap {deep:.2f}")
    if abs(ratio / expect - 1) > 0.15:  # mean overlaps: the force distribution widens a little when stiffened
        sys.exit("FAIL: near-surface overlaps do not follow Hertz")
    if abs(s1["phi0"] - s0["phi0"]) > 0.01:
        sys.exit("FAIL: the resettle changed the packing by more than 1 %")
    if s1["final_unbalanced_force"] > 0.02:
        sys.exit("FAIL: the resettled bed is not in static balance")
    # The poured bed against the paper's eq. 4: delta0 = (F0 / k)^(2/3), F0 = rho phi z pi R^2 g.
    r = b0["mean_overlap_m"] / b0["theory_overlap_m"]
    slope = np.polyfit(np.log(b0["depth_mid_over_R"]), np.log(b0["mean_overlap_m"]), 1)[0]
    print(f"poured bed: measured / eq. 4 = {r.min():.2f} .. {r.max():.2f} over depths 10 R .. floor - 8 R; "
          f"d ln delta0 / d ln z = {slope:.2f} (eq. 4: 0.67)")
    if not (0.6 < r.min() and r.max() < 1.6) or not 0.45 < slope < 0.8:
        sys.exit("FAIL: delta0(z) of the poured bed far from the paper's eq. 4")
    print("PASS")
elif MODE == "signal":
    # SIGTERM during the fill, SIGUSR1 while the landed bed comes to rest at the fill friction (fill_rest rows,
    # still the fill stage) and SIGTERM during the settle: exit 75 with a stage checkpoint each time, and
    # `--resume` ends with the bed an uninterrupted preparation makes, bit for bit.
    import signal
    import time
    cfg = '[prepare]\npreset = "medium"\nsize_in_radii = [32, 16, 24]\n[run]\nprogress_seconds = 30\n'
    for name in ("straight", "stopped"):
        shutil.rmtree(name, ignore_errors=True)
        open(f"{name}.toml", "w").write(cfg)
    run(["prepare", "straight.toml", "-q"])
    ref = json.load(open("straight/summary.json"))

    def stop_at(name, row, stage, sig, resume):
        """Runs `sid prepare NAME.toml`, sends sig once the log's last row is a `row` row; wants exit 75 and a
        stage checkpoint of `stage`."""
        args = [SID, "prepare", f"{name}.toml", "-q"] + (["--resume"] if resume else [])
        p = subprocess.Popen(args, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        t0, log = time.time(), f"{name}/prepare_log.csv"
        while time.time() - t0 < 120 and p.poll() is None:  # the log is flushed row by row
            rows = [r for r in open(log).read().split("\n")[1:] if r] if os.path.exists(log) else []
            if rows and rows[-1].startswith(row + ","):
                break
            time.sleep(0.05)
        os.kill(p.pid, sig)
        out, err = p.communicate(timeout=120)
        if p.returncode != 75 or "preparation checkpoint (" + stage not in err:
            sys.exit(f"FAIL: {signal.Signals(sig).name} at a {row} row of {name} -> rc {p.returncode}\n{out}\n{err}")
        print(f"ok: {signal.Signals(sig).name} at a {row} row of {name} -> exit 75:",
              err.strip().splitlines()[-1][:100])

    for k, (sig, row, stage) in enumerate(((signal.SIGTERM, "fill", "fill"), (signal.SIGUSR1, "fill_rest", "fill"),
                                           (signal.SIGTERM, "settle", "settle"))):
        stop_at("stopped", row, stage, sig, k > 0)
    run(["prepare", "stopped.toml", "-q", "--resume"])
    if os.path.exists("stopped/prepare_checkpoint.h5"):
        sys.exit("FAIL: the stage checkpoint was not removed after the preparation finished")
    if open("straight/bed.dump").read() != open("stopped/bed.dump").read():
        sys.exit("FAIL: the resumed preparation ended in another bed")
    print(f"ok: resumed three times, bed identical to the uninterrupted one ({ref['grains']} grains, phi0 {ref['phi0']:.4f})")
    # A resettle stopped by SIGUSR1 in its relax stage (at rest at the fill friction) and by SIGTERM in its
    # settle resumes bit for bit too.
    swap = (f'[[species]]\nname = "stiff"\nyoungs_modulus = 5e7\n[prepare]\nfrom = "{os.path.abspath("straight")}'
            '/bed.h5"\nsettle_unbalanced = 0.002\n[run]\nprogress_seconds = 30\n')
    for name in ("swap_straight", "swap_stopped"):
        shutil.rmtree(name, ignore_errors=True)
        open(f"{name}.toml", "w").write(swap)
    run(["prepare", "swap_straight.toml", "-q"])
    for k, (sig, stage) in enumerate(((signal.SIGUSR1, "relax"), (signal.SIGTERM, "settle"))):
        stop_at("swap_stopped", stage, stage, sig, k > 0)
    run(["prepare", "swap_stopped.toml", "-q", "--resume"])
    if open("swap_straight/bed.dump").read() != open("swap_stopped/bed.dump").read():
        sys.exit("FAIL: the resumed resettle ended in another bed")
    print("ok: a resettle stopped in its relax and its settle resumed to the uninterrupted bed")
    print("PASS")
else:
    sys.exit("unknown mode " + MODE)
