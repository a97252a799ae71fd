#!/usr/bin/python3
"""`sid campaign` end to end on a 3-run campaign of tiny channels (32 R x 8 R x 16 R, ~570 grains; impact runs
of 0.05 s): v0 = 4 and 8 on the poured bed, v0 = 6 with friction 0.5 on that bed re-settled (2 beds, 3 runs).
Two runs are stopped mid-run; the checks:
  - every bed and run ends done; each stopped run resumed from its checkpoint (2 attempts) and ends bit for
    bit as the same run made straight through by `sid run` (final.dump and the in-situ results);
  - `collect` has three rows, with the swept values; a submit after the end has nothing to do;
  - (local) a campaign whose run fails shows `failed` with sid's reason in `status`; a bad swept key is a
    config error (exit 2) naming the campaign file's line.
mode slurm (inside tests/slurm/localhost_slurm.sh): sbatch arrays; a second submit while the first is queued adds
nothing; run001 is preempted with `scancel --signal=USR1` (as Slurm does before the time limit): exit 75, its
job requeues itself (status: requeued), resumes; run000 is cancelled (scancel): cut, and the next submit
resubmits only it.
mode local: `submit --local -j 2`, SIGTERM to submit (both running runs checkpoint, exit 75), then submit again.
usage: campaign_run.py slurm|local SID WORKDIR"""
import csv
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "support"))
sys.path.insert(0, HERE)
from sidtest import ENV, Checks, read_dump, sid_runner  # noqa: E402
from slurm_jobs import release_requeued, sh  # noqa: E402

MODE, SID, WORK = sys.argv[1], sys.argv[2], os.path.abspath(sys.argv[3])
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
os.chdir(WORK)
check = Checks()
sid = sid_runner(SID)
CUT = "run001"  # preempted (v0 = 8): Slurm's time-limit signal, or SIGTERM to submit --local
CANCELLED = "run000"  # cancelled (v0 = 4): scancel, or the same SIGTERM to submit --local

open("bed.toml", "w").write('[domain]\ngravity = 9.81\n[[species]]\nname = "base"\n[prepare]\npreset = "medium"\n'
                            'size_in_radii = [32, 8, 16]\n[run]\nprogress_seconds = 30\n')
open("impact.toml", "w").write('[domain]\ngravity = 9.81\n[[species]]\nname = "base"\n[interaction]\n'
                               'restitution = 0.55\n[run]\ntimestep = 1e-6\nprogress_seconds = 0.5\n[impact]\n'
                               'v0 = 5\nmax_time = 0.15\n')  # ~10 s a run: long enough to be signalled on a quiet host
open("tiny.toml", "w").write('[campaign]\nname = "tiny"\nrun = "impact.toml"\nbed = "bed.toml"\nranks = 1\n'
                             'preparation = "resettle"\n[[sweep]]\nproduct = { "impact.v0" = [4, 8] }\n'
                             '[[sweep]]\n[sweep.zip]\n"interaction.friction" = [0.5]\n"impact.v0" = [6]\n')


def campaign(*args, check_rc=True):
    return sid("campaign", *args, check_rc=check_rc)


def record(task):
    path = f"tiny/{'beds' if task.startswith('bed') else 'runs'}/{task}/task.json"
    return json.load(open(path)) if os.path.exists(path) else {}


def wait_running(task, timeout=180):
    """Until the task's sid prints progress lines (it runs, its signal handlers are installed)."""
    log, end = f"tiny/runs/{task}/log.txt", time.time() + timeout
    while time.time() < end:
        if record(task).get("state") == "running" and os.path.exists(log) and \
                len(re.findall(r"particle-steps/s  ", open(log).read())) >= 2:
            return True
        time.sleep(0.2)
    return False


plan = campaign("plan", "tiny.toml").stdout
print(plan)
check("plan: 2 beds (one re-settled), 3 runs", "2 beds, 3 runs" in plan and "resettle bed00" in plan)

def drain_queue(timeout=300):
    """Until the Slurm queue is empty, starting requeued jobs without their 120 s hold."""
    end = time.time() + timeout
    while time.time() < end:
        q = [line.split() for line in sh("squeue", "-h", "-r", "-o", "%i %T %r").splitlines()]
        if not q:
            return True
        for jid, state, reason in q:
            release_requeued(jid, {"JobState": state, "Reason": reason})
        time.sleep(0.5)
    return False


def status_shows(task, state, timeout=60):
    end = time.time() + timeout
    while time.time() < end:
        if re.search(rf"^{task}\s+{state}", campaign("status", "tiny", check_rc=False).stdout, re.M):
            return True
        time.sleep(0.5)
    return False


