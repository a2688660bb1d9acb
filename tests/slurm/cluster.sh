# Sourced by the SLURM tests: a private one-node SLURM cluster in a temporary folder.
#
# Everything it starts (munged, slurmctld, slurmd) lives in $CLUSTER_DIR: its own munge
# key and socket, its own slurm.conf (exported as SLURM_CONF), state, spool, logs, and
# ports that were free, so it leaves any other SLURM or munge on the machine alone.
#
#   slurm_ensure_installed      installs Debian's packages if needed, else exits 77 (skip)
#   cluster_start               starts the daemons and waits for the node to be idle
#   cluster_stop                cancels jobs, stops the daemons, removes $CLUSTER_DIR
#   cluster_wait_jobs SECONDS ID...  waits until the jobs have left the queue
#   cluster_job_states ID...    prints "JOBID STATE" per job (array tasks one a line)
#   cluster_dump_logs           prints the daemons' logs (for failures)

SKIP=77
CLUSTER_NODE=thomtestnode

skip() { echo "SKIP: $*"; exit $SKIP; }

slurm_missing() {
  local b missing=()
  for b in slurmctld slurmd munged mungekey sbatch squeue sinfo scontrol; do
    command -v "$b" > /dev/null || [[ -x /usr/sbin/$b ]] || missing+=("$b")
  done
  echo "${missing[*]}"
}

slurm_ensure_installed() {
  export PATH=$PATH:/usr/sbin:/sbin
  local missing
  missing=$(slurm_missing)
  [[ -z $missing ]] && return 0
  echo "SLURM programs missing ($missing): installing Debian's slurmctld slurmd slurm-client munge"
  [[ $(id -u) == 0 ]] || skip "SLURM is not installed and installing it needs root (apt-get)"
  command -v apt-get > /dev/null || skip "SLURM is not installed and there is no apt-get"
  # Debian's maintainer scripts would start system-wide munged/slurmd: policy-rc.d
  # (exit 101 = "action forbidden") keeps them from doing so while we install.
  local policy=/usr/sbin/policy-rc.d own_policy=
  if [[ ! -e $policy ]]; then
    printf '#!/bin/sh\nexit 101\n' > "$policy" && chmod +x "$policy" && own_policy=1
  fi
  local log
  log=$(mktemp)
  local packages=(slurmctld slurmd slurm-client munge)
  if ! DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      "${packages[@]}" > "$log" 2>&1; then
    # The package lists may be missing or stale: refresh them once.
    apt-get update >> "$log" 2>&1
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      "${packages[@]}" >> "$log" 2>&1
  fi
  [[ -n $own_policy ]] && rm -f "$policy"
  missing=$(slurm_missing)
  if [[ -n $missing ]]; then
    tail -n 5 "$log"
    rm -f "$log"
    skip "could not install SLURM with apt-get (no network or no archive?); still missing: $missing"
  fi
  rm -f "$log"
}

# free_port FROM: the first TCP port >= FROM that nothing listens on or is bound to.
free_port() {
  /usr/bin/python3 - "$1" <<'EOF'
import socket, sys
port = int(sys.argv[1])
while True:
    s = socket.socket()
    # As the daemons do, so that a port lingering in TIME_WAIT counts as free.
    s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        s.bind(("", port))
        print(port)
        break
    except OSError:
        port += 1
    finally:
        s.close()
EOF
}

cluster_write_conf() {
  local dir=$1 ctld_port=$2 slurmd_port=$3 user cpus
  user=$(id -un)
  cpus=$(nproc)
  (( cpus < 2 )) && cpus=2   # two-rank slices must fit on the node
  cat > "$dir/slurm.conf" <<EOF
ClusterName=thomtest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$dir/run/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
TmpFS=$dir/tmp
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
# The node may claim more CPUs than the hardware has without being drained.
SlurmdParameters=config_overrides
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
SchedulerParameters=sched_interval=1
DependencyParameters=kill_invalid_depend
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SwitchType=switch/none
MailProg=/bin/true
KillWait=2
MinJobAge=600
NodeName=$CLUSTER_NODE NodeAddr=127.0.0.1 NodeHostname=localhost CPUs=$cpus State=UNKNOWN
PartitionName=thomtest Nodes=$CLUSTER_NODE Default=YES MaxTime=INFINITE State=UP
EOF
}

