#!/usr/bin/env bash
# The cluster path, tested for real: a one-node Slurm on this machine runs
# the array scripts as docs/cluster.md shows them (scripts/map_array.slurm,
# design_array.slurm, and attractors_array.slurm for JOB=basins, diagram
# and map), 4 tiles each and the merge as a dependent job
# (--dependency=afterok); each merged output must equal the single-process
# run of the same grid byte for byte (`cmp`; the map's PNG too). Called by
# .ci/test after the tests; runs alone too (about 20 s on 2 cores).
#
# Installs slurm-wlm and munge (Debian's packages) when missing; writes a
# minimal slurm.conf (one node with this machine's CPUs, proctrack/linuxproc,
# task/none, state, spool and logs under a temp folder); starts munged,
# slurmctld and slurmd itself and stops them by PID on every exit (a trap).
# The tiles ask for 1 CPU each (the scripts' 16 would never fit here).
# Quiet on success (one line); on failure it says which step failed and
# prints the daemons' and jobs' logs. Runs as root (through sudo if need
# be). Settings: STICKSLIP (the binary; `cargo build --release` when
# unset), SLURM_TEST_DEADLINE (seconds the jobs may take, default 240),
# SLURM_TEST_KEEP=1 (keep the temp folder).
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$PWD
start=$SECONDS

fail() {
    echo "test-slurm: FAILED: $*" >&2
    exit 1
}

# The binary under test, built first (as the caller, not as root).
if [ -z "${STICKSLIP:-}" ]; then
    cargo build --release --quiet --bin stickslip || fail "cargo build --release --bin stickslip"
    STICKSLIP=$repo/target/release/stickslip
fi
bin=$(command -v "$STICKSLIP") || fail "no binary at $STICKSLIP"
[ -x "$bin" ] || fail "no binary at $STICKSLIP"
STICKSLIP=$(realpath "$bin")
export STICKSLIP

# The daemons and apt-get want root: through sudo when the caller is not.
if [ "$(id -u)" != 0 ]; then
    command -v sudo >/dev/null 2>&1 || fail "needs root (it starts munged, slurmctld and slurmd)"
    exec sudo STICKSLIP="$STICKSLIP" SLURM_TEST_DEADLINE="${SLURM_TEST_DEADLINE:-}" \
        SLURM_TEST_KEEP="${SLURM_TEST_KEEP:-}" PATH="$PATH" "$repo/scripts/test-slurm.sh" "$@"
fi

# What the cluster needs, from Debian's packages. A service the packages
# would start on install is held back by policy-rc.d (ours, only for the
# install, when the machine has none): this script starts its own daemons.
missing=()
for cmd in sbatch squeue scontrol scancel sinfo slurmctld slurmd; do
    command -v "$cmd" >/dev/null 2>&1 || { missing+=(slurm-wlm); break; }
