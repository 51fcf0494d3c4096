#!/bin/sh
# The lumped-mass model of wire and body (issue 19), a short version of
# `make lumped-report`:
#  - tests/lumped_check: with quasi-static drag and a light wire, the
#    eigenvalues converge to the roots of sextic (39) at order 2, and after
#    Richardson extrapolation to 1e-6 or better; the limit converges to the
#    exact path's s_min_exact (1e-6 after extrapolation) for the example
#    body and 5 random bodies, and is told apart from (44); EA to infinity
#    (1/EA), the wire's weight to zero, the Schur complement against the
#    whole pencil, node mass to zero (full drag); the heavy wire with
#    quasi-static drag (weight and inertia): the weight alone lengthens the
#    example body's limit, the inertia alone shortens it by more, both
#    shorten it, the two add to first order, mass to zero gives the light
#    wire, order 2 in N, the body/wire split from 0.3 to 0.9 leaves it
#    where it is; the wire's own velocity damps bowing;
#  - towsim --lumped on its command line: --limit's one line (its value
#    equal to the library's, the extrapolated one to the exact path's
#    s_min_exact_m, towplan --exact-out, to 1e-6), --cable's named modes beside
#    (39)'s roots, and the usage errors (exit 2) for a segment count below 4
#    or above 1000, a drag word that is not one of the two, a negative wire
#    mass;
#  - towplan --lumped: its columns s_min_full_drag_m (empty: stable at every
#    length) and s_min_heavy_wire_m equal towsim --lumped at the same point;
#  - docs/lumped-full-drag.png regenerates byte for byte;
#  - towsim --lumped --integrate (the nonlinear model in time, full or
#    quasi-static drag, a wire with inertia) grows at its eigenvalues' rate
#    where they say it grows; --heavy-wire weight-only has nothing to
#    integrate (exit 2).
B=${1:-build}
t=$(mktemp -d); lc=; trap '[ -n "$lc" ] && kill $lc 2>/dev/null; rm -rf "$t"' EXIT
# lumped_check on one core while the programs' checks below run on the other; its lines last
"$B/tests/lumped_check" > "$t/check" 2>&1 &
lc=$!
S="$B/bin/towsim"
C=examples/sortie.ini
# --limit: the format, and the extrapolated value against the exact path
# (towplan --exact-out: ref_advise in double, at towplan's ISA density)
"$B/bin/towplan" -c $C --tas 50:50:5 -o "$t/band.csv" --exact-out "$t/ex.csv" 2>/dev/null || exit 1
rho=$(sed -n 2p "$t/band.csv" | cut -d, -f4)
col=$(head -1 "$t/ex.csv" | tr ',' '\n' | grep -n '^s_min_exact_m$' | cut -d: -f1)
sex=$(grep '^band,' "$t/ex.csv" | cut -d, -f"$col")
line=$("$S" --lumped -c $C --tas 50 --rho "$rho" --limit --wire-mass-per-m 0 --segments 80 --richardson) || exit 1
echo "  $line"
printf '%s\n' "$line" | grep -Eq '^s_min_m=[0-9.]+ sigma=[0-9.]+ drag=quasi-static segments=80 richardson=20,40,80$' ||
    { echo "towsim --limit: unexpected line"; exit 1; }
lm=$(printf '%s\n' "$line" | sed 's/^s_min_m=\([^ ]*\) .*/\1/')
awk -v a="$lm" -v b="$sex" 'BEGIN{ d = a / b - 1; if (d < 0) d = -d; printf "  lumped %s, the exact path (towplan --exact-out) %s: %.2e\n", a, b, d;
    exit !(d < 1e-6) }' || { echo "the lumped limit is not the exact path's"; exit 1; }
