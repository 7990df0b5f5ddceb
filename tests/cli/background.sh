#!/bin/sh
# background.sh -- the background effect shows the environment along each
# pixel's view direction, the same world whichever kind is sampled: renders
# of the analytic sky (evaluated per pixel, no texture), the baked cube map
# and a sphere map fixed in the world with the zenith at its centre
# ("spheremap_axes") must agree on views toward the horizon, the sun, the
# zenith and the nadir (that map's singular direction), while a view
# mirrored left-right must not (so the measure can tell). A generated sky's
# default sphere map is baked for the camera, its singular rim straight
# ahead: the background takes the cube map instead, and forced onto that
# sphere map it stays finite. Without an environment it is its `color`
# times `intensity`, exactly the clear colour. No pixel is NaN or infinite,
# even looking straight down a sphere map. Run from the repository root
# (tests/run-all.sh sets SCENE_BIN).
. "$(dirname "$0")/prelude.sh"
unset SCENE_EFFECT_PATH
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM

# scene FILE BACKGROUND LOOK_AT UP FOV [SKY_EXTRA]: the camera at (0, 1, 0),
# nothing in view (one speck far below), the sky generated at 512;
# SKY_EXTRA: more keys of the environment (default: the zenith-centred
# axes, a world-fixed sphere map; "" for the map baked for the camera).
zenith=', "spheremap_axes": { "center": [0, 1, 0], "up": [0, 0, -1] }'
scene() {
    extra=${6-$zenith}
    cat > "$1" <<EOF
{
  "camera": { "position": [0, 1, 0], "look_at": $3, "up": $4, "fov": $5 },
  "image": { "width": 160, "height": 120 },
  "background": $2,
  "environments": { "sky": { "generate": "sky", "size": 512$extra } },
  "materials": { "m": {} },
  "objects": [ { "type": "sphere", "center": [0, -1000, 0], "radius": 0.001, "material": "m" } ]
}
EOF
}
render() { # OUT SCENE [ARGS]
    out=$1
    shift
    "$bin" render "$@" -o "$out" >"$tmp/render.log" 2>&1 && return 0
    bad "render $*: $(cat "$tmp/render.log")"
    return 1
}
# batch DIR "SCENE..." [ARGS]: the scenes $tmp/SCENE.json rendered in one
# process (`scene render A.json B.json ... -o DIR/`: each scene read and
# drawn as a render of its own would be) into $tmp/DIR/SCENE.png, sparing a
# process start per scene (Mesa and LLVM loaded, about 0.15 s of CPU each).
# When the batch fails, each scene is rendered alone to name the culprit.
batch() {
    dir=$1
    names=$2
    shift 2
    mkdir -p "$tmp/$dir"
    files=""
    for n in $names; do files="$files $tmp/$n.json"; done
    # shellcheck disable=SC2086 # one word a scene (mktemp's folder has no blanks)
    "$bin" render $files "$@" -q -o "$tmp/$dir/" >"$tmp/render.log" 2>&1 && return 0
    for n in $names; do
        render "$tmp/$dir/$n.png" "$tmp/$n.json" "$@"
    done
}
# mean_error A B: the mean absolute error in 1/255 units, from scene compare.
mean_error() {
    "$bin" compare "$1" "$2" 2>/dev/null | sed -n 's/.* mean \([0-9.]*\)\/255.*/\1/p'
}
# below X LIMIT: X < LIMIT (decimals)
below() { awk -v x="$1" -v l="$2" 'BEGIN { exit !(x != "" && x + 0 < l + 0) }'; }

sky='{ "effect": "background", "environment": "sky" }'

# --- colour: the effect's colour equals the core's clear colour ----------
scene "$tmp/colour_fx.json" '{ "effect": "background", "color": [0.2, 0.4, 0.6], "intensity": 0.5 }' \
    "[0, 1, 1]" "[0, 1, 0]" 60
