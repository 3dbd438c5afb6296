#!/usr/bin/env bash
# scripts/slurm_local.sh start|stop|status|run-test [BUILD_DIR]
#
# A single-node Slurm on localhost, for testing `scalempa sweep --emit slurm` for real (.ci/run
# runs `run-test`). Everything lives in one scratch folder, $SLURM_LOCAL_DIR (default
# /tmp/scalempa-slurm): slurm.conf, cgroup.conf, an empty plugstack.conf, the munge key, the
# daemons' sockets, state, spool, logs and PID files. No systemd, no cgroups
# (proctrack/linuxproc, task/none), no accounting; munged, slurmctld and slurmd run in the
# foreground in the background of this script, each PID in its own file, and `stop` ends exactly
# those PIDs. The clients (sbatch, squeue, scontrol) find the cluster through SLURM_CONF.
#
#   start      writes the configuration, starts munged, slurmctld and slurmd (as root: slurmd
#              must be able to run jobs as the submitting user), waits until the node is idle
#   stop       ends the three daemons by PID (TERM, then KILL after 10 s)
#   status     prints `sinfo` and the PIDs
#   run-test   start (unless already running), then: a 4-point drone sweep emitted with
#              `--emit slurm --max-array-size 3` into a folder whose name holds a space and a
#              quote, on a cluster whose MaxArraySize is 3 (so the sweep is split into two
#              arrays; sbatch is shown to refuse an unsplit array of 4, and the script with its
#              --output path unquoted), submitted with sbatch, waited for, collected with
#              `sweep collect`; its results.csv must equal a local `scalempa sweep` of the same
#              file, host_* columns aside. Stops the daemons it started. BUILD_DIR (default
#              build) holds the scalempa binary. About 10 s.
#
# Needs Debian's slurm-wlm and munge (apt-get install --no-install-recommends slurm-wlm munge),
# and root (slurmd starts jobs as their user; munged is run as the munge user when it exists).
# Ports: $SLURM_LOCAL_PORT (slurmctld, default 16817) and the next one (slurmd).
set -euo pipefail
cd "$(dirname "$0")/.."

mode="${1:-}"
build="${2:-build}"
D="${SLURM_LOCAL_DIR:-/tmp/scalempa-slurm}"
port="${SLURM_LOCAL_PORT:-16817}"
max_array=3
export SLURM_CONF="$D/etc/slurm.conf"

usage() {
  echo "usage: scripts/slurm_local.sh start|stop|status|run-test [BUILD_DIR]" >&2
  exit 2
}
say() { echo "slurm_local: $*"; }
die() {
  echo "slurm_local: error: $*" >&2
  exit 1
}