cluster_start() {
  CLUSTER_DIR=$(mktemp -d "${TMPDIR:-/tmp}/thom-slurm.XXXXXX")
  # munged insists that everyone may traverse its socket's folders and that only its
  # user may read the key.
  chmod 755 "$CLUSTER_DIR"
  mkdir -p "$CLUSTER_DIR"/{key,run,state,spool,tmp,log}
  chmod 700 "$CLUSTER_DIR/key"
  cluster_watchdog
  local ctld_port slurmd_port
  ctld_port=$(free_port 16817)
  slurmd_port=$(free_port $((ctld_port + 1)))
  cluster_write_conf "$CLUSTER_DIR" "$ctld_port" "$slurmd_port"
  export SLURM_CONF=$CLUSTER_DIR/slurm.conf
  echo "cluster in $CLUSTER_DIR (slurmctld port $ctld_port, slurmd port $slurmd_port)"

  mungekey --create --keyfile="$CLUSTER_DIR/key/munge.key" --bits=1024 \
    || { echo "FAIL: mungekey"; return 1; }
  munged --socket="$CLUSTER_DIR/run/munge.socket" --key-file="$CLUSTER_DIR/key/munge.key" \
    --pid-file="$CLUSTER_DIR/run/munged.pid" --seed-file="$CLUSTER_DIR/key/munged.seed" \
    --log-file="$CLUSTER_DIR/log/munged.log" \
    || { echo "FAIL: munged did not start"; cluster_dump_logs; return 1; }
  slurmctld -f "$SLURM_CONF" \
    || { echo "FAIL: slurmctld did not start"; cluster_dump_logs; return 1; }
  slurmd -f "$SLURM_CONF" -N "$CLUSTER_NODE" \
    || { echo "FAIL: slurmd did not start"; cluster_dump_logs; return 1; }

  local t state
  for ((t = 0; t < 60; t++)); do
    state=$(sinfo -h -n "$CLUSTER_NODE" -o %t 2> /dev/null)
    [[ $state == idle ]] && { echo "node $CLUSTER_NODE idle after ${t}/2 s"; return 0; }
    sleep 0.5
  done
  echo "FAIL: node $CLUSTER_NODE not idle after 30 s (state '$state')"
  cluster_dump_logs
  return 1
}

# ctest kills a test that overruns its TIMEOUT with SIGKILL, so no EXIT trap runs: a
# detached watchdog (not a child, so not killed with the test) stops the cluster once
# this shell has gone.
cluster_watchdog() {
  ( setsid bash -c 'source "$0"; CLUSTER_DIR=$1; export SLURM_CONF=$1/slurm.conf
      while kill -0 "$2" 2> /dev/null; do sleep 1; done; cluster_stop' \
      "${BASH_SOURCE[0]}" "$CLUSTER_DIR" $$ < /dev/null > /dev/null 2>&1 & )
}

cluster_pid() { [[ -r $CLUSTER_DIR/run/$1.pid ]] && cat "$CLUSTER_DIR/run/$1.pid"; }

# stop_pid PID: SIGTERM, then SIGKILL if it is still there after 10 s.
stop_pid() {
  local pid=$1 t
  [[ -n $pid ]] && kill -0 "$pid" 2> /dev/null || return 0
  kill -TERM "$pid" 2> /dev/null
  for ((t = 0; t < 100; t++)); do
    kill -0 "$pid" 2> /dev/null || return 0
    sleep 0.1
  done
  kill -KILL "$pid" 2> /dev/null
}

cluster_stop() {
  [[ -n ${CLUSTER_DIR:-} && -d $CLUSTER_DIR ]] || return 0
  local ctld slurmd munged jobs t
  ctld=$(cluster_pid slurmctld)
  slurmd=$(cluster_pid slurmd)
  munged=$(cluster_pid munged)
  # slurmstepd outlives slurmd by design: cancel the jobs and let their steps end first.
  if [[ -n $ctld ]] && kill -0 "$ctld" 2> /dev/null; then
    jobs=$(squeue -h -o %A 2> /dev/null | sort -u)
    if [[ -n $jobs ]]; then
      scancel $jobs 2> /dev/null
      for ((t = 0; t < 40; t++)); do
        [[ -z $(squeue -h -o %A 2> /dev/null) ]] && break
        sleep 0.5
      done
    fi
  fi
  stop_pid "$slurmd"
  stop_pid "$ctld"
  stop_pid "$munged"
  rm -rf "$CLUSTER_DIR"
  CLUSTER_DIR=
}

cluster_wait_jobs() {
  local timeout=$1 start=$SECONDS ids
  shift
  ids=$(IFS=,; echo "$*")
  while [[ -n $(squeue -h -j "$ids" -o %i 2> /dev/null) ]]; do
    if (( SECONDS - start > timeout )); then
      echo "FAIL: jobs $ids still queued after $timeout s:"
      squeue -j "$ids"
      return 1
    fi
    sleep 1
  done
  echo "jobs $ids left the queue after $((SECONDS - start)) s"
}

cluster_job_states() {
  local id
  for id in "$@"; do
    scontrol -o show job "$id" | sed -n 's/^JobId=\([0-9]*\) .*JobState=\([A-Z_]*\).*/\1 \2/p'
  done
}

cluster_dump_logs() {
  local f
  for f in "$CLUSTER_DIR"/log/*; do
    echo "----- $f (last 40 lines)"
    tail -n 40 "$f"
  done
}
