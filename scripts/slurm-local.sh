#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for testing `ibis sweep --slurm --submit` for real
# (test/cli/slurm.sh submits to it when it answers). Debian's slurm-wlm and munge; run as root.
#   scripts/slurm-local.sh up     install if needed, write /etc/slurm/slurm.conf, start munged, slurmctld, slurmd
#   scripts/slurm-local.sh down   stop them (the packages stay)
# To use a real cluster instead: run `ibis sweep SWEEP --slurm --out DIR` on a login node whose
# file system the compute nodes share (DIR, the sweep's files and ibis), then DIR/slurm/submit.sh.
set -euo pipefail
STATE=/var/tmp/ibis-slurm
cmd=${1:?usage: slurm-local.sh up|down}

down() {
  for d in slurmd slurmctld munged; do
    if [ -f "$STATE/$d.pid" ]; then kill "$(cat "$STATE/$d.pid")" 2> /dev/null || true; rm -f "$STATE/$d.pid"; fi
  done
}

answers() { command -v sinfo > /dev/null && sinfo -h -o %T 2> /dev/null | grep -qE "idle|mixed|allocated"; }

up() {
  # Already up (another clone's test run, or an earlier `up`): keep it, so that runs share it.
  if answers; then echo "[slurm-local] already up: $(sinfo -h)"; return 0; fi
  if ! command -v slurmctld > /dev/null || ! command -v munged > /dev/null; then
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends slurm-wlm munge > /dev/null
  fi
  mkdir -p "$STATE" /etc/slurm /var/spool/slurmctld /var/spool/slurmd /run/munge /var/log/munge /var/lib/munge
  [ -f /etc/munge/munge.key ] || { mkdir -p /etc/munge; dd if=/dev/urandom bs=1 count=1024 of=/etc/munge/munge.key 2> /dev/null; }
  chmod 0400 /etc/munge/munge.key
  host=$(hostname -s)
  cpus=$(nproc)
  mem=$(awk '/MemTotal/ {print int($2 / 1024 * 0.8)}' /proc/meminfo)
  cat > /etc/slurm/slurm.conf <<CONF
ClusterName=ibis-local
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
StateSaveLocation=/var/spool/slurmctld
SlurmdSpoolDir=/var/spool/slurmd
ReturnToService=2
MpiDefault=none
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  down
  munged --force --pid-file="$STATE/munged.pid" 2> /dev/null || munged --force
  [ -f "$STATE/munged.pid" ] || pgrep -n munged > "$STATE/munged.pid"
  slurmctld -D -i > "$STATE/slurmctld.log" 2>&1 &
  echo $! > "$STATE/slurmctld.pid"
  slurmd -D > "$STATE/slurmd.log" 2>&1 &
  echo $! > "$STATE/slurmd.pid"
  for _ in $(seq 1 30); do
    if answers; then echo "[slurm-local] up: $(sinfo -h)"; return 0; fi
    sleep 1
  done
  echo "[slurm-local] the cluster did not come up (see slurmctld/slurmd logs)" >&2
  down
  return 1
}

case "$cmd" in
  up) up ;;
  down) down; echo "[slurm-local] down" ;;
  *) echo "usage: slurm-local.sh up|down" >&2; exit 2 ;;
esac
