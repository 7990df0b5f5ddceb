#!/bin/sh
# window.sh -- the GLFW window under Xvfb: (1) `scene view` shows the same
# pixels as the headless render (a screenshot of the window's own
# framebuffer, compared with the snapshot policy); (2) GLSL hot reload: an
# effect edited on disk while the window runs changes the picture, and a
# compile error is reported with file:line while the old program keeps
# drawing.
set -eu
. "$(dirname "$0")/prelude.sh"
. "$(dirname "$0")/support/window.sh"

# (1) window == headless
xvfb-run -a -s "-screen 0 1280x1024x24" env LD_PRELOAD="$pin" "$bin" view scenes/earth.json --after 3 \
    --screenshot "$tmp/window.png"
"$bin" render scenes/earth.json -o "$tmp/headless.png"
"$bin" compare "$tmp/headless.png" "$tmp/window.png"
echo "window: the window's screenshot matches the headless render"

# (2) hot reload: a private copy of phong, edited while the window runs.
mkdir -p "$tmp/fx"
cp -rL "$(dirname "$bin")/../lib/scene/effects/phong" "$tmp/fx/phong"
cat > "$tmp/scene.json" <<JSON
{ "camera": { "position": [0, 0, 10], "look_at": [0, 0, 0] },
  "image": { "width": 320, "height": 240 },
  "lights": [ { "position": [40, 70, 80] } ],
  "materials": { "m": { "diffuse": [0.8, 0.8, 0.8] } },
  "objects": [ { "type": "sphere", "radius": 3, "material": "m" } ] }
JSON
start_xvfb 90 140
start_view "$tmp/scene.json" --effects "$tmp/fx" --screenshot "$tmp/shot.png"
shot "$tmp/shot.png"
# Edit the fragment shader: everything lit turns red.
sed -i 's/frag_color = vec4(color \* attenuation, u_alpha_mode == 2 ? material_alpha : 1.0);/frag_color = vec4(color.r, 0.0, 0.0, 1.0);/' \
    "$tmp/fx/phong/phong.frag"
grep -q 'color.r, 0.0, 0.0' "$tmp/fx/phong/phong.frag"
for _ in $(seq 1 50); do grep -q "reloaded" "$tmp/view.log" && break; sleep 0.2; done
grep -q "reloaded 1 program" "$tmp/view.log"
shot "$tmp/shot-2.png"
if "$bin" compare "$tmp/shot.png" "$tmp/shot-2.png" >/dev/null; then
    echo "window: the picture did not change after the shader edit"; exit 1
fi
echo "window: editing phong.frag on disk changed the picture"
# A compile error: reported with file and line; the red program keeps drawing.
printf 'this is not glsl;\n' >> "$tmp/fx/phong/phong.frag"
line=$(wc -l < "$tmp/fx/phong/phong.frag")
for _ in $(seq 1 50); do grep -q "error" "$tmp/view.log" && break; sleep 0.2; done
grep "phong.frag:$line:" "$tmp/view.log" || { echo "window: no file:line error"; cat "$tmp/view.log"; exit 1; }
shot "$tmp/shot-3.png"
"$bin" compare "$tmp/shot-2.png" "$tmp/shot-3.png" >/dev/null
echo "window: a broken save is reported as phong.frag:$line and the previous program keeps drawing"
# The quality key: Q moves to the next preset ("high": 4x MSAA, finer
# spheres), which rebuilds the renderer and changes the picture. First put
# a good shader back (a rebuild compiles every program again).
save "$tmp/fx/phong/phong.frag" <"$(dirname "$bin")/../lib/scene/effects/phong/phong.frag"
for _ in $(seq 1 50); do [ "$(grep -c "reloaded" "$tmp/view.log")" -ge 2 ] && break; sleep 0.2; done
shot "$tmp/shot-4.png"
wid=$(DISPLAY=$display xdotool search --name "scene.json" | head -n 1)
[ -n "$wid" ] || { echo "window: xdotool found no window"; exit 1; }
DISPLAY=$display xdotool key --window "$wid" q
for _ in $(seq 1 50); do grep -q "quality: high" "$tmp/view.log" && break; sleep 0.2; done
grep -q "quality: high" "$tmp/view.log" || { echo "window: the Q key did nothing"; cat "$tmp/view.log"; exit 1; }
# No pause: "quality: high" is printed in the loop's turn that rebuilds the
# renderer for the preset, before its frame is drawn, and the screenshot
# asked for after it is taken in a later turn, so it shows the high preset
# (a second of waiting here was a second of the window drawing flat out,
# about 0.9 s of CPU).
shot "$tmp/shot-5.png"
if "$bin" compare "$tmp/shot-4.png" "$tmp/shot-5.png" >/dev/null; then
    echo "window: the picture did not change with the high preset"; exit 1
fi
echo "window: the Q key switched to the high preset and the picture changed"
kill "$pid"
wait "$pid" 2>/dev/null || true
kill "$xpid" 2>/dev/null || true
pid=""
xpid=""
