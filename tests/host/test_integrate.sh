#!/bin/sh
# towsim's time-domain runs of (37) confirm the advisory: for the example
# body at several speeds, 10 % below the advised exact lower limit the
# bowing oscillation grows, 10 % above it decays, and the measured growth
# rate equals the largest real part of the sextic's roots (within 2 %).
B=${1:-build}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
printf 't_s,cable_m,tas_mps\n0,100,35\n0.1,100,50\n0.2,100,80\n' > "$t/v.csv"
"$B/bin/towreplay" --config examples/sortie.ini -o "$t/a.csv" "$t/v.csv" 2>/dev/null || exit 1
# columns: 3 tas_mps, 18 s_min_exact_m
tail -n +2 "$t/a.csv" | cut -d, -f3,18 | while IFS=, read v sex; do
    for f in 0.9 1.1; do
        s=$(awk -v a="$sex" -v f="$f" 'BEGIN{printf "%.4f", a*f}')
        line=$("$B/bin/towsim" --integrate --config examples/sortie.ini --tas "$v" --cable "$s") || exit 1
        echo "  $line"
        g=$(printf '%s' "$line" | sed 's/.*growth_rate \([^ ]*\).*/\1/')
        r=$(printf '%s' "$line" | sed 's/.*max_real_root \([^ ]*\).*/\1/')
        awk -v g="$g" -v r="$r" -v f="$f" 'BEGIN{
            if (f < 1 && !(g > 0)) { print "not growing below the limit"; exit 1 }
            if (f > 1 && !(g < 0)) { print "not decaying above the limit"; exit 1 }
            d = g - r; if (d < 0) d = -d; a = r < 0 ? -r : r;
            if (d > 0.02 * a) { print "growth rate " g " vs root " r; exit 1 } }' || exit 1
    done
done
