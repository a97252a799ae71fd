"""Driving a Slurm cluster from a test: sbatch, the state of a job, waiting for it, and skipping the 120 s that
Slurm holds a requeued job (its begin time) so that a test does not sit idle."""
import os
import re
import subprocess
import time


def sh(*cmd, env=None, check=True):
    p = subprocess.run(list(cmd), capture_output=True, text=True, env=env)
    if check and p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} -> {p.returncode}: {p.stderr.strip()}")
    return p.stdout.strip()


def sbatch(script, *options, env=None):
    """Submits and returns the job id."""
    return sh("sbatch", "--parsable", *options, script, env=env).split(";")[0]


def job(jobid):
    """scontrol's fields of a job as a dict (JobState, Reason, Restarts, ExitCode, ...); {} once it is gone."""
    out = sh("scontrol", "show", "job", "-o", str(jobid), check=False)
    return dict(re.findall(r"(\w+)=(\S*)", out))


def release_requeued(jobid, info):
    """A requeued job waits 120 s for its begin time: start it now (the test's clock, not the job's logic)."""
    if info.get("JobState") == "PENDING" and info.get("Reason") == "BeginTime":
        sh("scontrol", "update", f"JobId={jobid}", "StartTime=now", check=False)


def wait_for(jobid, states=("COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY"),
             timeout=240, release=True):
    """Polls until the job is in one of `states`; returns its fields."""
    end = time.time() + timeout
    while time.time() < end:
        info = job(jobid)
        if info.get("JobState") in states:
            return info
        if release:
            release_requeued(jobid, info)
        time.sleep(0.5)
    raise TimeoutError(f"job {jobid} not in {states} after {timeout} s: {job(jobid)}")


def wait_for_text(path, pattern, timeout=120):
    """Waits until the file (a job's output) contains the regular expression."""
    end = time.time() + timeout
    while time.time() < end:
        if os.path.exists(path) and re.search(pattern, open(path, errors="replace").read()):
            return True
        time.sleep(0.25)
    return False