# the config's wire by default (0.02 kg/m, weight and inertia): shorter than
# the light wire's; its weight alone (a diagnostic) longer, its inertia alone
# shorter still
lim() { "$S" --lumped -c $C --tas 50 --rho "$rho" --limit --segments 80 --richardson "$@" | sed 's/^s_min_m=\([^ ]*\) .*/\1/'; }
heavy=$(lim) && hw=$(lim --heavy-wire weight-only) && hi=$(lim --heavy-wire inertia-only) || exit 1
awk -v h="$heavy" -v w="$hw" -v i="$hi" -v l="$lm" 'BEGIN{ printf "  the config heavy wire (0.02 kg/m): %s m (weight only %s, inertia only %s) against the light wire %s m\n", h, w, i, l;
    exit !(w > l * 1.03 && i < l * 0.96 && h < l * 0.99 && h > i) }' ||
    { echo "the config's heavy wire: weight should lengthen, inertia shorten, both shorten"; exit 1; }
"$S" --lumped -c $C --tas 50 --rho "$rho" --limit | grep -q ' heavy_wire=both$' || { echo "--limit: no heavy_wire=both"; exit 1; }
# full drag: the example body is stable at every length
"$S" --lumped -c $C --tas 50 --limit --drag full --wire-mass-per-m 0 --segments 20 > "$t/full" || exit 1
grep -q '^s_min_m=none sigma=none drag=full segments=20$' "$t/full" || { echo "full drag:"; cat "$t/full"; exit 1; }
# --cable: the three modes named, beside (39)'s roots, within 1e-3 at 40 segments
"$S" --lumped -c $C --tas 50 --cable 60 --wire-mass-per-m 0 > "$t/modes" || exit 1
sed 's/^/  /' "$t/modes"
for m in pendulum bowing pitching; do
    awk -v m="$m" '$1 == m { d = ($2 - $4)^2 + ($3 - $5)^2; r = $4^2 + $5^2; found = 1; exit !(d < 1e-6 * r) }
                   END { if (!found) exit 1 }' "$t/modes" || { echo "mode $m: not named or not near (39)"; exit 1; }
done
"$S" --lumped -c $C --tas 50 --cable 60 --drag full --segments 10 --wire-mass-per-m 0 > "$t/modes" || exit 1
grep -q '^wire  *9 modes' "$t/modes" && [ $(grep -c '^wire  *-' "$t/modes") -eq 9 ] || { echo "full drag, 10 segments: want 9 first-order wire modes"; cat "$t/modes"; exit 1; }
# towplan --lumped: the two columns, each the lumped model's own value at the point's airspeed and density
"$B/bin/towplan" -c $C --tas 40:60:20 --lumped -o "$t/lband.csv" 2>/dev/null || { echo "towplan --lumped failed"; exit 1; }
head -1 "$t/lband.csv" | grep -q ',binding,s_min_full_drag_m,s_min_heavy_wire_m$' || { echo "towplan --lumped: columns"; exit 1; }
n=0
tail -n +2 "$t/lband.csv" | while IFS=, read alt p tk rho v smin smax s51 sex slat slatx bind full heavy; do
    [ -z "$full" ] || { echo "towplan --lumped: the example body has a full-drag limit at $v m/s: $full"; exit 1; }
    want=$("$S" --lumped -c $C --tas "$v" --rho "$rho" --limit --segments 80 --richardson | sed 's/^s_min_m=\([^ ]*\) .*/\1/')
    # 1e-6: the heavy wire's pencil has a rounding floor near 1e-7 (EA / T 1e7 in the QZ's backward
    # error; docs/measurements.md), and towplan's density is a float printed to 9 digits, so towsim's
    # --rho is another double (1.2e-7 apart measured); weight only would be 6 % off, 40 segments 2e-4
    awk -v a="$heavy" -v b="$want" -v v="$v" 'BEGIN{ d = a / b - 1; if (d < 0) d = -d; printf "  towplan --lumped at %s m/s: heavy wire %s, towsim %s\n", v, a, b;
        exit !(d < 1e-6) }' || { echo "towplan's heavy-wire column is not towsim's"; exit 1; }
