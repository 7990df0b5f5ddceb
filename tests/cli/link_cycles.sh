#!/bin/sh
# link_cycles.sh -- no two files of a layer call each other, directly or
# round a loop: the graph of "A.o uses a symbol B.o defines" over every
# object of core/, bench/ and app/ (as the compiler built them, so a
# declaration in a shared header hides nothing) must have no cycle. A cycle
# means neither file can be understood, tested or moved without the other;
# the cure is to move the shared piece below both (the image type below
# the codecs, the text-file reader into file_read.c, the effect traits
# below the program and mesh builders).
# tsort(1) finds the loops. A negative control adds a loop (a fake object
# that calls into core/error.o and is called by it) and must be caught.
. "$(dirname "$0")/prelude.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/scene-cycles.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT

# edges OBJ...: "USER DEFINER" for every symbol an object uses that another
# of the list defines (names as folder/file, without .o).
edges() {
    nm -A "$@" | awk -v b="$build/obj/" '
        { obj = $1; sub(/:.*/, "", obj); sub("^" b, "", obj); sub(/\.o$/, "", obj) }
        # "OBJ:ADDRESS T NAME" (defined) or "OBJ: U NAME" (used)
        $2 ~ /^[TDBR]$/ { def[$3] = obj; next }
        $2 == "U" { use[++k] = obj " " $3 }
        END { for (i = 1; i <= k; i++) { split(use[i], p, " ");
              if ((p[2] in def) && def[p[2]] != p[1]) print p[1], def[p[2]] } }' | sort -u
}

for layer in core bench app; do
    # The objects of the sources there now (a stale object of a moved or
    # deleted file must not count); modules built as their own shared
    # objects have none and are not part of the layer's graph.
    set --
    for src in $(find "$layer" -name '*.c' | sort); do
        [ -f "$build/obj/${src%.c}.o" ] && set -- "$@" "$build/obj/${src%.c}.o"
    done
    [ $# -gt 0 ] || { bad "no objects for $layer in $build/obj (make builds them)"; continue; }
    edges "$@" > "$tmp/$layer.edges"
    # A graph with no edge means the reading broke, not that all is well.
    [ -s "$tmp/$layer.edges" ] || { bad "$layer: no call edges read from nm"; continue; }
    if tsort "$tmp/$layer.edges" > /dev/null 2> "$tmp/$layer.loops"; then
        ok "$layer: no file calls round a loop ($# objects, $(wc -l < "$tmp/$layer.edges") call edges)"
    else
        bad "$layer: files that call each other round a loop (tsort):"
        sed 's/^tsort: [^:]*: input contains a loop:/  a loop:/; s/^tsort: /    /' "$tmp/$layer.loops"
    fi
done

# Negative control: a loop made on purpose must be seen.
{ cat "$tmp/core.edges"; echo "core/error core/zz_fake"; echo "core/zz_fake core/error"; } \
    > "$tmp/control.edges"
if tsort "$tmp/control.edges" > /dev/null 2> "$tmp/control.loops" &&
   ! grep -q "zz_fake" "$tmp/control.loops"; then
    bad "the control loop error <-> zz_fake was not found"
else
    xfail "FAIL: the control loop error <-> zz_fake is found"
fi
[ "$failures" -eq 0 ]
