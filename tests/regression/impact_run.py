#!/usr/bin/python3
"""The impact run (issue 11, part 1) on a bed prepared in the test (160 R x 8 R x 20 R, medium preset, g = 9.81):
  - the decks' start sequence: the piston strip (x < 2R) at v0, its raft grains the sliding driver, which leaves
    through the far end and is counted (movers_removed = the strip's movers);
  - the DSW speed: with v0 above the bed's sound speed c0 (paper eq. 5 at the floor depth, from `sid predict`),
    the front travels at about v0 (the paper: c_p ~ 10.8 m/s at v0 = 10 m/s): within 10 %;
  - a SIGTERM mid-run checkpoints (exit 75) and --resume ends bit for bit as the straight run;
  - 2 ranks end bit for bit as 1 rank.
usage: impact_run.py SID WORKDIR"""
import filecmp
import json
import os
import shutil
import signal
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import ENV  # noqa: E402

SID, WORK = sys.argv[1], os.path.abspath(sys.argv[2])
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
os.chdir(WORK)
R, V0, G, HEIGHT_R = 1.25e-3, 12.0, 9.81, 20
ok = True


def check(name, good, detail=""):
    global ok
    print(f"{'ok' if good else 'FAIL'}: {name} {detail}")
    ok &= bool(good)


def sid(*args, ranks=1, check_rc=True):
    cmd = ([SID] if ranks == 1 else ["mpirun", "--oversubscribe", "-np", str(ranks), SID]) + list(args)
    p = subprocess.run(cmd, env=ENV, capture_output=True, text=True)
    if check_rc and p.returncode != 0:
        sys.exit(f"FAIL: {' '.join(cmd)} -> {p.returncode}\n{p.stdout[-2000:]}\n{p.stderr[-2000:]}")
    return p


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
        f'timestep = 1e-6\nprogress_seconds = 0.2\n{extra}[impact]\nv0 = {V0}\nmax_time = 0.025\n')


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
          r["impact"]["front_time_s_x_m"] == imp["front_time_s_x_m"] and r["sensors"] == sens)
    p = sid("run", "--resume", "stopped", "-q", check_rc=False)
    check("... resuming an ended impact run is refused", p.returncode == 2 and "already ended" in p.stderr,
          p.stderr.strip()[:120])

# Two ranks: the same answer bit for bit.
impact_config("np2")
sid("run", "np2.toml", "-q", ranks=2)
check("2 ranks: final state bit for bit the 1-rank run",
      filecmp.cmp("straight/final.dump", "np2/final.dump", shallow=False))
n2 = json.load(open("np2/summary.json"))
check("2 ranks: the same front record and sensor results", n2["impact"] == imp and n2["sensors"] == sens)
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
