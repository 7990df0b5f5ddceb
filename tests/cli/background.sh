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
if render "$tmp/colour_fx.png" "$tmp/colour_fx.json" && render "$tmp/colour_clear.png" "$tmp/colour_clear.json" &&
   render "$tmp/black_fx.png" "$tmp/black_fx.json" && render "$tmp/black_clear.png" "$tmp/black_clear.json"; then
    if "$bin" compare "$tmp/colour_clear.png" "$tmp/colour_fx.png" | grep -q "^identical"; then
        ok "color [0.2,0.4,0.6] x intensity 0.5 is exactly the clear colour [0.1,0.2,0.3]"
    else
        bad "colour background differs: $("$bin" compare "$tmp/colour_clear.png" "$tmp/colour_fx.png")"
    fi
    if "$bin" compare "$tmp/black_clear.png" "$tmp/black_fx.png" | grep -q "^identical" &&
       ! "$bin" compare "$tmp/black_clear.png" "$tmp/colour_fx.png" >/dev/null 2>&1; then
        ok "no environment and no colour: black, as a scene without a background"
    else
        bad "the default background is not black"
    fi
fi

# --- directions: three kinds of one sky agree ----------------------------
# name look_at up fov limit(1/255) kinds-to-compare
check_view() {
    name=$1
    scene "$tmp/$name.json" "$sky" "$2" "$3" "$4"
    for kind in analytic $6; do
        render "$tmp/${name}_$kind.png" "$tmp/$name.json" --set quality.environment=$kind || return 1
    done
    for kind in $6; do
        e=$(mean_error "$tmp/${name}_analytic.png" "$tmp/${name}_$kind.png")
        if below "$e" "$5"; then
            ok "$name view: $kind agrees with the analytic sky (mean error $e/255 < $5)"
        else
            bad "$name view: $kind against analytic: mean error $e/255 (limit $5)"
        fi
    done
}
# The limits leave room for what filtering does to the sky's sharp lines
# and window grids (the analytic sky is evaluated unfiltered); a frame
# mixed up between kinds puts ground where the sky is, errors near 100.
check_view horizon "[0.3, 1.2, 1]" "[0, 1, 0]" 100 6 "cubemap spheremap"
check_view sun "[0.2, 1.35, 1]" "[0, 1, 0]" 20 2 "cubemap spheremap"
check_view zenith "[0, 2, 0]" "[0, 0, 1]" 90 1 "cubemap spheremap"
# Straight down: the sphere map's singular direction; it holds the whole
# lower hemisphere in a thin ring and is blurry there by nature: checked
# for finite pixels below, not compared.
check_view nadir "[0, 0, 0]" "[0, 0, 1]" 90 10 "cubemap"

# The measure tells a mirrored world: the sun view against its mirror
# image (the camera turned to the sun's reflection in the x = 0 plane).
scene "$tmp/mirror.json" "$sky" "[-0.2, 1.35, 1]" "[0, 1, 0]" 20
if render "$tmp/mirror_cubemap.png" "$tmp/mirror.json" --set quality.environment=cubemap; then
    e=$(mean_error "$tmp/sun_analytic.png" "$tmp/mirror_cubemap.png")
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
scene "$tmp/eye.json" "$sky" "[0.2, 1.35, 1]" "[0, 1, 0]" 20 ""
if "$bin" render "$tmp/eye.json" -v -o "$tmp/eye_default.png" >"$tmp/eye.log" 2>&1 &&
   grep -qx "scene render:   environment sky: cubemap" "$tmp/eye.log"; then
    ok "a generated sky behind the scene: the background samples its cube map"
else
    bad "the background of a generated sky: $(cat "$tmp/eye.log")"
fi
if "$bin" render "$tmp/eye.json" --set quality.environment=spheremap --float --check-finite \
       -o "$tmp/eye_spheremap_float.png" >"$tmp/eye_finite.log" 2>&1 &&
   render "$tmp/eye_spheremap.png" "$tmp/eye.json" --set quality.environment=spheremap; then
    e=$(mean_error "$tmp/sun_analytic.png" "$tmp/eye_spheremap.png")
    ok "sun view on the sphere map baked for the camera: every pixel finite (mean error $e/255 against the analytic sky, at the singular rim)"
else
    bad "sun view on the sphere map baked for the camera: $(cat "$tmp/eye_finite.log")"
fi

# --- no NaN or Inf, the sphere map's singularity included ---------------
# --check-finite tests the float target's pixels before anything is written,
# whatever the file's format: these files (and eye_spheremap_float.png
# above) are PNG, read by nothing: any format would do.
for kind in spheremap cubemap analytic; do
    if "$bin" render "$tmp/nadir.json" --set quality.environment=$kind --float --check-finite \
           -o "$tmp/nadir_${kind}_float.png" >"$tmp/finite.log" 2>&1; then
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
