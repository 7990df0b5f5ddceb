#!/bin/sh
# install.sh -- copy a build into an installation prefix (`make install`).
#
# Usage: tools/install.sh DEST BUILD_DIR
#   DEST       where to install: "$(DESTDIR)$(PREFIX)", e.g. /usr/local
#   BUILD_DIR  the build tree (build/), as `make` left it
#
# Installs
#   DEST/bin/scene                          the binary (a real file)
#   DEST/lib/libscene.so.<version>          the library (libscene.h's), with its
#   DEST/lib/libscene.so.<soname version>     soname's link and the link -lscene
#   DEST/lib/libscene.so                      finds (relative links)
#   DEST/lib/libscene.a                     the same library as an archive
#   DEST/lib/scene/modules/*.so             backends, the image and model modules
#   DEST/lib/scene/effects/<name>/          <name>.so, its GLSL and README.md
#   DEST/lib/scene/glsl/*.glsl              the core's GLSL snippets
#   DEST/include/scene/effect.h             the plugin contract
#   DEST/include/scene/libscene.h           the library's public header (+ what it includes)
#   DEST/lib/pkgconfig/scene-effect.pc      Cflags: -I${includedir}/scene
#   DEST/lib/pkgconfig/scene.pc             the same, and Libs: -L${libdir} -lscene
#   DEST/share/doc/scene/                   README.md, effects/README.md
# The build tree links GLSL and READMEs to the sources (for hot reload);
# everything here is a real copy (cp -L), so the installation does not
# depend on the source tree; the library's two links are the only links.
# The installed binary finds lib/scene relative to itself (<prefix>/bin/scene
# -> <prefix>/lib/scene), the library relative to itself (<prefix>/lib/
# libscene.so.* -> <prefix>/lib/scene), so nothing records the prefix but
# the pkg-config files, whose prefix is DEST without $DESTDIR (make passes
# its command-line variables in the environment).
set -eu

die() {
    echo "install.sh: $*" >&2
    exit 1
}

