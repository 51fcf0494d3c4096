#!/bin/sh
# The lumped-mass model's growth rate (the largest real part of its roots)
# and its bowing root against s/c, with the
# paper's quasi-static drag (these are (39)'s roots, to 1e-4 at 40
# segments) and with the wire's own velocity in its drag (full), for the
# example body (examples/sortie.ini) on a light wire at 50 m/s: the damping
# the wire's motion adds (docs/design.md, "Beyond the paper").
#   sh tools/lumped_plot.sh BUILD OUT.png
# `make lumped-plot` writes docs/lumped-full-drag.png; tests/host/test_lumped.sh
# remakes it in a scratch directory and compares byte for byte.
B=${1:-build}; OUT=${2:-docs/lumped-full-drag.png}
set -e
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
C=examples/sortie.ini
c=$("$B/bin/towsim" --lumped -c $C --tas 50 --cable 100 --wire-mass-per-m 0 | sed -n 's/.* c_m=\([^ ]*\) .*/\1/p')
for d in quasi-static full; do
    i=0
    while [ $i -le 40 ]; do
        sg=$(awk -v i=$i 'BEGIN{ printf "%.6g", exp(log(0.3) + (log(30) - log(0.3)) * i / 40) }')
        s=$(awk -v a="$sg" -v c="$c" 'BEGIN{ printf "%.6g", a * c }')
        "$B/bin/towsim" --lumped -c $C --tas 50 --cable "$s" --wire-mass-per-m 0 --drag $d |
            awk -v sg="$sg" '$1 == "bowing" { b = $2 } $1 == "growth" { g = $2 } END { printf "%s %s %s\n", sg, b, g }' >> "$t/$d.dat"
        i=$((i + 1))
    done
done
gnuplot <<GP
set terminal pngcairo size 1100,640 font 'DejaVu Sans,12' background rgb 'white'
set output '$OUT'
set title 'Lumped-mass model, example body, light wire, 50 m/s, 40 segments: real parts of the roots, per unit tau' noenhanced
set xlabel 's/c'
set ylabel 'real part of the root (1/tau; > 0 grows)'
set logscale x
set grid lc rgb '#b0b0b0'
set key outside below horizontal
set xrange [0.3:30]
set yrange [-1.2:0.45]
set arrow from 0.3,0 to 30,0 nohead lc rgb 'black' lw 1
plot '$t/quasi-static.dat' u 1:3 w lines lw 3 lc rgb 'black' t 'growth rate, quasi-static drag (the paper: (39)): > 0 unstable', \
     '$t/full.dat' u 1:3 w lines lw 3 dt 2 lc rgb 'black' t 'growth rate, full drag (the wire moving through the air)', \
     '$t/quasi-static.dat' u 1:2 w lines lw 1.5 lc rgb '#b00000' t 'bowing root, quasi-static drag', \
     '$t/full.dat' u 1:2 w lines lw 1.5 dt 2 lc rgb '#b00000' t 'bowing root, full drag'
GP
