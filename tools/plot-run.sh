#!/usr/bin/env bash
# Plots a kjosim-cli CSV (docs/model.md §5 columns) as a 4-panel PNG with gnuplot (Debian: gnuplot-nox).
#   bash tools/plot-run.sh run.csv docs/default-scenario.png "title"
set -euo pipefail
csv="$1"; png="$2"; title="${3:-KJO Sim run}"; imax="${4:-8}"
gnuplot <<GP
set terminal pngcairo size 1400,1000 font "DejaVu Sans,11" noenhanced
set output "$png"
set datafile separator ","
set key autotitle columnhead
set multiplot layout 2,2 title "$title"
set grid
set xlabel "time (s)"
d = 180/pi
set ylabel "knee angle (deg)"
set yrange [-5:125]
plot "$csv" every 10 using 1:(\$2*d) with lines lw 2 lc rgb "#0072B2" title "theta_d", \
     "" every 10 using 1:(\$3*d) with lines lw 2 lc rgb "#E69F00" title "theta", \
     0 with lines dt 2 lc rgb "#555555" notitle, 120 with lines dt 2 lc rgb "#555555" title "stops 0/120 deg"
set autoscale y
set ylabel "sliding surface s (rad/s)"
set yrange [-0.3:1.6]
plot "$csv" every 10 using 1:7 with lines lw 2 lc rgb "#009E73" title "s", 0 with lines dt 2 lc rgb "#555555" notitle
set autoscale y
set ylabel "motor current (A)"
set yrange [-$imax-1:$imax+1]
plot "$csv" every 10 using 1:8 with lines lw 1.5 lc rgb "#D55E00" title "current (applied)", \
     $imax with lines dt 2 lc rgb "#555555" title "+-i_max", -$imax with lines dt 2 lc rgb "#555555" notitle
set autoscale y
set ylabel "adaptive estimates"
plot "$csv" every 10 using 1:10 with lines lw 2 lc rgb "#0072B2" title "psi_1 (B/km)", \
     "" every 10 using 1:11 with lines lw 2 lc rgb "#E69F00" title "psi_2 (-tau_g/km)", \
     "" every 10 using 1:12 with lines lw 2 lc rgb "#009E73" title "psi_3 (A/km)", \
     "" every 10 using 1:13 with lines lw 2 lc rgb "#CC79A7" title "psi_4 (-tau_k/km)"
unset multiplot
GP
