#!/usr/bin/env bash
# A real one-node Slurm cluster on this machine, for tests and demos.
#
#   tools/slurm/local-cluster.sh start    install slurm-wlm and munge if missing, generate a
#                                         munge key and a slurm.conf for this host, start munged,
#                                         slurmctld and slurmd, and wait until the node is idle
#   tools/slurm/local-cluster.sh stop     stop the daemons this script started, nothing else
#   tools/slurm/local-cluster.sh env      print the export line for SLURM_CONF
#
# Everything (key, config, state, spool, logs, pid files) lives in $TMPRL_SLURM_DIR, by default
# /tmp/tmprl-slurm. The daemons use their own ports and munge socket, so a system Slurm or munge
# is left alone. Clients need SLURM_CONF=$TMPRL_SLURM_DIR/slurm.conf (`eval "$(... env)"`).
set -euo pipefail

dir=${TMPRL_SLURM_DIR:-/tmp/tmprl-slurm}
conf=$dir/slurm.conf
host=$(hostname -s)

need() {
  local missing=()
  for cmd in munged mungekey slurmctld slurmd sbatch; do
    command -v "$cmd" >/dev/null 2>&1 || [ -x "/usr/sbin/$cmd" ] || missing+=("$cmd")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "local-cluster: installing slurm-wlm and munge (missing: ${missing[*]})" >&2
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo=sudo
    $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends slurm-wlm munge >&2
  fi
}

running() {  # running NAME: the daemon with pid file $dir/NAME.pid is alive
  [ -f "$dir/$1.pid" ] && kill -0 "$(cat "$dir/$1.pid")" 2>/dev/null
}

write_conf() {
  local cpus mem
  cpus=$(nproc)
  mem=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 / 2 ))  # MB; half the machine
  cat > "$conf" <<CONF
# Written by tools/slurm/local-cluster.sh: a one-node cluster on $host.
ClusterName=tmprl-local
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=$(id -un)
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=300
KillWait=5
Waittime=0
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
}

start() {
  need
  mkdir -p "$dir/state" "$dir/spool"
  chmod 700 "$dir"
  if ! running munged; then
    [ -f "$dir/munge.key" ] || mungekey --create --keyfile="$dir/munge.key" --force >/dev/null 2>&1 \
      || dd if=/dev/urandom of="$dir/munge.key" bs=1024 count=1 status=none
    chmod 600 "$dir/munge.key"
    munged --force --key-file="$dir/munge.key" --socket="$dir/munge.socket" \
      --pid-file="$dir/munged.pid" --log-file="$dir/munged.log" --seed-file="$dir/munged.seed"
  fi
  write_conf
  export SLURM_CONF=$conf
  running slurmctld || slurmctld -f "$conf"
  running slurmd || slurmd -f "$conf"
  for _ in $(seq 1 60); do
    if sinfo -h -N -o '%t' 2>/dev/null | grep -qE '^(idle|mix|alloc)'; then
      echo "local-cluster: up on $host ($(nproc) CPUs); export SLURM_CONF=$conf"
      return 0
    fi
    sleep 1
  done
  echo "local-cluster: the node did not come up; logs in $dir" >&2
  tail -n 20 "$dir"/slurmctld.log "$dir"/slurmd.log >&2 || true
  return 1
}

stop() {
  for d in slurmd slurmctld munged; do
    if running "$d"; then
      kill "$(cat "$dir/$d.pid")" 2>/dev/null || true
      for _ in $(seq 1 20); do running "$d" || break; sleep 0.25; done
      running "$d" && kill -9 "$(cat "$dir/$d.pid")" 2>/dev/null || true
    fi
    rm -f "$dir/$d.pid"
  done
  echo "local-cluster: stopped"
}

case "${1:-}" in
  start) start ;;
  stop) stop ;;
  env) echo "export SLURM_CONF=$conf" ;;
  *) echo "usage: $0 start|stop|env" >&2; exit 64 ;;
esac
