#!/usr/bin/python3
"""Labelled regression for the engine restructure (issue 10): the final states of the test beds must stay
bit for bit those of the version before the restructure. The SHA-256 of each output file was recorded with
that version (`--record`, Release preset, this machine kind) in tests/data/restructure_bitwise.json. This is
not a physics check (those are the other tests); it only says that moving code changed no bit. Drop it when
the restructure is done.
usage: restructure_bitwise.py SID WORKDIR [--record]"""
import hashlib
import json
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import ENV, base_config, impact_sets  # noqa: E402

SID, WORK = sys.argv[1], os.path.abspath(sys.argv[2])
RECORD = "--record" in sys.argv
HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "data")
REF = os.path.join(DATA, "restructure_bitwise.json")
BED = os.path.join(DATA, "bed_526.data")
BED2K = os.path.join(DATA, "bed_2k.data")
LIG = 'history = "liggghts"\n'
CASES = {  # name: (config text, ranks, command, output file)
    "settled_526": (base_config(BED, 1000), 1, "run", "final.dump"),
    "impact_526": (base_config(BED, 1000) + impact_sets((1.0, 0, 0)), 1, "run", "final.dump"),
    "impact_526_np2": (base_config(BED, 1000) + impact_sets((1.0, 0, 0)), 2, "run", "final.dump"),
    "impact_526_liggghts": (base_config(BED, 1000, run="movers_trigger_rebuild = true\n", interaction=LIG) +
                            impact_sets((1.0, 0, 0)), 1, "run", "final.dump"),
    "wave_2k": (base_config(BED2K, 1500, run='lost_particles = "delete"\n') + impact_sets((10.0, 0, 0)), 1,
                "run", "final.dump"),
    "prepare_loose": ('[prepare]\npreset = "loose"\nsize_in_radii = [32, 16, 24]\n[run]\nprogress_seconds = 60\n',
                      1, "prepare", "bed.data"),
}

os.makedirs(WORK, exist_ok=True)
got = {}
for name, (text, ranks, command, output) in CASES.items():
    cfg = os.path.join(WORK, f"{name}.toml")
    out = os.path.join(WORK, name)
    shutil.rmtree(out, ignore_errors=True)
    open(cfg, "w").write(text)
    cmd = ([ "mpirun", "--oversubscribe", "-np", str(ranks)] if ranks > 1 else []) + [SID, command, cfg, "-o", out,
                                                                                        "-q"]
    subprocess.run(cmd, env=ENV, check=True)
    got[name] = hashlib.sha256(open(os.path.join(out, output), "rb").read()).hexdigest()
if RECORD:
    json.dump(got, open(REF, "w"), indent=1)
    print(f"recorded {len(got)} hashes in {REF}")
    sys.exit(0)
ref = json.load(open(REF))
ok = True
for name, h in got.items():
    same = ref.get(name) == h
    ok &= same
    print(f"{name}: {'bit for bit as before the restructure' if same else 'CHANGED (' + h[:16] + ')'}")
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
