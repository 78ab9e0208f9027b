#!/usr/bin/env bash
# A throwaway single-node Slurm cluster for the tests: munged, slurmctld and
# slurmd started by hand as background processes from one temporary
# directory, on localhost, with the machine's cores; plugins that need no
# cgroups, systemd or accounting database. Debian's slurm-wlm and munge,
# installed through scripts/bootstrap.sh when missing.
#
#   tests/slurm/cluster.sh start DIR   # prints SLURM_CONF=DIR/slurm.conf once the node is idle
#   tests/slurm/cluster.sh stop DIR    # stops what start started (by PID), removes nothing else
#
# start exits 1 with the daemons' log tail when the cluster does not come up
# (and stops what it started). Client commands need SLURM_CONF=DIR/slurm.conf.
set -euo pipefail

usage() { echo "usage: $0 start|stop DIR" >&2; exit 2; }
[[ $# -eq 2 ]] || usage
action=$1
dir=$(realpath -m "$2")

stop() {
  local pid
  for daemon in slurmd slurmctld munged; do
    if [[ -f "$dir/$daemon.pid" ]]; then
      pid=$(cat "$dir/$daemon.pid")
      if kill -0 "$pid" 2>/dev/null; then
        kill "$pid" 2>/dev/null || true
        for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
        kill -9 "$pid" 2>/dev/null || true
      fi
      rm -f "$dir/$daemon.pid"
    fi
  done
}

fail() {
  echo "cluster.sh: $1" >&2
  for log in munged slurmctld slurmd; do
    [[ -f "$dir/$log.log" ]] && { echo "--- $log.log:" >&2; tail -n 15 "$dir/$log.log" >&2; }
  done
  stop
  exit 1
}

write_config() {
  local host cpus
  host=$(hostname -s)
  cpus=$(nproc)
  cat > "$dir/slurm.conf" <<CONF
ClusterName=aquasim-test
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
# cred_expire: how long a job's credential lives, and so how long slurmd
# refuses a job it killed and Slurm holds a requeued job back before it
# starts again (default 120 s; a requeued job started sooner on the same node
# is killed at once, "Job credential revoked": FAILED, ExitCode 1, RunTime 0).
AuthInfo=socket=$dir/munge.socket,cred_expire=5
CredType=cred/munge
SlurmctldPort=${AQUASIM_SLURMCTLD_PORT:-16817}
SlurmdPort=${AQUASIM_SLURMD_PORT:-16818}
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid.conf
SlurmdPidFile=$dir/slurmd.pid.conf
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
# The scheduling loops every second (defaults 60 s and 30 s): a requeued job
# whose hold ran out starts at once.
SchedulerParameters=sched_interval=1,bf_interval=1
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
ReturnToService=2
JobRequeue=1
KillWait=10
InactiveLimit=0
MinJobAge=300
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
}

start() {
  # What is missing comes from Debian through the bootstrap (as root).
  local missing=0
  for program in munged slurmctld slurmd sinfo sbatch; do
    command -v "$program" >/dev/null || missing=1
  done
  if ((missing)); then
    AQUASIM_EXTRA_PACKAGES="slurm-wlm munge" "$(dirname "$0")/../../scripts/bootstrap.sh" >&2 ||
      fail "slurm-wlm and munge are not installed and could not be (run scripts/bootstrap.sh as root with AQUASIM_EXTRA_PACKAGES=\"slurm-wlm munge\")"
  fi
  mkdir -p "$dir/state" "$dir/spool"
  chmod 700 "$dir"
  stop  # what an earlier start left
  dd if=/dev/urandom of="$dir/munge.key" bs=1024 count=1 status=none
  chmod 400 "$dir/munge.key"
  munged --foreground --force --key-file="$dir/munge.key" --socket="$dir/munge.socket" \
    --pid-file="$dir/munged.pid.own" --log-file="$dir/munged.log" --seed-file="$dir/munged.seed" \
    > "$dir/munged.out" 2>&1 &
  echo $! > "$dir/munged.pid"
  for _ in $(seq 50); do [[ -S "$dir/munge.socket" ]] && break; sleep 0.1; done
  [[ -S "$dir/munge.socket" ]] || fail "munged did not start"
  write_config
  export SLURM_CONF="$dir/slurm.conf"
  slurmctld -D -i -f "$SLURM_CONF" > "$dir/slurmctld.out" 2>&1 &
  echo $! > "$dir/slurmctld.pid"
  slurmd -D -f "$SLURM_CONF" > "$dir/slurmd.out" 2>&1 &
  echo $! > "$dir/slurmd.pid"
  for _ in $(seq 150); do
    state=$(sinfo -h -o %T 2>/dev/null || true)
    [[ $state == idle* ]] && { echo "SLURM_CONF=$SLURM_CONF"; return 0; }
    for daemon in munged slurmctld slurmd; do
      kill -0 "$(cat "$dir/$daemon.pid")" 2>/dev/null || fail "$daemon exited"
    done
    sleep 0.2
  done
  fail "the node did not become idle in 30 s (state: ${state:-none})"
}

case $action in
  start) start ;;
  stop) stop ;;
  *) usage ;;
esac