if MODE == "slurm":
    print(campaign("submit", "tiny.toml").stdout)
    out = campaign("submit", "tiny.toml").stdout
    check("a second submit while the first is queued submits no task again",
          "5 task(s) done or in flight; submitting 0 pour, 0 resettle, 0 impact" in out, out.strip()[:160])
    ok = wait_running(CUT) and wait_running(CANCELLED)
    check(f"{CUT} and {CANCELLED} run under Slurm", ok, f"(records {record(CUT)}, {record(CANCELLED)})")
    if ok:  # both signals at once, while both run (on a quiet host a tiny run ends within seconds)
        sh("scancel", record(CANCELLED)["slurm_job"])  # a user's cancel: SIGTERM to the job, then SIGKILL
        sh("scancel", "--signal=USR1", record(CUT)["slurm_job"])  # to the job's steps, as at the time limit
        check(f"{CUT} checkpoints, exits 75 and its job requeues it: status shows it requeued",
              status_shows(CUT, "requeued"))
    check("the Slurm queue drains", drain_queue())
    check(f"the cancelled {CANCELLED} is cut (its checkpoint written on the cancel's SIGTERM)",
          status_shows(CANCELLED, "cut", 5))
    out = campaign("submit", "tiny.toml").stdout
    print(out)
    check(f"submit again resubmits only {CANCELLED}", "submitting 0 pour, 0 resettle, 1 impact" in out)
    check("the Slurm queue drains again", drain_queue())
else:
    # -j 3: the three runs at once, so both signalled runs are running when SIGTERM comes.
    p = subprocess.Popen([SID, "campaign", "submit", "tiny.toml", "--local", "-j", "3"], env=ENV,
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    ok = wait_running(CUT) and wait_running(CANCELLED)
    check(f"{CUT} and {CANCELLED} run under submit --local", ok, f"(records {record(CUT)}, {record(CANCELLED)})")
    p.send_signal(signal.SIGTERM)
    first = p.communicate(timeout=120)[0]
    print(first)
    check("submit stopped by SIGTERM exits 75", p.returncode == 75, f"(rc {p.returncode})")
    st = campaign("status", "tiny").stdout
    print(st)
    check(f"status shows {CUT} and {CANCELLED} cut",
          all(re.search(rf"^{t}\s+cut", st, re.M) for t in (CUT, CANCELLED)))
    again = campaign("submit", "tiny.toml", "--local", "-j", "2", check_rc=False)
    print(again.stdout, again.stderr)
    check("the second submit finishes the campaign (exit 0)", again.returncode == 0, f"(rc {again.returncode})")

st = campaign("status", "tiny", check_rc=False)
print(st.stdout)
check("status: 5 done (2 beds, 3 runs)", st.returncode == 0 and "total: 5 done" in st.stdout)
for task in (CUT, CANCELLED):
    log = open(f"tiny/runs/{task}/log.txt").read()
    stop = re.search(r"stop signal received: checkpoint at step (\d+)", log)
    check(f"{task} was stopped mid-run with a checkpoint and resumed from it",
          stop is not None and "resumed from" in log and record(task).get("attempts") == 2,
          f"(step {stop.group(1) if stop else None}, attempts {record(task).get('attempts')})")
    # The same run straight through, from the campaign's own config of that run (on the campaign's bed).
    sid("run", f"tiny/runs/{task}/config.toml", "-o", f"straight_{task}", "-q")
    a, b = read_dump(f"straight_{task}/final.dump"), read_dump(f"tiny/runs/{task}/out/final.dump")
    check(f"{task}: stopped + resumed = straight run, bit for bit", a.shape == b.shape and (a == b).all(),
          f"({a.shape[0]} grains)")
    s0, s1 = json.load(open(f"straight_{task}/summary.json")), json.load(open(f"tiny/runs/{task}/out/summary.json"))
    for key in ("steps", "impact", "sensors", "dilation"):
        check(f"  and its summary's {key} is the straight run's", s0.get(key) == s1.get(key))

if MODE == "slurm":
    check("the collect job ran", os.path.exists("tiny/results.csv"))
else:
    campaign("collect", "tiny")
rows = list(csv.DictReader(open("tiny/results.csv")))
check("collect: three rows, all done, with the swept v0", len(rows) == 3 and all(r["state"] == "done" for r in rows)
      and sorted(r["impact.v0"] for r in rows) == ["4", "6", "8"], f"({[(r['run'], r['state']) for r in rows]})")
check("collect: results.json has three summaries",
      sum(1 for r in json.load(open("tiny/results.json"))["runs"] if r["summary"]) == 3)

again = campaign("submit", "tiny.toml", *(["--local"] if MODE == "local" else [])).stdout
check("a submit after the end has nothing to do",
      "0 task(s) to do" in again or "submitting 0 pour, 0 resettle, 0 impact" in again, again.strip()[:200])

if MODE == "local":
    open("bad.toml", "w").write('[campaign]\nname = "bad"\nrun = "impact.toml"\nbed = "bed.toml"\n'
                                '[[sweep]]\nproduct = { "impact.v0" = [-3] }\n')
    p = campaign("submit", "bad.toml", "--local", check_rc=False)
    st = campaign("status", "bad", check_rc=False).stdout
    print(st)
    check("a failing run: submit exits 1, status names it failed with sid's reason",
          p.returncode == 1 and re.search(r"^run000\s+failed.*exit 2: .*v0", st, re.M) is not None)
    open("typo.toml", "w").write('[campaign]\nname = "typo"\nrun = "impact.toml"\nbed = "bed.toml"\n\n'
                                 '[[sweep]]\nproduct = { "impact.speed" = [1, 2] }\n')
    p = campaign("plan", "typo.toml", check_rc=False)
    check("a swept key that is no config key: exit 2 naming the line", p.returncode == 2 and
          "typo.toml:7" in p.stderr and "impact.speed" in p.stderr, p.stderr.strip())
check.finish()
