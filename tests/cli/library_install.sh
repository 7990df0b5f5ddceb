#!/bin/sh
# library_install.sh -- libscene as a user gets it: tools/install.sh into a
# temporary prefix ships the shared library (a real file, its soname's link
# and the -lscene link, relative), the archive and scene.pc; a program of
# the test's own, built against the INSTALLED tree with nothing but
# `pkg-config --cflags --libs scene`, kept outside the prefix and run from
# another folder, renders a copy of the earth through the library's API to
# a PNG byte-identical to `scene render`'s at the same size, its modules
# and effects found inside the prefix beside the library (checked with the
# dynamic loader's log). The same program linked with the archive
# (`pkg-config --static`) renders the same bytes. Run from the repository
# root (tests/run-all.sh sets SCENE_BIN, SCENE_BUILD).
#
# The shared program finds libscene through an rpath to <prefix>/lib, as a
# program built for a prefix outside the loader's search path would be
# linked: it then runs with no environment at all, which is what is tested
# (LD_LIBRARY_PATH would do as well, and would hide a missing rpath). The
# static one has the library inside itself, so only its own folder or
# SCENE_LIBDIR can say where lib/scene is: it is run with SCENE_LIBDIR.
. "$(dirname "$0")/prelude.sh"
case $build in /*) ;; *) build=$(pwd)/$build ;; esac
CC=${CC:-cc}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM
# Where lib/scene is must come from the library alone (run-all.sh sets the
# module folder for the build tree's tests).
unset SCENE_EFFECT_PATH SCENE_LIBDIR SCENE_MODULE_DIR LD_LIBRARY_PATH
prefix=$tmp/prefix
for tool in pkg-config readelf; do
    if ! command -v $tool >/dev/null 2>&1; then
        echo "skip: no $tool"
        exit 0
    fi
done
pc() { PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config "$@"; }

if sh tools/install.sh "$prefix" "$build" >"$tmp/install.log" 2>&1; then
    ok "tools/install.sh $prefix $build"
else
    bad "tools/install.sh failed: $(cat "$tmp/install.log")"
    exit 1
fi

# --- what is installed --------------------------------------------------
version=$(sed -n 's/^#define SCN_VERSION "\([0-9.]*\)".*/\1/p' core/base/version.h)
solib=$prefix/lib/libscene.so.$version
soname=$(readelf -d "$solib" 2>/dev/null | sed -n 's/.*(SONAME).*\[\(.*\)\]/\1/p')
case $soname in
libscene.so.[0-9]*) ok "lib/libscene.so.$version, soname $soname" ;;
*) bad "$solib: no soname libscene.so.N ('$soname')"; soname=libscene.so.none ;;
esac
if [ -f "$solib" ] && [ ! -L "$solib" ] && cmp -s "$solib" "$build/lib/libscene.so.$version" &&
   [ "$(readlink "$prefix/lib/$soname")" = "libscene.so.$version" ] &&
   [ "$(readlink "$prefix/lib/libscene.so")" = "libscene.so.$version" ] &&
   cmp -s "$prefix/lib/libscene.a" "$build/lib/libscene.a"; then
    ok "the library is a copy of the build's, lib/$soname and lib/libscene.so relative links to it, lib/libscene.a the build's"
else
    bad "installed library files: $(ls -l "$prefix/lib")"
fi
# The dynamic symbol table is the API (core/libscene.map): scn_* only.
others=$(nm -D --defined-only "$solib" | awk '{print $NF}' | grep -v '^scn_' | head -5)
count=$(nm -D --defined-only "$solib" | grep -c ' scn_')
if [ -z "$others" ] && [ "$count" -gt 0 ]; then
    ok "libscene.so exports $count names, every one scn_*"
else
    bad "libscene.so exports names outside scn_*: $others"
fi
if [ "$(pc --modversion scene)" = "$version" ] &&
   pc --cflags scene | grep -q -- "-I$prefix/include/scene" &&
   pc --libs scene | grep -q -- "-L$prefix/lib -lscene"; then
    ok "pkg-config scene $version: $(pc --cflags --libs scene)"
else
    bad "pkg-config scene: $(pc --modversion --cflags --libs scene 2>&1)"
fi

# --- a program of one's own ---------------------------------------------
# A sanitized build's library needs its runtime loaded first: the program
# is built with the same sanitizers (what the build's own programs do).
san=""
if readelf -d "$solib" | grep -q 'NEEDED.*libasan'; then
    san="-fsanitize=address,undefined -fno-sanitize-recover=undefined"
fi
mkdir -p "$tmp/src" "$tmp/elsewhere/bin" "$tmp/run" "$tmp/copy/textures"
cat > "$tmp/src/mine.c" <<'EOF'
/* mine SCENE WIDTH HEIGHT OUT.png: one frame of SCENE at its own time. */
#include <stdio.h>
#include <stdlib.h>

#include <libscene.h>

