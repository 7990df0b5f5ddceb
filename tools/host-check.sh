#!/bin/sh
# host-check.sh -- what this machine offers that .ci/run's steps depend on,
# in one screen, in the first minute of a CI run: so that a host
# difference (a CPU flag valgrind needs, a missing Xvfb, Slurm or ffmpeg)
# shows before the long steps, not half an hour into them.
#
# One line a fact ("host: NAME: VALUE"). A tool a step needs that is not
# there is a "host: MISSING ..." line, and the script exits 1 after the
# report (tools/install-deps.sh should have installed it). What only
# changes how a step runs -- a CPU that makes make valgrind leave the image
# module out -- is a "host: note ..." line, never a failure.
#
# Usage: tools/host-check.sh   (from anywhere; needs no build)
set -u
cd "$(dirname "$0")/.." || exit 1
missing=""
fact() { echo "host: $1: $2"; }
need() { # need NAME WHAT-NEEDS-IT COMMAND...: the first command found
    name=$1; why=$2; shift 2
    for c in "$@"; do
        if command -v "$c" >/dev/null 2>&1; then
            fact "$name" "$(command -v "$c")"
            return 0
        fi
    done
    echo "host: MISSING $name ($*), which $why needs"
    missing="$missing $name"
    return 1
}

# --- the machine
fact os "$(. /etc/os-release 2>/dev/null && echo "${PRETTY_NAME:-?}") (kernel $(uname -r), $(uname -m))"
fact cpu "$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1), $(nproc) cores"
fact memory "$(awk '/^MemTotal/ { printf "%.1f GiB", $2 / 1048576 }' /proc/meminfo)"
fact disk "$(df -h . | awk 'NR == 2 { print $4 " free of " $2 " here" }')"
flags=$(sed -n 's/^flags[[:space:]]*: //p' /proc/cpuinfo | head -n 1)
has_flag() { case " $flags " in *" $1 "*) return 0 ;; esac; return 1; }
listed=""
for f in rdtscp avx2 avx512f; do has_flag "$f" && listed="$listed $f" || listed="$listed no-$f"; done
fact "cpu flags valgrind cares about" "${listed# }"

# --- the tools each step runs
need compiler "make (every step)" cc gcc
need valgrind "make valgrind" valgrind
need Xvfb "make test (the window tests)" Xvfb
need xvfb-run "make test (the window tests)" xvfb-run
need xdotool "make test (the window tests)" xdotool
need ffmpeg "make test (video outputs)" ffmpeg
need ffprobe "make test (video outputs)" ffprobe
need parallel "make test (the GNU parallel farm script)" parallel
need slurmctld "make farm-test" slurmctld
need slurmd "make farm-test" slurmd
need sbatch "make farm-test" sbatch
need munged "make farm-test" munged
need clang "make fuzz (libFuzzer)" clang
command -v python3 >/dev/null 2>&1 && fact python3 "$(command -v python3)" ||
    echo "host: note: no python3: the tests that write damaged files with it skip"

if command -v valgrind >/dev/null 2>&1; then
    fact "valgrind version" "$(valgrind --version)"
fi
if command -v slurmd >/dev/null 2>&1; then
    # slurmd -V needs no configuration (sbatch --version wants a controller).
    fact "slurm version" "$(slurmd -V 2>/dev/null)"
fi
if command -v ffmpeg >/dev/null 2>&1; then
    fact "ffmpeg version" "$(ffmpeg -version 2>/dev/null | head -n 1)"
fi

# --- can valgrind run OpenImageIO's start-up code here? The same question
# tools/valgrind-unit.sh's probe asks of the built image module, asked of
# the system library before anything is built: a CPU without rdtscp makes
# libhwy's initialiser (OpenImageIO -> libjxl -> libhwy) refuse to run.
if command -v valgrind >/dev/null 2>&1 && command -v cc >/dev/null 2>&1; then
    libdir=$(pkg-config --variable=libdir OpenImageIO 2>/dev/null)
    lib=""
    [ -n "$libdir" ] && lib=$(ls "$libdir"/libOpenImageIO.so.[0-9]* 2>/dev/null | head -n 1)
    tmp=$(mktemp -d "${TMPDIR:-/tmp}/scene-host-check.XXXXXX") || exit 1
    if [ -z "$lib" ]; then
        echo "host: note: OpenImageIO is not installed, so valgrind's start-up check of it is not made"
    elif ! cc -o "$tmp/probe" tests/valgrind/dlopen_probe.c -ldl 2>"$tmp/cc.log"; then
        echo "host: MISSING a working compiler for tests/valgrind/dlopen_probe.c ($(head -n 1 "$tmp/cc.log"))"
        missing="$missing probe"
    elif valgrind --tool=none --log-file="$tmp/log" "$tmp/probe" "$lib" >/dev/null 2>&1; then
        fact "valgrind runs OpenImageIO's start-up code" "yes"
    else
        where=$(sed -n '/Unrecognised instruction at address/{n;s/^==[0-9]*== *at 0x[0-9A-Fa-f]*: //;p;q;}' "$tmp/log")
        bytes=$(sed -n 's/^vex amd64->IR: unhandled instruction bytes: //p' "$tmp/log" | head -n 1)
        if [ -n "$where" ]; then
            echo "host: note: valgrind cannot run OpenImageIO's start-up code here: $where executes the bytes ${bytes:-?}; make valgrind will leave the image module out (tools/valgrind-unit.sh)"
        else
            echo "host: note: OpenImageIO does not load under valgrind here (log: $(tail -n 1 "$tmp/log")); make valgrind's probe will tell more"
        fi
    fi
    rm -rf "$tmp"
fi

if [ -n "$missing" ]; then
    echo "host-check: missing:$missing (tools/install-deps.sh installs them)" >&2
    exit 1
fi
echo "host-check: every tool the CI steps need is here"
