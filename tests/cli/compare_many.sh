#!/bin/sh
# compare_many.sh -- `scene compare EXPECTED ACTUAL...`: each ACTUAL compared
# with the one EXPECTED, one line each prefixed with its name; exit 0 when
# all pass, 1 when one fails, 2 when one cannot be read (the others still
# compared and printed); --diff takes one ACTUAL; one ACTUAL prints its line
# as before, unprefixed.
. "$(dirname "$0")/prelude.sh"
[ -x "$bin" ] || { echo "compare_many: no $bin (run make)"; exit 1; }
T=$(mktemp -d "${TMPDIR:-/tmp}/compare_many.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT INT TERM
scene=scenes/pool.json
"$bin" render "$scene" --size 64x48 -o "$T/ref.png" &&
    cp "$T/ref.png" "$T/same.png" &&
    # The water moves: another time is another image.
    "$bin" render "$scene" --size 64x48 --time 1 -o "$T/later.png" || { bad "renders"; exit 1; }

"$bin" compare "$T/ref.png" "$T/same.png" "$T/ref.png" >"$T/all.log" 2>&1
rc=$?
[ "$rc" -eq 0 ] && [ "$(grep -c "^$T/\(same\|ref\)\.png: identical: " "$T/all.log")" -eq 2 ] &&
    ok "two passing ACTUALs: exit 0, one prefixed line each" || bad "all pass (exit $rc): $(cat "$T/all.log")"

"$bin" compare "$T/ref.png" "$T/later.png" "$T/same.png" >"$T/one.log" 2>&1
rc=$?
[ "$rc" -eq 1 ] && grep -q "^$T/later.png: FAIL: " "$T/one.log" &&
    grep -q "^$T/same.png: identical: " "$T/one.log" &&
    ok "one failing ACTUAL: exit 1, and the one after it still compared" ||
    bad "one fails (exit $rc): $(cat "$T/one.log")"

"$bin" compare "$T/ref.png" "$T/nosuch.png" "$T/later.png" "$T/same.png" >"$T/out.log" 2>"$T/err.log"
rc=$?
[ "$rc" -eq 2 ] && [ "$(cat "$T/err.log")" = "scene compare: $T/nosuch.png: cannot open: No such file or directory" ] &&
    grep -q "^$T/later.png: FAIL: " "$T/out.log" && grep -q "^$T/same.png: identical: " "$T/out.log" &&
    ok "an unreadable ACTUAL: exit 2 over a failure, one stderr line, the rest compared" ||
    bad "unreadable (exit $rc): $(cat "$T/err.log" "$T/out.log")"

"$bin" compare "$T/ref.png" "$T/same.png" "$T/later.png" --diff "$T/d.png" >/dev/null 2>"$T/diff.log"
rc=$?
[ "$rc" -eq 2 ] && [ ! -e "$T/d.png" ] &&
    [ "$(cat "$T/diff.log")" = "scene compare: --diff writes one comparison's images: give one ACTUAL" ] &&
    ok "--diff with two ACTUALs: a usage error, no file" || bad "--diff (exit $rc): $(cat "$T/diff.log")"

line=$("$bin" compare "$T/ref.png" "$T/later.png")
rc=$?
case $line in
"FAIL: max error "*) [ "$rc" -eq 1 ] && ok "one ACTUAL: its line unprefixed, exit 1 on a failure" ||
    bad "one ACTUAL: exit $rc" ;;
*) bad "one ACTUAL: $line" ;;
esac

[ "$failures" -eq 0 ] || { echo "compare_many: $failures check(s) failed"; exit 1; }
echo "compare_many: all checks passed"
