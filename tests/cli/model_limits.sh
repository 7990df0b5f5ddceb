#!/bin/sh
# model_limits.sh -- the hostile model files of issue 22, each made here
# by tools/modelgen.c at the issue's size, are refused before Assimp reads
# them (core/geom/model_gltf_check.c, core/geom/model_glb.c, core/geom/model_obj_check.c,
# core/geom/model_estimate.c): exit 1, one line naming the file and the place
# (FILE:LINE:COL in a .gltf, FILE: byte N in a .glb, FILE:LINE in an OBJ),
# no output file, in under 10 s, within 1 GiB of address space. Before:
#   deep-gltf 200000 (extras nested 200 000 deep, 400 KB)   SIGSEGV
#   chain-gltf 20000 (20 000 nested nodes)                  SIGSEGV
#   huge-chunk-glb (300 bytes, JSON chunk 0xfffffff0)        4.1 GB, 24 s
#   groups-obj 100000 o                                      minutes
#   extbin-gltf 1200 600 (40 MB .bin) under --memory-limit 50M: rendered at
#     562 MB peak (and imported whole to look up a texture by role)
# and the valid skin without inverseBindMatrices, as .gltf and .glb
# (SIGSEGV inside Assimp), renders as the same triangle without a skin does.
. "$(dirname "$0")/prelude.sh"
gen=$build/bin/modelgen
[ -x "$gen" ] || { echo "model_limits: no $gen (run make)"; exit 1; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/model_limits.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
mkdir "$tmp/out"
cat > "$tmp/m.json" <<'EOF'
{
  "camera": { "position": [0.3, 0.3, 3], "look_at": [0.3, 0.3, 0] },
  "image": { "width": 32, "height": 24 },
  "lights": [ { "position": [1, 1, 5] } ],
  "materials": { "m": { "diffuse": [1, 0, 0] } },
  "objects": [ { "type": "mesh", "file": "none.gltf", "material": "m" } ]
}
EOF
model() { "$gen" "$@" >/dev/null || { bad "modelgen $*"; exit 1; }; }
model deep-gltf "$tmp/deep.gltf" 200000
model chain-gltf "$tmp/chain.gltf" 20000
model cycle-gltf "$tmp/cycle.gltf"
model required-gltf "$tmp/meshopt.gltf" EXT_meshopt_compression
model required-gltf "$tmp/unlit.gltf" KHR_materials_unlit
model huge-chunk-glb "$tmp/huge.glb"
model groups-obj "$tmp/objects.obj" 100000 o
model groups-obj "$tmp/groups.obj" 12000 g
model skin-gltf "$tmp/skin.gltf"
model skin-glb "$tmp/skin.glb"
model extbin-gltf "$tmp/big.gltf" 1200 600

# The address-space limit shows a refusal allocates nothing large; the
# sanitizer build reserves terabytes of shadow memory, so it runs without.
limit_as() {
    case $build in *sanitize*) ;; *) ulimit -v 1048576 ;; esac
}

# refused NAME PATTERN ARGS...: `scene ARGS` exits 1 within 10 s, one line
# on stderr matching PATTERN (grep -E), nothing on stdout, no output file.
refused() {
    name=$1 pattern=$2
    shift 2
    start=$(date +%s)
    ( limit_as; exec timeout 60 "$bin" "$@" ) >"$tmp/stdout" 2>"$tmp/err"
    rc=$?
    took=$(($(date +%s) - start))
    lines=$(wc -l < "$tmp/err" | tr -d ' ')
    if [ $rc -eq 1 ] && [ "$lines" -eq 1 ] && [ ! -s "$tmp/stdout" ] &&
       [ -z "$(ls "$tmp/out")" ] && [ "$took" -lt 10 ] && grep -Eq "$pattern" "$tmp/err"; then
        ok "$name: exit 1 in ${took}s, one line: $(cut -c 1-200 "$tmp/err")"
    else
        bad "$name: exit $rc in ${took}s, $lines line(s), out: $(ls "$tmp/out"): $(head -c 600 "$tmp/err")"
    fi
    rm -f "$tmp/out/"*
}
m=$tmp/m.json
file=objects.0.file
refused "extras nested 200 000 deep" \
    "objects\[0\]\.file: $tmp/deep\.gltf:[0-9]+:[0-9]+: JSON: nested deeper than 64 levels$" \
    render "$m" --set $file=deep.gltf -o "$tmp/out/a.png"
