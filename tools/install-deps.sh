#!/bin/sh
# install-deps.sh -- install the Debian packages scene needs, only those
# missing (apt-get; through sudo when not root). A no-op when all are there.
set -eu
packages="build-essential pkg-config libosmesa6-dev libegl-dev libegl1 libegl-mesa0
libgl1-mesa-dri libglfw3-dev libopenimageio-dev libcmocka-dev libfyaml-dev
libpng-dev libopenexr-dev libassimp-dev mesa-common-dev ffmpeg xvfb xauth xdotool gnuplot-nox parallel valgrind clang
libclang-rt-14-dev slurm-wlm munge"
missing=""
for p in $packages; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing="$missing $p"
    fi
done
[ -z "$missing" ] && exit 0
echo "installing:$missing"
if [ "$(id -u)" -eq 0 ]; then sudo=""; else sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
# shellcheck disable=SC2086
$sudo apt-get install -y -q --no-install-recommends $missing
