#!/bin/sh
# Sweeps on a real scheduler (issue "speed and scale"): a single-node Slurm (slurmctld and slurmd
# from Debian's packages) started in a private network namespace, whose loopback (and a veth
# pair joined only to itself) nothing outside can reach, so auth/none is safe; the reduced
# calibration's job list submitted as one job array (scripts/submit_job_list.sh) and waited
# for; the same list also run under GNU parallel; then each collected by the command that
# collects local runs. Both give the same screening table. Slurm is stopped on exit.
# Exits 77 (ctest: skipped) where Slurm, GNU parallel or a network namespace is not available.
set -eu
exe="$1"; out="$2"
skip() { echo "SKIPPED: $1"; exit 77; }
for tool in slurmctld slurmd sbatch sinfo parallel unshare ip; do
  command -v "$tool" > /dev/null || skip "$tool is not installed (bash scripts/setup.sh --with-test-tools installs it)"
done
if [ -z "${STEMCUT_IN_NETNS:-}" ]; then
  unshare -n true 2> /dev/null || skip "cannot create a private network namespace (unshare -n needs root)"
  exec unshare -n env STEMCUT_IN_NETNS=1 sh "$0" "$@"
fi
# Inside the namespace: the loopback, and a veth pair joined only to itself, whose address
# lets Slurm's resolver (AI_ADDRCONFIG wants one non-loopback address) work; nothing outside
# the namespace can reach either.
ip link set lo up
ip link add stemcut0 type veth peer name stemcut1 2> /dev/null || skip "cannot create a veth pair in the namespace"
ip addr add 10.253.0.1/30 dev stemcut0
ip addr add 10.253.0.2/30 dev stemcut1
ip link set stemcut0 up
ip link set stemcut1 up
rm -rf "$out"
D="$out/slurm"
mkdir -p "$D/state" "$D/spool"
cat > "$D/slurm.conf" <<CONF
ClusterName=stemcut-test
SlurmctldHost=localhost
SlurmctldPort=46817
SlurmdPort=46818
AuthType=auth/none
CredType=cred/none
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$D/state
SlurmdSpoolDir=$D/spool
SlurmctldPidFile=$D/slurmctld.pid
SlurmdPidFile=$D/slurmd.pid
SlurmctldLogFile=$D/slurmctld.log
SlurmdLogFile=$D/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/builtin
ReturnToService=2
MpiDefault=none
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$D/slurm.conf"
stop() {
  for p in slurmd slurmctld; do [ -f "$D/$p.pid" ] && kill "$(cat "$D/$p.pid")" 2> /dev/null || true; done
}
trap stop EXIT
timeout 30 slurmctld -i || { echo "slurmctld did not start"; cat "$D/slurmctld.log"; exit 1; }
timeout 30 slurmd -N localhost || { echo "slurmd did not start"; cat "$D/slurmd.log"; exit 1; }
up=0
for i in $(seq 30); do
  sinfo -h -o %t 2> /dev/null | grep -q idle && { up=1; break; }
  sleep 1
done
[ "$up" = 1 ] || { echo "Slurm did not come up"; cat "$D/slurmctld.log" "$D/slurmd.log"; exit 1; }
echo "Slurm up: $(sinfo -h -o '%P %D %t %C')"

calibrate() { "$exe" calibrate scenarios/tests/reduced/calibrate.toml --out "$1" --job-list "$1.txt"; }
# the job list of the first stage (the screening design), for Slurm and for GNU parallel
calibrate "$out/slurm_runs" > "$out/slurm_list.log" 2>&1
calibrate "$out/parallel_runs" > "$out/parallel_list.log" 2>&1
n=$(grep -c . "$out/slurm_runs.txt")
[ "$n" -eq 15 ] || { echo "expected 15 jobs in the list, got $n"; exit 1; }
sh scripts/submit_job_list.sh "$out/slurm_runs.txt" --wait > "$out/sbatch.log" 2>&1 || { cat "$out/sbatch.log"; exit 1; }
echo "Slurm array done: $(cat "$out/sbatch.log")"
parallel --jobs "$(nproc)" < "$out/parallel_runs.txt"
# collect: the same invocation finds the 15 runs done and goes on to the next stage's list
for w in slurm parallel; do
  calibrate "$out/${w}_runs" > "$out/${w}_collect.log" 2>&1
  done_runs=$(grep -c "already done (resumed)" "$out/${w}_collect.log" || true)
  [ "$done_runs" -eq 15 ] || { echo "$w: expected the 15 screening runs collected, got $done_runs"; cat "$out/${w}_collect.log"; exit 1; }
done
cmp "$out/slurm_runs/screening/runs.csv" "$out/parallel_runs/screening/runs.csv" \
  || { echo "the screening tables differ between Slurm and GNU parallel"; exit 1; }
echo "collected: 15 screening runs from the Slurm array and from GNU parallel, identical tables"
