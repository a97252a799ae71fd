#!/usr/bin/env bash
# A one-node Slurm cluster on localhost for a test: munged (own key and socket), slurmctld and slurmd from
# Debian's slurm-wlm with their own slurm.conf, state, spool and logs under WORKDIR/slurm, 2 CPUs, as root.
# Waits until sinfo shows the node idle, runs COMMAND with SLURM_CONF pointing at this cluster, and always
# tears the daemons down (trap on exit). If Slurm cannot start it fails and prints why (its log lines): there
# is no silent skip (docs/campaigns.md, "Testing on a real Slurm").
#   usage: localhost_slurm.sh WORKDIR COMMAND [ARGS...]      exit code: COMMAND's, or 1 if Slurm did not start
set -u
[ $# -ge 2 ] || { echo "usage: $0 WORKDIR COMMAND [ARGS...]" >&2; exit 2; }
WORK=$(mkdir -p "$1" && cd "$1" && pwd)
shift
D=$WORK/slurm
export PATH=$PATH:/usr/sbin:/sbin

fail() {  # why Slurm did not start, with the daemons' own words
  echo "FAIL: localhost Slurm did not start: $*" >&2
  for f in "$D"/log/munged.log "$D"/log/slurmctld.log "$D"/log/slurmd.log; do
    [ -s "$f" ] && { echo "--- last lines of $f" >&2; tail -n 25 "$f" >&2; }
  done
  exit 1
}

for b in munged munge unmunge slurmctld slurmd sinfo sbatch scontrol scancel squeue; do
  command -v "$b" >/dev/null || fail "'$b' is not installed (Debian packages slurm-wlm and munge: run tools/install-deps)"
done
[ "$(id -u)" -eq 0 ] || fail "the harness runs the daemons as root (SlurmUser=root); run the test as root"

# Stop what we started, newest first, by pid file only; jobs first so no slurmstepd outlives its slurmd.
teardown() {
  local rc=$?
  if [ -S "$D/munge/socket" ] && [ -f "$D/slurmctld.pid" ]; then
    scancel --quiet --user=root 2>/dev/null
    for _ in $(seq 1 40); do [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break; sleep 0.5; done
  fi
  for p in slurmd slurmctld munged; do
    local f=$D/$p.pid
    [ -f "$f" ] || continue
    local pid
    pid=$(cat "$f")
    kill "$pid" 2>/dev/null
    for _ in $(seq 1 40); do kill -0 "$pid" 2>/dev/null || break; sleep 0.25; done
    kill -0 "$pid" 2>/dev/null && kill -9 "$pid" 2>/dev/null
    rm -f "$f"
  done
  exit $rc
}
trap teardown EXIT
trap 'exit 130' INT TERM

rm -rf "$D"
mkdir -p "$D"/munge "$D"/state "$D"/spool "$D"/log "$D"/tmp
chmod 0711 "$D" "$D"/munge  # munged wants its socket directory searchable, not writable, by others
dd if=/dev/urandom of="$D/munge/munge.key" bs=1024 count=1 status=none
chmod 0400 "$D/munge/munge.key"
munged --force --key-file="$D/munge/munge.key" --socket="$D/munge/socket" --pid-file="$D/munged.pid" \
  --seed-file="$D/munge/seed" --log-file="$D/log/munged.log" || fail "munged exited with $?"
for _ in $(seq 1 20); do [ -S "$D/munge/socket" ] && break; sleep 0.25; done
munge -S "$D/munge/socket" -n | unmunge -S "$D/munge/socket" >/dev/null 2>"$D/log/unmunge.err" ||
  fail "munge cannot encode and decode a credential: $(cat "$D/log/unmunge.err")"

# Two free TCP ports on the loopback (the kernel picks them), so parallel or stale clusters cannot collide.
read -r CTLD_PORT SLURMD_PORT < <(/usr/bin/python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
HOST=$(hostname -s)
cat >"$D/slurm.conf" <<EOF
# Written by tests/slurm/localhost_slurm.sh: a one-node test cluster, no accounting, no cgroups.
ClusterName=sidtest
SlurmctldHost=$HOST(127.0.0.1)
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$D/munge/socket
CredType=cred/munge
StateSaveLocation=$D/state
SlurmdSpoolDir=$D/spool
# Per-cluster TmpFS: the PMIx plugin makes its per-job spmix_appdir_<uid>_<job> there, and every test
# cluster numbers its jobs from 1 (a shared /tmp made parallel clusters collide).
TmpFS=$D/tmp
SlurmctldPidFile=$D/slurmctld.pid
SlurmdPidFile=$D/slurmd.pid
SlurmctldLogFile=$D/log/slurmctld.log
SlurmdLogFile=$D/log/slurmd.log
SlurmdParameters=config_overrides
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
# Debian's Open MPI starts under srun through PMIx (with mpi/none MPI_Init fails under srun).
MpiDefault=pmix
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=600
KillWait=5
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=local Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$D/slurm.conf

slurmctld -f "$SLURM_CONF" -i || fail "slurmctld exited with $?"
for _ in $(seq 1 60); do scontrol ping 2>/dev/null | grep -q UP && break; sleep 0.5; done
scontrol ping 2>/dev/null | grep -q UP || fail "slurmctld does not answer scontrol ping after 30 s"
slurmd -f "$SLURM_CONF" || fail "slurmd exited with $?"
state=""
for _ in $(seq 1 120); do
  state=$(sinfo -h -n "$HOST" -o %T 2>/dev/null)
  [ "$state" = idle ] && break
  sleep 0.5
done
[ "$state" = idle ] || fail "node $HOST is '${state:-absent}' in sinfo after 60 s, not idle"
echo "localhost Slurm up: $(sinfo -h -o '%P %D %c %T %N') (ports $CTLD_PORT/$SLURMD_PORT, $D)"

"$@"
rc=$?
if [ $rc -ne 0 ]; then
  echo "--- the test failed with $rc; last lines of the Slurm logs:" >&2
  tail -n 15 "$D/log/slurmctld.log" "$D/log/slurmd.log" >&2
fi
exit $rc
