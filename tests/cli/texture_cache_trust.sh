#!/bin/sh
# texture_cache_trust.sh -- what the texture cache trusts
# (core/image/texcache_folder.h), from the command line: under umask 000 the
# folders are made 0700 and the entries 0600; an entry another user owns is
# not read (the render is the cache-off one, -v says so once, ours replaces
# it); a shared 1777 folder is not used (one -v note); rendering with
# another user's HOME, or an XDG_CACHE_HOME under it, makes nothing there;
# and a process of another user (nobody, through setpriv) does not use
# root's cache. "Another user" is uid 65534: as root files are given to it
# with chown; without root those cases are skipped, saying so.
. "$(dirname "$0")/prelude.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
identical() { case "$("$bin" compare "$1" "$2" 2>&1)" in identical*) return 0 ;; esac; return 1; }
mode() { stat -c %a "$1"; }
# The scene: a sphere with one image file, the build's 512x512 checker
# (named by its absolute path, so that a copy of the scene elsewhere finds
# it), rather than the earth's 2048x1024 planet: what is checked is which
# entries and folders are trusted, whatever the image's size, and every
# render here that does not take the entry reads the file anew (about
# 0.1 s of CPU a render less).
tex_scene() {
    printf '{"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 40},\n "lights": [{"position": [2, 2, 2]}],\n "textures": {"t": "%s"},\n "materials": {"m": {"effect": "phong", "texture": "t"}},\n "objects": [{"type": "sphere", "material": "m", "center": [0, 0, 0], "radius": 1}]}\n' \
        "$root/scenes/textures/checker.png"
}
[ -f "$root/scenes/textures/checker.png" ] || bad "no scenes/textures/checker.png (run make)"
scene="$tmp/checker.json"
tex_scene >"$scene"
tex() { # OUT [ENV...]: the scene at 64x48 with -v, its log in OUT.log
    out=$1
    shift
    env "$@" "$bin" render -v "$scene" --size 64x48 -o "$out" 2>"$out.log"
}
tex "$tmp/off.png" SCENE_TEXTURE_CACHE=off || bad "render with the cache off failed"
cache="$tmp/made/cache"
(umask 000 && tex "$tmp/cold.png" SCENE_TEXTURE_CACHE="$cache") || bad "cold render failed"
entry=$(ls "$cache"/*.tex 2>/dev/null | head -1)
if [ -n "$entry" ] && [ "$(mode "$entry")" = 600 ] && [ "$(mode "$cache")" = 700 ] &&
   [ "$(mode "$tmp/made")" = 700 ]; then
    ok "umask 000: the entry is written 0600, the folders made 0700"
else
    bad "modes under umask 000: entry $(mode "$entry" 2>&1), folders $(mode "$tmp/made") $(mode "$cache")"
fi
note_once() { # LOG PATTERN: the pattern on exactly one line of LOG
    [ "$(grep -c "$2" "$1")" -eq 1 ]
}
if [ "$(id -u)" -ne 0 ]; then
    echo "skip: the other-user cases need root (chown to uid 65534, setpriv)"
else
    # Another user's entry in our folder: not read, replaced by ours.
    chown 65534:65534 "$entry"
    tex "$tmp/planted.png" SCENE_TEXTURE_CACHE="$cache" || bad "render over a planted entry failed"
    if note_once "$tmp/planted.png.log" "^scene render: texture cache: 1 entries not used: not this user's own, or writable by others (made again)$" &&
       grep -q "^scene render: texture cache: 0 of 1 image files from $cache$" "$tmp/planted.png.log" &&
       identical "$tmp/off.png" "$tmp/planted.png" && [ "$(stat -c %u "$entry")" = 0 ] &&
       [ "$(mode "$entry")" = 600 ]; then
        ok "an entry owned by uid 65534 is not read (one note), and ours replaces it"
    else
        bad "planted entry: $(grep 'texture cache' "$tmp/planted.png.log"); $(ls -l "$entry")"
    fi
    # Ours, but writable by others.
    chmod 666 "$entry"
    tex "$tmp/open.png" SCENE_TEXTURE_CACHE="$cache"
    note_once "$tmp/open.png.log" "texture cache: 1 entries not used" && [ "$(mode "$entry")" = 600 ] &&
        ok "an entry others may write is not read either" ||
        bad "0666 entry: $(grep 'texture cache' "$tmp/open.png.log")"
    # A shared folder, 1777, with an entry of another user's in it.
    shared="$tmp/shared"
    mkdir "$shared"
    cp "$entry" "$shared/"
    chown 65534:65534 "$shared"/*.tex
    chmod 1777 "$shared"
    tex "$tmp/shared.png" SCENE_TEXTURE_CACHE="$shared" || bad "render with a shared folder failed"
    if note_once "$tmp/shared.png.log" "^scene render: texture cache: not used: $shared is writable by its group or others$" &&
       identical "$tmp/off.png" "$tmp/shared.png" && [ "$(ls "$shared" | wc -l)" -eq 1 ]; then
        ok "a 1777 folder is not used: one note, nothing written to it"
    else
        bad "shared folder: $(grep 'texture cache' "$tmp/shared.png.log"); $(ls -la "$shared")"
    fi
    # Root rendering with another user's HOME (sudo without -H): nothing
    # made in it, not ~/.cache, with one note.
    home="$tmp/alice"
    mkdir -m 755 "$home"
    chown 65534:65534 "$home"
    tex "$tmp/home.png" HOME="$home" XDG_CACHE_HOME= SCENE_TEXTURE_CACHE= ||
        bad "render with another user's HOME failed"
    if note_once "$tmp/home.png.log" "^scene render: texture cache: not used: HOME ($home) is owned by uid 65534, not by this user: no folder is made in it$" &&
       [ -z "$(ls -A "$home")" ] && identical "$tmp/off.png" "$tmp/home.png"; then
        ok "another user's HOME: no ~/.cache made in it, one note"
    else
        bad "another user's HOME: $(grep 'texture cache' "$tmp/home.png.log"); $(ls -lA "$home")"
    fi
    # (Mesa's shader cache, not ours, makes $XDG_CACHE_HOME/mesa_shader_cache
    # there all the same: only our folder is checked.)
    tex "$tmp/xdg.png" HOME="$tmp" XDG_CACHE_HOME="$home/.cache" SCENE_TEXTURE_CACHE= ||
        bad "render with XDG_CACHE_HOME in another user's HOME failed"
    if note_once "$tmp/xdg.png.log" "^scene render: texture cache: not used: $home/.cache/scene/textures would be made in $home, which is owned by uid 65534, not by this user$" &&
       [ ! -e "$home/.cache/scene" ]; then
        ok "XDG_CACHE_HOME under another user's HOME: no cache folder made, one note"
    else
        bad "XDG under another's HOME: $(grep 'texture cache' "$tmp/xdg.png.log"); $(ls -lA "$home")"
    fi
    # A process of another user, with root's cache (reached through a
    # descriptor: the test's scratch folder is 0700 root's).
    as_user="setpriv --reuid=65534 --regid=65534 --clear-groups"
    if ! command -v setpriv >/dev/null 2>&1 ||
       ! $as_user "$bin" check scenes/earth.json >/dev/null 2>&1; then
        echo "skip: uid 65534 cannot run $bin through setpriv"
    else
        out="$tmp/nobody-out"
        mkdir "$out"
        chown 65534:65534 "$out"
        # shellcheck disable=SC2086 # as_user is a command and its arguments
        # The scene too, beside the output (the test's own copy is
        # under the 0700 scratch folder).
        tex_scene >"$out/checker.json"
        (exec 8<"$out" 9<"$cache" &&
            $as_user env SCENE_TEXTURE_CACHE=/proc/self/fd/9 "$bin" render -v /proc/self/fd/8/checker.json \
                --size 64x48 -o /proc/self/fd/8/nobody.png 2>"$tmp/nobody.log")
        if note_once "$tmp/nobody.log" "^scene render: texture cache: not used: /proc/self/fd/9 is owned by uid 0, not by this user (uid 65534)$" &&
           identical "$tmp/off.png" "$out/nobody.png"; then
            ok "uid 65534 rendering with root's cache folder does not use it: one note"
        else
            bad "as nobody: $(tail -3 "$tmp/nobody.log")"
        fi
    fi
fi
[ "$failures" -eq 0 ] && echo "texture_cache_trust: all passed"
exit "$failures"