done
command -v munged >/dev/null 2>&1 || missing+=(munge)
if [ ${#missing[@]} -gt 0 ]; then
    echo "test-slurm: installing: ${missing[*]}"
    policy=""
    if [ ! -e /usr/sbin/policy-rc.d ]; then
        policy=/usr/sbin/policy-rc.d
        printf '#!/bin/sh\nexit 101\n' > "$policy"
        chmod 755 "$policy"
    fi
    status=0
    apt_log=$(mktemp)
    {
        # Waits for a dpkg lock another install holds, rather than failing.
        apt-get -o DPkg::Lock::Timeout=300 update -qq &&
            DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=300 install -y -qq \
                --no-install-recommends "${missing[@]}" </dev/null
    } >"$apt_log" 2>&1 || status=$?
    [ -z "$policy" ] || rm -f "$policy"
    if [ "$status" != 0 ]; then
        cat "$apt_log" >&2
        rm -f "$apt_log"
        fail "apt-get install ${missing[*]} (exit $status)"
    fi
    rm -f "$apt_log"
fi

work=$(mktemp -d /tmp/stickslip-slurm.XXXXXX)
chmod 700 "$work"
mkdir -p "$work"/{munge,state,spool,logs,out}
pids=()
ctld=""

# Stops what this script started: the jobs first (so that no slurmstepd
# outlives slurmd), then the daemons, newest first, by PID.
cleanup() {
    local code=$? pid n
    trap - EXIT INT TERM
    if [ -n "$ctld" ] && [ -n "$(squeue -h -o %A 2>/dev/null)" ]; then
        # shellcheck disable=SC2046
        scancel $(squeue -h -o %A) 2>/dev/null || true
        for _ in $(seq 50); do
            [ -z "$(squeue -h -o %A 2>/dev/null)" ] && break
            sleep 0.2
        done
    fi
    for ((n = ${#pids[@]} - 1; n >= 0; n--)); do
        pid=${pids[n]}
        kill -TERM "$pid" 2>/dev/null || continue
        for _ in $(seq 50); do
            kill -0 "$pid" 2>/dev/null || break
            sleep 0.2
        done
        kill -KILL "$pid" 2>/dev/null || true
        wait "$pid" 2>/dev/null || true
    done
    # A job's slurmstepd may take a moment to exit after its job.
    for _ in $(seq 50); do
        pgrep -x slurmstepd >/dev/null || break
        sleep 0.2
    done
    if [ "$code" != 0 ] || [ -n "${SLURM_TEST_KEEP:-}" ]; then
        echo "test-slurm: logs kept in $work" >&2
    else
        rm -rf "$work"
    fi
    exit "$code"
}
trap cleanup EXIT
trap 'echo "test-slurm: interrupted" >&2; exit 130' INT TERM

# Prints the daemons' and jobs' logs, then fails with the message.
fail_logs() {
    local f
    for f in "$work"/*.log "$work"/logs/*.log; do
        [ -f "$f" ] || continue
        [ -s "$f" ] || continue
        echo "--- $f (last 20 lines)" >&2
        tail -n 20 "$f" >&2
    done
    fail "$@"
}

# Waits up to $1 seconds for the command after it to succeed.
wait_for() {
    local limit=$1 t0=$SECONDS
    shift
    until "$@" >/dev/null 2>&1; do
        [ $((SECONDS - t0)) -lt "$limit" ] || return 1
        sleep 0.2
    done
}

# A free TCP port on localhost, from a random start (no listener answers).
free_port() {
    local p=$((20000 + RANDOM % 20000))
    while (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; do p=$((p + 1)); done
    echo "$p"
}

host=$(hostname -s)
cpus=$(nproc)
socket=$work/munge/munge.socket
ctld_port=$(free_port)
slurmd_port=$ctld_port
while [ "$slurmd_port" = "$ctld_port" ]; do slurmd_port=$(free_port); done
export SLURM_CONF=$work/slurm.conf
# Beyond the minimum: the node as declared whatever slurmd detects
# (config_overrides), CPUs the only consumable (CR_CPU: two 1-CPU tiles run
# at once), a merge whose tiles failed cancelled rather than pending for
# ever (kill_invalid_depend), finished jobs kept for `scontrol show job`
# (MinJobAge), and the next job started as soon as one ends (no 3 s
# batch_sched_delay: the run took 28 s with it, 19 s without).
cat > "$SLURM_CONF" <<EOF
ClusterName=stickslip-ci
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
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
MpiDefault=none
SwitchType=switch/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SlurmdParameters=config_overrides
ReturnToService=2
DependencyParameters=kill_invalid_depend
MinJobAge=3600
KillWait=5
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=ci Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF

# munged with its own key and socket; slurm finds it through AuthInfo.
# Each daemon in its own session (setsid execs in place: $! is the daemon),
# so that a signal to this script's process group (a CI timeout, ^C) reaches
# the trap, which cancels the jobs before it stops slurmd.
head -c 1024 /dev/urandom > "$work/munge/munge.key"
chmod 400 "$work/munge/munge.key"
setsid munged -F --force --key-file="$work/munge/munge.key" --socket="$socket" \
    --pid-file="$work/munge/munged.pid" --seed-file="$work/munge/munged.seed" \
    --log-file="$work/munged.log" >"$work/munged.out" 2>&1 &
pids+=($!)
wait_for 20 test -S "$socket" || fail_logs "munged did not start"
setsid slurmctld -D -f "$SLURM_CONF" >"$work/slurmctld.out" 2>&1 &
pids+=($!)
ctld=$!
up() { scontrol ping | grep -q UP; }
wait_for 30 up || fail_logs "slurmctld did not answer"
setsid slurmd -D -f "$SLURM_CONF" -N "$host" >"$work/slurmd.out" 2>&1 &
pids+=($!)
idle() { sinfo -h -n "$host" -o %T | grep -qx idle; }
wait_for 60 idle || fail_logs "the node did not come up idle: $(sinfo -h -o '%T %E' 2>&1)"

# Submits tiles 1-4 of a script and its merge after them; the machine's
# CPUs, not the scripts' 16 per task, and logs in the temp folder.
submit() {
    local name=$1 script=$2 array
    local opts=(--parsable --cpus-per-task=1 --chdir="$work" --time=10)
    array=$(sbatch "${opts[@]}" --array=1-4 --output="$work/logs/$name-%a.log" "$script") ||
        fail_logs "sbatch $script (tiles)"
    array=${array%%;*}
    sbatch "${opts[@]}" --dependency=afterok:"$array" \
        --output="$work/logs/$name-merge.log" "$script" merge >/dev/null ||
        fail_logs "sbatch $script merge"
    cases=$((cases + 1))
}

out=$work/out
cases=0
# Small grids: a second or less of work each on 2 cores.
map_v=0.2:2.6:24
map_mu=0.05:1.1:16
MAP_V=$map_v MAP_MU=$map_mu MAP_DIR=$out/map submit map scripts/map_array.slurm
design_x="gap 0.05:0.056:3"
design_y="gamma 0.6:0.9:4"
design_flags="--v 1 --mu 0.3 --transient 10"
DESIGN_X=$design_x DESIGN_Y=$design_y DESIGN_FLAGS=$design_flags DESIGN_DIR=$out/design \
    submit design scripts/design_array.slurm
basins_flags="--v 1.5 --mu 0.55 --impact-gap 0.03 --restitution 0.5 --starts 8 --seed 2 --budget 300"
JOB=basins FLAGS=$basins_flags DIR=$out/basins submit basins scripts/attractors_array.slurm
# The attractor script's other two analyses: the diagram (merged by
# concatenation) and the map with Lyapunov exponents.
diagram_flags="--param mu --range 0.3:0.6:8 --v 1.5 --impact-gap 0.03 --restitution 0.5"
JOB=diagram FLAGS=$diagram_flags DIR=$out/diagram submit diagram scripts/attractors_array.slurm
lyapunov_flags="--v 0.2:2.6:12 --mu 0.05:1.1:8"
JOB=map FLAGS=$lyapunov_flags DIR=$out/lyapunov submit lyapunov scripts/attractors_array.slurm

# The single-process runs of the same grids, while the cluster works:
# `single NAME ARGS...` runs `stickslip ARGS...`, stdout to NAME.csv.
single=$work/single
mkdir -p "$single"
single() {
    local name=$1
    shift
    timeout 300 "$STICKSLIP" "$@" >"$single/$name.csv" 2>"$single/$name.err" ||
        fail_logs "the single $name run (stickslip $*): $(tail -n 5 "$single/$name.err")"
}
single map map --v "$map_v" --mu "$map_mu" --out "$single/map.csv" --png "$single/map.png"
# shellcheck disable=SC2086
single design design --x $design_x --y $design_y $design_flags --out "$single/design.csv"
# shellcheck disable=SC2086
single basins basins $basins_flags
# shellcheck disable=SC2086
single diagram diagram $diagram_flags --out "$single/diagram.csv"
# shellcheck disable=SC2086
single lyapunov map $lyapunov_flags --lyapunov --out "$single/lyapunov.csv"

# Every job finished, within the deadline.
deadline=${SLURM_TEST_DEADLINE:-240}
pending() { [ -n "$(squeue -h -o %i)" ]; }
t0=$SECONDS
while pending; do
    [ $((SECONDS - t0)) -lt "$deadline" ] ||
        fail_logs "jobs still queued or running after ${deadline}s: $(squeue -h -o '%i %T %r')"
    sleep 0.5
done
# Each case's 4 tiles and merge COMPLETED with exit code 0.
want=$((cases * 5))
states=$(scontrol -o show job 2>&1 || true)
done_ok=$(grep -c 'JobState=COMPLETED .* ExitCode=0:0' <<<"$states" || true)
if [ "$done_ok" != "$want" ]; then
    fail_logs "$done_ok of the $want jobs completed with exit 0; the others:$(awk '
        !/JobState=COMPLETED .* ExitCode=0:0/ {
            s = ""
            for (i = 1; i <= NF; i++)
                if ($i ~ /^(JobId|JobName|ArrayTaskId|JobState|Reason|ExitCode)=/) s = s " " $i
            printf " [%s]", substr(s, 2)
        }' <<<"$states")"
fi

# The merges equal the single runs, byte for byte.
check() {
    [ -f "$2" ] || fail_logs "$1: the merge wrote no $2"
    local diff
    diff=$(cmp "$2" "$3" 2>&1) || fail_logs "$1: the merged $(basename "$2") differs from the single run's: $diff"
}
check map "$out/map/map.csv" "$single/map.csv"
check map "$out/map/map.png" "$single/map.png"
check design "$out/design/design.csv" "$single/design.csv"
check basins "$out/basins/basins.csv" "$single/basins.csv"
check diagram "$out/diagram/diagram.csv" "$single/diagram.csv"
check lyapunov "$out/lyapunov/map.csv" "$single/lyapunov.csv"
echo "test-slurm: map, design, basins, diagram, map --lyapunov: 4 Slurm tiles merged = one run, byte for byte ($((SECONDS - start)) s)"
