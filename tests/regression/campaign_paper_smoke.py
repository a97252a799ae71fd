#!/usr/bin/python3
"""The paper's campaign files end to end on small channels (`submit --local -j 2`): the base files of
jobs/campaigns/paper/ with the sweeps' kinds of beds, so that what plan writes for the real study is what
`sid prepare` and `sid run` accept.
  rho    the compact base file on a 24 R x 8 R x 12 R channel: the loose pour re-settled with rho = 0.8 g/cc, the
         loose pour itself at 2.5 g/cc, and the lunar-like grain (the R = 125 um pour re-settled with E and rho,
         dt 1e-8 s), 4 ms (0.5 ms lunar-like) of impact each
  disp   paper/bed_dispersity.toml on 4 cm x 1.6 cm x 1.2 cm with the bi- and tri-disperse mixtures of
         paper_dispersity.toml and paper/impact_dispersity.toml
Checks: every task done; a re-settle keeps its parent's grains and takes its material (bed.data densities); the
mixtures' number fractions within 4 binomial sigma; each run's derived [cadence] interval in its config.
usage: campaign_paper_smoke.py SID SOURCE_DIR WORKDIR"""
import collections
import json
import math
import os
import shutil
import subprocess
import sys
import tomllib

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import ENV, Checks  # noqa: E402

SID, SRC, WORK = sys.argv[1:4]
PAPER = os.path.join(SRC, "jobs", "campaigns", "paper")
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
check = Checks()

RHO = f"""[campaign]
name = "rho"
run = "{PAPER}/impact.toml"
bed = "{PAPER}/bed.toml"
preparation = "resettle"
[cadence]
"run.checkpoint_every" = 2000
[[sweep]]
product = {{ "prepare.size_in_radii" = [[24, 8, 12]], "prepare.preset" = ["loose"], "species.0.density" = [800, 2500], "impact.max_time" = [0.004] }}
[[sweep]]
product = {{ "prepare.size_in_radii" = [[24, 8, 12]], "impact.v0" = [5.0], "impact.max_time" = [0.0005] }}
zip = {{ "species.0.radius" = [1.25e-4], "species.0.youngs_modulus" = [5e8], "species.0.density" = [3000], "run.timestep" = [1e-8] }}
"""
DISP = """[campaign]
name = "disp"
run = "PAPER/impact_dispersity.toml"
bed = "bed_dispersity.toml"
preparation = "repour"
[[sweep]]
product = { "impact.max_time" = [0.004] }
[sweep.zip]
"species.0.radius" = [6.0e-4, 7.5e-4]
"species.1.radius" = [1.2e-3, 1.5e-3]
"species.2.radius" = [1.2e-3, 3.0e-3]
"prepare.fractions" = [[0.8954, 0.1046, 0.0], [0.8952, 0.0966, 0.0082]]
"run.skin" = [3.0e-4, 3.75e-4]
""".replace("PAPER", PAPER)


def submit(name, text):
    path = os.path.join(WORK, name + ".toml")
    open(path, "w").write(text)
    d = os.path.join(WORK, name)
    p = subprocess.run([SID, "campaign", "submit", path, "-d", d, "--local", "-j", "2"], env=ENV,
                       capture_output=True, text=True)
    check(f"{name}: submit --local exits 0", p.returncode == 0, (p.stdout + p.stderr)[-1500:])
    return d, json.load(open(os.path.join(d, "campaign.json")))


def atoms(path):
    """Rows of a LIGGGHTS data file's Atoms section: id type diameter density x y z."""
    lines = open(path).read().split("\n")
    i = lines.index("Atoms") if "Atoms" in lines else [k for k, l in enumerate(lines) if l.startswith("Atoms")][0]
    out = []
    for l in lines[i + 1:]:
        if not l.strip():
            if out:
                break
            continue
        out.append(l.split())
    return out


def check_cadence(d, plan):
    for run in plan["runs"]:
        with open(os.path.join(d, "runs", run["id"], "config.toml"), "rb") as f:
            cfg = tomllib.load(f)
        for key, n in run["cadence"].items():
            table, k = key.split(".")
            check(f"{run['id']}: {key} = {n} in its config", cfg[table][k] == n)
        s = json.load(open(os.path.join(d, "runs", run["id"], "out", "summary.json")))
        check(f"{run['id']}: impact run with sensors ended by its time limit",
              "sensors" in s and "time limit" in s.get("end_reason", ""), s.get("end_reason", ""))


d, plan = submit("rho", RHO)
beds = {b["id"]: b for b in plan["beds"]}
for b in plan["beds"]:
    rows = atoms(os.path.join(d, "beds", b["id"], "bed", "bed.data"))
    want = dict((k, v) for k, v in b["assignments"]).get("species.0.density", "2500")
    dens = {float(r[3]) for r in rows}
    check(f"{b['id']}: every grain at rho = {want}", dens == {float(want)}, str(sorted(dens)[:3]))
    if b["parent"]:
        parent = atoms(os.path.join(d, "beds", b["parent"], "bed", "bed.data"))
        check(f"{b['id']}: re-settled from {b['parent']} with its {len(parent)} grains", len(rows) == len(parent),
              f"({len(rows)})")
check("the loose pour at 2.5 g/cc is the pour itself, the lunar-like bed a re-settle of the 125 um pour",
      len(plan["beds"]) == 4 and plan["runs"][1]["bed"] == "bed00" and beds[plan["runs"][2]["bed"]]["parent"])
check_cadence(d, plan)

bed = open(os.path.join(PAPER, "bed_dispersity.toml")).read()
for a, b in [("length = 2.0", "length = 0.04"), ("width = 0.02", "width = 0.016"), ("height = 0.2", "height = 0.012")]:
    bed = bed.replace(a, b)
open(os.path.join(WORK, "bed_dispersity.toml"), "w").write(bed)
d, plan = submit("disp", DISP)
for b in plan["beds"]:
    fractions = tomllib.loads("v = " + dict((k, v) for k, v in b["assignments"])["prepare.fractions"])["v"]
    rows = atoms(os.path.join(d, "beds", b["id"], "bed", "bed.data"))
    n = len(rows)
    count = collections.Counter(int(r[1]) for r in rows)
    for t, f0 in enumerate(fractions, start=1):
        f = count.get(t, 0) / n
        sigma = math.sqrt(max(f0 * (1 - f0), 1e-12) / n)
        check(f"{b['id']}: species {t} number fraction {f:.4f} of {n} (mixture {f0})", abs(f - f0) <= 4 * sigma)
check_cadence(d, plan)
check.finish()
