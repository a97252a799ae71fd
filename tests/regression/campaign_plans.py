#!/usr/bin/python3
"""`sid campaign plan` on the shipped campaigns and on the cadence rule (docs/campaigns.md).
  all     every jobs/campaigns/*.toml with a [campaign] table plans (exit 0), each run's config has its swept
          values and its bed, each resettled bed names its parent's bed.h5
  cadence a campaign sweeping E and rho: the derived intervals follow the wave-crossing time pitch / c0 / dt,
          c0 from sid's theory code (`sid predict`), whose exponents E^(1/3) rho^(-1/3) are checked against the
          paper's eqs. 3-5 evaluated here independently
  paper   paper_base at paper scale: particle-steps of the base run within 10 % of 600k x 2e6, and its LIGGGHTS
          core-hours equal to particle-steps / 1.97 M/s (../shared/bench/BASELINE.md, 588 954 grains, 1 rank)
usage: campaign_plans.py MODE SID SOURCE_DIR WORKDIR"""
import glob
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tomllib

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import ENV, Checks  # noqa: E402

MODE, SID, SRC, WORK = sys.argv[1:5]
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
check = Checks()


def plan(campaign, name):
    d = os.path.join(WORK, name)
    p = subprocess.run([SID, "campaign", "plan", campaign, "-d", d], env=ENV, capture_output=True, text=True)
    return p, d


def toml(path):
    with open(path, "rb") as f:
        return tomllib.load(f)


def lookup(cfg, key):
    """A dotted key of a generated config ("species.0.density"), None when absent."""
    node = cfg
    for part in key.split("."):
        if isinstance(node, list):
            node = node[int(part)]
        elif isinstance(node, dict) and part in node:
            node = node[part]
        else:
            return None
    return node


def check_all():
    files = sorted(glob.glob(os.path.join(SRC, "jobs", "campaigns", "*.toml")))
    campaigns = [f for f in files if "campaign" in toml(f)]
    check("the shipped campaigns are found", len(campaigns) >= 17, f"({len(campaigns)} of {len(files)} files)")
    for f in campaigns:
        name = os.path.basename(f)[:-5]
        p, d = plan(f, name)
        check(f"{name}: plan exits 0", p.returncode == 0, p.stderr[-500:])
        if p.returncode != 0:
            continue
        warnings = [l for l in p.stdout.splitlines() if "warning:" in l]
        check(f"{name}: every dt within 2 % of the Hertz contact time at v0", not warnings, "; ".join(warnings[:3]))
        j = json.load(open(os.path.join(d, "campaign.json")))
        bad = []
        for run in j["runs"]:
            cfg = toml(os.path.join(d, "runs", run["id"], "config.toml"))
            if not cfg["run"]["initial"].endswith(f"beds/{run['bed']}/bed/bed.h5"):
                bad.append(f"{run['id']}: initial {cfg['run']['initial']}")
            for key, text in run["assignments"]:
                if key.startswith("prepare."):
                    continue  # only the bed's
                want = tomllib.loads("v = " + text)["v"]
                if lookup(cfg, key) != want:
                    bad.append(f"{run['id']}: {key} = {lookup(cfg, key)}, swept {want}")
            for key, n in run["cadence"].items():
                if lookup(cfg, key) != n:
                    bad.append(f"{run['id']}: {key} = {lookup(cfg, key)}, derived {n}")
        for bed in j["beds"]:
            cfg = toml(os.path.join(d, "beds", bed["id"], "config.toml"))
            frm = cfg.get("prepare", {}).get("from")
            if (bed["parent"] is None) != (frm is None) or (frm and not frm.endswith(f"{bed['parent']}/bed/bed.h5")):
                bad.append(f"{bed['id']}: parent {bed['parent']}, from {frm}")
        check(f"{name}: {len(j['runs'])} runs on {len(j['beds'])} beds carry their values, beds and cadences",
              not bad, "; ".join(bad[:5]))


# The paper's eqs. 3-5 (PHYSICS.md): F0 = rho phi z pi R^2 g, delta0 = 2 (3 (1 - nu^2) F0 / (4 E))^(2/3) / R^(1/3),
# c0 = (sqrt(3)/2) sqrt(E (2R)^(1/2) / (3 (1 - nu^2) m) delta0^(1/2) 6 R^2).
def c0(E, rho, nu=0.2, R=1.25e-3, phi=0.6, g=1.625, z=0.2):
    F0 = rho * phi * z * math.pi * R * R * g
    d0 = 2 * (3 * (1 - nu * nu) * F0 / (4 * E)) ** (2 / 3) / R ** (1 / 3)
    m = 4 / 3 * math.pi * R ** 3 * rho
    return math.sqrt(3) / 2 * math.sqrt(E * math.sqrt(2 * R) / (3 * (1 - nu * nu) * m) * math.sqrt(d0) * 6 * R * R)


