# render.sh -- the render-and-compare helpers the model tests share
# (tests/cli/mesh.sh, model_honesty.sh), sourced after prelude.sh. The
# sourcing script sets tmp (its scratch folder) and defines die().
# Every render runs with -v, its lines kept in OUT.log: the picture and
# what -v says come from one process (a render's picture does not depend
# on -v).
render() { # scene out [options]
    s=$1 o=$2
    shift 2
    "$bin" render "$tmp/$s" -o "$tmp/$o" -v "$@" 2>"$tmp/$o.log" ||
        die "render $s failed: $(cat "$tmp/$o.log")"
}
# psnr A B: the PSNR in dB `scene compare` prints ("inf" for identical).
psnr() {
    "$bin" compare "$tmp/$1" "$tmp/$2" 2>&1 | sed -n 's/.*PSNR \([^ ]*\) .*/\1/p'
}