scene "$tmp/colour_clear.json" '[0.1, 0.2, 0.3]' "[0, 1, 1]" "[0, 1, 0]" 60
scene "$tmp/black_fx.json" '{ "effect": "background" }' "[0, 1, 1]" "[0, 1, 0]" 60
scene "$tmp/black_clear.json" '[0, 0, 0]' "[0, 1, 1]" "[0, 1, 0]" 60
batch colour "colour_fx colour_clear black_fx black_clear"
c=$tmp/colour
if [ -s "$c/colour_fx.png" ] && [ -s "$c/colour_clear.png" ] && [ -s "$c/black_fx.png" ] &&
   [ -s "$c/black_clear.png" ]; then
    if "$bin" compare "$c/colour_clear.png" "$c/colour_fx.png" | grep -q "^identical"; then
        ok "color [0.2,0.4,0.6] x intensity 0.5 is exactly the clear colour [0.1,0.2,0.3]"
    else
        bad "colour background differs: $("$bin" compare "$c/colour_clear.png" "$c/colour_fx.png")"
    fi
    if "$bin" compare "$c/black_clear.png" "$c/black_fx.png" | grep -q "^identical" &&
       ! "$bin" compare "$c/black_clear.png" "$c/colour_fx.png" >/dev/null 2>&1; then
        ok "no environment and no colour: black, as a scene without a background"
    else
        bad "the default background is not black"
    fi
fi

# --- directions: three kinds of one sky agree ----------------------------
# The views' scenes are written first, then each kind renders all of its
# views in one batch (with the mirrored control view below among the cube
# map's): $tmp/KIND/NAME.png.
# view name look_at up fov limit(1/255) kinds-to-compare: one line of
# $tmp/views, and the scene
: >"$tmp/views"
view() {
    scene "$tmp/$1.json" "$sky" "$2" "$3" "$4"
    echo "$1 $5 $6" >>"$tmp/views"
}
# The limits leave room for what filtering does to the sky's sharp lines
# and window grids (the analytic sky is evaluated unfiltered); a frame
# mixed up between kinds puts ground where the sky is, errors near 100.
view horizon "[0.3, 1.2, 1]" "[0, 1, 0]" 100 6 "cubemap spheremap"
view sun "[0.2, 1.35, 1]" "[0, 1, 0]" 20 2 "cubemap spheremap"
view zenith "[0, 2, 0]" "[0, 0, 1]" 90 1 "cubemap spheremap"
# Straight down: the sphere map's singular direction; it holds the whole
# lower hemisphere in a thin ring and is blurry there by nature: checked
# for finite pixels below, not compared.
view nadir "[0, 0, 0]" "[0, 0, 1]" 90 10 "cubemap"
# The measure tells a mirrored world: the sun view against its mirror
# image (the camera turned to the sun's reflection in the x = 0 plane).
scene "$tmp/mirror.json" "$sky" "[-0.2, 1.35, 1]" "[0, 1, 0]" 20
# The sphere map baked for the camera (below): its view toward the sun.
scene "$tmp/eye.json" "$sky" "[0.2, 1.35, 1]" "[0, 1, 0]" 20 ""
batch analytic "horizon sun zenith nadir" --set quality.environment=analytic
batch cubemap "horizon sun zenith nadir mirror" --set quality.environment=cubemap
batch spheremap "horizon sun zenith eye" --set quality.environment=spheremap
while read -r name limit kinds; do
    [ -s "$tmp/analytic/$name.png" ] || continue
    for kind in $kinds; do
        [ -s "$tmp/$kind/$name.png" ] || continue
        e=$(mean_error "$tmp/analytic/$name.png" "$tmp/$kind/$name.png")
        if below "$e" "$limit"; then
            ok "$name view: $kind agrees with the analytic sky (mean error $e/255 < $limit)"
        else
            bad "$name view: $kind against analytic: mean error $e/255 (limit $limit)"
        fi
    done
