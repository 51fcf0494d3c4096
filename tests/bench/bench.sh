#!/bin/sh
# make bench: instructions per advisory update by callgrind (deterministic:
# the difference of two run lengths removes start-up), and median ns.
B=${1:-build}
X=$B/bench/bench_update
set -e
instr() { # mode n [case] -> total instructions; a failing run stops the bench
    log=$(mktemp)
    if ! valgrind --tool=callgrind --error-exitcode=3 --callgrind-out-file=/dev/null "$X" "$@" >"$log" 2>&1; then
        echo "bench run '$*' failed:" >&2; cat "$log" >&2; rm -f "$log"; exit 1
    fi
    sed -n 's/.*Collected : *\([0-9]*\).*/\1/p' "$log"; rm -f "$log"
}
per() { # mode n1 n2 [case]
    a=$(instr "$1" "$2" $4) || exit 1; b=$(instr "$1" "$3" $4) || exit 1
    echo $(( (b - a) / ($3 - $2) ))
}
out=$B/bench/bench.txt
t=$(per table 200 1200) || exit 1
tf=$(per table 200 1200 full) || exit 1
tb=$(per table 200 1200 box) || exit 1
e=$(per exact 2 6) || exit 1
# the damping watch per IMU sample: the steady state with its fits (a set
# of 9 every 75 s of a 600 s window) and the filters alone, the signal's
# own cost taken off; the fits' count from the program
sig=$(per signal 35000 72500) || exit 1
wf=$(( $(per watch 35000 72500) - sig )) || exit 1
sig2=$(per signal 5000 25000) || exit 1
wn=$(( $(per watchnofit 5000 25000) - sig2 )) || exit 1
f1=$("$X" watch 35000 | sed -n 's/fits \([0-9]*\).*/\1/p'); f2=$("$X" watch 72500 | sed -n 's/fits \([0-9]*\).*/\1/p')
perfit=$(( (wf - wn) * (72500 - 35000) / (f2 - f1) ))
{
echo "instructions per full advisory update, its two inputs set and tow_adv_update (x86-64, gcc -O2, callgrind):"
echo "  table path, sortie mix:        $t"
echo "  table path, a body stable over the whole table (the scan runs to the bottom): $tf"
echo "  table path, sortie mix with a tolerance box of +-15 % on every coefficient: $tb ($(awk -v a="$tb" -v b="$t" 'BEGIN { printf "%.2f", a / b }')x the nominal)"
echo "  exact double path:             $e"
echo "  ratio exact / table:           $((e / t)) (worst case $((e / tf)))"
echo "the damping watch (x86-64, callgrind; 50 Hz IMU, 600 s window, a fit set every 75 s):"
echo "  per IMU sample, filters and lagged products: $wn"
echo "  per IMU sample, with the fits spread over the samples: $wf"
echo "  per fit (one of the 9 a set; the most one sample costs): $perfit"
echo "  per second of flight: $((50 * wf)), $(awk -v a="$wf" -v b="$t" 'BEGIN { printf "%.2f", 50 * a / (10 * b) }')x the advisory's own at 10 Hz ($((10 * t)))"
"$X" time
} | tee "$out"
sh tests/bench/record.sh bench "$out"