int main(int argc, char **argv)
{
    if (argc != 5) {
        fprintf(stderr, "usage: mine SCENE WIDTH HEIGHT OUT.png\n");
        return 2;
    }
    struct scn_session_options o = {
        .scene_path = argv[1], .width = atoi(argv[2]), .height = atoi(argv[3]), .log = stderr};
    struct scn_session s;
    struct scn_error err;
    struct scn_image img;
    if (scn_session_open(&s, &o, &err) < 0) {
        fprintf(stderr, "mine: %s\n", err.message);
        return 1;
    }
    int rc = scn_renderer_draw(s.renderer, s.scene->time, NULL, &err);
    if (rc == 0 && (rc = scn_renderer_read(s.renderer, &img, &err)) == 0) {
        rc = scn_image_write(argv[4], &img, &err);
        scn_image_free(&img);
    }
    if (rc < 0)
        fprintf(stderr, "mine: %s\n", err.message);
    scn_session_close(&s);
    return rc < 0;
}
EOF
cp scenes/earth.json "$tmp/copy/"
cp scenes/textures/planet.png "$tmp/copy/textures/"
# shellcheck disable=SC2046,SC2086
if $CC -std=c11 -Wall -Wextra -Werror $san $(pc --cflags scene) -o "$tmp/elsewhere/bin/mine" \
       "$tmp/src/mine.c" $(pc --libs scene) -Wl,-rpath,"$prefix/lib" 2>"$tmp/cc.log"; then
    ok "mine.c builds warning-free with \$(pkg-config --cflags --libs scene) and an rpath"
else
    bad "building mine.c: $(cat "$tmp/cc.log")"
fi
needed=$(readelf -d "$tmp/elsewhere/bin/mine" | sed -n 's/.*(NEEDED).*\[\(libscene[^]]*\)\].*/\1/p')
if [ "$needed" = "$soname" ]; then
    ok "mine needs $needed"
else
    bad "mine needs '$needed', not $soname"
fi

"$bin" render "$tmp/copy/earth.json" --size 160x120 -o "$tmp/ref.png" >"$tmp/ref.log" 2>&1 ||
    bad "scene render: $(cat "$tmp/ref.log")"
# Outside the prefix, so "<exe>/../lib/scene" is $tmp/elsewhere/lib/scene,
# which does not exist: the library must go by its own place.
cd "$tmp/run" || exit 1
if LD_DEBUG=files "$tmp/elsewhere/bin/mine" "$tmp/copy/earth.json" 160 120 "$tmp/run/mine.png" \
       >"$tmp/mine.log" 2>&1; then
    ok "mine renders a copy of earth.json from another folder, no environment"
else
    bad "mine failed: $(grep -v 'file=\|calling\|symbol\|binding\|^ *[0-9]*:	*$' "$tmp/mine.log" | tail -5)"
fi
cd "$root" || exit 1
if cmp -s "$tmp/ref.png" "$tmp/run/mine.png"; then
    ok "mine's PNG is byte-identical to scene render's ($(wc -c < "$tmp/ref.png") bytes, 160x120)"
else
    bad "mine's PNG differs from scene render's: $("$bin" compare "$tmp/ref.png" "$tmp/run/mine.png" 2>&1)"
fi
# What the loader opened: libscene from the prefix at start-up, the
# backend, the phong effect (the earth's) from the prefix's lib/scene.
# (A needed library's "file=" line has its bare name; its init has the path.)
lib_loaded=$(sed -n 's/.*calling init: \([^ ]*libscene[^ ]*\).*/\1/p' "$tmp/mine.log" | sort -u)
dl_loaded=$(sed -n 's/.*file=\([^ ]*\) .*dynamically loaded by.*/\1/p' "$tmp/mine.log" | sort -u)
missing=""
for need in modules/backend_osmesa.so effects/phong/phong.so; do
    echo "$dl_loaded" | grep -qx "$prefix/lib/scene/$need" || missing="$missing $need"
done
outside=$(echo "$dl_loaded" | grep '/lib/scene/' | grep -v "^$prefix/lib/scene/")
if [ "$lib_loaded" = "$prefix/lib/$soname" ] && [ -z "$missing" ] && [ -z "$outside" ]; then
    ok "loaded $soname from $prefix/lib, the backend and phong from $prefix/lib/scene, nothing from elsewhere"
else
    bad "loader: libscene '$lib_loaded'; missing:$missing; outside: $outside"
fi

# --- the archive ----------------------------------------------------------
# pkg-config --static adds what the core links (Requires.private,
# Libs.private); -l:libscene.a picks the archive beside the shared library,
# as a user asking for a static link writes it.
libs=""
for w in $(pc --static --libs scene); do
    [ "$w" = -lscene ] && w=-l:libscene.a
    libs="$libs $w"
done
# shellcheck disable=SC2046,SC2086
if $CC -std=c11 -Wall -Wextra -Werror $san $(pc --cflags scene) -o "$tmp/elsewhere/bin/mine_static" \
       "$tmp/src/mine.c" $libs 2>"$tmp/cc_static.log" &&
   ! readelf -d "$tmp/elsewhere/bin/mine_static" | grep -q 'NEEDED.*libscene'; then
    ok "mine.c links libscene.a with \$(pkg-config --static --libs scene):$libs"
else
    bad "static link: $(cat "$tmp/cc_static.log")"
fi
if SCENE_LIBDIR="$prefix/lib/scene" "$tmp/elsewhere/bin/mine_static" "$tmp/copy/earth.json" 160 120 \
       "$tmp/static.png" >"$tmp/static.log" 2>&1 && cmp -s "$tmp/ref.png" "$tmp/static.png"; then
    ok "the static program's PNG (SCENE_LIBDIR=<prefix>/lib/scene) is byte-identical too"
else
    bad "static program: $(cat "$tmp/static.log")"
fi

if [ $failures -ne 0 ]; then
    echo "library_install: $failures check(s) failed"
    exit 1
fi
echo "library_install: all checks passed"
