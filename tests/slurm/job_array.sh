#!/usr/bin/env bash
# The Slurm recipe of docs/sweeps.md, run on a real Slurm: starts a private single-node
# cluster on this machine (munged, slurmctld and slurmd on 127.0.0.1 and free ports, all
# state in a temporary directory, the machine's own Slurm and munge configuration untouched),
# submits examples/slurm/sweep-array.sh as a 4-task array, then examples/slurm/merge.sh with
# --dependency=afterok, and compares the merged CSV and summary byte for byte with one
# unsharded run of the same sweep.
#
#   tests/slurm/job_array.sh RNSIM SOURCE_DIR [SWEEP]
#
# Exit 77 (ctest: skipped) with the reason when Slurm or munge is not installed (tools/setup
# --slurm installs them) or when not run as root (slurmd starts the jobs as their user).
set -uo pipefail
rnsim=$(realpath "$1") src=$(realpath "$2")
sweep=$(realpath "${3:-$src/models/sweeps/paper-area.yaml}")
skip() { echo "SKIPPED: $*"; exit 77; }
for t in munged slurmctld slurmd sbatch sinfo scontrol; do
  command -v "$t" >/dev/null || skip "'$t' not found: install Slurm and munge with tools/setup --slurm (Debian: slurm-wlm munge)"
done
[ "$(id -u)" -eq 0 ] || skip "not root: this test's slurmd runs jobs as root"

d=$(mktemp -d)
chmod 755 "$d"  # munged wants its socket's directories searchable by all
pids=()
cleanup() {
  if [ "${SLURM_CONF:-}" = "$d/slurm.conf" ]; then  # the private cluster's jobs only, then its daemons
    scancel --quiet --user=root 2>/dev/null
    for _ in $(seq 50); do [ -z "$(squeue -h 2>/dev/null)" ] && break; sleep 0.1; done
  fi
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null; done
  for p in $(pgrep -x slurmstepd); do  # steps of this cluster left by an interrupted run
    ls -l "/proc/$p/fd" 2>/dev/null | grep -qF " $d/" && kill -9 "$p" 2>/dev/null
  done
  [ -z "${RNSIM_SLURM_KEEP:-}" ] && rm -rf "$d" || echo "kept $d"
}
trap cleanup EXIT
trap 'exit 143' TERM INT  # so that a ctest time-out still runs cleanup
fail() {
  echo "FAIL: $*"
  for f in "$d"/*.log "$d"/job/*.out; do [ -f "$f" ] && { echo "--- $f"; tail -n 20 "$f"; }; done
  exit 1
}
elapsed() { local ms=$((($(date +%s%N) - $1) / 1000000)); printf '%d.%03d s' $((ms / 1000)) $((ms % 1000)); }
# two distinct free ports: both sockets stay bound until both numbers are printed (another process
# can still take one before the daemons bind it; that fails the test with the daemon's log)
free_ports() {
  /usr/bin/python3 -c 'import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*(x.getsockname()[1] for x in s))'
}

# munge, with its own key and socket
mkdir -m 700 "$d/munge" "$d/state" "$d/spool"
mkdir "$d/job" "$d/shards"
head -c 1024 /dev/urandom > "$d/munge/munge.key" && chmod 400 "$d/munge/munge.key"
munged -F --key-file="$d/munge/munge.key" --socket="$d/munge.sock" --pid-file="$d/munge/munged.pid" \
       --log-file="$d/munged.log" --seed-file="$d/munge/munged.seed" >/dev/null 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$d/munge.sock" ] && break; sleep 0.1; done
[ -S "$d/munge.sock" ] || fail "munged did not start"

host=$(hostname -s)
read -r ctld_port slurmd_port < <(free_ports) || fail "could not find two free ports on 127.0.0.1"
export SLURM_CONF=$d/slurm.conf
cat > "$SLURM_CONF" <<CONF
ClusterName=rnsim-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$d/munge.sock
CredType=cred/munge
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/slurmctld.log
SlurmdLogFile=$d/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SchedulerParameters=sched_interval=1
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
MailProg=/bin/true
NodeName=rnsim-node NodeHostname=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=1000 State=UNKNOWN
PartitionName=rnsim Nodes=rnsim-node Default=YES MaxTime=10 State=UP
CONF
slurmctld -D -c -i -f "$SLURM_CONF" >/dev/null 2>&1 &
pids+=($!)
slurmd -D -N rnsim-node -f "$SLURM_CONF" >/dev/null 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  [ "$(sinfo -h -N -o %t 2>/dev/null)" = idle ] && break
  sleep 0.2
done
[ "$(sinfo -h -N -o %t 2>/dev/null)" = idle ] || fail "the node did not come up: sinfo says '$(sinfo -h -N -o %t 2>&1)'"
echo "cluster up: slurm $(sinfo -V | cut -d' ' -f2), 1 node with $(nproc) CPUs"

# the reference: one unsharded run
start=$(date +%s%N)
"$rnsim" sweep "$sweep" -q -j "$(nproc)" -o "$d/unsharded.csv" --summary "$d/unsharded.summary.txt" \
  || fail "the unsharded run"
echo "unsharded run: $(elapsed "$start")"

# the documented recipe: the array, then the merge once it is done
start=$(date +%s%N)
export SWEEP=$sweep SHARDS=$d/shards RNSIM=$rnsim OUT=$d/merged.csv
jid=$(sbatch --parsable --array=1-4 --cpus-per-task=1 --time=5 --chdir="$d" \
      --output="$d/job/sweep-%A_%a.out" "$src/examples/slurm/sweep-array.sh") || fail "sbatch of the array"
mid=$(sbatch --parsable --dependency="afterok:$jid" --time=5 --chdir="$d" \
      --output="$d/job/merge-%j.out" "$src/examples/slurm/merge.sh") || fail "sbatch of the merge"
# poll (sbatch --wait polls at growing intervals and returned ~30 s after the jobs ended)
state=
for _ in $(seq 1500); do  # at most 300 s
  info=$(scontrol -o show job "$mid" 2>/dev/null)
  state=$(grep -o 'JobState=[A-Z_]*' <<<"$info" | cut -d= -f2)
  if grep -q 'Reason=DependencyNeverSatisfied' <<<"$info"; then state="never: a task of array job $jid failed"; break; fi
  case "$state" in PENDING|CONFIGURING|RUNNING|COMPLETING|"") sleep 0.2 ;; *) break ;; esac
done
[ "$state" = COMPLETED ] || fail "the merge job $mid (after array job $jid) ended $state"
echo "array job $jid (4 tasks) + merge: $(elapsed "$start")"

ls "$d/shards" | sort -V | tr '\n' ' '; echo
n=$(ls "$d/shards" | wc -l)
[ "$n" -eq 4 ] || fail "$n shard files, expected 4"
for k in 1 2 3 4; do
  tail -n +2 "$d/shards/$(basename "$sweep" .yaml).$k.csv" | cut -d, -f1 | awk -v k="$k" '$1 % 4 != k - 1 { exit 1 }' \
    || fail "shard $k holds cases of another shard"
done
cmp "$d/merged.csv" "$d/unsharded.csv" || fail "the merged CSV differs from the unsharded run"
cmp "$d/merged.summary.txt" "$d/unsharded.summary.txt" || fail "the merged summary differs from the unsharded run"
echo "merged CSV ($(($(wc -l < "$d/merged.csv") - 1)) cases, $(wc -c < "$d/merged.csv") bytes) and summary are byte-identical to the unsharded run"
