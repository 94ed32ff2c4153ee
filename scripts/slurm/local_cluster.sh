#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, from Debian's packages (installed when missing:
# slurm-wlm, munge; needs root): munged, slurmctld and slurmd with a generated slurm.conf in
# DIR, no systemd. For scripts/slurm/test.sh, and for running a sweep through the Slurm path
# on one machine (resumable shards, the same commands as on a real cluster).
#
#   scripts/slurm/local_cluster.sh up DIR [CPUS]   starts it (CPUS: default nproc), waits
#                                                   until the node is idle, prints
#                                                   `export SLURM_CONF=DIR/slurm.conf`
#   scripts/slurm/local_cluster.sh down DIR        cancels every job, stops the daemons
#
# The daemons outlive `up` (their pids in DIR/*.pid); `down` stops them, whatever state the
# jobs are in. One-CPU slots (CR_CPU), no cgroups, no accounting; KillWait 20 s.
set -euo pipefail
self=$(realpath "$0")
usage() { sed -n '7,10p' "$self" | sed 's/^# *//' >&2; exit 2; }
(($# >= 2)) || usage
action=$1 dir=$(realpath -m "$2") cpus=${3:-$(nproc)}
cd "$(dirname "$self")/../.."
[[ $cpus =~ ^[1-9][0-9]*$ ]] || { echo "local_cluster: CPUS '$cpus': not a number >= 1" >&2; exit 2; }

fail() { echo "local_cluster: $* (logs in $dir)" >&2; exit 1; }
source scripts/slurm/wait_for.sh

# Stops the daemons whose pid files DIR holds (slurmd first), each TERM then KILL.
stop_daemons() {
  local name pid
  for name in slurmd slurmctld munged; do
    [[ -f $dir/$name.pid ]] || continue
    pid=$(cat "$dir/$name.pid")
    if kill "$pid" 2>/dev/null; then
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -KILL "$pid" 2>/dev/null || true
    fi
    rm -f "$dir/$name.pid"
  done
}

down() {
  [[ -f $dir/slurm.conf ]] || { echo "local_cluster: $dir: no cluster there" >&2; exit 2; }
  export SLURM_CONF=$dir/slurm.conf
  # Jobs first, while slurmctld still answers (their processes end with them).
  if [[ -f $dir/slurmctld.pid ]] && kill -0 "$(cat "$dir/slurmctld.pid")" 2>/dev/null; then
    scancel --quiet --user="$(id -un)" 2>/dev/null || true
    for _ in $(seq 60); do [[ -z $(squeue -h 2>/dev/null) ]] && break; sleep 0.5; done
  fi
  stop_daemons
  echo "local_cluster: down ($dir)" >&2
}

up() {
  scripts/install_missing.sh "local_cluster" slurm-wlm munge
  [[ $(id -u) -eq 0 ]] || { echo "local_cluster: slurmd must run as root" >&2; exit 2; }
  mkdir -p "$dir/state" "$dir/spool"
  [[ ! -f $dir/slurmctld.pid ]] || { echo "local_cluster: $dir: a cluster is up there" >&2; exit 2; }
  # A failure on the way up stops what was started.
  trap 'rc=$?; ((rc == 0)) || stop_daemons; exit $rc' EXIT
  # Two free TCP ports (bound together, so they differ), for slurmctld and slurmd.
  local ctld_port slurmd_port node
  read -r ctld_port slurmd_port < <(python3 -c 'import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')

  # Munge: a fresh key, its socket in DIR (--force: we are root). setsid: the daemons keep
  # running when this script's shell (and its terminal) is gone.
  dd if=/dev/urandom of="$dir/munge.key" bs=1024 count=1 status=none
  chmod 400 "$dir/munge.key"
  setsid munged --foreground --force --key-file="$dir/munge.key" --socket="$dir/munge.sock" \
    --pid-file="$dir/munged.pid.own" --seed-file="$dir/munged.seed" \
    </dev/null >"$dir/munged.log" 2>&1 &
  echo $! >"$dir/munged.pid"
  wait_for 10 "munged" test -S "$dir/munge.sock"

  node=$(hostname -s)
  cat >"$dir/slurm.conf" <<EOF
# Written by scripts/slurm/local_cluster.sh: one node, $cpus one-CPU slots.
ClusterName=bathbench-local
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge.sock
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid.own
SlurmdPidFile=$dir/slurmd.pid.own
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
KillWait=20
MinJobAge=3600
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF=$dir/slurm.conf
  setsid slurmctld -D -f "$SLURM_CONF" </dev/null >"$dir/slurmctld.log" 2>&1 &
  echo $! >"$dir/slurmctld.pid"
  setsid slurmd -D -f "$SLURM_CONF" -N "$node" </dev/null >"$dir/slurmd.log" 2>&1 &
  echo $! >"$dir/slurmd.pid"
  node_idle() { [[ $(sinfo -h -n "$node" -o %T 2>/dev/null) == idle ]]; }
  wait_for 60 "node $node idle" node_idle
  echo "local_cluster: up (node $node, $cpus CPUs, $dir)" >&2
  echo "export SLURM_CONF=$dir/slurm.conf"
}

case $action in
  up) up ;;
  down) down ;;
  *) usage ;;
esac