refused "a chain of 20 000 nodes" \
    "$tmp/chain\.gltf:[0-9]+:[0-9]+: node 256 is 257 levels deep, more than 256$" \
    check "$m" --set $file=chain.gltf
refused "a cycle of nodes" \
    "$tmp/cycle\.gltf:[0-9]+:[0-9]+: node [12] is its own ancestor \(glTF 2\.0 §3\.5\.2" \
    render "$m" --set $file=cycle.gltf -o "$tmp/out/a.png"
refused "extensionsRequired EXT_meshopt_compression" \
    "$tmp/meshopt\.gltf:[0-9]+:[0-9]+: the file requires the glTF extension 'EXT_meshopt_compression', which is not supported \(supported: KHR_materials" \
    render "$m" --set $file=meshopt.gltf -o "$tmp/out/a.png"
refused "a GLB whose JSON chunk says 0xfffffff0 bytes, --memory-limit 64M" \
    "$tmp/huge\.glb: byte 12: the JSON chunk says 4294967280 bytes, the GLB has 280 after its header$" \
    render "$m" --set $file=huge.glb -o "$tmp/out/a.png" --memory-limit 64M
refused "an OBJ of 100 000 'o' groups" \
    "$tmp/objects\.obj:620001: more than 10000 'o' statements" \
    check "$m" --set $file=objects.obj
refused "a .gltf with a 40 MB .bin under --memory-limit 50M" \
    "m\.json: needs about [0-9.]+ MiB of memory .*over the budget of 50\.0 MiB .*the largest model, $tmp/big\.gltf, about" \
    render "$m" --set $file=big.gltf -o "$tmp/out/a.png" --memory-limit 50M
# The same file as a texture's model by role: importing it to find the
# texture is refused before it starts.
refused "the same .gltf as a texture's model, --memory-limit 50M" \
    "m\.json: texture 't': reading its model $tmp/big\.gltf needs about [0-9.]+ MiB of memory, over the budget of 50\.0 MiB" \
    render "$m" --set 'textures.t={"model":"big.gltf","role":"base_color"}' \
        --set materials.m.texture=t --set $file=unlit.gltf -o "$tmp/out/a.png" --memory-limit 50M

# Accepted: 'g' groups past the 'o' limit (Assimp reads them in linear
# time), and the skin.
if "$bin" check "$m" --set $file=groups.obj >/dev/null 2>"$tmp/err"; then
    ok "12 000 'g' groups are read"
else
    bad "12 000 'g' groups: $(cat "$tmp/err")"
fi
if "$bin" render "$m" --set $file=skin.gltf -o "$tmp/skin.png" 2>"$tmp/err" &&
   "$bin" render "$m" --set $file=skin.glb -o "$tmp/skin_glb.png" 2>>"$tmp/err" &&
   "$bin" render "$m" --set $file=unlit.gltf -o "$tmp/plain.png" 2>>"$tmp/err" &&
   "$bin" render "$m" --set $file=unlit.gltf --set objects.0.scale=[0.5,0.5,0.5] \
       -o "$tmp/small.png" 2>>"$tmp/err"; then
    if "$bin" compare "$tmp/skin.png" "$tmp/plain.png" 2>&1 | grep -q 'PSNR inf'; then
        ok "a skin without inverseBindMatrices renders as the same triangle unskinned"
    else
        bad "skin.gltf differs from the triangle: $("$bin" compare "$tmp/skin.png" "$tmp/plain.png" 2>&1)"
    fi
    # The .glb form: its JSON chunk read at an offset, the skin hidden all the same.
    if "$bin" compare "$tmp/skin_glb.png" "$tmp/plain.png" 2>&1 | grep -q 'PSNR inf'; then
        ok "the same skin in a .glb renders as the triangle unskinned"
    else
        bad "skin.glb differs from the triangle: $("$bin" compare "$tmp/skin_glb.png" "$tmp/plain.png" 2>&1)"
    fi
    # The comparison can see a difference: the triangle at half size.
    if "$bin" compare "$tmp/skin.png" "$tmp/small.png" 2>&1 | grep -q 'PSNR inf'; then
        bad "the half-size triangle compares identical: the comparison sees nothing"
    else
        xfail "the triangle at half size differs from the skinned one"
    fi
else
    bad "skin.gltf or unlit.gltf does not render: $(cat "$tmp/err")"
fi

if [ "$failures" -ne 0 ]; then
    echo "model_limits: $failures check(s) failed"
    exit 1
fi
echo "model_limits: all checks passed"
