#!/usr/bin/python3
"""End-to-end checks of `sid run` and `sid schema`: run directory contents, dump format, clear errors with
exit codes (2 bad input naming file:line:key, 3 lost particle naming it), the single-rank guard.
usage: run_cli.py SID WORKDIR"""
import json
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import gas_config  # noqa: E402

SID, WORK = sys.argv[1], sys.argv[2]
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def sid(*args, cfg_text=None, name="case.toml"):
    if cfg_text is not None:
        with open(os.path.join(WORK, name), "w") as f:
            f.write(cfg_text)
    return subprocess.run([SID, *args], cwd=WORK, env=ENV, capture_output=True, text=True)


GAS = gas_config(run="steps = 200\nthermo_every = 50\n")

r = sid("run", "gas.toml", "-o", "gas", "-q", cfg_text=GAS, name="gas.toml")
check(r.returncode == 0, f"valid run exits 0 ({r.returncode}: {r.stderr.strip()})")
for f in ("config.toml", "summary.json", "thermo.csv", "final.dump"):
    check(os.path.exists(os.path.join(WORK, "gas", f)), f"run directory has {f}")
if r.returncode == 0:
    s = json.load(open(os.path.join(WORK, "gas", "summary.json")))
    check(s["steps"] == 200 and s["particles_initial"] == 60, "summary.json counts steps and particles")
    lines = open(os.path.join(WORK, "gas", "final.dump")).read().split("\n")
    check(lines[8] == "ITEM: ATOMS id type x y z vx vy vz fx fy fz omegax omegay omegaz radius",
          "dump columns are LIGGGHTS' id type x y z vx vy vz fx fy fz omegax omegay omegaz radius")
    ids = [int(l.split()[0]) for l in lines[9:] if l.strip()]
    check(ids == sorted(ids) and len(ids) == 60, "dump sorted by id")
    fz = [float(l.split()[10]) for l in lines[9:] if l.strip()]
    check(min(fz) < 0, "dumped force includes gravity")
    echo = sid("run", "gas/config.toml", "-o", "gas_echo", "-q")
    check(echo.returncode == 0, "the echoed config.toml runs again")

# A LIGGGHTS-style dump as the initial bed: restarting from gas/final.dump reproduces its state and forces.
RESTART = """[domain]
walls = ["xlo", "xhi", "zlo"]
[[species]]
name = "base"
[interaction]
restitution = 0.8
[run]
initial = "gas/final.dump"
steps = 0
"""
r = sid("run", "from_dump.toml", "-o", "from_dump", "-q", cfg_text=RESTART, name="from_dump.toml")


def state(path):  # id type x y z vx vy vz omegax omegay omegaz radius (forces depend on contact history)
    rows = [l.split() for l in open(path).read().split("\n")[9:] if l.strip()]
    return [r[:8] + r[11:15] for r in rows]


same = r.returncode == 0 and state(os.path.join(WORK, "from_dump", "final.dump")) == state(
    os.path.join(WORK, "gas", "final.dump"))
check(same, f"a dump as initial bed reproduces ids, types, positions, velocities, spins, radii ({r.stderr.strip()[:120]})")

bad = GAS.replace("seed = 7", "seed = 7\nsede = 8")
r = sid("run", "bad.toml", cfg_text=bad, name="bad.toml")
check(r.returncode == 2 and "bad.toml:14" in r.stderr and "sede" in r.stderr, f"unknown key: exit 2, file:line:key ({r.stderr.strip()})")
r = sid("run", "nu.toml", cfg_text=GAS.replace('name = "base"', 'name = "base"\npoisson_ratio = 0.5'), name="nu.toml")
check(r.returncode == 2 and "poisson_ratio" in r.stderr, f"nu = 0.5 rejected ({r.stderr.strip()})")
r = sid("run", "dt.toml", cfg_text=GAS.replace("steps = 200", "steps = 200\ntimestep = 2e-5"), name="dt.toml")
check(r.returncode == 2 and "Hertz contact time" in r.stderr, f"dt above 2 % of tau_c rejected ({r.stderr.strip()})")
with open(os.path.join(WORK, "broken.data"), "w") as f:
    f.write("title\n\n2 atoms\n1 atom types\n\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n\nAtoms\n\n1 1 0.0025 2500 0.5 0.5 0.5\n")
r = sid("run", "broken.toml", cfg_text='[run]\ninitial = "broken.data"\nsteps = 1\n', name="broken.toml")
check(r.returncode == 2 and "broken.data" in r.stderr, f"truncated data file: exit 2 naming it ({r.stderr.strip()})")

LOST = GAS.replace('walls = ["xlo", "xhi", "zlo"]', 'walls = ["zlo"]').replace(
    "[run]", "[[set]]\nids = [5]\nvelocity = [30.0, 0.0, 0.0]\n[run]").replace("steps = 200", "steps = 3000\nimpact_speed = 30.0\ntimestep = 5e-7")
r = sid("run", "lost.toml", "-q", cfg_text=LOST, name="lost.toml")
check(r.returncode == 3 and "particle 5 left the domain" in r.stderr, f"lost particle: exit 3 naming it ({r.stderr.strip()[:160]})")
r = sid("run", "lostd.toml", "-o", "lostd", "-q", cfg_text=LOST.replace("[run]", '[run]\nlost_particles = "delete"'), name="lostd.toml")
ok = r.returncode == 0 and json.load(open(os.path.join(WORK, "lostd", "summary.json")))["lost_particles"] >= 1
check(ok, "lost_particles = delete removes and counts")

r = sid("schema")
check(r.returncode == 0 and all(k in r.stdout for k in ("restitution", "periodic_y", "final_dump", "youngs_modulus")),
      "sid schema lists the keys")
if shutil.which("mpirun"):
    r = subprocess.run(["mpirun", "-np", "2", "--oversubscribe", SID, "run", "gas.toml", "-o", "gas2", "-q"], cwd=WORK,
                       env=ENV, capture_output=True, text=True)
    same = r.returncode == 0 and open(os.path.join(WORK, "gas", "final.dump")).read() == open(
        os.path.join(WORK, "gas2", "final.dump")).read()
    check(same, "mpirun -np 2 gives the same final.dump as one rank, bit for bit")
    r = subprocess.run(["mpirun", "-np", "12", "--oversubscribe", SID, "run", "gas.toml", "-o", "gas12", "-q"],
                       cwd=WORK, env=ENV, capture_output=True, text=True)
    check(r.returncode == 2 and "allows at most" in r.stderr, f"too many ranks: exit 2 naming the maximum ({r.stderr.strip()[:200]})")
print("FAILED: " + "; ".join(failures) if failures else "all passed")
sys.exit(1 if failures else 0)