need_tools() {
  local t missing=()
  for t in munged mungekey slurmctld slurmd sbatch squeue scontrol sinfo; do
    command -v "$t" > /dev/null || missing+=("$t")
  done
  ((${#missing[@]} == 0)) ||
    die "not installed: ${missing[*]} (apt-get install -y --no-install-recommends slurm-wlm munge)"
  [[ $(id -u) -eq 0 ]] || die "must run as root (slurmd starts the jobs as their user)"
}

alive() { # PIDFILE: the PID in it is a running process
  [[ -s "$1" ]] && kill -0 "$(cat "$1")" 2> /dev/null
}

running() { alive "$D/run/munged.pid" && alive "$D/run/slurmctld.pid" && alive "$D/run/slurmd.pid"; }

write_config() {
  local host cpus
  host="$(hostname -s)"
  cpus="$(nproc)"
  mkdir -p "$D/etc" "$D/run" "$D/log" "$D/state" "$D/spool" "$D/munge"
  cat > "$SLURM_CONF" << EOF
# Written by scripts/slurm_local.sh: a single-node cluster on localhost, no cgroups.
ClusterName=scalempa-local
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$D/munge/munge.socket
StateSaveLocation=$D/state
SlurmdSpoolDir=$D/spool
SlurmctldPidFile=$D/run/slurmctld.daemon.pid
SlurmdPidFile=$D/run/slurmd.daemon.pid
SlurmctldLogFile=$D/log/slurmctld.log
SlurmdLogFile=$D/log/slurmd.log
PlugStackConfig=$D/etc/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
MpiDefault=none
ReturnToService=2
MaxArraySize=$max_array
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=600
KillWait=5
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
  # Read by slurmd even without cgroup plugins; nothing here uses them.
  cat > "$D/etc/cgroup.conf" << 'EOF'
# Written by scripts/slurm_local.sh: proctrack/linuxproc and task/none use no cgroups.
CgroupAutomount=no
ConstrainCores=no
ConstrainRAMSpace=no
EOF
  : > "$D/etc/plugstack.conf"
}

start_munge() {
  local user=root
  id munge > /dev/null 2>&1 && user=munge
  [[ -s "$D/munge/munge.key" ]] || mungekey --create --keyfile="$D/munge/munge.key" --force
  chmod 755 "$D/munge" # the socket folder: munged wants it searchable by all
  chmod 600 "$D/munge/munge.key"
  chown -R "$user:" "$D/munge"
  local args=(--foreground --key-file="$D/munge/munge.key" --socket="$D/munge/munge.socket"
    --pid-file="$D/munge/munged.pid" --seed-file="$D/munge/munged.seed")
  if [[ "$user" == root ]]; then
    munged --force "${args[@]}" > "$D/log/munged.log" 2>&1 &
  else
    # setpriv keeps this script's process: $! is munged itself.
    setpriv --reuid="$user" --regid="$(id -g "$user")" --clear-groups munged "${args[@]}" \
      > "$D/log/munged.log" 2>&1 &
  fi
  echo $! > "$D/run/munged.pid"
  local i
  for ((i = 0; i < 100; i++)); do
    [[ -S "$D/munge/munge.socket" ]] && return
    alive "$D/run/munged.pid" || die "munged did not start: $(tail -n 3 "$D/log/munged.log" 2> /dev/null)"
    sleep 0.1
  done
  die "munged made no socket in 10 s"
}

start() {
  need_tools
  if running; then
    say "already running in $D"
    return
  fi
  stop quiet
  rm -rf "$D/state" "$D/spool" # a fresh cluster: no jobs of an earlier one
  write_config
  start_munge
  slurmctld -D -c -f "$SLURM_CONF" > "$D/log/slurmctld.stdout" 2>&1 &
  echo $! > "$D/run/slurmctld.pid"
  slurmd -D -f "$SLURM_CONF" -N "$(hostname -s)" > "$D/log/slurmd.stdout" 2>&1 &
  echo $! > "$D/run/slurmd.pid"
  local i state=""
  for ((i = 0; i < 300; i++)); do
    alive "$D/run/slurmctld.pid" || die "slurmctld ended: $(tail -n 5 "$D/log/slurmctld.log" 2> /dev/null)"
    alive "$D/run/slurmd.pid" || die "slurmd ended: $(tail -n 5 "$D/log/slurmd.log" 2> /dev/null)"
    state="$(sinfo -h -o '%t' 2> /dev/null | head -n1 || true)"
    if [[ "$state" == idle* ]]; then
      say "up in $D: munged $(cat "$D/run/munged.pid"), slurmctld $(cat "$D/run/slurmctld.pid"), slurmd $(cat "$D/run/slurmd.pid") (SLURM_CONF=$SLURM_CONF)"
      return
    fi
    sleep 0.1
  done
  die "the node is not idle after 30 s (state '${state}'); logs in $D/log"
}

stop_pid() { # NAME: ends the daemon whose PID is in $D/run/NAME.pid
  local file="$D/run/$1.pid" pid i
  [[ -s "$file" ]] || return 0
  pid="$(cat "$file")"
  if kill -0 "$pid" 2> /dev/null; then
    kill -TERM "$pid" 2> /dev/null || true
    for ((i = 0; i < 100; i++)); do
      kill -0 "$pid" 2> /dev/null || break
      sleep 0.1
    done
    if kill -0 "$pid" 2> /dev/null; then
      kill -KILL "$pid" 2> /dev/null || true
      say "$1 ($pid) did not end on TERM in 10 s: killed"
    fi
  fi
  rm -f "$file"
}

stop() {
  local quiet="${1:-}"
  stop_pid slurmd
  stop_pid slurmctld
  stop_pid munged
  [[ -n "$quiet" ]] || say "stopped the daemons of $D"
}

status() {
  local n
  for n in munged slurmctld slurmd; do
    if alive "$D/run/$n.pid"; then say "$n: $(cat "$D/run/$n.pid")"; else say "$n: not running"; fi
  done
  running && sinfo
}

# results.csv of a sweep folder without its host_* columns.
without_host() {
  python3 - "$1" << 'EOF'
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
keep = [i for i, c in enumerate(rows[0]) if not c.startswith("host_")]
w = csv.writer(sys.stdout, lineterminator="\n")
for r in rows:
    w.writerow([r[i] for i in keep])
EOF
}

run_test() {
  local exe
  exe="$(cd "$build" 2> /dev/null && pwd)/scalempa"
  [[ -x "$exe" ]] || die "no $build/scalempa: build it first"
  need_tools
  if ! running; then
    start
    started=1
  fi
  local work="$D/work"
  rm -rf "$work"
  mkdir -p "$work"
  # A folder name with a space and a quote: every path in the script must be quoted.
  local out="$work/sweep out/it's here"
  mkdir -p "$work/sweep out"
  cat > "$work/sweep.yaml" << EOF
base: $PWD/configs/drone.yaml
set:
  workload.tasks: 2
  workload.workspace: 40
  workload.obstacles: 10
axes:
  architecture.parallelism: [1, 2]
  workload.seed: [3, 4]
EOF
  say "local sweep"
  "$exe" sweep "$work/sweep.yaml" --out "$work/local" 2> /dev/null > /dev/null
  say "emitting for Slurm (arrays of at most $max_array tasks)"
  "$exe" sweep "$work/sweep.yaml" --out "$out" --emit slurm --max-array-size "$max_array" |
    tee "$work/emit.txt"
  local scripts=()
  mapfile -t scripts < <(find "$out" -maxdepth 1 -name 'sweep-*.slurm' | sort)
  ((${#scripts[@]} == 2)) || die "expected 2 scripts for 4 points in arrays of $max_array, got ${#scripts[@]}"
  # The limit is real: an unsplit array of the 4 points is refused by this cluster.
  sed 's/^#SBATCH --array=.*/#SBATCH --array=0-3/' "${scripts[0]}" > "$work/unsplit.slurm"
  if sbatch --test-only "$work/unsplit.slurm" > "$work/unsplit.txt" 2>&1; then
    die "sbatch accepted --array=0-3 with MaxArraySize=$max_array: the split is not tested"
  fi
  say "sbatch refuses an unsplit array: $(head -n1 "$work/unsplit.txt")"
  # And the quotes are needed: the same script with the --output path unquoted is refused.
  awk -v line="#SBATCH --output=$out/slurm-%A_%a.out" \
    '/^#SBATCH --output=/ { print line; next } { print }' "${scripts[0]}" > "$work/unquoted.slurm"
  if sbatch --test-only "$work/unquoted.slurm" > "$work/unquoted.txt" 2>&1; then
    die "sbatch accepted an unquoted --output holding a space: the quoting is not tested"
  fi
  say "sbatch refuses the --output path unquoted: $(head -n1 "$work/unquoted.txt")"
  local s id
  for s in "${scripts[@]}"; do
    id="$(sbatch --parsable "$s")"
    jobs+=("${id%%;*}")
    say "submitted $(basename "$s") as job ${id%%;*}"
  done
  local i left
  for ((i = 0; i < 1200; i++)); do
    left="$(squeue -h -j "$(IFS=,; echo "${jobs[*]}")" 2> /dev/null | wc -l)"
    ((left == 0)) && break
    sleep 0.1
  done
  ((left == 0)) || die "the jobs did not end in 120 s: $(squeue)"
  # Every array task completed with exit 0, its log in the (quoted) folder.
  local ok logs
  ok="$(for id in "${jobs[@]}"; do scontrol -o show job "$id"; done |
    grep -c 'JobState=COMPLETED .*ExitCode=0:0' || true)"
  logs="$(find "$out" -maxdepth 1 -name 'slurm-*_*.out' | wc -l)"
  if ((ok != 4 || logs != 4)); then
    for id in "${jobs[@]}"; do scontrol -o show job "$id"; done >&2
    die "expected 4 array tasks completed with exit 0 and 4 logs in the sweep folder, got $ok and $logs"
  fi
  say "collecting"
  "$exe" sweep collect "$out" || die "sweep collect: not every point is complete"
  without_host "$work/local/results.csv" > "$work/local.csv"
  without_host "$out/results.csv" > "$work/slurm.csv"
  (($(wc -l < "$work/local.csv") == 5)) || die "the local sweep's results.csv has not 4 rows"
  diff "$work/local.csv" "$work/slurm.csv" ||
    die "results.csv of the Slurm run differs from the local sweep's"
  say "ok: $(($(wc -l < "$out/results.csv") - 1)) points on Slurm, results.csv equal to the local sweep's (host_* columns aside)"
  if [[ -n "$started" ]]; then stop; fi
  started=""
}

case "$mode" in
  start) start ;;
  stop) stop ;;
  status) status ;;
  run-test)
    started="" # set once run_test started the daemons: they are stopped however it ends
    jobs=()    # the jobs it submitted: cancelled if it fails
    trap 'rc=$?
      if ((rc != 0)); then
        ((${#jobs[@]} == 0)) || scancel "${jobs[@]}" 2> /dev/null || true
        echo "slurm_local: logs in $D/log" >&2
      fi
      if [[ -n "$started" ]]; then stop; fi' EXIT
    run_test
    ;;
  *) usage ;;
esac
