#!/bin/sh
# farm_parallel.sh -- the GNU parallel recipe of tools/farm/ as users run
# it: tools/farm/parallel.sh renders frames 0..7 of the pool in four chunks,
# two jobs at a time, and every frame is byte-identical to one `scene
# render` over 0..7. Skips (with the reason) only where GNU parallel is
# missing; tools/install-deps.sh installs it.
. "$(dirname "$0")/prelude.sh"
[ -x "$bin" ] || { echo "farm_parallel: no $bin (run make)"; exit 1; }
# GNU parallel is a Perl script that names itself: read first, so that
# the usual case starts no Perl just to ask (some 0.2 s of CPU); anything
# else is asked for its --version as before.
gnu_parallel() {
    p=$(command -v parallel) || return 1
    grep -q 'GNU parallel' "$p" 2>/dev/null || parallel --version 2>/dev/null | grep -q GNU
}
if ! gnu_parallel; then
    echo "skip: farm_parallel: GNU parallel is not installed (tools/install-deps.sh installs it)"
    exit 0
fi
T=$(mktemp -d "${TMPDIR:-/tmp}/farm_parallel.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM
scene=scenes/pool.json
opts="--size 160x120 --fps 24"
mkdir "$T/one" "$T/farm" "$T/with space"
# shellcheck disable=SC2086
"$bin" render "$scene" --frames 0:7 -o "$T/one/pool_%04d.png" $opts 2>"$T/log" ||
    bad "scene render --frames 0:7: $(cat "$T/log")"
# shellcheck disable=SC2086
if tools/farm/parallel.sh -j 2 -n 4 -b "$bin" "$scene" 0:7 "$T/farm/pool_%04d.png" $opts \
       2>"$T/log"; then
    ok "tools/farm/parallel.sh -j 2 -n 4 rendered 0:7"
else
    bad "tools/farm/parallel.sh: $(cat "$T/log")"
fi
same=0
for f in 0 1 2 3 4 5 6 7; do
    name=$(printf 'pool_%04d.png' "$f")
    if cmp -s "$T/one/$name" "$T/farm/$name"; then
        same=$((same + 1))
    else
        bad "$name: the chunked frame differs from one process's (or is missing)"
    fi
done
[ "$same" -eq 8 ] && ok "all 8 frames of 4 chunks on 2 jobs are byte-identical to one process"
[ "$(ls "$T/farm" | wc -l)" -eq 8 ] || bad "the farm wrote $(ls "$T/farm" | wc -l) files, expected 8"
cmp -s "$T/one/pool_0000.png" "$T/one/pool_0007.png" &&
    bad "frames 0 and 7 are equal: the pool does not animate, the comparison proves nothing"
# An output path with a space reaches scene render as one argument (one
# chunk: the path is every chunk's alike; the chunking is checked above).
# shellcheck disable=SC2086
if tools/farm/parallel.sh -j 2 -n 1 -b "$bin" "$scene" 6:7 "$T/with space/p_%04d.png" $opts \
       2>"$T/log" && cmp -s "$T/one/pool_0007.png" "$T/with space/p_0007.png"; then
    ok "an output path with a space works"
else
    bad "an output path with a space: $(cat "$T/log")"
fi
# A failing chunk fails the run.
if tools/farm/parallel.sh -j 2 -n 2 -b "$bin" "$T/missing.json" 0:1 "$T/farm/x_%04d.png" \
       2>"$T/log"; then
    bad "a scene that does not exist: parallel.sh exited 0"
else
    ok "a failing chunk makes parallel.sh fail"
fi

# The user's own text is never parallel's: a folder named '{} {#}' holds
# the scene, the output and an --effects folder; parallel would rewrite
# {} to the chunk and {#} to the job number if they reached its template
# (the scene and the effects folder would then not be found, the frames
# would land elsewhere). Two chunks of two frames: two jobs, so {#} would
# differ between them, in two scene processes rather than four.
water='{
  "camera": { "position": [0, 3, 4], "look_at": [0, 0, 0] },
  "lights": [ { "position": [5, 5, 5] } ],
  "materials": { "w": { "diffuse": [0, 0.2, 0.3], "specular": [1, 1, 1], "shininess": 20 } },
  "objects": [ { "type": "water", "scale": [3, 0.4, 3], "resolution": [16, 16], "material": "w",
                 "waves": [ { "origin": [0.4, 0.5], "falloff": 2, "amplitude": 0.3,
                              "time_rate": -18.85, "frequency": 50.27 } ] } ]
}'
braces="$T/{} {#}"
mkdir "$braces" "$braces/fx" "$T/ref"
printf '%s\n' "$water" > "$braces/w{#}.json"
small="--size 32x24 --fps 24"
# shellcheck disable=SC2086
"$bin" render "$braces/w{#}.json" --frames 0:3 -o "$T/ref/w_%04d.png" $small 2>"$T/log" ||
    bad "scene render of the water scene: $(cat "$T/log")"
