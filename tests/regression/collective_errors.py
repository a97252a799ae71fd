#!/usr/bin/python3
"""An error every rank raises together prints one clean message and exits with the documented code, without an
MPI_ABORT banner or interleaved duplicates (issue 15): a preparation whose fill does not land or whose bed does
not settle within [prepare] max_steps (exit 1), a bad config of sid run (exit 2), sid measure on a missing
dump directory (exit 2), all on 2 ranks.

usage: collective_errors.py SID WORKDIR"""
import os
import shutil
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from sidtest import Checks, sid_runner  # noqa: E402

sid = sid_runner(sys.argv[1])
WORK = sys.argv[2]
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
os.chdir(WORK)
check = Checks()


def write(name, text):
    open(name, "w").write(text)
    return name


def once(name, p, rc, message):
    """Exit code rc, `message` exactly once on stderr, no abort banner, no rank-tagged duplicate."""
    err = p.stderr
    noise = [w for w in ("MPI_ABORT", "MPI_Abort", "(rank ", "mpirun has exited", "prterun") if w in err]
    check(name, p.returncode == rc and err.count(message) == 1 and err.count("sid: error") == 1 and not noise,
          f"rc {p.returncode} (want {rc}), {err.count(message)} x '{message}', noise {noise}:\n{err.strip()[:600]}")


small = '[prepare]\npreset = "medium"\nsize_in_radii = [24, 8, 16]\n'
# The fill cannot land within a few hundred steps.
p = sid("prepare", write("fill.toml", small + "max_steps = 200\n"), "-q", ranks=2, check_rc=False)
once("fill beyond max_steps on 2 ranks", p, 1, "the fill did not land within [prepare] max_steps")
# A bed to resettle, then a resettle that cannot come to rest in 100 steps (its relax stage), and one that
# relaxes (any balance will do) but cannot settle (a balance no bed reaches).
sid("prepare", write("bed.toml", small), "-q", ranks=2)
stiff = '[[species]]\nname = "stiff"\nyoungs_modulus = 5e7\n[prepare]\nfrom = "bed/bed.h5"\n'
p = sid("prepare", write("relax.toml", stiff + "max_steps = 100\n"), "-q", ranks=2, check_rc=False)
once("relax beyond max_steps on 2 ranks", p, 1, "the swapped bed did not come to rest at its fill friction")
p = sid("prepare", write("settle.toml", stiff + "max_steps = 4000\nrelax_unbalanced = 10\nsettle_unbalanced = 1e-12\n"),
        "-q", ranks=2, check_rc=False)
once("settle beyond max_steps on 2 ranks", p, 1, "the bed did not settle within [prepare] max_steps")
# Bad input: every rank parses the same config and fails alike.
p = sid("run", write("bad.toml", '[run]\ninitial = "bed/bed.h5"\nsteps = 10\nno_such_key = 1\n'), "-q",
        ranks=2, check_rc=False)
once("bad run config on 2 ranks", p, 2, "no_such_key")
os.makedirs("empty", exist_ok=True)
p = sid("measure", write("m.toml", '[run]\ninitial = "bed/bed.h5"\ntimestep = 1e-6\n[impact]\n'), "--dumps",
        "empty", ranks=2, check_rc=False)
check("sid measure on 2 ranks reports once", p.returncode == 2 and p.stderr.count("sid: error") == 1,
      f"rc {p.returncode}:\n{p.stderr.strip()[:400]}")
check.finish()