done || exit 1
# the nonlinear model in time (a wire with mass) against its own
# eigenvalues: a body whose (39) pendulum limit binds (mu m_w 2.9), 10 m at
# 95.972 m/s, where full drag still leaves the pendulum unstable: the body's
# displacement grows at the eigenvalues' rate (within 3 %: the fit of an
# oscillation's envelope; 0.8 % measured, the body raised 0.01 mm); at 40 m
# both decay. Quasi-static drag with the heavy wire's inertia: 10 m grows
# (0.3 % measured) and so does 40 m (a pendulum-bound body)
sed -e 's/^mass_kg = .*/mass_kg = 30.6704617/' -e 's/^pitch_inertia_kgm2 = .*/pitch_inertia_kgm2 = 57.3050652/' \
    -e 's/^cd = .*/cd = 0.535541534/' -e 's/^czw = .*/czw = 4.46180058/' -e 's/^cma = .*/cma = -0.32550016/' \
    -e 's/^cmq = .*/cmq = -0.438542157/' $C > "$t/low.ini"
for run in "full 10" "full 40" "quasi-static 10" "quasi-static 40"; do
    set -- $run
    line=$("$S" --lumped -c "$t/low.ini" --tas 95.972 --cable $2 --drag $1 --segments 6 --ea-over-t 100 --integrate) || exit 1
    echo "  $line"
    g=$(printf '%s' "$line" | sed 's/.*growth_rate=\([^ ]*\).*/\1/'); e=$(printf '%s' "$line" | sed 's/.*eigen_growth=\([^ ]*\).*/\1/')
    awk -v g="$g" -v e="$e" -v s=$2 -v d=$1 'BEGIN{ if (s == 10 || d == "quasi-static") { r = g / e - 1; if (r < 0) r = -r; exit !(e > 0 && r < 0.03) }
        exit !(g < 0 && e < 0) }' || { echo "the time-domain run disagrees with the eigenvalues at $2 m ($1 drag)"; exit 1; }
done
"$S" --lumped -c $C --tas 50 --cable 40 --integrate --heavy-wire weight-only >/dev/null 2>&1; rc=$?
[ $rc -eq 2 ] || { echo "towsim --lumped --integrate --heavy-wire weight-only: exit $rc, want 2"; exit 1; }
# --cable with the heavy wire: the body's three modes named, each with its share, the wire's apart
"$S" --lumped -c $C --tas 50 --cable 46 > "$t/hmodes" || exit 1
for m in pendulum bowing pitching; do
    awk -v m="$m" '$1 == m { found = 1; exit !($6 > 0.9) } END { if (!found) exit 1 }' "$t/hmodes" ||
        { echo "heavy wire: mode $m not named or not the body's"; cat "$t/hmodes"; exit 1; }
done
grep -q '^wire_growth ' "$t/hmodes" && awk '$1 == "wire" && $3 + 0 < 1000 && $6 + 0 >= 0.5 { exit 1 }' "$t/hmodes" ||
    { echo "heavy wire: the wire's modes not apart"; exit 1; }
# the full-drag plot under docs/ is current (make lumped-plot)
sh tools/lumped_plot.sh "$B" "$t/plot.png" || exit 1
cmp -s "$t/plot.png" docs/lumped-full-drag.png || { echo "docs/lumped-full-drag.png is not what 'make lumped-plot' makes"; exit 1; }
echo "  docs/lumped-full-drag.png: regenerates byte for byte"
# usage errors
for a in "--segments 3" "--segments 1001" "--segments 12.5" "--drag viscous" "--wire-mass-per-m -0.01" "--cable 0" \
         "--heavy-wire light" "--body-share 0" "--body-share 1.5"; do
    "$S" --lumped -c $C --tas 50 $a --limit >/dev/null 2>"$t/e"; rc=$?
    [ $rc -eq 2 ] || { echo "towsim --lumped $a: exit $rc, want 2"; exit 1; }
    echo "  $a: exit 2, $(head -1 "$t/e")"
done
"$S" --lumped -c $C --tas 50 >/dev/null 2>&1; rc=$?
[ $rc -eq 2 ] || { echo "towsim --lumped without --limit or --cable: exit $rc"; exit 1; }
wait $lc; rc=$?; lc=
sed 's/^/  /' "$t/check" | grep -v '^   *cd ' | head -80
[ $rc -eq 0 ] || { echo "lumped_check failed"; exit 1; }
exit 0
