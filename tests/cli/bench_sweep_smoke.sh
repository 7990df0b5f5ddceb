#!/bin/sh
# bench_sweep_smoke.sh -- the machinery of `scene bench --sweep` on tiny
# images (--size 64x48): the earth (CPU reference; 2 frames a row, one in
# each of the sweep's two passes) and a small water-and-sphere scene (the
# GL path's converged reference, since the ray caster cannot render water;
# 1 frame a row, so one pass: the second pass is the earth's machinery as
# much as the water's, and the water's repeated its reference-preset row,
# a 480-cell water, and its sessions for some 1.7 s of CPU). Checks the CSV's header, its rows
# (one per knob setting the scene can use, and none it cannot), that PSNR
# agrees with RMSE, that 8 slices score worse than 512, that the Pareto
# column is what an independent recomputation (awk) gives, that the prose
# around the Markdown's generated part survives and its stars match the
# CSV, that the plot script draws a PNG from the CSV, and that a bad folder
# is refused. Run from the repository root (tests/run-all.sh sets SCENE_BIN).
. "$(dirname "$0")/prelude.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM

header='scene,knob,value,reference,ms_median,ms_p10,ms_p90,gl_ms,rmse,psnr,mean_abs,p99_abs,pct_over_3,pareto,predicted'

cat >"$tmp/tiny.json" <<'EOF'
{
  "camera": { "position": [0, 3, 5], "look_at": [0, 0, 0] },
  "image": { "width": 64, "height": 48 },
  "lights": [ { "position": [5, 5, 5] } ],
  "materials": {
    "w": { "diffuse": [0, 0.2, 0.3], "specular": [1, 1, 1], "shininess": 20 },
    "ball": { "diffuse": [0.8, 0.3, 0.2], "specular": [1, 1, 1], "shininess": 30 }
  },
  "objects": [
    { "type": "water", "scale": [3, 0.4, 3], "resolution": [40, 40], "material": "w",
      "waves": [ { "origin": [0.3, 0.3], "falloff": 2, "amplitude": 0.3,
                   "time_rate": -6, "frequency": 16 } ] },
    { "type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "ball" }
  ]
}
EOF

# The rows each scene must have: presets, and the knobs it can use.
earth_rows='preset,default preset,draft preset,high preset,reference
sphere_slices,8/4 sphere_slices,16/8 sphere_slices,32/16 sphere_slices,48/24 sphere_slices,64/32
sphere_slices,128/64 sphere_slices,256/128 sphere_slices,512/256 sphere_impostor,true
filter,nearest filter,bilinear filter,trilinear filter,anisotropic_2 filter,anisotropic_4
filter,anisotropic_8 filter,anisotropic_16 msaa,0 msaa,2 msaa,4 msaa,8
lighting,per_pixel lighting,per_vertex'
tiny_rows='preset,default preset,draft preset,high preset,reference
sphere_slices,8/4 sphere_slices,16/8 sphere_slices,32/16 sphere_slices,48/24 sphere_slices,64/32
sphere_slices,128/64 sphere_slices,256/128 sphere_slices,512/256 sphere_impostor,true
water_resolution,15 water_resolution,30 water_resolution,60 water_resolution,120
water_resolution,240 water_resolution,480 water_normals,analytic
water_normals,finite_difference water_normals,per_pixel water_refine,0 water_refine,1
water_refine,2 water_refine,4
msaa,0 msaa,2 msaa,4 msaa,8 lighting,per_pixel lighting,per_vertex'

# check_sweep NAME DIR EXPECTED_ROWS REFERENCE
check_sweep() {
    name=$1 dir=$2 rows=$3 ref=$4
    csv="$dir/tradeoffs.csv"
    if [ "$(head -n 1 "$csv")" = "$header" ]; then
        ok "$name: the CSV header has the 15 columns"
    else
        bad "$name: CSV header: $(head -n 1 "$csv")"
    fi
    want=$(echo "$rows" | wc -w)
    got=$(($(wc -l <"$csv") - 1))
    # The CSV has "anisotropic 2"; the list above writes it with '_'.
    actual=$(awk -F, 'NR > 1 { v = $3; gsub(/ /, "_", v); print $2 "," v }' "$csv" | sort)
    expected=$(echo "$rows" | tr ' ' '\n' | sed '/^$/d' | sort)
    if [ "$got" -eq "$want" ] && [ "$actual" = "$expected" ]; then
        ok "$name: $got rows, one per setting the scene can use"
    else
        bad "$name: rows differ (got $got, want $want):"
        echo "$actual" >"$tmp/actual" && echo "$expected" >"$tmp/expected"
        diff "$tmp/expected" "$tmp/actual"
    fi
    if awk -F, -v ref="$ref" 'NR > 1 && (NF != 15 || $4 != ref) { exit 1 }' "$csv"; then
        ok "$name: every row has 15 fields and the reference '$ref'"
    else
        bad "$name: a row with another field count or reference"
    fi
    # Measured and scored: positive times, PSNR = 20 log10(255 / RMSE).
    if awk -F, 'NR > 1 {
            if (!($5 > 0) || !($6 <= $5) || !($5 <= $7) || !($9 > 0)) exit 1
            d = $10 - 20 * log(255 / $9) / log(10); if (d < -0.01 || d > 0.01) exit 1
        }' "$csv"; then
        ok "$name: times positive with p10 <= median <= p90; PSNR agrees with RMSE"
    else
        bad "$name: a row with bad figures:"; cat "$csv"
    fi
    coarse=$(awk -F, '$2 == "sphere_slices" && $3 == "8/4" { print $9 }' "$csv")
    fine=$(awk -F, '$2 == "sphere_slices" && $3 == "512/256" { print $9 }' "$csv")
    if awk -v c="$coarse" -v f="$fine" 'BEGIN { exit !(c > 1.5 * f) }'; then
        ok "$name: 8/4 slices RMSE $coarse > 1.5 x 512/256 slices RMSE $fine"
    else
        bad "$name: 8/4 slices RMSE $coarse vs 512/256 $fine"
    fi
    # The Pareto column against an independent recomputation: a row is off
    # the front when another of its scene is both faster and more accurate.
    if awk -F, 'NR > 1 { n++; s[n] = $1; t[n] = $5; e[n] = $9; p[n] = $14 }
        END {
            for (i = 1; i <= n; i++) {
                front = 1
                for (j = 1; j <= n; j++)
                    if (j != i && s[j] == s[i] && t[j] < t[i] && e[j] < e[i]) front = 0
                if (front != p[i]) { print "row " i ": pareto " p[i] ", expected " front; bad = 1 }
            }
            exit bad
        }' "$csv"; then
        ok "$name: the pareto column matches a recomputation from ms_median and rmse"
    else
        bad "$name: the pareto column is wrong"
    fi
    md="$dir/tradeoffs.md"
    stars=$(grep -c '^| ★ |' "$md")
    front=$(awk -F, 'NR > 1 && $14 == 1' "$csv" | wc -l)
    if [ "$stars" -eq "$front" ] && [ "$front" -ge 1 ]; then
        ok "$name: the Markdown stars $stars rows, as the CSV marks"
    else
        bad "$name: $stars stars in the Markdown, $front rows on the front in the CSV"
    fi
}

