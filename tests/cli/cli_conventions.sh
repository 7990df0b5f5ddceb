#!/bin/sh
# cli_conventions.sh -- the conventions every command keeps: --help lists
# exactly what the command accepts (each option in it is accepted, in each
# of its forms; every other command's option is refused with exit 2), a
# missing value is named as such, --version prints the one version, "--"
# ends the options, usage errors exit 2 and failures 1, and every line on
# stderr begins with "scene CMD: ".
. "$(dirname "$0")/prelude.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
commands="render view check effects compare bench reference quality"

# run ARGS...: the command's exit status in $rc, its outputs in $tmp/out, $tmp/err
run() {
    "$bin" "$@" >"$tmp/out" 2>"$tmp/err"
    rc=$?
}
# expect_usage CMD WHAT MESSAGE ARGS...: exit 2, exactly MESSAGE on stderr, nothing on stdout
expect_usage() {
    cmd=$1 what=$2 want=$3
    shift 3
    run "$@"
    got=$(cat "$tmp/err")
    if [ "$rc" -eq 2 ] && [ "$got" = "$want" ] && [ ! -s "$tmp/out" ]; then
        ok "$what: exit 2, '$got'"
    else
        bad "$what: exit $rc, stderr '$got' (expected 2, '$want')"
    fi
}

# The options of a --help text, one a line: "LONG SHORT METAVAR" ("-" for
# none). The option column is the 21 characters after the indent.
options_of() {
    awk '/^  -/ {
        left = substr($0, 3, 21); sub(/ +$/, "", left)
        n = split(left, f, " "); short = "-"; i = 1
        if (f[1] ~ /^-.,$/) { short = substr(f[1], 1, 2); i = 2 }
        print f[i], short, (n > i ? f[i + 1] : "-")
    }' "$1"
}
# A valid value for each metavar the helps use.
sample() {
    case $1 in
    FILE) echo "$tmp/x.png" ;; A:B) echo 0:1 ;; N | W) echo 3 ;; PRESET) echo draft ;;
    WxH) echo 64x48 ;; T) echo 0.5 ;; F) echo 0.01 ;; NAME) echo egl ;; DIR) echo "$tmp" ;;
    SIZE) echo 512M ;; KEY=VALUE) echo camera.fov=45 ;; EXT) echo png ;;
    *) echo "no sample value for $1" >&2; echo "?" ;;
    esac
}

: > "$tmp/all"
for c in $commands; do
    run "$c" --help
    [ "$rc" -eq 0 ] && [ -s "$tmp/out" ] && [ ! -s "$tmp/err" ] || bad "$c --help: exit $rc"
    cp "$tmp/out" "$tmp/help.$c"
    options_of "$tmp/help.$c" > "$tmp/options.$c"
    [ -s "$tmp/options.$c" ] || bad "$c --help lists no options"
    cat "$tmp/options.$c" >> "$tmp/all"
done
sort -u -o "$tmp/all" "$tmp/all"

