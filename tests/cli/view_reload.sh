#!/bin/sh
# view_reload.sh -- `scene view` under Xvfb reloads its scene file on save:
# a valid edit replaces the scene (the picture changes, "reloaded scene" is
# printed), an invalid one is printed once with file:line:col and the old
# scene keeps drawing, a save of the same bytes is no change, and the title
# shows the frame time and the error. A new scene whose programs do not
# compile is refused the same way, the old scene drawing on.
set -eu
. "$(dirname "$0")/prelude.sh"
. "$(dirname "$0")/support/window.sh"
scene_with() { # scene_with R G B: the test scene with a sphere of that colour
    cat > "$tmp/scene.json.new" <<JSON
{ "camera": { "position": [0, 0, 10], "look_at": [0, 0, 0] },
  "image": { "width": 160, "height": 120 },
  "lights": [ { "position": [40, 70, 80] } ],
  "materials": { "m": { "diffuse": [$1, $2, $3] } },
  "objects": [ { "type": "sphere", "radius": 3, "material": "m" } ] }
JSON
    mv "$tmp/scene.json.new" "$tmp/scene.json" # as editors save: whole at once
}
scene_with 0.8 0.8 0.8

start_xvfb 141 190
# A private copy of phong, so that its GLSL can be broken below.
mkdir -p "$tmp/fx"
cp -rL "$(dirname "$bin")/../lib/scene/effects/phong" "$tmp/fx/phong"
start_view "$tmp/scene.json" --effects "$tmp/fx" --screenshot "$tmp/shot.png"
fail() { echo "view_reload: $*; log:"; cat "$tmp/view.log"; exit 1; }
wait_for() { # wait_for COUNT PATTERN: until the log has COUNT lines matching
    for _ in $(seq 1 50); do
        [ "$(grep -c -- "$2" "$tmp/view.log")" -ge "$1" ] && return 0
        sleep 0.2
    done
    fail "no '$2' in the log"
}
shot "$tmp/shot.png"

# A valid edit: the sphere turns red.
scene_with 0.9 0.1 0.1
wait_for 1 "^scene view: reloaded scene $tmp/scene.json\$"
# No pause: the reload is printed in the loop's turn that adopts the new
# scene, and the screenshot asked for after it is taken in a later turn,
# so it draws the new scene.
shot "$tmp/shot-2.png"
if "$bin" compare "$tmp/shot.png" "$tmp/shot-2.png" >/dev/null; then
    fail "the picture did not change after the scene edit"
fi
ok "a valid edit of the scene file is reloaded and changes the picture"

# An invalid edit: one message with file:line:col; the red scene keeps drawing.
sed 's/"radius": 3/"radius": "big"/' "$tmp/scene.json" > "$tmp/bad.json"
mv "$tmp/bad.json" "$tmp/scene.json"
wait_for 1 "^scene view: $tmp/scene.json:[0-9]*:[0-9]*: objects\[0\]\.radius: expected a number"
kill -0 "$pid" || fail "the window exited on an invalid scene"
shot "$tmp/shot-3.png"
"$bin" compare "$tmp/shot-2.png" "$tmp/shot-3.png" >/dev/null ||
    fail "the picture changed after an invalid edit"
ok "an invalid edit is reported as file:line:col and the old scene keeps drawing"

# The title: the scene, the frame time, the error.
wid=$(DISPLAY=$display xdotool search --name "scene.json" | head -n 1)
[ -n "$wid" ] || fail "xdotool found no window"
title=$(DISPLAY=$display xdotool getwindowname "$wid")
case $title in
*"scene.json - "*" ms - error: "*"expected a number"*) ok "title: $title" ;;
*) fail "the title '$title' lacks the frame time or the error" ;;
esac

# Saving the same bytes again (a new mtime) is no change: no second message.
touch "$tmp/scene.json"
sleep 1.5
[ "$(grep -c "radius: expected a number" "$tmp/view.log")" -eq 1 ] ||
    fail "the error was printed more than once for one change"
ok "an unchanged save prints nothing again"

# A valid edit after the invalid one: reloaded, the error leaves the title.
scene_with 0.1 0.1 0.9
wait_for 2 "^scene view: reloaded scene "
# The title is set as the reload is printed; the X server may show it a
# moment later: look until it has no error (at most 5 s), then judge it.
for _ in $(seq 1 50); do
    title=$(DISPLAY=$display xdotool getwindowname "$wid")
    case $title in *error*) sleep 0.1 ;; *) break ;; esac
done
case $title in
*error*) fail "the title still shows an error: $title" ;;
*" ms") ok "fixed: the title is '$title' again" ;;
*) fail "unexpected title '$title'" ;;
esac
shot "$tmp/shot-4.png"

# A valid scene whose GLSL does not compile: the new renderer is refused,
# the blue scene (its programs built before the break) draws on.
printf 'this is not glsl;\n' >> "$tmp/fx/phong/phong.frag"
wait_for 1 "phong.frag:[0-9]*:[0-9]*: error"
scene_with 0.1 0.9 0.1
wait_for 2 "phong.frag:[0-9]*:[0-9]*: error"
# The screenshot is a frame drawn after the refusal: the window lived on.
shot "$tmp/shot-5.png" || fail "no frame after a scene whose GLSL does not compile"
kill -0 "$pid" || fail "the window exited on a scene whose GLSL does not compile"
[ "$(grep -c "^scene view: reloaded scene " "$tmp/view.log")" -eq 2 ] ||
    fail "a scene whose GLSL does not compile was reported as reloaded"
"$bin" compare "$tmp/shot-4.png" "$tmp/shot-5.png" >/dev/null ||
    fail "the picture changed though the new scene's programs did not compile"
ok "a new scene whose GLSL does not compile is refused, the old one draws on"
kill "$pid"
wait "$pid" 2>/dev/null || true
pid=""
[ "$failures" -eq 0 ]