# The earth: CPU reference. Prose around an old generated part survives.
mkdir -p "$tmp/earth"
{
    echo "# My notes"
    echo "PROSE BEFORE"
    echo '<!-- sweep:begin (generated by `scene bench --sweep`; edits between these lines are overwritten) -->'
    echo "OLD TABLE"
    echo '<!-- sweep:end -->'
    echo "PROSE AFTER"
} >"$tmp/earth/tradeoffs.md"
start=$(date +%s)
if "$bin" bench scenes/earth.json --sweep "$tmp/earth" --size 64x48 --frames 2 --warmup 0 \
        >"$tmp/earth.log" 2>&1; then
    ok "earth: the sweep ran ($(($(date +%s) - start)) s)"
    check_sweep earth "$tmp/earth" "$earth_rows" "cpu 64spp"
    md="$tmp/earth/tradeoffs.md"
    if grep -q '^# My notes$' "$md" && grep -q '^PROSE BEFORE$' "$md" &&
       grep -q '^PROSE AFTER$' "$md" && ! grep -q 'OLD TABLE' "$md" &&
       grep -q '^| | knob | value | ms |' "$md" && grep -q 'Targets (earth)' "$md"; then
        ok "earth: the Markdown's prose survives, the old table is replaced"
    else
        bad "earth: tradeoffs.md:"; cat "$md"
    fi
else
    bad "earth: the sweep failed:"; cat "$tmp/earth.log"
fi

# Water: the GL reference.
start=$(date +%s)
if "$bin" bench "$tmp/tiny.json" --sweep "$tmp/tiny" --size 64x48 --frames 1 --warmup 0 \
        >"$tmp/tiny.log" 2>&1; then
    ok "tiny water scene: the sweep ran ($(($(date +%s) - start)) s)"
    check_sweep tiny "$tmp/tiny" "$tiny_rows" "gl converged"
    if grep -q '^# Speed against accuracy' "$tmp/tiny/tradeoffs.md" &&
       grep -q 'GL path at its converged highest setting' "$tmp/tiny/tradeoffs.md"; then
        ok "tiny water scene: a new tradeoffs.md names the GL reference"
    else
        bad "tiny water scene: tradeoffs.md:"; cat "$tmp/tiny/tradeoffs.md"
    fi
else
    bad "tiny water scene: the sweep failed:"; cat "$tmp/tiny.log"
fi

# The plot, from the earth's CSV.
if command -v gnuplot >/dev/null 2>&1 && [ -f "$tmp/earth/tradeoffs.csv" ]; then
    if gnuplot -e "csv='$tmp/earth/tradeoffs.csv'; png='$tmp/plot.png'" \
            tools/plot_tradeoffs.gp >"$tmp/gnuplot.log" 2>&1 &&
       [ "$(head -c 4 "$tmp/plot.png" | od -An -c | tr -d ' ')" = '211PNG' ]; then
        ok "tools/plot_tradeoffs.gp draws a PNG from the CSV"
    else
        bad "the plot:"; cat "$tmp/gnuplot.log"
    fi
else
    echo "skip: gnuplot not installed"
fi

# A folder that is a file is refused, with one line and a non-zero status.
: >"$tmp/afile"
if "$bin" bench scenes/earth.json --sweep "$tmp/afile" --size 64x48 --frames 1 \
        >"$tmp/bad.log" 2>&1; then
    bad "--sweep into a file succeeded"
elif grep -q 'not a folder' "$tmp/bad.log" && [ "$(wc -l <"$tmp/bad.log")" -eq 1 ]; then
    ok "--sweep into a file is refused: $(cat "$tmp/bad.log")"
else
    bad "--sweep into a file: $(cat "$tmp/bad.log")"
fi

if [ "$failures" -ne 0 ]; then
    echo "bench_sweep_smoke: $failures failure(s)"
    exit 1
fi
echo "bench_sweep_smoke: all passed"
