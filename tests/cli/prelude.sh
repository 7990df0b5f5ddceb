# prelude.sh -- the opening every tests/cli/*.sh shares, sourced first as
# `. "$(dirname "$0")/prelude.sh"`, so each script still runs alone from the
# repository root with the environment tests/run-all.sh sets (SCENE_BIN,
# SCENE_BUILD; both default to the normal build). Sets:
#   bin       the scene binary, made absolute so a script may cd
#   build     the build tree
#   root      the repository root (the folder the script was started in)
#   failures  a count that bad() raises; ok(), bad() and xfail() print one
#             line each
set -u
bin=${SCENE_BIN:-build/bin/scene}
case $bin in /*) ;; *) bin=$(pwd)/$bin ;; esac
build=${SCENE_BUILD:-build}
root=$(pwd)
failures=0
ok() { echo "ok: $*"; }
bad() { echo "FAIL: $*"; failures=$((failures + 1)); }
# fx_compile DIR NAME: the test effect DIR/NAME/NAME.c into DIR/NAME/NAME.so,
# against core/effect.h alone, with effects/README.md's one build line.
fx_compile() {
    ${CC:-cc} -shared -fPIC -fvisibility=hidden -I"$root/core" -o "$1/$2/$2.so" "$1/$2/$2.c" \
        -Wl,-z,defs || bad "building the test effect $2"
}
# xfail: a negative control came out as it must -- a check run on something
# broken or changed on purpose (a coarse mesh, a faulty shader copy, a turned
# light) failed, which shows the check can see the fault. Printed as
# "xfail: ..." (tests/run-all.sh counts these apart from the passes), with
# the "FAIL: " of the verdict it quotes dropped, so that a caught fault does
# not read as a failing test. A control whose fault is NOT caught is a bad().
xfail() { echo "xfail: $*" | sed 's/FAIL: //g'; }
