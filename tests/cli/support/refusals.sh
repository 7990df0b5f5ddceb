# refusals.sh -- damaged inputs refused in one batch, each still judged as
# if alone (tests/cli/decoder_errors.sh, png_textures.sh), sourced after
# prelude.sh. The sourcing script sets tmp (its scratch folder, holding
# scene_NAME.json for each NAME and an out/ folder) and bin.
#
# refusals_render WHAT NAME...: renders every $tmp/scene_NAME.json in one
# batch into $tmp/out/. A batch reports a bad scene and goes on, so it must
# exit 1 with one line per scene and then "N of N scenes failed"; when it
# does not add up (its exit, its count, its number of lines), refusals_alone
# is 1 and every scene is rendered alone by refusal_of, for its own exit and
# lines (WHAT names the batch in that note).
refusals_render() {
    what=$1
    shift
    n=$#
    scenes=""
    for name in "$@"; do scenes="$scenes $tmp/scene_$name.json"; done
    # shellcheck disable=SC2086 # one word a scene (mktemp's folder has no blanks)
    "$bin" render $scenes -o "$tmp/out/" >/dev/null 2>"$tmp/batch.err"
    rc=$?
    refusals_alone=0
    [ "$rc" -eq 1 ] && [ "$(wc -l < "$tmp/batch.err")" -eq $((n + 1)) ] &&
        [ "$(tail -n 1 "$tmp/batch.err")" = "scene render: $n of $n scenes failed" ] ||
        refusals_alone=1
    [ "$refusals_alone" -eq 1 ] &&
        echo "$what's batch: exit $rc: $(cat "$tmp/batch.err"); each alone:"
}

# refusal_of NAME: NAME's refusal into $tmp/err (its lines of the batch,
# found in the shell, or its own render's when alone), its exit status in
# rc and the picture it must not have written in out.
refusal_of() {
    out=$tmp/out/scene_$1.png
    if [ "$refusals_alone" -eq 1 ]; then
        out=$tmp/out/$1.png
        "$bin" render "$tmp/scene_$1.json" -o "$out" >/dev/null 2>"$tmp/err"
        rc=$?
    else
        rc=1
        : >"$tmp/err"
        while IFS= read -r line; do
            case $line in *"/scene_$1.json:"*) echo "$line" >>"$tmp/err" ;; esac
        done <"$tmp/batch.err"
    fi
}
