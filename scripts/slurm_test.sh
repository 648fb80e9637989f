#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Runs neuraltailor on a real one-node Slurm cluster on this machine and
# checks it against a single-machine run: installs Debian's slurm-wlm and
# munge, starts munged, slurmctld and slurmd (their own configuration, ports
# and state under a scratch folder), submits `run` and `synth` as job arrays
# of 4 tasks (scripts/slurm/neuraltailor_array.sbatch), merges the shard
# reports with `neuraltailor merge-reports`, and compares every output file
# with the same command run in one process. Stops the daemons at the end.
#
#   bash scripts/slurm_test.sh [build/apps/neuraltailor]
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
nt=$(realpath "${1:-build/apps/neuraltailor}")
[ -x "$nt" ] || { echo "slurm_test: no executable $nt (build first)" >&2; exit 2; }

packages=(slurm-wlm munge)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  echo "slurm_test: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q > /dev/null
  # The packages' own services are not wanted: the daemons are started here.
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}" > /dev/null
fi

work=$(mktemp -d /tmp/nt_slurm.XXXXXX)
chmod 755 "$work"
export SLURM_CONF=$work/slurm.conf
host=$(hostname -s)
pids=()
cleanup() {
  scancel --quiet --user="$(id -un)" 2>/dev/null || true
  for f in "$work"/slurmd.pid "$work"/slurmctld.pid "$work"/munged.pid; do
    [ -s "$f" ] && kill "$(cat "$f")" 2>/dev/null || true
  done
  sleep 1
  rm -rf "$work"
}
trap cleanup EXIT

# munge: a key of this cluster's own, and a daemon on its own socket.
mkdir -p "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chown -R munge:munge "$work/munge" 2>/dev/null || true
chmod 755 "$work/munge"
chmod 400 "$work/munge/munge.key"
socket=$work/munge/munge.socket
runuser -u munge -- /usr/sbin/munged --key-file="$work/munge/munge.key" --socket="$socket" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" --seed-file="$work/munge/munged.seed"
cp "$work/munge/munged.pid" "$work/munged.pid" 2>/dev/null || true

cpus=$(nproc)
memory=$(($(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 - 512))
cat > "$SLURM_CONF" <<EOF
ClusterName=neuraltailor-test
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
SlurmctldPort=16817
SlurmdPort=16818
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
NodeName=$host CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=60 State=UP
EOF
mkdir -p "$work/state" "$work/spool"
slurmctld
slurmd
for _ in $(seq 120); do
  sinfo -h -o %T 2>/dev/null | grep -qE "^idle" && break
  sleep 0.5
done
sinfo -h -o "%P %D %T %c" | grep -q idle || { echo "slurm_test: the node did not come up"; tail -20 "$work"/slurm*.log; exit 1; }
echo "slurm_test: cluster up ($host, $cpus CPUs)"

status=0
# Waits for a job (all tasks of an array) to end, polling twice a second
# (sbatch --wait backs off to half a minute); fails unless every task completed.
wait_for() {
  local job=$1 states
  while :; do
    states=$(scontrol -o show job "$job" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | sort -u | tr '\n' ' ')
    case "$states" in
      *PENDING* | *RUNNING* | *CONFIGURING* | *COMPLETING* | "") sleep 0.5 ;;
      *) break ;;
    esac
  done
  [ "$states" = "JobState=COMPLETED " ] || { echo "slurm_test: job $job ended $states"; return 1; }
}

# One command as a 4-task array; the same command in one process. Every file
# but the reports must be the same.
array() {
  local name=$1
  shift
  local job
  job=$(sbatch --parsable --array=0-3 --chdir="$root" --output="$work/$name-%a.log" \
    --export=ALL,NT="$nt",OUTPUT="$work/$name-sharded","$@" scripts/slurm/neuraltailor_array.sbatch)
  wait_for "$job" || {
    echo "slurm_test: the $name array failed"
    cat "$work/$name"-*.log
    return 1
  }
  echo "slurm_test: $name array $job done"
}
merge() {
  echo "slurm_test: $1: merge-reports: $("$nt" merge-reports "$work/$1-sharded")"
}
same() {
  local name=$1
  # dataset_properties.json holds the median drape time: compared below without it.
  if diff -r -q -x 'run_report*' -x '.lock*' -x dataset_properties.json "$work/$name-single" "$work/$name-sharded"; then
    echo "slurm_test: $name: the sharded outputs equal the single run's ($(find "$work/$name-single" -type f | wc -l) files)"
  else
    echo "slurm_test: $name: the sharded outputs differ from the single run's"
    return 1
  fi
  /usr/bin/python3 - "$work/$name-single/run_report.json" "$work/$name-sharded/run_report.json" <<'PY' || return 1
import json, sys
single, merged = (json.load(open(f)) for f in sys.argv[1:])
def rows(r, out):
    return [(i["input"], i["status"], i["output"].replace(out, "")) for i in r["inputs"]]
a, b = rows(single, single["output"]), rows(merged, merged["output"])
if a != b or single["counts"] != merged["counts"]:
    print("slurm_test: the merged report differs from the single run's:", single["counts"], merged["counts"])
    sys.exit(1)
print("slurm_test: the merged report lists the same", len(a), "inputs with the same status:", merged["counts"])
PY
  /usr/bin/python3 - "$work/$name-single" "$work/$name-sharded" <<'PY' || return 1
import glob, json, os, sys
single, sharded = sys.argv[1:]
for f in sorted(glob.glob(os.path.join(single, "*", "dataset_properties.json"))):
    a = json.load(open(f))
    b = json.load(open(os.path.join(sharded, os.path.relpath(f, single))))
    for d in (a, b):
        d.pop("drape_seconds_median", None)
    if a != b:
        print("slurm_test: dataset_properties.json differs:", f, a, b)
        sys.exit(1)
PY
}

array run CONFIG=configs/neuraltailor_fast.yaml,INPUT=examples && merge run || status=1
"$nt" run configs/neuraltailor_fast.yaml --input examples --output "$work/run-single" --quiet
same run || status=1

array synth COMMAND=synth,CONFIG=configs/synth/fresh_test.yaml,SYNTH_ARGS=--per-type=1 || status=1
# The dataset's split.json and per-type properties are of every shard's samples
# once all are done: one more synth over the folder (nothing left to drape) writes them.
job=$(sbatch --parsable --chdir="$root" --output="$work/synth-finish.log" \
  --wrap "$nt synth configs/synth/fresh_test.yaml --output $work/synth-sharded --per-type 1 --quiet")
wait_for "$job" || status=1
merge synth || status=1
"$nt" synth configs/synth/fresh_test.yaml --output "$work/synth-single" --per-type 1 --quiet
same synth || status=1

[ $status -eq 0 ] && echo "slurm_test: ok" || echo "slurm_test: FAILED"
exit $status