for c in $commands; do
    # Each option of the help, in every form, parses: followed by --help it
    # ends in that help, exit 0.
    accepted=0
    help=$(cat "$tmp/help.$c"; echo x)
    help=${help%x}
    while read -r long short metavar; do
        forms=""
        if [ "$metavar" = "-" ]; then
            forms="$long"
            [ "$short" = "-" ] || forms="$forms|$short"
        else
            v=$(sample "$metavar")
            forms="$long $v|$long=$v"
            [ "$short" = "-" ] || forms="$forms|$short $v|$short$v"
        fi
        old_ifs=$IFS
        IFS='|'
        for form in $forms; do
            IFS=$old_ifs
            # Its stdout held by the shell, with an "x" after it so that no
            # trailing newline is lost: compared with the help as cmp would,
            # without a cmp and a cat for each of ~160 forms.
            # shellcheck disable=SC2086 # the form is split on purpose
            out=$("$bin" "$c" $form --help 2>"$tmp/err"; echo "x$?")
            rc=${out##*x} out=${out%x*}
            # --version, first, answers itself; every other option goes on to --help.
            [ "$long" = --version ] && out=$help
            if [ "$rc" -ne 0 ] || [ "$out" != "$help" ]; then
                bad "$c $form: refused (exit $rc: $(cat "$tmp/err")) though --help lists it"
            fi
            accepted=$((accepted + 1))
        done
        IFS=$old_ifs
        # A value left out is named as such.
        if [ "$metavar" != "-" ]; then
            expect_usage "$c" "$c $long (no value)" "scene $c: option '$long' needs a value ($metavar)" "$c" "$long"
        fi
    done < "$tmp/options.$c"
    ok "$c: the $accepted forms of the options its --help lists are accepted"
    # Every option some other command takes, and this one's help does not
    # list, is refused.
    # (Its own options' lines and the message matched by the shell, not by
    # a grep and a cat for each of ~300 options.)
    refused=0
    own=$(cat "$tmp/options.$c")
    while read -r long short metavar; do
        case "
$own" in *"
$long "*) continue ;; esac
        err=$("$bin" "$c" "$long" x 2>&1 >"$tmp/out")
        rc=$?
        if [ "$rc" -ne 2 ] || [ "$err" != "scene $c: unknown option '$long' (see scene $c --help)" ]; then
            bad "$c $long: exit $rc, '$err' (not in its --help: expected exit 2)"
        fi
        refused=$((refused + 1))
    done < "$tmp/all"
    ok "$c: the $refused options of other commands that its --help does not list are refused"
    expect_usage "$c" "$c -Z" "scene $c: unknown option '-Z' (see scene $c --help)" "$c" -Z
    # --version: the one version, from core/base/version.h.
    run "$c" --version
    want=$(sed -n 's/^#define SCN_VERSION "\(.*\)"$/scene \1/p' core/base/version.h)
    [ "$rc" -eq 0 ] && [ "$(head -n 1 "$tmp/out")" = "$want" ] ||
        bad "$c --version: exit $rc, '$(head -n 1 "$tmp/out")' (expected '$want')"
done
ok "every command's --version says '$want'"
run --version
[ "$rc" -eq 0 ] && [ "$(head -n 1 "$tmp/out")" = "$want" ] && grep -q "^effect ABI [0-9]*\.[0-9]*$" "$tmp/out" &&
    grep -q "^image module ABI [0-9]*$" "$tmp/out" && ok "scene --version: $(tr '\n' ';' < "$tmp/out")" ||
    bad "scene --version: exit $rc, $(cat "$tmp/out")"

# view never offers a backend it refuses.
grep -q -- "--backend\|osmesa" "$tmp/help.view" && bad "view --help offers --backend"
grep -q -- "--backend" "$tmp/help.view" || ok "view --help offers no --backend"

# No display: a hint (after the scene is validated), exit 1.
env -u DISPLAY -u WAYLAND_DISPLAY "$bin" view scenes/earth.json >"$tmp/out" 2>"$tmp/err"
rc=$?
hint="scene view: no display (DISPLAY/WAYLAND_DISPLAY unset): run under xvfb-run, or use \`scene render\`"
[ "$rc" -eq 1 ] && [ "$(cat "$tmp/err")" = "$hint" ] && ok "view without a display: exit 1, '$hint'" ||
    bad "view without a display: exit $rc, '$(cat "$tmp/err")'"

# Values: usage errors, exit 2, with the prefix.
expect_usage render "--quality hihg" "scene render: --quality hihg: unknown preset (expected draft, default, high or reference)" render scenes/earth.json -o "$tmp/x.png" --quality hihg
expect_usage render "--size 800" "scene render: --size 800: expected WxH, each 1..16384" render scenes/earth.json -o "$tmp/x.png" --size 800
expect_usage render "-o without a value" "scene render: option '-o' needs a value (FILE)" render scenes/earth.json -o
expect_usage render "--verbose=1" "scene render: option '--verbose' takes no value" render scenes/earth.json --verbose=1
expect_usage render "an ambiguous abbreviation" "scene render: option '--eff' is ambiguous (see scene render --help)" render --eff x
run render --effects-f --help
[ "$rc" -eq 0 ] && ok "render --effects-f: an unambiguous abbreviation is accepted" || bad "render --effects-f: exit $rc"
# check takes several scenes (effect_contract.sh); a command of one SCENE
# refuses a second.
expect_usage bench "a second SCENE" "scene bench: unexpected argument 'b.json'" bench a.json b.json
expect_usage scene "no command" "scene: no command given (see scene --help)"
expect_usage scene "an unknown command, near one" "scene: unknown command 'rendr' (did you mean 'render'? see scene --help)" rendr
expect_usage scene "an unknown command" "scene: unknown command 'frobnicate' (see scene --help)" frobnicate
# What the user typed is echoed printable: a --set key that is not UTF-8
# is refused as the parser refuses such a file; C0 and C1 controls (ESC,
# U+009B, the one-character CSI) come out as '?'.
expect_usage render "--set with a key not UTF-8" "scene render: --set ??=3: the key is not valid UTF-8 text" \
    render scenes/earth.json -o "$tmp/x.png" --set "$(printf '\377\376=3')"
expect_usage render "an unknown option holding C0 and C1 controls" \
    "scene render: unknown option '--q?1m?[2J' (see scene render --help)" \
    render scenes/earth.json -o "$tmp/x.png" "$(printf -- '--q\302\2331m\033[2J')"
expect_usage render "--size holding a C1 control" "scene render: --size 8?0: expected WxH, each 1..16384" \
    render scenes/earth.json -o "$tmp/x.png" --size "$(printf '8\302\2330')"
# --format names a folder's images: elsewhere refused, not ignored (the
# output would be PNG whatever it said). -o FILE's case is in tests/bad_input.
expect_usage render "--format with -o -" "scene render: --format exr: only with -o DIR/ (-o - writes PNG, or raw RGB with --raw)" \
    render scenes/earth.json -o - --format exr
[ -f "$tmp/x.png" ] && bad "a usage error wrote $tmp/x.png"

# --opt=value, -ovalue and "--" ending the options.
run render scenes/earth.json --size=32x24 -o"$tmp/eq.png"
[ "$rc" -eq 0 ] && [ -s "$tmp/eq.png" ] && ok "render --size=32x24 -oFILE renders" || bad "render --size=32x24 -oFILE: exit $rc: $(cat "$tmp/err")"
cat > "$tmp/-v.json" <<JSON
{ "camera": { "position": [0, 0, 10], "look_at": [0, 0, 0] },
  "materials": { "m": { "diffuse": [0.8, 0.8, 0.8] } },
  "objects": [ { "type": "sphere", "radius": 3, "material": "m" } ] }
JSON
(cd "$tmp" && "$bin" check -- -v.json >out 2>err)
rc=$?
if [ "$rc" -eq 0 ] && grep -q "^-v.json: ok" "$tmp/out"; then
    ok "check -- -v.json: after \"--\", -v.json is the SCENE"
else
    bad "check -- -v.json: exit $rc: $(cat "$tmp/err")"
fi

# A failure exits 1, and every line on stderr (the library's log too) has the prefix.
run check "$tmp/no_such.json"
[ "$rc" -eq 1 ] && grep -q "^scene check: $tmp/no_such.json: " "$tmp/err" && ok "a missing scene: exit 1, prefixed" ||
    bad "check of a missing scene: exit $rc, '$(cat "$tmp/err")'"
run render scenes/earth.json -o "$tmp/v.png" --size 32x24 -v
lines=$(wc -l < "$tmp/err")
unprefixed=$(grep -cv "^scene render: " "$tmp/err")
[ "$rc" -eq 0 ] && [ "$lines" -gt 3 ] && [ "$unprefixed" -eq 0 ] &&
    ok "render -v: all $lines lines on stderr begin with 'scene render: '" ||
    { bad "render -v: exit $rc, $unprefixed of $lines lines unprefixed:"; grep -v "^scene render: " "$tmp/err" | head -n 5; }

[ "$failures" -eq 0 ]
