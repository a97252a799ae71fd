#!/usr/bin/python3
"""sid and LIGGGHTS 3.8.0 side by side on the same 526-particle dense bed with the paper's base material
(E 5 MPa, nu 0.2, rho 2500, e 0.55, mu 1, mu_r 0.8, eta_r 2, k_c 1 kPa, lunar g, dt 1e-6, skin R/2,
walls xlo xhi zlo, periodic y). Two scenarios:
  settled: the bed as given, 1000 steps;
  impact:  floor raft z < 2 mm frozen, piston strip x < 2R at 1 m/s (frozen raft movers included), 1000 steps.
Both codes keep contact springs by LIGGGHTS' rule (sid: [interaction] history = "liggghts", LIGGGHTS'
rebuild schedule). Asserts per-particle forces at step 0 agree to 1e-9 relative, final positions to 1e-6 R,
and that the grains moved at least 1000 times that tolerance.
usage: liggghts_side_by_side.py SID_BINARY BED.data WORKDIR"""
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import (ENV, LIGGGHTS_MODEL, base_config, impact_sets, liggghts_channel_preamble,  # noqa: E402
                     max_relative_force_difference, read_dump)

SID, BED, WORK = sys.argv[1], os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3])
R = 1.25e-3
STEPS = int(os.environ.get("SIDE_STEPS", "1000"))
FMT = " ".join(["%d", "%d"] + ["%.17g"] * 13)
COLS = "id type x y z vx vy vz fx fy fz omegax omegay omegaz radius"

MODEL = LIGGGHTS_MODEL
DECK = liggghts_channel_preamble(BED, 0.000625) + f"""variable L equal xhi
fix m1 all property/global youngsModulus peratomtype 5.0e6
fix m2 all property/global poissonsRatio peratomtype 0.2
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.55
fix m4 all property/global coefficientFriction peratomtypepair 1 1.0
fix m5 all property/global characteristicVelocity scalar 0.01
fix m6 all property/global cohesionEnergyDensity peratomtypepair 1 1000.0
fix m7 all property/global coefficientRollingFriction peratomtypepair 1 0.8
fix m8 all property/global coefficientRollingViscousDamping peratomtypepair 1 2.0
pair_style gran {MODEL} torsionTorque on
pair_coeff * *
fix wall_x1 all wall/gran {MODEL} primitive type 1 xplane 0.0
fix wall_x2 all wall/gran {MODEL} primitive type 1 xplane ${{L}}
fix wall_z1 all wall/gran {MODEL} primitive type 1 zplane 0.0
timestep 1.0e-6
fix integr all nve/sphere
fix grav all gravity 1.625 vector 0.0 0.0 -1.0
%IMPACT%
thermo_modify lost ignore
run 0
write_dump all custom dump0.txt {COLS} modify sort id format "{FMT}"
run {STEPS}
write_dump all custom dumpN.txt {COLS} modify sort id format "{FMT}"
"""
IMPACT_DECK = """region floor block INF INF INF INF INF 0.002 units box
group floor region floor
region piston block INF 0.0025 INF INF INF INF units box
group piston region piston
fix freezer floor freeze
velocity piston set 1.0 0 0 units box"""
def run_liggghts(d, impact):
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "in.side"), "w") as f:
        f.write(DECK.replace("%IMPACT%", IMPACT_DECK if impact else ""))
    subprocess.run(["liggghts", "-in", "in.side", "-log", "log.liggghts", "-screen", "none"], cwd=d, env=ENV,
                   check=True)
    return read_dump(os.path.join(d, "dump0.txt")), read_dump(os.path.join(d, "dumpN.txt"))


def run_sid(d, impact, steps):
    os.makedirs(d, exist_ok=True)
    cfg = os.path.join(d, f"side{steps}.toml")
    with open(cfg, "w") as f:
        # LIGGGHTS' history lifetime and rebuild schedule, so that separated pairs keep and lose their springs
        # at the same steps (docs/liggghts-semantics.md).
        f.write(base_config(BED, steps, run='lost_particles = "delete"\nmovers_trigger_rebuild = true\n',
                            interaction='history = "liggghts"\n') +
                (impact_sets((1.0, 0, 0)) if impact else ""))
    out = os.path.join(d, f"sid{steps}")
    subprocess.run([SID, "run", cfg, "-o", out, "-q", "--overwrite"], env=ENV, check=True)
    return read_dump(os.path.join(out, "final.dump"))


def compare(name, lig0, ligN, sid0, sidN):
    ok = True
    assert (lig0[:, 0] == sid0[:, 0]).all(), "step-0 ids differ"
    rel = max_relative_force_difference(lig0, sid0)
    print(f"{name}: step-0 force max relative difference {rel:.3e} (limit 1e-9)")
    ok &= rel < 1e-9
    if ligN.shape != sidN.shape or not (ligN[:, 0] == sidN[:, 0]).all():
        print(f"{name}: particle sets differ after {STEPS} steps: {ligN.shape[0]} vs {sidN.shape[0]}")
        return False
    dx = np.abs(ligN[:, 2:5] - sidN[:, 2:5]).max() / R
    dv = np.abs(ligN[:, 5:8] - sidN[:, 5:8]).max()
    moved = np.abs(ligN[:, 2:5] - lig0[:, 2:5]).max() / R
    print(f"{name}: after {STEPS} steps max |dx| = {dx:.3e} R (limit 1e-6), max |dv| = {dv:.3e} m/s; "
          f"largest displacement {moved:.3e} R")
    ok &= dx < 1e-6
    # The position check means something only if the grains moved far more than its tolerance.
    if moved < 1e3 * 1e-6:
        print(f"{name}: the grains moved only {moved:.3e} R: the comparison would be vacuous")
        ok = False
    return ok


ok = True
for name, impact in (("settled", False), ("impact", True)):
    d = os.path.join(WORK, name)
    lig0, ligN = run_liggghts(os.path.join(d, "liggghts"), impact)
    sid0 = run_sid(os.path.join(d, "sid"), impact, 0)
    sidN = run_sid(os.path.join(d, "sid"), impact, STEPS)
    ok &= compare(name, lig0, ligN, sid0, sidN)
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