# shellcheck disable=SC2086
if tools/farm/parallel.sh -j 2 -n 2 -b "$bin" "$braces/w{#}.json" 0:3 "$braces/w{}_%04d.png" \
       --effects "$braces/fx" $small 2>"$T/log"; then
    n=0
    for f in 0 1 2 3; do
        cmp -s "$T/ref/$(printf 'w_%04d.png' $f)" "$braces/$(printf 'w{}_%04d.png' $f)" && n=$((n + 1))
    done
    if [ "$n" -eq 4 ] && [ "$(ls "$braces" | wc -l)" -eq 6 ]; then
        ok "a scene, an output and an option holding '{}' and '{#}' reach scene render as typed (4 frames, nothing else written)"
    else
        bad "'{}' and '{#}' in the paths: $n of 4 frames match; the folder holds: $(ls "$braces" | tr '\n' ' ')"
    fi
else
    bad "'{}' and '{#}' in the paths: $(cat "$T/log")"
fi
# A user option ':::' is not parallel's separator: it reaches scene render
# (which refuses it as a second scene) instead of starting a new input.
if tools/farm/parallel.sh -j 1 -n 1 -b "$bin" "$braces/w{#}.json" 0:0 "$T/sep_%04d.png" ':::' \
       2>"$T/log"; then
    bad "an argument ':::': parallel.sh exited 0"
elif grep -q "render .*':::'" "$T/log"; then
    ok "an argument ':::' reaches scene render as an argument"
else
    bad "an argument ':::': $(cat "$T/log")"
fi

# A scene named '-x.json' is a scene, not an option of scene render (the
# '--' before it); parallel.sh's own '--' lets the name through getopts
# (one chunk: the name is every chunk's alike).
mkdir "$T/dash"
printf '%s\n' "$water" > "$T/dash/-x.json"
# shellcheck disable=SC2086
if (cd "$T/dash" && "$root/tools/farm/parallel.sh" -j 2 -n 1 -b "$bin" -- -x.json 0:3 'x_%04d.png' \
        $small) 2>"$T/log" &&
       cmp -s "$T/ref/w_0000.png" "$T/dash/x_0000.png" && cmp -s "$T/ref/w_0003.png" "$T/dash/x_0003.png"
then
    ok "a scene named -x.json renders (scene render gets '-- -x.json')"
else
    bad "a scene named -x.json: $(cat "$T/log")"
fi

# Its own usage line, one line, exit 2: for a missing argument, an unknown
# option, a bad range (chunks.sh's reason under parallel.sh's name, not
# chunks.sh's usage) and a bad -j.
usage_is() { # WHAT EXPECTED-TEXT ARGS...
    what=$1 want=$2
    shift 2
    tools/farm/parallel.sh "$@" >"$T/out" 2>"$T/log"
    st=$?
    if [ "$st" -eq 2 ] && [ ! -s "$T/out" ] && [ "$(wc -l <"$T/log")" -eq 1 ] &&
           grep -q "^parallel.sh: .*$want" "$T/log"; then
        ok "parallel.sh $*: $what ($(cat "$T/log"))"
    else
        bad "parallel.sh $*: $what: exit $st, '$(cat "$T/out")' '$(cat "$T/log")'"
    fi
}
usage_is "too few arguments" "usage: tools/farm/parallel.sh" "$scene" 0:7
usage_is "an unknown option" "-x: no such option; usage: tools/farm/parallel.sh" -x.json 0:7 out_%04d.png
usage_is "a range that is not FIRST:LAST" "expected FIRST:LAST" "$scene" 7 "$T/o_%04d.png"
usage_is "08 is decimal; 8:7 is backwards" "8:07: the last frame is before the first" "$scene" 08:07 "$T/o_%04d.png"
usage_is "a range past the frame limit" "too large (at most 2147483647)" "$scene" 0:9223372036854775808 "$T/o_%04d.png"
usage_is "a bad -j" "-j {}: expected a number of jobs" -j '{}' "$scene" 0:7 "$T/o_%04d.png"

# Without -b: the binary of the checkout the script is in (build/bin/scene
# after make), not `scene` on the PATH, which a fresh clone does not have.
# A copy of tools/farm in a tree whose build/bin/scene is a stand-in that
# records its call and runs the real binary.
mkdir -p "$T/tree/tools" "$T/tree/build/bin"
cp -R tools/farm "$T/tree/tools/farm"
printf '#!/bin/sh\necho called >> "%s/tree/called"\nexec "%s" "$@"\n' "$T" "$bin" > "$T/tree/build/bin/scene"
chmod 755 "$T/tree/build/bin/scene"
# shellcheck disable=SC2086
if (cd "$T/dash" && PATH=/usr/bin:/bin "$T/tree/tools/farm/parallel.sh" -j 2 -n 2 -- -x.json 0:1 \
        'd_%04d.png' $small) 2>"$T/log" &&
       [ "$(wc -l <"$T/tree/called")" -eq 2 ] && cmp -s "$T/ref/w_0001.png" "$T/dash/d_0001.png"; then
    ok "without -b, parallel.sh runs its checkout's build/bin/scene (2 chunks)"
else
    bad "without -b: $(cat "$T/log") $(cat "$T/tree/called" 2>/dev/null)"
fi

if [ "$failures" -ne 0 ]; then
    echo "farm_parallel: $failures check(s) failed"
    exit 1
fi
echo "farm_parallel: all checks passed"
