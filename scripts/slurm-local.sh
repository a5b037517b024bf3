#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for reyes-farm and its tests:
#   slurm-local.sh start    start munged, slurmctld and slurmd (idempotent);
#                           waits until the node is idle
#   slurm-local.sh stop     cancel the cluster's jobs, stop the daemons, remove
#                           the state directory
#   slurm-local.sh status   print the state; exit 0 if up, 1 if not
#   slurm-local.sh env      print the line that points Slurm's commands here
# Everything lives in one state directory (REYES_SLURM_DIR, default
# /tmp/reyes-slurm): the munge key and socket, slurm.conf, the daemons' state,
# pid files and logs. Nothing under /etc is read or written, so a system
# Slurm or munge is left alone. Runs as root, with no systemd.
set -euo pipefail

dir=${REYES_SLURM_DIR:-/tmp/reyes-slurm}
conf=$dir/slurm.conf
node=localhost
partition=local
marker="# written by reyes scripts/slurm-local.sh"

say() { echo "slurm-local: $*"; }
die() { echo "slurm-local: error: $*" >&2; exit 1; }

export SLURM_CONF=$conf

# The pid in FILE if that process is alive and is the program NAME (a pid
# file left by a killed daemon may name a pid reused by another process).
live_pid() {
  local file=$1 name=$2 pid
  [ -s "$file" ] || return 1
  pid=$(cat "$file")
  [ -d "/proc/$pid" ] && [ "$(cat "/proc/$pid/comm" 2>/dev/null)" = "$name" ] || return 1
  echo "$pid"
}

# The node's state as sinfo reports it ("idle", "mixed", "down*"...), empty
# when the controller does not answer.
node_state() {
  sinfo -h -n "$node" -p "$partition" -o %T 2>/dev/null | head -n1 || true
}

write_conf() {
  local cpus mem
  cpus=$(nproc)
  # RealMemory in MiB; the node is not drained for having less, since
  # config_overrides trusts this file over what slurmd measures.
  mem=$(awk '/^MemTotal:/ { print int($2 / 1024) }' /proc/meminfo)
  cat >"$conf" <<EOF
$marker
ClusterName=reyes-local
SlurmctldHost=$node
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/ctld
SlurmdSpoolDir=$dir/slurmd
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
# No cgroups (no systemd in a container): plain process tracking.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
# Cores are the consumable resource, so several 1-core tasks run at once.
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
# No accounting database: reyes-farm reads its own status files instead.
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
# A node that comes back (this machine, restarted) returns to service.
ReturnToService=2
SlurmdParameters=config_overrides
SlurmdTimeout=300
InactiveLimit=0
KillWait=5
MinJobAge=60
# Start batch jobs as soon as they are submitted or cores free up (the default
# may hold them up to 3 s, which a short render would mostly spend waiting).
SchedulerParameters=batch_sched_delay=0
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=$partition Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
}

start_munged() {
  if live_pid "$dir/munge/munged.pid" munged >/dev/null; then return; fi
  mkdir -p "$dir/munge"
  # munged wants its socket directory open to all (execute) and not writable
  # by others; the key itself is readable by root only.
  chmod 0755 "$dir/munge"
  local key=$dir/munge/munge.key
  if [ ! -s "$key" ]; then
    dd if=/dev/urandom of="$key" bs=1024 count=1 status=none
    chmod 0400 "$key"
  fi
  munged --key-file="$key" --socket="$dir/munge/munge.socket" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" \
    --seed-file="$dir/munge/munged.seed" ||
    die "munged did not start; see $dir/munge/munged.log"
}

start() {
  if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
    die "slurmctld or munged is not installed (apt-get install slurm-wlm munge)"
  fi
  [ "$(id -u)" -eq 0 ] || die "run as root (the daemons run as root here)"
  mkdir -p "$dir/ctld" "$dir/slurmd"
  # Rewritten only when the daemons are down: they read it at start.
  if ! live_pid "$dir/slurmctld.pid" slurmctld >/dev/null; then write_conf; fi
  start_munged
  if ! live_pid "$dir/slurmctld.pid" slurmctld >/dev/null; then
    slurmctld || die "slurmctld did not start; see $dir/slurmctld.log"
  fi
  if ! live_pid "$dir/slurmd.pid" slurmd >/dev/null; then
    slurmd -N "$node" || die "slurmd did not start; see $dir/slurmd.log"
  fi
  # The node registers within a few seconds; ReturnToService=2 lifts a
  # "down" state left by an earlier run.
  local state=""
  for _ in $(seq 1 60); do
    state=$(node_state)
    case $state in
      idle | mixed | allocated | completing)
        say "up: node $node $state, partition $partition, $(nproc) cores"
        echo "export SLURM_CONF=$conf"
        return 0
        ;;
    esac
    sleep 0.5
  done
  die "node $node is not idle after 30 s (state: '${state:-no answer}'); see $dir/slurmctld.log and $dir/slurmd.log"
}

# Sends TERM to the daemon of pid file FILE (program NAME), then KILL if it
# has not gone after 10 s.
stop_daemon() {
  local file=$1 name=$2 pid
  pid=$(live_pid "$file" "$name") || return 0
  kill "$pid" 2>/dev/null || true
  for _ in $(seq 1 20); do
    [ -d "/proc/$pid" ] || return 0
    sleep 0.5
  done
  kill -KILL "$pid" 2>/dev/null || true
}

stop() {
  if [ ! -e "$conf" ]; then
    say "not running (no $conf)"
    return 0
  fi
  grep -qxF "$marker" "$conf" || die "$conf was not written by this script; not touching $dir"
  # Cancel the jobs first: slurmstepd and the job's processes outlive slurmd.
  if live_pid "$dir/slurmctld.pid" slurmctld >/dev/null; then
    local jobs
    jobs=$(squeue -h -o %A 2>/dev/null | sort -u | tr '\n' ' ' || true)
    if [ -n "${jobs// /}" ]; then
      # shellcheck disable=SC2086
      scancel $jobs 2>/dev/null || true
      for _ in $(seq 1 20); do
        [ -z "$(squeue -h -t PD,R,CG,S -o %A 2>/dev/null || true)" ] && break
        sleep 0.5
      done
    fi
  fi
  stop_daemon "$dir/slurmd.pid" slurmd
  stop_daemon "$dir/slurmctld.pid" slurmctld
  stop_daemon "$dir/munge/munged.pid" munged
  rm -rf "$dir"
  say "stopped"
}

status() {
  local missing=() d
  live_pid "$dir/munge/munged.pid" munged >/dev/null || missing+=(munged)
  live_pid "$dir/slurmctld.pid" slurmctld >/dev/null || missing+=(slurmctld)
  live_pid "$dir/slurmd.pid" slurmd >/dev/null || missing+=(slurmd)
  if [ ${#missing[@]} -gt 0 ]; then
    say "down: not running: ${missing[*]} (state directory $dir)"
    return 1
  fi
  d=$(node_state)
  case $d in
    idle | mixed | allocated | completing)
      say "up: node $node $d, partition $partition (SLURM_CONF=$conf)"
      return 0
      ;;
  esac
  say "down: the daemons run but node $node is '${d:-no answer}'; see $dir/slurmctld.log"
  return 1
}

case ${1:-} in
  start) start ;;
  stop) stop ;;
  status) status ;;
  env) echo "export SLURM_CONF=$conf" ;;
  *)
    echo "usage: $0 start|stop|status|env" >&2
    exit 2
    ;;
esac
