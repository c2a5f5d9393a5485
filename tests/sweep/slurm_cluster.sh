#!/usr/bin/env bash
# A one-node Slurm cluster in a temporary folder, for the tests that need a real scheduler
# (docs/design/0021-sweeps.md says why each setting): munged with its own key and socket,
# slurmctld and slurmd on ports of their own, a generated slurm.conf. Source it, then:
#   slurm_cluster_start DIR   starts everything, exports SLURM_CONF, waits for the node to be idle
#   slurm_cluster_stop        stops what was started (safe to call twice, and from a trap)
# Works as root without systemd (CI on this machine); needs slurm-wlm and munge.

slurm_cluster_pids=()

slurm_cluster_log() { echo "slurm_cluster: $*" >&2; }

# A TCP port nothing listens on, from a range away from Slurm's 6817-6819.
slurm_cluster_free_port() {
  local port
  for _ in $(seq 1 50); do
    port=$((20000 + RANDOM % 20000))
    (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null || { echo "$port"; return 0; }
  done
  return 1
}

slurm_cluster_write_conf() {
  local dir=$1 node=$2 node_line=$3 ctld_port=$4 slurmd_port=$5
  cat >"$dir/slurm.conf" <<CONF
ClusterName=morphomap-test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
$node_line NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
}

slurm_cluster_start() {
  local dir=$1
  mkdir -p "$dir/munge" "$dir/state" "$dir/spool"
  chmod 700 "$dir/munge"
  # munge: a fresh key of its own (1 KiB of random bytes), never the machine's /etc/munge
  head -c 1024 /dev/urandom >"$dir/munge/munge.key"
  chmod 400 "$dir/munge/munge.key"
  munged --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" \
    --seed-file="$dir/munge/munged.seed" || { slurm_cluster_log "munged did not start"; return 1; }
  slurm_cluster_pids+=("$(cat "$dir/munge/munged.pid")")
  export SLURM_CONF=$dir/slurm.conf
  local node node_line ctld_port slurmd_port
  node=$(hostname -s)
  # the node as slurmd sees it (CPUs, sockets, cores, memory), so it is not drained for a mismatch
  node_line=$(slurmd -C | head -n 1)
  ctld_port=$(slurm_cluster_free_port) && slurmd_port=$(slurm_cluster_free_port) || return 1
  slurm_cluster_write_conf "$dir" "$node" "$node_line" "$ctld_port" "$slurmd_port"
  slurmctld -i || { slurm_cluster_log "slurmctld did not start"; cat "$dir/slurmctld.log" >&2; return 1; }
  slurm_cluster_wait_pid_file "$dir/slurmctld.pid" || return 1
  slurmd || { slurm_cluster_log "slurmd did not start"; cat "$dir/slurmd.log" >&2; return 1; }
  slurm_cluster_wait_pid_file "$dir/slurmd.pid" || return 1
  slurm_cluster_wait_idle "$node" "$dir"
}

slurm_cluster_wait_pid_file() {
  for _ in $(seq 1 100); do
    if [[ -s $1 ]]; then
      slurm_cluster_pids+=("$(cat "$1")")
      return 0
    fi
    sleep 0.1
  done
  slurm_cluster_log "no $1 after 10 s"
  return 1
}

slurm_cluster_wait_idle() {
  local node=$1 dir=$2 state
  for _ in $(seq 1 120); do
    state=$(sinfo --noheader --nodes="$node" --format=%t 2>/dev/null | head -n 1)
    [[ $state == idle ]] && return 0
    sleep 0.5
  done
  slurm_cluster_log "node $node is '$state', not idle, after 60 s"
  tail -n 20 "$dir/slurmctld.log" "$dir/slurmd.log" >&2
  return 1
}

slurm_cluster_stop() {
  local pid
  for pid in "${slurm_cluster_pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${slurm_cluster_pids[@]}"; do
    for _ in $(seq 1 50); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    kill -9 "$pid" 2>/dev/null || true
  done
  slurm_cluster_pids=()
}
