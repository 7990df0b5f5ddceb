#!/bin/sh
# slurm.sh -- tools/farm/slurm-array.sh on a real Slurm: a single-node
# cluster on this machine (munged, slurmctld, slurmd from Debian's munge and
# slurm-wlm; tools/farm/README.md gives the set-up), started here with its key,
# configuration, state and logs in a temporary folder, runs a job array of
# four chunks of the pool; the frames must be byte-identical to one
# `scene render` over the whole range. The daemons are stopped by their pid
# files and the folder removed on every exit, failure included; every wait
# has a time limit. Needs root (slurmd starts jobs as their user). Run from
# the repository root after make (`make farm-test`; .ci/run runs it).
# Usage: tests/farm/slurm.sh [BUILD_DIR]
set -u
build=${1:-build}
root=$(pwd)
bin=$root/$build/bin/scene
fail() {
    echo "FAIL: slurm: $*"
    exit 1
}
[ -x "$bin" ] || fail "no $bin (run make)"
for p in munged slurmctld slurmd sbatch squeue sinfo scontrol; do
    command -v "$p" >/dev/null 2>&1 ||
        fail "$p is missing (tools/install-deps.sh installs munge and slurm-wlm)"
done
[ "$(id -u)" -eq 0 ] || fail "needs root: slurmd runs as root to start jobs as their user"

T=$(mktemp -d "${TMPDIR:-/tmp}/slurm-test.XXXXXX") || exit 1
chmod 755 "$T"
# Stop what was started: the job (its tasks with it) while the controller
# still answers, then the daemons in reverse order by pid file (slurmctld
# takes a few seconds to save its state), then the folder.
job=""
stop() {
    [ -n "$job" ] && scancel "$job" 2>/dev/null
    for d in slurmd slurmctld munged; do
        if [ -f "$T/$d.pid" ]; then
            pid=$(cat "$T/$d.pid")
            kill "$pid" 2>/dev/null
            i=0
            while kill -0 "$pid" 2>/dev/null && [ "$i" -lt 50 ]; do
                sleep 0.1
                i=$((i + 1))
            done
            kill -9 "$pid" 2>/dev/null
        fi
    done
    rm -rf "$T"
}
trap stop EXIT
trap 'exit 1' INT TERM HUP
# Poll a condition (a shell command) every 0.2 s for at most $1 seconds.
wait_for() {
    limit=$1
    shift
    n=0
    until eval "$@"; do
        n=$((n + 1))
        [ "$n" -ge $((limit * 5)) ] && return 1
        sleep 0.2
    done
}
show_logs() {
    for f in "$T"/*.log; do
        [ -f "$f" ] && { echo "--- $f"; tail -n 15 "$f"; }
    done
}

# munge: a fresh key and a private socket, so nothing in /etc is touched
# and a munged already running on this machine is left alone. munged wants
# its files owned by the user it runs as: the munge user where there is one.
mkdir -p "$T/munge"
dd if=/dev/urandom of="$T/munge/munge.key" bs=1024 count=1 2>/dev/null
chmod 700 "$T/munge"
chmod 400 "$T/munge/munge.key"
as_munge=""
if id munge >/dev/null 2>&1; then
    chown -R munge:munge "$T/munge"
    as_munge="munge"
fi
# The socket's folder must be open to all (munged checks), the key's not.
mkdir -p "$T/run"
chmod 755 "$T/run"
[ -n "$as_munge" ] && chown munge:munge "$T/run"
socket=$T/run/munge.socket
touch "$T/munged.pid" "$T/munged.log"
[ -n "$as_munge" ] && chown munge:munge "$T/munged.pid" "$T/munged.log"
munge_cmd="munged --key-file=$T/munge/munge.key --socket=$socket --pid-file=$T/munged.pid
    --log-file=$T/munged.log --seed-file=$T/munge/munge.seed"
if [ -n "$as_munge" ]; then
    # shellcheck disable=SC2086
    su -s /bin/sh munge -c "$(echo $munge_cmd)" || { show_logs; fail "munged did not start"; }
else
    # shellcheck disable=SC2086
    $munge_cmd --force || { show_logs; fail "munged did not start"; }
fi
wait_for 10 '[ -S "$socket" ] && [ -s "$T/munged.pid" ]' || { show_logs; fail "munged: no socket"; }

# slurm.conf: this host as controller and only node, no cgroups, no
# accounting, ports away from the defaults (a real Slurm may run here).
host=$(hostname -s)
cpus=$(nproc)
port=$((20000 + $$ % 20000))
mkdir -p "$T/state" "$T/spool" "$T/out" "$T/one" "$T/logs"
cat > "$T/slurm.conf" <<EOF
ClusterName=scenetest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=farm Nodes=$host Default=YES MaxTime=10 State=UP
EOF
export SLURM_CONF="$T/slurm.conf"
slurmctld -c -f "$SLURM_CONF" || { show_logs; fail "slurmctld did not start"; }
slurmd -f "$SLURM_CONF" || { show_logs; fail "slurmd did not start"; }
wait_for 30 'sinfo -h -o %T 2>/dev/null | grep -q idle' ||
    { sinfo; show_logs; fail "the node did not come up idle in 30 s"; }
echo "slurm: $(sinfo --version), node $host idle ($cpus CPUs), conf in a temporary folder"

# The pool, frames 0..7 at a small size: four chunks, one per array task.
scene=scenes/pool.json
frames=0:7
opts="--size 160x120 --fps 24"
# shellcheck disable=SC2086
job=$(SCENE_BIN=$bin sbatch --parsable --array=0-3 --chdir="$root" \
          --output="$T/logs/task_%a.log" "$root/tools/farm/slurm-array.sh" \
          "$scene" "$frames" "$T/out/pool_%04d.png" $opts) ||
    { show_logs; fail "sbatch refused the job array"; }
job=${job%%;*}
echo "slurm: submitted job array $job (4 tasks, frames $frames of $scene)"
wait_for 120 '[ -z "$(squeue -h -j "$job" 2>/dev/null)" ]' ||
    { squeue; show_logs; fail "the job array did not finish in 120 s"; }
states=$(scontrol -o show job "$job" 2>/dev/null |
             sed -n 's/.*ArrayTaskId=\([0-9]*\) .*JobState=\([A-Z_]*\) .*ExitCode=\([0-9:]*\) .*/task \1: \2 exit \3/p' |
             sort)
echo "$states"
cat "$T"/logs/task_*.log
[ "$(echo "$states" | grep -c 'COMPLETED exit 0:0')" -eq 4 ] ||
    { show_logs; fail "not all four tasks completed with exit 0"; }

# One process over the whole range, then compare every frame.
# shellcheck disable=SC2086
"$bin" render "$scene" --frames "$frames" -o "$T/one/pool_%04d.png" $opts 2>"$T/render.log" ||
    fail "scene render: $(cat "$T/render.log")"
n=0
for f in "$T"/one/pool_*.png; do
    name=$(basename "$f")
    cmp -s "$f" "$T/out/$name" || fail "$name: the Slurm task's frame differs from one process's"
    n=$((n + 1))
done
[ "$n" -eq 8 ] || fail "one process wrote $n frames, expected 8"
[ "$(ls "$T/out" | wc -l)" -eq 8 ] || fail "the array wrote $(ls "$T/out" | wc -l) frames, expected 8"
cmp -s "$T/one/pool_0000.png" "$T/one/pool_0007.png" && fail "frames 0 and 7 are equal: the pool does not animate"
echo "ok: slurm: a job array of 4 chunks of $scene ($frames) wrote 8 frames byte-identical to one process"
