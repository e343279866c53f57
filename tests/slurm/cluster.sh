#!/usr/bin/env bash
# A real single-node Slurm cluster on loopback, for tests: munged, slurmctld and slurmd started
# from a private directory (config, keys, state, logs), nothing installed system-wide except the
# Debian packages. Source it, then:
#   cluster_start DIR    # writes DIR/slurm.conf, starts the daemons, waits until the node is idle
#   cluster_stop         # stops exactly the daemons it started (by process id)
#   cluster_logs         # prints the daemons' logs (for failures)
# Exports SLURM_CONF so sbatch/squeue/sinfo talk to this cluster.

cluster_install() {
  local missing=()
  for p in slurm-wlm munge; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    local SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  fi
}

cluster_start() {
  CLUSTER_DIR="$1"
  mkdir -p "$CLUSTER_DIR"/{state,spool,log,munge}
  chmod 700 "$CLUSTER_DIR/munge"
  local host; host="$(hostname -s)"
  # Ports from the process id, so that two runs on one machine do not collide.
  local base=$(( 20000 + ($$ % 2000) * 2 ))
  dd if=/dev/urandom of="$CLUSTER_DIR/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$CLUSTER_DIR/munge/munge.key"
  cat > "$CLUSTER_DIR/slurm.conf" <<CONF
ClusterName=bendrt-test
SlurmctldHost=${host}(127.0.0.1)
SlurmctldPort=${base}
SlurmdPort=$(( base + 1 ))
SlurmUser=$(id -un)
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=${CLUSTER_DIR}/munge/munge.socket
CredType=cred/munge
StateSaveLocation=${CLUSTER_DIR}/state
SlurmdSpoolDir=${CLUSTER_DIR}/spool
SlurmctldPidFile=${CLUSTER_DIR}/slurmctld.pid
SlurmdPidFile=${CLUSTER_DIR}/slurmd.pid
SlurmctldLogFile=${CLUSTER_DIR}/log/slurmctld.log
SlurmdLogFile=${CLUSTER_DIR}/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=5
NodeName=${host} NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$CLUSTER_DIR/slurm.conf"
  munged --socket="$CLUSTER_DIR/munge/munge.socket" --key-file="$CLUSTER_DIR/munge/munge.key" \
    --pid-file="$CLUSTER_DIR/munge/munged.pid" --log-file="$CLUSTER_DIR/log/munged.log" \
    --seed-file="$CLUSTER_DIR/munge/munged.seed" --force || { echo "munged failed to start"; return 1; }
  MUNGED_PID="$(cat "$CLUSTER_DIR/munge/munged.pid")"
  slurmctld -f "$SLURM_CONF" -i || { echo "slurmctld failed to start"; return 1; }
  slurmd -f "$SLURM_CONF" -N "$host" || { echo "slurmd failed to start"; return 1; }
  local i
  for i in $(seq 1 60); do
    if [ -s "$CLUSTER_DIR/slurmctld.pid" ] && [ -s "$CLUSTER_DIR/slurmd.pid" ]; then
      SLURMCTLD_PID="$(cat "$CLUSTER_DIR/slurmctld.pid")"
      SLURMD_PID="$(cat "$CLUSTER_DIR/slurmd.pid")"
      if sinfo -h -o '%T' 2>/dev/null | grep -Eq '^idle'; then return 0; fi
    fi
    sleep 1
  done
  echo "the node did not become idle within 60 s"
  return 1
}

cluster_stop() {
  local pid
  for pid in "${SLURMD_PID:-}" "${SLURMCTLD_PID:-}" "${MUNGED_PID:-}"; do
    [ -n "$pid" ] && kill "$pid" 2>/dev/null || true
  done
  for pid in "${SLURMD_PID:-}" "${SLURMCTLD_PID:-}" "${MUNGED_PID:-}"; do
    [ -n "$pid" ] || continue
    for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
}

cluster_logs() {
  local f
  for f in "$CLUSTER_DIR"/log/*.log; do echo "==== $f"; tail -n 40 "$f"; done
}
