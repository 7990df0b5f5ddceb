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
    for o in "$@"; do
        n=${o#"$build"/obj/}; n=${n%.o}
        nm "$o" | awk -v n="$n" '$2 ~ /^[TDBR]$/ { print "D", n, $3 } $1 == "U" { print "U", n, $2 }'
    done | awk '$1 == "D" { def[$3] = $2; next } { use[++k] = $2 " " $3 }
        END { for (i = 1; i <= k; i++) { split(use[i], p, " ");
              if ((p[2] in def) && def[p[2]] != p[1]) print p[1], def[p[2]] } }' | sort -u
}

for layer in core bench app; do
    set -- "$build"/obj/"$layer"/*.o
    [ -f "$1" ] || { bad "no objects in $build/obj/$layer (make builds them)"; continue; }
    edges "$@" > "$tmp/$layer.edges"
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