done <"$tmp/views"

if [ -s "$tmp/cubemap/mirror.png" ]; then
    e=$(mean_error "$tmp/analytic/sun.png" "$tmp/cubemap/mirror.png")
    if below "$e" 2; then
        bad "a mirrored view passes the measure (mean error $e/255): it cannot tell"
    else
        xfail "control: the mirrored sun view differs (mean error $e/255)"
    fi
fi

# --- the sphere map baked for the camera: its singular rim is ahead -------
# By default the background of a generated sky takes its cube map; forced
# onto the eye-space sphere map it shows the rim's thin annulus (measured,
# not bounded: the view toward the sun looks straight at the singular
# point), and every pixel is finite.
if "$bin" render "$tmp/eye.json" -v -o "$tmp/eye_default.png" >"$tmp/eye.log" 2>&1 &&
   grep -qx "scene render:   environment sky: cubemap" "$tmp/eye.log"; then
    ok "a generated sky behind the scene: the background samples its cube map"
else
    bad "the background of a generated sky: $(cat "$tmp/eye.log")"
fi
# --- no NaN or Inf, the sphere map's singularity included ---------------
# --check-finite tests the float target's pixels before anything is written,
# whatever the file's format: these files are PNG, read by nothing: any
# format would do. The two sphere-map views in one batch, each alone when
# it fails, to name the one.
# finite NAME KIND: $tmp/NAME.json with the KIND has only finite pixels
finite() {
    "$bin" render "$tmp/$1.json" --set quality.environment=$2 --float --check-finite \
        -o "$tmp/$1_$2_float.png" >"$tmp/finite.log" 2>&1
}
mkdir "$tmp/float_spheremap"
if "$bin" render "$tmp/eye.json" "$tmp/nadir.json" --set quality.environment=spheremap --float \
       --check-finite -q -o "$tmp/float_spheremap/" >"$tmp/finite.log" 2>&1; then
    eye_finite=0 nadir_finite=0
else
    finite eye spheremap
    eye_finite=$?
    cp "$tmp/finite.log" "$tmp/eye_finite.log"
    finite nadir spheremap
    nadir_finite=$?
fi
if [ "$eye_finite" -eq 0 ] && [ -s "$tmp/spheremap/eye.png" ]; then
    e=$(mean_error "$tmp/analytic/sun.png" "$tmp/spheremap/eye.png")
    ok "sun view on the sphere map baked for the camera: every pixel finite (mean error $e/255 against the analytic sky, at the singular rim)"
else
    bad "sun view on the sphere map baked for the camera: $(cat "$tmp/eye_finite.log" 2>/dev/null)"
fi
if [ "$nadir_finite" -eq 0 ]; then
    ok "straight down with the spheremap: every pixel finite"
else
    bad "straight down with the spheremap: $(cat "$tmp/finite.log")"
fi
for kind in cubemap analytic; do
    if finite nadir $kind; then
        ok "straight down with the $kind: every pixel finite"
    else
        bad "straight down with the $kind: $(cat "$tmp/finite.log")"
    fi
done

# --- the pool with a sky behind it loads the background effect -----------
if [ -f scenes/pool_sky.json ]; then
    if "$bin" render scenes/pool_sky.json -v --size 80x60 -o "$tmp/pool_sky.png" >"$tmp/pool_sky.log" 2>&1 &&
       grep -q "^scene render:   effect background (.*) from .*/background\.so \[.*\], first used by background$" \
           "$tmp/pool_sky.log" &&
       grep -qx "scene render:   environment sky: spheremap" "$tmp/pool_sky.log"; then
        ok "pool_sky: the background effect is loaded, the sky once, as the water's sphere map"
    else
        bad "pool_sky: $(cat "$tmp/pool_sky.log")"
    fi
fi

if [ $failures -ne 0 ]; then
    echo "background: $failures check(s) failed"
    exit 1
fi
echo "background: all checks passed"