def predicted_c0(name, values):
    """c0 at the floor from sid's theory code (`sid predict`, phi 0.6 as the impact run), one per value."""
    p = subprocess.run([SID, "predict", "--sweep", f"{name}=" + ",".join(str(v) for v in values), "--set",
                        "packing_fraction=0.6", "--format", "csv"], env=ENV, capture_output=True, text=True)
    rows = p.stdout.strip().split("\n")
    k = rows[0].split(",").index("c0_floor")
    return [float(r.split(",")[k]) for r in rows[1:]]


def check_cadence():
    camp = os.path.join(SRC, "jobs", "campaigns")
    # The exponents of c0 in E and rho: from sid's theory code (sid predict) and, independently, from the
    # equations above: a log-log slope over a decade.
    cE, crho = predicted_c0("youngs_modulus", [5e6, 5e7]), predicted_c0("density", [2500, 25000])
    aE, arho = math.log10(cE[1] / cE[0]), math.log10(crho[1] / crho[0])
    bE = math.log(c0(5e7, 2500) / c0(5e6, 2500)) / math.log(10)
    brho = math.log(c0(5e6, 25000) / c0(5e6, 2500)) / math.log(10)
    check("sid predict's c0 ~ E^(1/3) rho^(-1/3), as eqs. 3-5 give", abs(aE - bE) < 1e-6 and abs(arho - brho) < 1e-6
          and abs(bE - 1 / 3) < 1e-12 and abs(brho + 1 / 3) < 1e-12,
          f"(sid {aE:.9f} {arho:.9f}; eqs. {bE:.15f} {brho:.15f})")
    # A base run at v0 = 0.5 m/s, below c0 (~9.5 m/s for the base grain) at every swept value: the wave speed
    # is c0 everywhere (at the paper's v0 = 10 m/s the base run is v0-limited).
    base = open(os.path.join(camp, "paper", "impact.toml")).read().replace("\nv0 = 10\n", "\nv0 = 0.5\n")
    open(os.path.join(WORK, "impact.toml"), "w").write(base)
    E = [5e6, 2e7, 5e8, 5e9]
    rho = [800, 2500, 25000]
    text = f"""[campaign]
name = "cadence"
run = "impact.toml"
bed = "{camp}/paper/bed.toml"
[cadence]
"run.dump_every" = 250
"post.every" = 50
"run.checkpoint_every" = 25000
[[sweep]]
product = {{ "species.0.youngs_modulus" = {E} }}
[[sweep]]
product = {{ "species.0.density" = {rho} }}
[[sweep]]
zip = {{ "run.timestep" = [1e-7] }}
"""
    path = os.path.join(WORK, "cadence.toml")
    open(path, "w").write(text)
    p, d = plan(path, "cadence")
    check("the E / rho campaign plans", p.returncode == 0, p.stderr[-500:])
    if p.returncode != 0:
        return
    runs = json.load(open(os.path.join(d, "campaign.json")))["runs"]
    cfgs = [toml(os.path.join(d, "runs", r["id"], "config.toml")) for r in runs]
    # The base run (E 5 MPa, rho 2.5 g/cc, dt 1e-6) keeps the given intervals; it is run000.
    check("the base material keeps the given intervals",
          cfgs[0]["run"]["dump_every"] == 250 and cfgs[0]["post"]["every"] == 50 and
          cfgs[0]["run"]["checkpoint_every"] == 25000, str(runs[0]["cadence"]))
    # Expected: the base interval times c0(base) / c0(run), c0 from sid predict (v0 below c0 everywhere).
    cE, crho = predicted_c0("youngs_modulus", E), predicted_c0("density", rho)
    check("v0 = 0.5 m/s is below every c0", min(cE + crho) > 0.5, str(min(cE + crho)))
    for k, e in enumerate(E):
        check(f"E = {e:g}: c0 = {cE[k]:.4g} m/s is c0(5 MPa) (E / 5 MPa)^(1/3)",
              abs(cE[k] / cE[0] / (e / 5e6) ** (1 / 3) - 1) < 1e-6)
        want = 25000 * cE[0] / cE[k]
        got = cfgs[k]["run"]["checkpoint_every"]
        check(f"E = {e:g}: checkpoint_every = 25000 (5 MPa / E)^(1/3)", abs(got - want) <= 0.5, f"({got}, {want:.2f})")
        want = 250 * cE[0] / cE[k]
        got = cfgs[k]["run"]["dump_every"]
        check(f"E = {e:g}: dump_every = 250 (5 MPa / E)^(1/3)", abs(got - want) <= 0.5, f"({got}, {want:.2f})")
    for k, r in enumerate(rho):
        want = 25000 * crho[1] / crho[k]  # rho[1] is the base 2500
        got = cfgs[len(E) + k]["run"]["checkpoint_every"]
        check(f"rho = {r}: checkpoint_every = 25000 (rho / 2500)^(1/3)", abs(got - want) <= 0.5, f"({got}, {want:.2f})")
    last = cfgs[-1]["run"]
    check("dt / 10: ten times the steps (the same simulated interval)",
          last["dump_every"] == 2500 and last["checkpoint_every"] == 250000, str(runs[-1]["cadence"]))
    shown = re.findall(r"run\.dump_every=(\d+)", p.stdout)
    check("plan prints every run's derived interval", len(shown) == len(runs), f"({len(shown)} of {len(runs)})")
    # A time step sid would refuse: E 5 GPa at 316 m/s with dt 1e-6 s is 14.6 % of the paper's tau_c 6.848e-6 s
    # (Table "youngs": 1e-7 s is its 1.46 %).
    bad = text.replace("[[sweep]]\nzip", '[[sweep]]\nproduct = { "species.0.youngs_modulus" = [5e9], "impact.v0" = [316.0] }\n'
                       "[[sweep]]\nzip")
    open(os.path.join(WORK, "bad_dt.toml"), "w").write(bad)
    p, _ = plan(os.path.join(WORK, "bad_dt.toml"), "bad_dt")
    taus = [float(t) for t in re.findall(r"warning: run\d+: dt = 1e-06 s is \S+ % of the Hertz contact time (\S+) s",
                                         p.stdout)]
    check("a time step above 2 % of tau_c at v0 is flagged", any(abs(t / 6.848e-6 - 1) < 0.005 for t in taus),
          str(taus))
    # A swept interval and a scaled one for the same key: a config error at the sweep's line.
    line = text.count("\n") + 1
    open(path, "a").write('[[sweep]]\nproduct = { "run.dump_every" = [10] }\n')
    p, _ = plan(path, "cadence_bad")
    check("a key both swept and in [cadence] is exit 2 naming the line",
          p.returncode == 2 and f"cadence.toml:{line}:" in p.stderr and "both swept and in [cadence]" in p.stderr,
          p.stderr.strip()[-300:])


