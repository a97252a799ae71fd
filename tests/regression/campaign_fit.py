#!/usr/bin/python3
"""`sid fit` and `sid report` on a real tiny campaign: one poured bed (32 R x 8 R x 16 R, ~570 grains) and four
impact runs, v0 = 4, 6, 8, 12 m/s, 0.02 s each (the wave crosses the 40 mm channel in ~4 ms), made with
`sid campaign submit --local -j 2`. The physics of so small a channel is not asserted against the paper (the
synthetic unit tests, tests/unit/test_fit.cpp, assert the fitting math); the checks:
  - the fit table has the v0 sweep with its 4 runs, C_1 > 0 and finite, a finite 95 % exponent interval and
    the expected exponent 6/5; C_1 equals the closed form recomputed here from the runs' summaries with
    eq. 11 written out independently; text, CSV and JSON agree, and a results.json gives the same fit;
  - a run marked failed is left out with its reason (n = 3); one run alone is exit 1, no campaign exit 2;
  - `sid report` writes every PNG (non-empty) and report.md links each, with the fit table in it; a run whose
    sensors.h5 is missing is said so in the page instead of a crash.
usage: campaign_fit.py SID WORKDIR"""
import csv
import io
import json
import math
import os
import shutil
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "support"))
from sidtest import Checks, sid_runner  # noqa: E402

SID, WORK = sys.argv[1], os.path.abspath(sys.argv[2])
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
os.chdir(WORK)
check = Checks()
sid = sid_runner(SID)
V0 = [4, 6, 8, 12]

open("bed.toml", "w").write('[domain]\ngravity = 9.81\n[[species]]\nname = "base"\n[prepare]\npreset = "medium"\n'
                            'size_in_radii = [32, 8, 16]\n[run]\nprogress_seconds = 30\n')
open("impact.toml", "w").write('[domain]\ngravity = 9.81\n[[species]]\nname = "base"\n[interaction]\n'
                               'restitution = 0.55\n[run]\ntimestep = 1e-6\nprogress_seconds = 30\n[impact]\n'
                               'v0 = 5\nmax_time = 0.02\n')
open("fit.toml", "w").write('[campaign]\nname = "fit"\nrun = "impact.toml"\nbed = "bed.toml"\nranks = 1\n'
                            f'[[sweep]]\nproduct = {{ "impact.v0" = {V0} }}\n')
sid("campaign", "submit", "fit.toml", "--local", "-j", "2")

text = sid("fit", "fit").stdout
print(text)
fit = json.loads(sid("fit", "fit", "--format", "json").stdout)
sweeps = fit["sweeps"]
check("one sweep, over impact.v0, from the campaign's [[sweep]] block",
      len(sweeps) == 1 and sweeps[0]["key"] == "impact.v0" and sweeps[0]["block"] == 0, [s["label"] for s in sweeps])
s = sweeps[0]
f = s["fit"] or {}
check("the sweep has its 4 runs, none left out", s["n"] == 4 and not s["left_out"], s["left_out"])
check("C_1 > 0 and finite", f and math.isfinite(f["C1"]) and f["C1"] > 0, f.get("C1"))
ex = f.get("exponent") or {}
check("the exponent and its 95 % interval are finite",
      ex and ex.get("ci") and all(math.isfinite(v) for v in [ex["exponent"]] + ex["ci"]) and ex["ci"][0] < ex["ci"][1],
      ex)
check("expected exponent 6/5 (eq. 11 over v0)", abs(f.get("expected_exponent", 0) - 1.2) < 1e-9)
check("r^2 (correlation) lies in [0, 1]", f.get("r2_correlation") is not None and 0 <= f["r2_correlation"] <= 1)

# C_1 recomputed here: eq. 11 with C_1 = 1 written out, k = 4/3 E* sqrt(R*), E* = E / (2 (1 - nu^2)), R* = R / 2.
results = json.load(open("fit/results.json"))
num = den = 0.0
for r in results["runs"]:
    S = r["summary"]
    i = S["assessment"]["inputs"]
    E, nu, rho, R, v0 = (i["youngs_modulus_Pa"], i["poisson_ratio"], i["density_kg_per_m3"], i["radius_m"],
                         i["v0_m_per_s"])
    k = 4 / 3 * E / (2 * (1 - nu * nu)) * math.sqrt(R / 2)
    m = rho * 4 / 3 * math.pi * R ** 3
    fm = k * (5 * m * v0 * v0 / (4 * k)) ** 0.6
    fs = S["sensors"]["region"]["F_m_N"]["mean"]
    num, den = num + fs * fm, den + fm * fm
    check(f"{r['id']}: v0 in its summary is its swept value", abs(v0 - float(r["assignments"]["impact.v0"])) < 1e-12)