[ $# -eq 2 ] || die "usage: tools/install.sh DEST BUILD_DIR"
dest=$1
build=$2
src=$(cd "$(dirname "$0")/.." && pwd)
[ -n "$dest" ] || die "empty destination"

# Validate before copying anything: a half-installed tree helps no one.
[ -f "$build/bin/scene" ] && [ -x "$build/bin/scene" ] ||
    die "$build/bin/scene: no binary (run make first)"
lib=$build/lib/scene
for d in "$lib/modules" "$lib/effects" "$lib/glsl"; do
    [ -d "$d" ] || die "$d: missing (run make first)"
done
header=$build/include/scene/effect.h
[ -f "$header" ] || header=$src/core/effect.h
[ -f "$header" ] || die "no effect.h in $build/include/scene or $src/core"
[ -f "$src/effects/README.md" ] || die "$src/effects/README.md: missing"
[ -f "$build/lib/libscene.a" ] || die "$build/lib/libscene.a: missing (run make first)"
[ -f "$build/lib/pkgconfig/scene.pc" ] || die "$build/lib/pkgconfig/scene.pc: missing (run make first)"
# The shared library: the one real file, and the soname it was linked with
# (libscene.so.<soname version>, a link to it in the build tree).
set -- "$build"/lib/libscene.so.*.*.*
[ -f "$1" ] && [ ! -L "$1" ] && [ $# -eq 1 ] ||
    die "$build/lib: not one libscene.so.<version> (run make first)"
solib=$1
soname=""
for l in "$build"/lib/libscene.so.*; do
    [ -L "$l" ] && [ "$(readlink "$l")" = "$(basename "$solib")" ] && soname=$(basename "$l")
done
[ -n "$soname" ] || die "$build/lib: no soname link to $(basename "$solib") (run make first)"
set -- "$lib"/modules/*.so
[ -f "$1" ] || die "$lib/modules: no modules (run make first)"
set -- "$lib"/effects/*/
[ -d "$1" ] || die "$lib/effects: no effects (run make first)"

# The ABI version from the header, for the pkg-config file.
major=$(sed -n 's/^#define FX_ABI_MAJOR \([0-9][0-9]*\).*/\1/p' "$header")
minor=$(sed -n 's/^#define FX_ABI_MINOR \([0-9][0-9]*\).*/\1/p' "$header")
[ -n "$major" ] && [ -n "$minor" ] || die "$header: no FX_ABI_MAJOR/FX_ABI_MINOR"

# copy MODE SOURCE TARGET: a real file (symlinks followed), written beside
# the target first and renamed, so a reader never sees half a file.
copy() {
    cp -L "$2" "$3.tmp.$$"
    chmod "$1" "$3.tmp.$$"
    mv -f "$3.tmp.$$" "$3"
}

mkdir -p "$dest/bin" "$dest/lib/scene/modules" "$dest/lib/scene/effects" \
    "$dest/lib/scene/glsl" "$dest/include/scene" "$dest/lib/pkgconfig" \
    "$dest/share/doc/scene/effects"

copy 755 "$build/bin/scene" "$dest/bin/scene"
echo "  bin/scene"

copy 755 "$solib" "$dest/lib/$(basename "$solib")"
# Relative links, so the prefix can move as a whole; written beside their
# name and renamed, as the files are.
for l in "$soname" libscene.so; do
    ln -sf "$(basename "$solib")" "$dest/lib/$l.tmp.$$"
    mv -f "$dest/lib/$l.tmp.$$" "$dest/lib/$l"
done
echo "  lib/$(basename "$solib") (and lib/$soname, lib/libscene.so)"
copy 644 "$build/lib/libscene.a" "$dest/lib/libscene.a"
echo "  lib/libscene.a"

for m in "$lib"/modules/*.so; do
    copy 755 "$m" "$dest/lib/scene/modules/$(basename "$m")"
    echo "  lib/scene/modules/$(basename "$m")"
done

for dir in "$lib"/effects/*/; do
    name=$(basename "$dir")
    [ -f "$dir/$name.so" ] || die "$dir: no $name.so"
    out=$dest/lib/scene/effects/$name
    mkdir -p "$out"
    # The plugin, its shaders and snippets, its README; not the build's
    # dependency files (.d).
    for f in "$dir"/*; do
        base=$(basename "$f")
        case $base in
        *.so) copy 755 "$f" "$out/$base" ;;
        *.vert | *.frag | *.glsl | *.md) copy 644 "$f" "$out/$base" ;;
        *) continue ;;
        esac
    done
    echo "  lib/scene/effects/$name/"
done

for g in "$lib"/glsl/*.glsl; do
    [ -e "$g" ] || continue
    copy 644 "$g" "$dest/lib/scene/glsl/$(basename "$g")"
done
echo "  lib/scene/glsl/"

copy 644 "$header" "$dest/include/scene/effect.h"
echo "  include/scene/effect.h"
# The library's public header and the headers it reaches (the Makefile
# puts exactly those in the build's include/scene).
for h in "$build"/include/scene/*.h; do
    [ -f "$h" ] || continue
    [ "$(basename "$h")" = effect.h ] && continue
    copy 644 "$h" "$dest/include/scene/$(basename "$h")"
done
[ -f "$build/include/scene/libscene.h" ] && echo "  include/scene/libscene.h (and the headers it includes)"

# pkg-config: the prefix the files will live at once DESTDIR is gone.
prefix=$dest
destdir=${DESTDIR:-}
if [ -n "$destdir" ]; then
    case $dest in
    "$destdir"*) prefix=${dest#"$destdir"} ;;
    esac
fi
[ -n "$prefix" ] || prefix=/
pc=$dest/lib/pkgconfig/scene-effect.pc
cat > "$pc.tmp.$$" <<EOF
# scene-effect.pc -- build a scene effect plugin against the installed
# effect.h: cc -shared -fPIC -fvisibility=hidden \$(pkg-config --cflags
# scene-effect) -o mine/mine.so mine/mine.c -Wl,-z,defs
prefix=$prefix
includedir=\${prefix}/include
effectsdir=\${prefix}/lib/scene/effects
glsldir=\${prefix}/lib/scene/glsl

Name: scene-effect
Description: the effect plugin contract of scene (effect.h, ABI $major.$minor); plugins link nothing
Version: $major.$minor
Cflags: -I\${includedir}/scene
EOF
chmod 644 "$pc.tmp.$$"
mv -f "$pc.tmp.$$" "$pc"
echo "  lib/pkgconfig/scene-effect.pc (prefix $prefix)"
# The build's scene.pc (the Makefile writes what the core links) with the
# installed prefix in place of the build tree's.
pc=$dest/lib/pkgconfig/scene.pc
sed "s|^prefix=.*|prefix=$prefix|" "$build/lib/pkgconfig/scene.pc" > "$pc.tmp.$$"
chmod 644 "$pc.tmp.$$"
mv -f "$pc.tmp.$$" "$pc"
echo "  lib/pkgconfig/scene.pc (prefix $prefix)"

for doc in README.md FEATURES.md; do
    if [ -f "$src/$doc" ]; then
        copy 644 "$src/$doc" "$dest/share/doc/scene/$doc"
        echo "  share/doc/scene/$doc"
    fi
done
copy 644 "$src/effects/README.md" "$dest/share/doc/scene/effects/README.md"
echo "  share/doc/scene/effects/README.md"
echo "installed into $dest"
