#!/usr/bin/python3
"""Faults of the state (issue 14, items 3 and 4): NaN never passes silently and periodic wrapping is right
for any coordinate.
  - nan / inf in a config number, a [[set]] velocity, or a data file: exit 2 naming file, line and key; a data
    file giving one atom two velocities: exit 2 naming the line and the id;
  - two coincident grains inside a bed (1 and 2 ranks): exit 2 naming the pair and [run] max_start_overlap
    (a starting overlap above 25 % of the smaller radius is an input error); allowed (max_start_overlap = 3),
    the contact law has no normal: exit 3 naming a particle and "non-finite", no final.dump with nan;
  - a pair placed at 50 % overlap (it flew apart at meters per second): exit 2 naming both ids;
  - a grain placed 2 and 3 periods outside the periodic y range runs exactly like the same grain placed
    inside (positions within 1e-12 R after 300 steps of a piston impact, both mod W).
usage: faults_state.py SID WORKDIR"""
import os
import shutil
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import ENV, base_config, impact_sets, read_dump  # noqa: E402

SID, WORK = sys.argv[1], os.path.abspath(sys.argv[2])
BED = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "bed_526.data")
R, W = 1.25e-3, 0.02
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
ok = True


def run(name, text, ranks=1):
    cfg = os.path.join(WORK, f"{name}.toml")
    open(cfg, "w").write(text)
    cmd = (["mpirun", "--oversubscribe", "-np", str(ranks)] if ranks > 1 else []) + [SID, "run", cfg, "-o",
                                                                                     os.path.join(WORK, name)]
    return subprocess.run(cmd, env=ENV, capture_output=True, text=True)


def expect(name, p, code, *words):
    global ok
    good = p.returncode == code and all(w in p.stderr for w in words)
    print(f"{'ok' if good else 'FAIL'}: {name}: exit {p.returncode} (want {code}): {p.stderr.strip()[:160]}")
    ok &= good


def bed_lines():
    return open(BED).read().split("\n")


def write_bed(path, edit):
    lines = bed_lines()
    start = lines.index("Atoms") + 2
    atoms = [l.split() for l in lines[start:] if l.strip()]
    edit(atoms)
    with open(path, "w") as f:
        f.write("\n".join(lines[:start]) + "\n" + "\n".join(" ".join(a) for a in atoms) + "\n")


# 1. nan / inf in the inputs are bad input.
expect("gravity = nan", run("g_nan", base_config(BED, 10, domain="gravity = nan\n").replace(
    "gravity = 1.625\n", "")), 2, "[domain] gravity", "finite")
expect("[[set]] velocity inf", run("set_inf", base_config(BED, 10) + "[[set]]\nids = [3]\nvelocity = [inf, 0, 0]\n"),
       2, "[set] velocity", "finite")
nan_bed = os.path.join(WORK, "nan_bed.data")
write_bed(nan_bed, lambda a: a[4].__setitem__(4, "1e999"))
expect("data file position 1e999", run("bed_inf", base_config(nan_bed, 10)), 2, "nan_bed.data:")
dup_v = os.path.join(WORK, "dup_velocity.data")
open(dup_v, "w").write("\n".join(bed_lines()) + "\n\nVelocities\n\n1 0 0 0 0 0 0\n1 0.5 0 0 0 0 0\n")
expect("a duplicate Velocities id", run("dup_v", base_config(dup_v, 10)), 2, "dup_velocity.data:",
       "duplicate Velocities id 1")

# 2. Coincident grains: the contact law has no normal; the run must stop and say so.
same = os.path.join(WORK, "coincident.data")
write_bed(same, lambda a: a[20].__setitem__(slice(4, 7), a[21][4:7]))
for ranks in (1, 2):
    p = run(f"coincident_start_np{ranks}", base_config(same, 50), ranks)
    expect(f"coincident grains, {ranks} rank(s)", p, 2, "grains 21 and 22", "max_start_overlap")
    p = run(f"coincident_np{ranks}", base_config(same, 50, run="max_start_overlap = 3\n"), ranks)
    expect(f"coincident grains allowed to start, {ranks} rank(s)", p, 3, "non-finite", "particle ")
    fd = os.path.join(WORK, f"coincident_np{ranks}", "final.dump")
    if os.path.exists(fd) and "nan" in open(fd).read():
        print(f"FAIL: a final.dump with nan was written at {ranks} rank(s)")
        ok = False

# A pair at 50 % overlap (their centres 1.5 R apart), alone in the box: it flew apart at meters per second.
half = os.path.join(WORK, "half.data")
open(half, "w").write("two grains\n\n2 atoms\n1 atom types\n\n0 0.03 xlo xhi\n0 0.02 ylo yhi\n0 0.03 zlo zhi\n\n"
                      f"Atoms\n\n1 1 {2 * R!r} 2500 0.01 0.01 0.01\n2 1 {2 * R!r} 2500 {0.01 + 1.5 * R!r} 0.01 0.01\n")
expect("a pair at 50 % overlap", run("half", base_config(half, 50)), 2, "grains 1 and 2", "0.5 of the smaller")

# 3. A grain several periods outside [0, W) behaves as the same grain inside.
ref = run("wrap_ref", base_config(BED, 300) + impact_sets((1.0, 0, 0)))
assert ref.returncode == 0, ref.stderr
A = read_dump(os.path.join(WORK, "wrap_ref", "final.dump"))
for periods in (2, -3):
    shifted = os.path.join(WORK, f"shift{periods}.data")
    write_bed(shifted, lambda a: [r.__setitem__(5, repr(float(r[5]) + periods * W)) for r in a[100:110]])
    p = run(f"wrap{periods}", base_config(shifted, 300) + impact_sets((1.0, 0, 0)))
    if p.returncode != 0:
        print(f"FAIL: grains {periods} periods out: exit {p.returncode}: {p.stderr.strip()[:200]}")
        ok = False
        continue
    B = read_dump(os.path.join(WORK, f"wrap{periods}", "final.dump"))
    d = A[:, 2:5] - B[:, 2:5]
    d[:, 1] -= W * np.round(d[:, 1] / W)
    inside = ((B[:, 3] >= 0) & (B[:, 3] < W)).all()
    dx = np.abs(d).max() / R
    good = dx < 1e-12 and inside
    print(f"{'ok' if good else 'FAIL'}: ten grains placed {periods} periods out of the width: max |dx| vs placed "
          f"inside {dx:.2e} R (limit 1e-12), all wrapped into [0, W): {inside}")
    ok &= good
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
