# plot_tradeoffs.gp -- the speed/accuracy plot of `make bench`: for each scene
# of the sweep's CSV, median milliseconds per frame (log) against RMSE in
# 1/255 (log), one series per knob, the presets labelled, the Pareto front
# drawn through the starred rows, each row's p10-p90 time spread as a bar.
# Usage: gnuplot -e "csv='docs/tradeoffs.csv'; png='docs/tradeoffs.png'" tools/plot_tradeoffs.gp
# Columns (BENCH_SWEEP_CSV_HEADER, bench/bench_sweep.h): 1 scene, 2 knob, 3 value,
# 4 reference, 5 ms_median, 6 ms_p10, 7 ms_p90, 8 gl_ms, 9 rmse, 10 psnr,
# 11 mean_abs, 12 p99_abs, 13 pct_over_3, 14 pareto, 15 predicted.

if (!exists("csv")) csv = 'docs/tradeoffs.csv'
if (!exists("png")) png = 'docs/tradeoffs.png'

set datafile separator ','
set datafile missing 'nan'

# The scenes, in the CSV's order (column 1 of every line but the header).
scenes = system(sprintf("awk -F, 'NR > 1 && !seen[$1]++ { printf \"%%s \", $1 }' '%s'", csv))
nscenes = words(scenes)
if (nscenes < 1) {
    print sprintf("plot_tradeoffs.gp: %s has no rows", csv)
    exit
}

set terminal pngcairo size (760 * nscenes), 640 font 'DejaVu Sans,10' noenhanced
set output png
set multiplot layout 1, nscenes title "Speed against accuracy (scene bench --sweep): lower left is better"

set logscale xy
set grid xtics ytics mxtics mytics lc rgb '#dddddd'
set xlabel 'median wall-clock ms per frame (log)'
set ylabel 'RMSE against the reference, 1/255 (log)'
set key outside bottom center horizontal maxrows 4 font ',9'
set pointsize 1.1
# One colour and point shape per knob (the sweep has at most 11).
set linetype 1 lc rgb '#1f77b4' pt 7
set linetype 2 lc rgb '#ff7f0e' pt 5
set linetype 3 lc rgb '#2ca02c' pt 9
set linetype 4 lc rgb '#d62728' pt 11
set linetype 5 lc rgb '#9467bd' pt 13
set linetype 6 lc rgb '#8c564b' pt 6
set linetype 7 lc rgb '#e377c2' pt 4
set linetype 8 lc rgb '#7f7f7f' pt 8
set linetype 9 lc rgb '#bcbd22' pt 10
set linetype 10 lc rgb '#17becf' pt 12
set linetype 11 lc rgb '#393b79' pt 14
set linetype 12 lc rgb '#637939' pt 1
# The data's own range (not whole decades), with a margin.
set autoscale xfix
set autoscale yfix
set offsets graph 0.03, graph 0.05, graph 0.06, graph 0.06
set format x '%g'
set format y '%g'
# 1-2-5 ticks: a narrow range (the pool's errors) still gets labels.
set xtics (0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000)
set ytics (0.01, 0.02, 0.03, 0.05, 0.07, 0.1, 0.15, 0.2, 0.3, 0.5, 0.7, 1, 1.5, 2, 3, 5, 7, 10, 15, 20, 30, 50, 70, 100)

# NaN outside the selected scene (and knob), so each series has its rows only.
on(s) = strcol(1) eq s
row(s, k) = on(s) && strcol(2) eq k

do for [i = 1:nscenes] {
    s = word(scenes, i)
    ref = system(sprintf("awk -F, -v s='%s' 'NR > 1 && $1 == s { print $4; exit }' '%s'", s, csv))
    set title sprintf("%s (reference: %s)", s, ref)
    # The starred rows in order of time (filtered here: a NaN between them
    # would break the line into pieces).
    front = sprintf("< awk -F, -v s='%s' 'NR > 1 && $1 == s && $14 == 1 { print $5 \",\" $9 }' '%s' | sort -g", s, csv)
    # This scene's knobs (the sweep skips those a scene cannot use).
    knobs = system(sprintf("awk -F, -v s='%s' 'NR > 1 && $1 == s && $2 != \"preset\" && !seen[$2]++ { printf \"%%s \", $2 }' '%s'", s, csv))
    plot \
        csv using (on(s) ? $5 : NaN):(on(s) ? $9 : NaN):(on(s) ? $6 : NaN):(on(s) ? $7 : NaN) \
            with xerrorbars lc rgb '#bbbbbb' pt -1 notitle, \
        front using 1:2 with lines lw 2 dt 2 lc rgb '#444444' title 'Pareto front', \
        for [n = 1:words(knobs)] csv \
            using (row(s, word(knobs, n)) ? $5 : NaN):(row(s, word(knobs, n)) ? $9 : NaN) \
            with linespoints lt n lw 1.5 title word(knobs, n), \
        csv using (row(s, 'preset') ? $5 : NaN):(row(s, 'preset') ? $9 : NaN) \
            with points pt 5 ps 1.6 lc rgb 'black' title 'presets', \
        csv using (row(s, 'preset') ? $5 : NaN):(row(s, 'preset') ? $9 : NaN):3 \
            with labels offset 0, 1.1 font ',9' notitle
}
unset multiplot
