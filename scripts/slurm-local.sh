#!/usr/bin/env bash
# Starts (or stops) a single-node Slurm cluster on localhost for Repose's Slurm tests:
#   scripts/slurm-local.sh start STATE_DIR   installs slurm-wlm and munge if missing, starts
#                                            munged, slurmctld and slurmd; prints the
#                                            SLURM_CONF to export
#   scripts/slurm-local.sh stop STATE_DIR    stops the daemons it started
# Needs root (the daemons run as root with state under STATE_DIR).
set -euo pipefail
action=${1:?usage: slurm-local.sh start|stop STATE_DIR}
state=$(mkdir -p "${2:?usage: slurm-local.sh start|stop STATE_DIR}" && cd "$2" && pwd)
conf=$state/slurm.conf

# Waits until the daemons have exited: slurmctld writes its state files while it shuts down,
# and a caller that removes STATE_DIR right after `stop` must not race with it.
stop() {
  local pids=()
  for p in slurmd slurmctld munged; do
    if [ -f "$state/$p.pid" ]; then
      pid=$(cat "$state/$p.pid")
      kill "$pid" 2>/dev/null && pids+=("$pid")
      rm -f "$state/$p.pid"
    fi
  done
  for pid in "${pids[@]}"; do
    for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
}

if [ "$action" = stop ]; then
  stop
  exit 0
fi
[ "$action" = start ] || { echo "slurm-local: unknown action '$action'" >&2; exit 2; }

if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends slurm-wlm munge >/dev/null
fi

mkdir -p "$state"/{spool,ctld,munge,log}
chmod 700 "$state/munge"
[ -f "$state/munge/munge.key" ] || mungekey -c -k "$state/munge/munge.key" >/dev/null 2>&1 ||
  dd if=/dev/urandom of="$state/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$state/munge/munge.key"
stop
munged --key-file="$state/munge/munge.key" --socket="$state/munge/munge.socket" \
  --pid-file="$state/munged.pid" --log-file="$state/log/munged.log" --seed-file="$state/munge/seed" --force

cpus=$(nproc)
mem=$(awk '/MemTotal/ {print int($2 / 1024 * 0.8)}' /proc/meminfo)
cat > "$conf" <<CONF
ClusterName=repose-local
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$state/munge/munge.socket
CredType=cred/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
ReturnToService=2
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
StateSaveLocation=$state/ctld
SlurmdSpoolDir=$state/spool
SlurmctldPidFile=$state/slurmctld.pid
SlurmdPidFile=$state/slurmd.pid
SlurmctldLogFile=$state/log/slurmctld.log
SlurmdLogFile=$state/log/slurmd.log
SlurmctldPort=6817
SlurmdPort=6818
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
NodeName=localhost CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$conf
slurmctld -f "$conf"
slurmd -f "$conf"
for _ in $(seq 1 30); do
  if sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed|allocated)'; then
    echo "SLURM_CONF=$conf"
    exit 0
  fi
  sleep 1
done
echo "slurm-local: the node did not come up; see $state/log" >&2
exit 1
