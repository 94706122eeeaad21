#!/usr/bin/env bash
# A one-node Slurm cluster of the test's own (munged, slurmctld and slurmd from Debian, every
# file under STATE_DIR, ports of their own), for tests/cli/slurm_tiles.sh. Needs root (slurmd
# runs the jobs as the submitting user, and starts them as root).
#   slurm_cluster.sh start STATE_DIR    writes STATE_DIR/slurm.conf, starts the daemons, waits
#                                       for the node to be idle; clients need
#                                       SLURM_CONF=STATE_DIR/slurm.conf
#   slurm_cluster.sh stop STATE_DIR     stops them (also after a failed start)
set -euo pipefail
cmd=${1:?usage: slurm_cluster.sh start|stop STATE_DIR} state=${2:?usage: slurm_cluster.sh start|stop STATE_DIR}

stop() {
  local pid
  for daemon in slurmd slurmctld munged; do
    [ -f "$state/$daemon.pid" ] || continue
    pid=$(cat "$state/$daemon.pid")
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    rm -f "$state/$daemon.pid"
  done
}

start() {
  [ "$(id -u)" -eq 0 ] || { echo "slurm_cluster.sh: needs root"; exit 1; }
  stop  # daemons a killed run left behind (a CTest timeout skips the test's EXIT trap)
  rm -rf "$state"
  mkdir -p "$state"/{spool,ctld,log}
  chmod 700 "$state"
  state=$(realpath "$state")
  # munge: a fresh key; --force because the test's folders are not munge's own.
  dd if=/dev/urandom of="$state/munge.key" bs=1024 count=1 status=none
  chmod 400 "$state/munge.key"
  # --origin: the host's name need not resolve (a bare chroot has no /etc/hosts).
  munged --force --origin=127.0.0.1 --key-file="$state/munge.key" --socket="$state/munge.socket" --pid-file="$state/munged.pid" \
    --log-file="$state/log/munged.log" --seed-file="$state/munged.seed"
  local host cpus mem_mb port
  host=$(hostname -s)
  cpus=$(nproc)
  mem_mb=$(($(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 / 2))
  port=$((20000 + RANDOM % 20000))
  cat >"$state/slurm.conf" <<EOF
ClusterName=hillshadowtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$state/munge.socket
CredType=cred/munge
StateSaveLocation=$state/ctld
SlurmdSpoolDir=$state/spool
SlurmctldPidFile=$state/slurmctld.pid
SlurmdPidFile=$state/slurmd.pid
SlurmctldLogFile=$state/log/slurmctld.log
SlurmdLogFile=$state/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerParameters=sched_interval=1
MinJobAge=30
KillWait=5
NodeName=$host NodeAddr=127.0.0.1 NodeHostname=$host CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF=$state/slurm.conf
  slurmctld -i -f "$SLURM_CONF"
  slurmd -f "$SLURM_CONF"
  # Every client call is bounded: without a controller, sinfo retries for a minute.
  for _ in $(seq 60); do
    if timeout 5 sinfo -h -N -o '%t' 2>/dev/null | grep -qx idle; then
      echo "slurm: one-node cluster $host ($cpus cores, $mem_mb MB) up in $state"
      return 0
    fi
    sleep 0.5
  done
  echo "slurm_cluster.sh: the node did not come up; the daemons' logs:"
  tail -5 "$state"/log/*.log
  stop
  exit 1
}

case "$cmd" in
  start) start ;;
  stop) stop ;;
  *) echo "usage: slurm_cluster.sh start|stop STATE_DIR"; exit 2 ;;
esac
