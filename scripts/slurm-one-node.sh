#!/usr/bin/env bash
# A one-node Slurm cluster on this machine for the tests, everything in DIR (no systemd, nothing
# in /etc/slurm; its own munged socket and free ports, so it does not meet another cluster):
#   scripts/slurm-one-node.sh start DIR [--or-skip]   munged, slurmctld, slurmd; waits for an idle node
#   scripts/slurm-one-node.sh stop DIR                stops the three by the pids saved in DIR
# After start: export SLURM_CONF=DIR/slurm.conf for sbatch/squeue/scontrol; DIR/ready exists.
# --or-skip: if the cluster cannot start and CI is not "true", say why and exit 0 (DIR/ready is
# then absent and the Slurm tests skip); with CI=true it is an error.
# SLURM_ONE_NODE_MAX_ARRAY_SIZE sets MaxArraySize (default 1001, Slurm's default). Needs root and the Debian
# packages slurmctld slurmd slurm-client munge (scripts/install-deps.sh installs them).
set -euo pipefail

usage() { echo "usage: $0 start DIR [--or-skip] | stop DIR" >&2; exit 2; }
[ $# -ge 2 ] || usage
cmd=$1
dir=$(realpath -m "$2")
or_skip=${3:-}

log() { echo "slurm-one-node: $*" >&2; }

# Stops the daemon whose pid is in DIR/NAME.pid, if that pid is still that program.
stop_one() {
  local name=$1 pidfile="$dir/$1.pid" pid
  [ -f "$pidfile" ] || return 0
  pid=$(cat "$pidfile")
  if [ -n "$pid" ] && [ "$(cat /proc/"$pid"/comm 2>/dev/null)" = "$name" ]; then
    kill -TERM "$pid" 2>/dev/null || true
    for _ in $(seq 100); do [ -d /proc/"$pid" ] || break; sleep 0.1; done
    [ -d /proc/"$pid" ] && kill -KILL "$pid" 2>/dev/null || true
  fi
  rm -f "$pidfile"
}

stop() {
  rm -f "$dir/ready"
  stop_one slurmd
  stop_one slurmctld
  stop_one munged
}

port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

start() {
  [ "$(id -u)" -eq 0 ] || { log "needs root (slurmd runs as root)"; return 1; }
  local p
  for p in munged munge unmunge slurmctld slurmd sinfo sbatch squeue scontrol setpriv; do
    command -v "$p" >/dev/null || [ -x "/usr/sbin/$p" ] ||
      { log "'$p' not found: install slurmctld slurmd slurm-client munge (scripts/install-deps.sh)"; return 1; }
  done
  [ -r /etc/munge/munge.key ] || { log "/etc/munge/munge.key missing (the munge package creates it)"; return 1; }
  stop  # a previous cluster in DIR, by its pids
  rm -rf "$dir/state" "$dir/spool" "$dir/log" "$dir/munge"
  mkdir -p "$dir/state" "$dir/spool" "$dir/log"
  chmod 0755 "$dir"
  install -d -o munge -g munge -m 0755 "$dir/munge"

  # 1. munged, as the munge user, on a socket of its own.
  local sock="$dir/munge/munge.socket"
  # Unix socket paths (munged's, slurmd's step sockets in the spool) must fit in 108 bytes.
  [ ${#dir} -le 70 ] || { log "DIR is too long for Unix sockets (${#dir} > 70 characters): $dir"; return 1; }
  setsid setpriv --reuid=munge --regid=munge --init-groups /usr/sbin/munged --foreground \
    --socket="$sock" --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" \
    --seed-file="$dir/munge/munged.seed" </dev/null >"$dir/log/munged.out" 2>&1 &
  echo $! >"$dir/munged.pid"
  local ok=
  for _ in $(seq 50); do
    if munge -n -S "$sock" 2>/dev/null | unmunge -S "$sock" >/dev/null 2>&1; then ok=1; break; fi
    sleep 0.1
  done
  [ -n "$ok" ] || { log "munged did not start:"; cat "$dir/log/munged.out" "$dir/munge/munged.log" >&2 2>/dev/null || true; return 1; }

  # 2. slurm.conf, two free ports, slurmctld and slurmd in the foreground (-D) in the background.
  local host ctld_port=6817 cpus mem
  host=$(hostname -s)
  while ! port_free "$ctld_port" || ! port_free $((ctld_port + 1)); do ctld_port=$((ctld_port + 2)); done
  cpus=$(nproc)
  [ "$cpus" -ge 2 ] || cpus=2  # the tests run two tasks at once; config_overrides lets one core pass as two
  mem=$(awk '/MemTotal/ {print int($2 / 1024 * 0.8)}' /proc/meminfo)
  cat >"$dir/slurm.conf" <<CONF
ClusterName=fracsph-test
SlurmctldHost=$host(127.0.0.1)
SlurmdParameters=config_overrides
SlurmctldPort=$ctld_port
SlurmdPort=$((ctld_port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$sock
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/log/slurmctld.daemon.pid
SlurmdPidFile=$dir/log/slurmd.daemon.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
MailProg=/bin/true
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
KillWait=5
MaxArraySize=${SLURM_ONE_NODE_MAX_ARRAY_SIZE:-1001}
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$dir/slurm.conf"
  setsid /usr/sbin/slurmctld -D -c </dev/null >"$dir/log/slurmctld.out" 2>&1 &
  echo $! >"$dir/slurmctld.pid"
  sleep 0.3
  setsid /usr/sbin/slurmd -D </dev/null >"$dir/log/slurmd.out" 2>&1 &
  echo $! >"$dir/slurmd.pid"

  # 3. Wait for the node to be idle.
  local state=
  for _ in $(seq 150); do
    state=$(sinfo -h -o %t 2>/dev/null | head -1 || true)
    [ "$state" = idle ] && break
    sleep 0.2
  done
  if [ "$state" != idle ]; then
    log "the node did not become idle (sinfo: '${state}'); logs in $dir/log:"
    tail -n 20 "$dir/log/slurmctld.log" "$dir/log/slurmd.log" "$dir/log/"*.out >&2 2>/dev/null || true
    return 1
  fi
  touch "$dir/ready"
  log "cluster up in $dir (SLURM_CONF=$dir/slurm.conf, port $ctld_port, node $host, $cpus CPUs)"
}

case "$cmd" in
  start)
    mkdir -p "$dir"
    if ! start; then
      stop
      if [ "$or_skip" = --or-skip ] && [ "${CI:-}" != true ]; then
        log "SKIP: the one-node Slurm cluster could not start; the Slurm tests will skip (with CI=true they fail)"
        exit 0
      fi
      exit 1
    fi
    ;;
  stop) stop ;;
  *) usage ;;
esac