check("C_1 = sum F_sim F_m,3D / sum F_m,3D^2 recomputed from the summaries", abs(f["C1"] / (num / den) - 1) < 1e-9,
      f"{f['C1']} vs {num / den}")

rows = list(csv.DictReader(io.StringIO(sid("fit", "fit", "--format", "csv").stdout)))
check("CSV: one row, n = 4, the same C_1", len(rows) == 1 and rows[0]["n"] == "4" and
      abs(float(rows[0]["C1_x1e3"]) / (f["C1"] * 1e3) - 1) < 1e-5, rows)
check("text: the paper's columns and the sweep's row",
      "C_1 x1e3" in text and "r^2 (%)" in text and f"{f['C1'] * 1e3:.3g}" in text and "impact.v0" in text)
again = json.loads(sid("fit", "fit/results.json", "--format", "json").stdout)
check("results.json gives the same fit", abs(again["sweeps"][0]["fit"]["C1"] - f["C1"]) < 1e-15 * f["C1"] + 1e-300)

# A failed run is left out with its reason; one run alone cannot be fitted; a directory without campaign.json.
os.makedirs("edited")
bad = json.loads(json.dumps(results))
bad["runs"][1]["state"], bad["runs"][1]["summary"] = "failed", None
json.dump(bad, open("edited/failed.json", "w"))
e = json.loads(sid("fit", "edited/failed.json", "--format", "json").stdout)["sweeps"][0]
check("a failed run is left out with its reason, n = 3",
      e["n"] == 3 and e["left_out"] and e["left_out"][0]["run"] == "run001" and "failed" in e["left_out"][0]["reason"],
      e["left_out"])
one = dict(results, runs=results["runs"][:1])
json.dump(one, open("edited/one.json", "w"))
p = sid("fit", "edited/one.json", check_rc=False)
check("one run: exit 1, no sweep (said so), no nan",
      p.returncode == 1 and "no sweep" in p.stdout and "nan" not in p.stdout.lower(), p.stdout + p.stderr)
p = sid("fit", "edited", check_rc=False)
check("a directory without campaign.json: exit 2 with the reason", p.returncode == 2 and "campaign.json" in p.stderr,
      p.stderr)

PNGS = ["fm_vs_impact_v0.png", "fm_vs_depth.png", "blast_loading.png", "dilation.png", "dz_vs_params.png",
        "zsd_vs_zld.png"]


def report_ok(out, what):
    md = open(os.path.join(out, "report.md")).read() if os.path.exists(os.path.join(out, "report.md")) else ""
    sizes = {n: os.path.getsize(os.path.join(out, n)) if os.path.exists(os.path.join(out, n)) else 0 for n in PNGS}
    check(f"{what}: every PNG exists and is not empty", all(v > 1000 for v in sizes.values()), sizes)
    check(f"{what}: report.md links every PNG", all(f"]({n})" in md for n in PNGS))
    check(f"{what}: report.md has the fit table row and the collect table",
          "| impact.v0 |" in md and "## Collected results" in md and "run003" in md)
    return md


sid("report", "fit")
report_ok("fit/report", "report")
check("report: fit.txt, fit.csv, fit.json beside it",
      all(os.path.getsize(os.path.join("fit/report", n)) > 0 for n in ("fit.txt", "fit.csv", "fit.json")))
shutil.copytree("fit", "fit_missing", ignore=shutil.ignore_patterns("checkpoints", "report"))
os.remove("fit_missing/runs/run002/out/sensors.h5")
sid("report", "fit_missing", "-o", "missing_out")
md = report_ok("missing_out", "a run without sensors.h5")
check("the page says run002 has no sensors.h5", "run002: no sensors.h5" in md)
check.finish()