def check_paper():
    p, d = plan(os.path.join(SRC, "jobs", "campaigns", "paper_base.toml"), "paper_base")
    check("paper_base plans", p.returncode == 0, p.stderr[-500:])
    print(p.stdout)
    m = re.search(r"run000 on bed00\s+(\S+) steps\s+(\S+) particle-steps\s+core-h sid (\S+)\s+LIGGGHTS (\S+)\s+"
                  r"(\d+) ranks", p.stdout)
    check("the run's line has steps, particle-steps, both core-hours and ranks", m is not None)
    if not m:
        return
    steps, ps, sid_h, lig_h, ranks = (float(x) for x in m.groups())
    # The paper's base run: ~600k grains (1600 x 16 x 160 R at phi0 0.62) for 2e6 steps (2 s at 1e-6 s).
    check("base run: particle-steps within 10 % of 600k x 2e6", abs(ps / (600e3 * 2e6) - 1) < 0.10,
          f"({ps:.4g}, steps {steps:.4g})")
    want = ps / 1.97e6 / 3600  # BASELINE.md: LIGGGHTS 3.8.0, 588 954 grains, 1 rank, 1.97 M particle-steps/s
    check("LIGGGHTS core-hours = particle-steps / 1.97 M/s", abs(lig_h / want - 1) < 1e-3, f"({lig_h}, {want:.4g})")
    check("sid core-hours at its stated rate", re.search(r"at sid's (\S+) M particle-steps/s", p.stdout) is not None and
          abs(sid_h / (ps / float(re.search(r"at sid's (\S+) M", p.stdout).group(1)) / 1e6 / 3600) - 1) < 2e-3)
    # docs/scaling.md: 128 slabs of the 600k channel model ~81 %, 256 below 80 %.
    check("ranks from the slab model: 128 for the paper's channel", ranks == 128)
    check("the total line states both rates and their sources",
          "docs/performance.md" in p.stdout and "BASELINE.md" in p.stdout and "total:" in p.stdout)


{"all": check_all, "cadence": check_cadence, "paper": check_paper}[MODE]()
check.finish()
